date: 2026-12-18
world: earlier
question: >-
  Does a D1 head beside D2 (the paper's Nav A3C+D1D2) bring the take-off on hidden_goal sooner on
  seeds 0 and 1 than Nav A3C+D2 alone (0.60M and 0.35M)?
changes: >-
  Agent nav_a3c_d1d2 with the D1 weight at the paper's lowest divided by ten (loss.beta_d1=0.333,
  default 3.33), beta_d2 at the batched 0.1, the sync collector (trainer.collector=sync); 1M agent
  steps (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d1d2 --seeds 0,1 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-d1d2 trainer=batched trainer.collector=sync
  loss.beta_d1=0.333
seeds: [0, 1]
budget: 1000000 agent steps
verdict: >-
  No: neither seed takes off within 1M (AUC 7.3 and 5.1, finals 6.4 and 13.8, both under 5 x random
  14.4), against Nav A3C+D2's 16.2 and 35.8; the depth heads learn better, the policy does not. No
  third seed was run.
