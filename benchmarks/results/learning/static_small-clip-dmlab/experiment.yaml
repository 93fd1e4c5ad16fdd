date: 2026-12-24
world: dmlab
question: >-
  Static 1's baselines under Nav A3C+D2's trainer configuration (static_small-dmlab): is the mean AUC
  of Nav A3C+D2 above FF A3C*'s and Nav A3C*'s (paper 104.3, 41.3, 60.1), and what is the ratio of Nav
  A3C+D2's to Nav A3C*'s (paper 1.74)?
changes: >-
  static_small-dmlab's settings (trainer=batched, trainer.anneal_lr=false, loss.entropy_coeff=3e-3),
  rewards clipped (agent.options.reward_clip=true), 3M agent steps, FF A3C* and Nav A3C* on seeds 0
  and 1
command: >-
  S=benchmarks/results/learning/static_small-clip-dmlab; T="trainer=batched trainer.anneal_lr=false
  loss.entropy_coeff=3e-3 agent.options.reward_clip=true"; python benchmarks/learning.py --maze
  static_small --agents ff_a3c --seeds 0,1 --steps 3000000 --out $S $T && python benchmarks/learning.py
  --maze static_small --agents nav_a3c --seeds 0,1 --steps 3000000 --out $S $T
seeds: [0, 1]
budget: 3000000 agent steps
verdict: >-
  Not started: FF A3C* seed 0 first, after the I-maze's seeds 2 (i_maze-best).
