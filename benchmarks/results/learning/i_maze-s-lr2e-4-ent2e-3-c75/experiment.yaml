date: 2026-12-24
world: dmlab
question: >-
  The I-maze screen, sample 2 of 4: how far do Nav A3C+D2, Nav A3C* and FF A3C* get in 1M agent steps
  with lr 2e-4, entropy 2e-3 and chunks of 75?
changes: >-
  trainer=batched over 2 x 2 envs with the rate held constant; lr, entropy and chunk length drawn
  (docs/experiments.md, "2026-12-24: the I-maze screen")
command: >-
  O="trainer=batched trainer.anneal_lr=false trainer.envs_per_worker=2 trainer.lr=2e-4
  loss.entropy_coeff=2e-3 trainer.chunk_len=75"; python benchmarks/learning.py --maze i_maze --agents
  nav_a3c_d2 --seeds 0 --steps 1000000 --out benchmarks/results/learning/i_maze-s-lr2e-4-ent2e-3-c75 $O && python
  benchmarks/learning.py --maze i_maze --agents ff_a3c,nav_a3c --seeds 0 --steps 1000000 --out
  benchmarks/results/learning/i_maze-s-lr2e-4-ent2e-3-c75 $O agent.options.reward_clip=true
seeds: [0]
budget: 1000000 agent steps
verdict: >-
  Running: FF A3C* done (AUC 22.5, final 38.2; it leaves random at 0.2M agent steps and climbs to 35
  over 0.9-1M); Nav A3C+D2 done (AUC 31.9, final 49.0, below sample 1's 44.2; it climbs to 47 per
  episode at 0.9-1M and its entropy falls to 1.0); still to run, the second command with
  --agents nav_a3c only.
