date: 2026-12-18
world: earlier
question: >-
  Do 32 envs per update (twice the defaults' rows, half as many updates) bring Nav A3C+D2's take-off
  on hidden_goal sooner on seeds 0 and 1?
changes: >-
  16 envs per worker, 32 in all, instead of 8 and 16 (trainer.envs_per_worker=16), the sync collector
  (trainer.collector=sync); 1M agent steps (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0,1 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-envs32 trainer=batched trainer.collector=sync
  trainer.envs_per_worker=16
seeds: [0, 1]
budget: 1000000 agent steps
verdict: >-
  No, later: seed 0 never takes off (AUC 4.1, final 8.7, under 5 x random), seed 1 takes off at 0.40M
  against 0.35M and levels off lower (AUC 20.9, final 32.1), against the defaults' 16.2 / 49.6 and
  35.8 / 57.7.
