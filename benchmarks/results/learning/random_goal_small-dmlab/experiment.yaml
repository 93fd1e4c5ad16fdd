date: 2026-12-24
world: dmlab
question: >-
  Random Goal 1 under Static 1's trainer configuration (static_small-dmlab, the same layout): is the
  mean AUC of Nav A3C+D2 above FF A3C*'s (paper 71.1, 37.5), and does its best run reach the goal in
  at least 90 of 100 test episodes with later goals found in under 0.8 of the first's latency (paper
  14.0 s : 7.1 s)?
changes: >-
  static_small-dmlab's settings (trainer=batched, trainer.anneal_lr=false, loss.entropy_coeff=3e-3)
  on random_goal_small (the goal drawn from 11 candidates and the fruit re-placed every episode), 3M
  agent steps; FF A3C* with rewards clipped (agent.options.reward_clip=true)
command: >-
  R=benchmarks/results/learning/random_goal_small-dmlab; T="trainer=batched trainer.anneal_lr=false
  loss.entropy_coeff=3e-3"; python benchmarks/learning.py --maze random_goal_small --agents nav_a3c_d2
  --seeds 0,1 --steps 3000000 --out $R $T && python benchmarks/learning.py --maze random_goal_small
  --agents ff_a3c --seeds 0,1 --steps 3000000 --out $R $T agent.options.reward_clip=true
seeds: [0, 1]
budget: 3000000 agent steps
verdict: >-
  Running (FF A3C* seed 0, then seed 1 of each). Nav A3C+D2 seed 0: AUC 27.9 (paper 71.1), final
  54.2 (random 6.82, scripted 164.7); 10.5, 11.8, 19.4, 29.6, 42.5 and 51.2 per episode over the six
  half-millions, five times random first at 1.21M agent steps and half of scripted at 2.18M, the
  entropy from 1.5 to 0.7 and the explained variance from 0.1 to 0.6: still climbing at 3M.
