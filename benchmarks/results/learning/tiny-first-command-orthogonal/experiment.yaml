date: 2026-12-25
world: dmlab
question: With the orthogonal initialisation, does the first command learn on every seed (final at least 4 x random, 40)?
changes: >-
  agent.options.init=orthogonal (the default since 2026-12-25) and async batches of one chunk from each worker;
  otherwise the defaults of 2026-12-25 before the entropy bonus changed (loss.entropy_coeff=1e-2, today 3e-2).
command: for s in 0 1 2 3 4 5 6 7 8 9; do navrl-train seed=$s loss.entropy_coeff=1e-2 hydra.run.dir=benchmarks/results/learning/tiny-first-command-orthogonal/async-seed$s; done
compare: python benchmarks/first_command.py --table --out benchmarks/results/learning/tiny-first-command-orthogonal
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
budget: 150000 agent steps (3-4 minutes a run on 2 cores)
verdict: >-
  No: 8 of 10 learn (finals 75.6-85.1); seeds 2 and 6 end at 20.0 and 25.4, seed 2 pressing into the walls at the
  arms' ends as before. Seed 0 learns (75.6). The policy stays near uniform over the first 50k agent steps (median
  entropy 1.33-2.02) and sharpens between 50k and 100k; the failures sharpened onto the wall-pressing policy.
