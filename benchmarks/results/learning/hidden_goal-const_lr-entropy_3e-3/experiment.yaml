date: 2026-12-17
world: earlier
question: >-
  Do the settings that learned Static 1 (entropy 3e-3, a constant learning rate) help on hidden_goal,
  for all three agents on seed 0 and for Nav A3C+D2 on seeds 0-2?
changes: >-
  No learning-rate annealing and a weaker entropy bonus (trainer.anneal_lr=false
  loss.entropy_coeff=3e-3 instead of 1e-2); the default async collector and beta_d2=0.1; 1M agent
  steps (trainer.total_steps=1000000). Unclipped rewards.
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0,1,2 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-const_lr-entropy_3e-3 trainer=batched
  trainer.anneal_lr=false loss.entropy_coeff=3e-3; python benchmarks/learning.py --maze hidden_goal
  --agents nav_a3c,ff_a3c --seeds 0 --steps 1000000 --out
  benchmarks/results/learning/hidden_goal-const_lr-entropy_3e-3 trainer=batched trainer.anneal_lr=false
  loss.entropy_coeff=3e-3
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  Nav A3C+D2 gains a little: mean AUC 29.7 (sd 11.2; 18.0, 40.3, 30.8) against the defaults' 27.2,
  finals 50.7-65.3 (the best on hidden_goal), take-offs 0.49M, 0.25M, 0.30M. But on seed 0 FF A3C
  collapses and recovers over and over and ends at 6.7 (AUC 7.8), under 5 x random, and Nav A3C
  reaches only 9.0 (final 17.4), so the defaults stay.
