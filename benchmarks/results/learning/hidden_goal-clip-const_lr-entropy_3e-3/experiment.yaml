date: 2026-12-18
world: earlier
question: >-
  With the Static 1 settings (entropy 3e-3, a constant learning rate), how do the paper's clipped
  baselines do on hidden_goal, against Nav A3C+D2 with the same settings
  (hidden_goal-const_lr-entropy_3e-3)?
changes: >-
  No learning-rate annealing and a weaker entropy bonus (trainer.anneal_lr=false
  loss.entropy_coeff=3e-3 instead of 1e-2), rewards clipped (agent.options.reward_clip=true); the
  default async collector; 1M agent steps (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents ff_a3c,nav_a3c --seeds 0,1,2 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-clip-const_lr-entropy_3e-3 trainer=batched
  trainer.anneal_lr=false loss.entropy_coeff=3e-3 agent.options.reward_clip=true
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  FF A3C* stays stable and gains, mean AUC 23.2 (sd 8.9; 30.1, 26.3, 13.1), finals 41.9-50.9; Nav
  A3C* loses, 10.3 (sd 7.8; 18.3, 2.8, 9.8), seed 1 never taking off (final 4.2). The order becomes
  Nav A3C+D2 29.7 > FF A3C* > Nav A3C* (hidden_goal-static1-report).
