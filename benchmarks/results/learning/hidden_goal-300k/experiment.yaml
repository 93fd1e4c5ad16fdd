date: 2026-12-16
world: earlier
question: Does any of the three agents rise above random on hidden_goal within 300k agent steps with the batched defaults (seed 0 each)?
changes: >-
  Only the budget, 300k agent steps (trainer.total_steps=300000), on the batched defaults of 2026-12-16:
  16 envs (2 workers x 8), chunks of 10, Adam 3e-4 annealed, entropy 1e-2, the sync collector, beta_d2=1
  (train_config.json). The command pins trainer.collector=sync and loss.beta_d2=1, which today's batched
  defaults (async, 0.1) would change.
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2,nav_a3c,ff_a3c --seeds 0 --steps 300000
  --out benchmarks/results/learning/hidden_goal-300k trainer=batched trainer.collector=sync loss.beta_d2=1
seeds: [0]
budget: 300000 agent steps
verdict: >-
  No agent takes off (5 x random, 14.4, over 50k) within 300k: AUC FF A3C 8.05, Nav A3C+D2 6.60, Nav A3C
  3.76, finals 10.8, 4.5, 8.5 (random 2.87, scripted 70.6); FF A3C comes closest and Nav A3C+D2 levels
  off at 2-3 x random, so the 1M runs (hidden_goal) followed.
