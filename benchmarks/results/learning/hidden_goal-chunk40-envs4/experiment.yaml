date: 2026-12-18
world: earlier
question: >-
  Do chunks of 40 over 4 envs (the defaults' 160 agent steps per update, in rows four times as long)
  bring Nav A3C+D2's take-off on hidden_goal sooner than the defaults' chunks of 10 over 16 envs
  (hidden_goal-beta_d2_0.1)?
changes: >-
  Chunks of 40 agent steps over 2 envs per worker (4 envs) instead of 10 over 16, and the sync
  collector instead of the default async one (trainer.collector=sync trainer.chunk_len=40
  trainer.envs_per_worker=2); 1M agent steps (trainer.total_steps=1000000). This is what
  experiment=hidden_goal now names.
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0,1,2 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-chunk40-envs4 trainer=batched trainer.collector=sync
  trainer.chunk_len=40 trainer.envs_per_worker=2
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  Yes: every seed takes off sooner (0.33M, 0.21M, 0.31M against the defaults' 0.60M, 0.35M, 0.34M);
  mean AUC 32.1 (sd 5.6; 27.3, 38.2, 30.7) against 27.2 (sd 10.0), finals 54.4-56.2 (77-80 % of
  scripted 70.6).
