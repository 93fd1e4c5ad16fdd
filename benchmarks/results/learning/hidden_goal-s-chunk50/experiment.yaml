date: 2026-12-16
world: earlier
question: >-
  In a 200k screen, do the paper's chunks of 50 (800 agent steps per update) make Nav A3C+D2 learn
  hidden_goal sooner than the batched chunks of 10?
changes: >-
  trainer.chunk_len=50 (the default: 10), 200k agent steps (trainer.total_steps=200000), Nav A3C+D2 only;
  otherwise the batched defaults of 2026-12-16 (2 x 8 envs, Adam 3e-4 annealed, entropy 1e-2, the sync
  collector, beta_d2=1; the command pins the last two, today's defaults being async and 0.1).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 200000
  --out benchmarks/results/learning/hidden_goal-s-chunk50 trainer=batched trainer.collector=sync
  loss.beta_d2=1 trainer.chunk_len=50
seeds: [0]
budget: 200000 agent steps
verdict: >-
  No: AUC 5.09, final 4.4, against 6.4 over the defaults' first 200k (hidden_goal-300k), no take-off
  (5 x random, 14.4).
