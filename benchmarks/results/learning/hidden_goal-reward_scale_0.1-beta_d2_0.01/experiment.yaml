date: 2026-12-18
world: earlier
question: >-
  With unclipped rewards scaled by 0.1 (the goal worth 1 in the loss, an apple 0.1), does Nav A3C+D2
  seed 0 take off sooner and score above the AUC of 20.7 it needed to make the D2 lead exceed the
  spread?
changes: >-
  Rewards scaled by 0.1 in the A3C loss (agent.options.reward_scale=0.1), a tenth of the default
  depth weight (loss.beta_d2=0.01), the sync collector (trainer.collector=sync); 1M agent steps
  (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-reward_scale_0.1-beta_d2_0.01 trainer=batched
  trainer.collector=sync loss.beta_d2=0.01 agent.options.reward_scale=0.1
seeds: [0]
budget: 1000000 agent steps
verdict: >-
  No: take-off 0.61M (the defaults 0.60M, clipped 0.48M), AUC 12.2, final 20.6, under both the
  clipped run (19.1, 33.9) and the unclipped defaults (16.2, 49.6); no further seeds were run.
