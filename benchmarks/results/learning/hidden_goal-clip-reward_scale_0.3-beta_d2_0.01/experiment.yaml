date: 2026-12-18
world: earlier
question: >-
  With rewards scaled by 0.3 before the clip (the goal keeps its clipped weight 1, an apple weighs
  0.3), does Nav A3C+D2 seed 0 take off sooner and score above the AUC of 20.7 it needed to make the
  D2 lead exceed the spread?
changes: >-
  Rewards scaled by 0.3 and clipped (agent.options.reward_scale=0.3 agent.options.reward_clip=true),
  a tenth of the default depth weight (loss.beta_d2=0.01), the sync collector
  (trainer.collector=sync); 1M agent steps (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-clip-reward_scale_0.3-beta_d2_0.01 trainer=batched
  trainer.collector=sync loss.beta_d2=0.01 agent.options.reward_scale=0.3 agent.options.reward_clip=true
seeds: [0]
budget: 1000000 agent steps
verdict: >-
  No: take-off 0.71M (clipped alone 0.48M, the unclipped defaults 0.60M), AUC 11.5, final 25.0, under
  both the clipped run (19.1, 33.9) and the defaults (16.2, 49.6); no further seeds were run.
