date: 2026-12-16
world: earlier
question: >-
  In a 200k screen, does a larger learning rate (1e-3) make Nav A3C+D2 learn hidden_goal sooner than the
  batched 3e-4?
changes: >-
  trainer.lr=1e-3 (the default: 3e-4, annealed), 200k agent steps (trainer.total_steps=200000), Nav A3C+D2
  only; otherwise the batched defaults of 2026-12-16 (2 x 8 envs, chunks of 10, entropy 1e-2, the sync
  collector, beta_d2=1; the command pins the last two, today's defaults being async and 0.1).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 200000
  --out benchmarks/results/learning/hidden_goal-s-lr1e-3 trainer=batched trainer.collector=sync
  loss.beta_d2=1 trainer.lr=1e-3
seeds: [0]
budget: 200000 agent steps
verdict: >-
  No: AUC 3.99, final 6.9, against 6.4 over the defaults' first 200k (hidden_goal-300k), no take-off
  (5 x random, 14.4).
