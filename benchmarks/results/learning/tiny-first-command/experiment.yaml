date: 2026-12-25
world: dmlab
question: Does the README's first command learn on every seed and every time, as a new user runs it (final at least 4 x random, 40)?
changes: >-
  none: navrl-train with the defaults of 2026-12-25 (Nav A3C+D2 with the orthogonal initialisation, tiny,
  trainer=batched with the async collector taking one chunk from each worker, entropy bonus 3e-2, 150k agent
  steps). Async seeds 0-9 were run as the screen of the bonus, before it became the default, with
  loss.entropy_coeff=3e-2 on the command line: the same configuration (train_config.json).
command: python benchmarks/first_command.py
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
budget: 150000 agent steps (3-4 minutes a run on 2 cores)
verdict: >-
  Yes: 17 of 17 runs learn, finals 43.3-85.4: async seeds 0-9 43.3-85.4, seed 0 three times 75.9, 81.6, 78.1, sync seeds 0-4 72.6-80.0. Every final is at least 4 x random (40); seed 7 is the lowest, on a plateau of 40-45 from 50k agent steps. Wall time 3.1-4.2 minutes on idle cores (sync seed 0 ran beside the test suite). A first run of target 3's slow checks, slow-learner-seed0 (python benchmarks/first_command.py --check slow-learner: 0.1 s added to every update, which raised the mean policy lag from 0.82-0.87 to 1.0), ended at 27.1: not learned, so timing may still decide; slow-learner-seed1 learned (71.25, lag 1.0); the other eight slow runs are to come.
