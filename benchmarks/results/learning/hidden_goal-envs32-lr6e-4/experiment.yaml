date: 2026-12-18
world: earlier
question: >-
  With 32 envs per update at twice the learning rate (6e-4), so the weights move as far per agent
  step as with the defaults, does Nav A3C+D2's take-off on seeds 0 and 1 come back?
changes: >-
  32 envs (trainer.envs_per_worker=16) and twice the learning rate (trainer.lr=6e-4 instead of 3e-4),
  the sync collector (trainer.collector=sync); 1M agent steps (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0,1 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-envs32-lr6e-4 trainer=batched trainer.collector=sync
  trainer.envs_per_worker=16 trainer.lr=6e-4
seeds: [0, 1]
budget: 1000000 agent steps
verdict: >-
  No: seed 0 takes off at 0.54M (defaults 0.60M) but levels off low (AUC 11.6, final 25.2, against
  16.2 and 49.6), seed 1 at 0.68M against 0.35M (AUC 9.0, final 15.8, against 35.8 and 57.7); 32
  envs per update lower the AUC at either rate.
