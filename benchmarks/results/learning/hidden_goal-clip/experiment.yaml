date: 2026-12-17
world: earlier
question: >-
  Do the paper's reward-clipped baselines (Nav A3C*, FF A3C*) learn hidden_goal on every seed, where
  the unclipped Nav A3C did not, and how do they stand against Nav A3C+D2 (hidden_goal-beta_d2_0.1)?
  And does Nav A3C+D2 learn with clipped rewards (Nav A3C+D2*, seed 0)?
changes: >-
  Rewards clipped to [-1, 1] (agent.options.reward_clip=true) and the sync collector instead of the
  default async one (trainer.collector=sync); 1M agent steps (trainer.total_steps=1000000); Nav
  A3C+D2* at the batched default beta_d2=0.1, seed 0 only.
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c,ff_a3c --seeds 0,1,2 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-clip trainer=batched trainer.collector=sync
  agent.options.reward_clip=true; python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2
  --seeds 0 --steps 1000000 --out benchmarks/results/learning/hidden_goal-clip trainer=batched
  trainer.collector=sync agent.options.reward_clip=true
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  Clipping makes both baselines learn on every seed (take-off 0.28-0.48M): Nav A3C* mean AUC 21.7 (sd
  1.7; 22.0, 23.2, 19.9), FF A3C* 22.4 (sd 2.3; 24.5, 19.8, 22.8), but they level off, finals
  31.5-39.3, all under Nav A3C+D2's 44.1-57.7 (hidden_goal-report). Nav A3C+D2* seed 0 never takes
  off: AUC 6.4, final 7.6, under 5 x random (14.4).
