date: 2026-12-21
world: dmlab
question: Does the README's first command learn on every seed, as a new user runs it (issue target - every final at least 4 x random)?
changes: none; navrl-train with its defaults (Nav A3C+D2, tiny, trainer=batched with the async collector, 150k agent steps), seeds 0-4, on DeepMind Lab's scale
command: for s in 0 1 2 3 4; do navrl-train seed=$s hydra.run.dir=benchmarks/results/learning/tiny-first-command/seed$s; done
seeds: [0, 1, 2, 3, 4]
budget: 150000 agent steps (4-6.5 minutes a run on 2 cores)
verdict: Every seed learns - finals 67.3-90.0 per episode (6.7-9.0 x random's 10.0; scripted 140.0), AUC 40.1-69.7 (seedN/summary.json).
