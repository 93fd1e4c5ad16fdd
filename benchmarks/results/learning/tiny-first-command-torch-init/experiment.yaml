date: 2026-12-21
world: dmlab
question: Does the README's first command learn on every seed, as a new user runs it (issue target - every final at least 4 x random)?
changes: >-
  none then; navrl-train with the defaults of 2026-12-21 (Nav A3C+D2, tiny, trainer=batched with the async
  collector, 150k agent steps), seeds 0-4, on DeepMind Lab's scale. Those defaults differ from today's in two
  ways: PyTorch's default initialisation (today agent.options.init=torch) and async updates that took the first
  two deliveries, whichever worker sent them (today one chunk from each worker).
command: for s in 0 1 2 3 4; do navrl-train seed=$s agent.options.init=torch hydra.run.dir=benchmarks/results/learning/tiny-first-command-torch-init/seed$s; done
seeds: [0, 1, 2, 3, 4]
budget: 150000 agent steps (4-6.5 minutes a run on 2 cores)
verdict: >-
  These five runs learn - finals 67.3-90.0 per episode (6.7-9.0 x random's 10.0; scripted 140.0), AUC 40.1-69.7
  (seedN/summary.json) - but the command did not: reruns of seed 0 ended at 25.4, 11.9 and, with the sync
  collector, 13.5 and 26.9, because seed 0's initial parameters fail (tiny-first-command-init). Superseded by
  tiny-first-command, with the orthogonal initialisation.
