date: 2026-12-24
world: dmlab
question: >-
  The I-maze screen, sample 1 of 4: how far do Nav A3C+D2, Nav A3C* and FF A3C* get in 1M agent steps
  with lr 2.4e-4, entropy 2.7e-3 and chunks of 50?
changes: >-
  trainer=batched over 2 x 2 envs with the rate held constant; lr, entropy and chunk length drawn
  (docs/experiments.md, "2026-12-24: the I-maze screen")
command: >-
  O="trainer=batched trainer.anneal_lr=false trainer.envs_per_worker=2 trainer.lr=2.4e-4
  loss.entropy_coeff=2.7e-3 trainer.chunk_len=50"; python benchmarks/learning.py --maze i_maze --agents
  nav_a3c_d2 --seeds 0 --steps 1000000 --out benchmarks/results/learning/i_maze-s-lr2.4e-4-ent2.7e-3-c50 $O && python
  benchmarks/learning.py --maze i_maze --agents ff_a3c,nav_a3c --seeds 0 --steps 1000000 --out
  benchmarks/results/learning/i_maze-s-lr2.4e-4-ent2.7e-3-c50 $O agent.options.reward_clip=true
seeds: [0]
budget: 1000000 agent steps
verdict: >-
  All three leave random, in the paper's order: AUC Nav A3C+D2 44.2 > Nav A3C* 24.3 > FF A3C* 18.4,
  finals 58.2, 36.1, 40.4 (random 8.85). Nav A3C+D2 peaks at 71 per episode (0.5-0.6M) and falls back
  to about 40; Nav A3C* leaves random at 0.4M, FF A3C* climbs slowly from 0.2M, 37 over its last 100k.
