date: 2026-12-17
world: earlier
question: >-
  With clipped rewards, does Nav A3C+D2 learn hidden_goal when the depth loss is scaled down as
  clipping scales the goal down (beta_d2=0.01), and does the depth loss then beat Nav A3C* on the same
  rewards?
changes: >-
  Rewards clipped (agent.options.reward_clip=true), a tenth of the batched default depth weight
  (loss.beta_d2=0.01 instead of 0.1), the sync collector (trainer.collector=sync); 1M agent steps
  (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0,1,2 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-clip-beta_d2_0.01 trainer=batched trainer.collector=sync
  agent.options.reward_clip=true loss.beta_d2=0.01
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  It learns on every seed (take-off 0.41-0.48M) but only as well as Nav A3C*: mean AUC 21.8 (sd 2.4;
  19.1, 22.6, 23.7) against Nav A3C*'s 21.7, finals 33.9-40.9; with clipped rewards the depth loss
  does not help.
