date: 2026-12-17
world: earlier
question: Does any agent learn Static 1 (static_small) within 3M agent steps with the batched defaults, i.e. reach half the scripted score (29.1)?
changes: >-
  none from the defaults of its day (trainer=batched: the async collector, 16 envs, chunks of 10, Adam 3e-4
  annealed to 0 over the 3M, entropy 1e-2, beta_d2 0.1 for Nav A3C+D2); a 3M-step budget; one seed each
command: python benchmarks/learning.py --maze static_small --agents nav_a3c_d2,nav_a3c --seeds 0 --steps 3000000 --out benchmarks/results/learning/static_small trainer=batched
seeds: [0]
budget: 3000000 agent steps
verdict: >-
  No: Nav A3C+D2 AUC 5.98, 8.2 over its last 250k (final window 7.9; scripted 58.2, random 0.95), Nav A3C
  AUC 3.28, 4.2 over its last 250k (final 6.4); the policy stays near uniform (entropy 1.76-1.91) though the
  depth loss helps (1.8 x Nav A3C's AUC).
