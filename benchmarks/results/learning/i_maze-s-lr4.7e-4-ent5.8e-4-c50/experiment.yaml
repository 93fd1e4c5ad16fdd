date: 2026-12-24
world: dmlab
question: >-
  The I-maze screen, sample 3 of 4: how far do Nav A3C+D2, Nav A3C* and FF A3C* get in 1M agent steps
  with lr 4.7e-4, entropy 5.8e-4 and chunks of 50?
changes: >-
  trainer=batched over 2 x 2 envs with the rate held constant; lr, entropy and chunk length drawn
  (docs/experiments.md, "2026-12-24: the I-maze screen")
command: >-
  O="trainer=batched trainer.anneal_lr=false trainer.envs_per_worker=2 trainer.lr=4.7e-4
  loss.entropy_coeff=5.8e-4 trainer.chunk_len=50"; python benchmarks/learning.py --maze i_maze --agents
  nav_a3c_d2 --seeds 0 --steps 1000000 --out benchmarks/results/learning/i_maze-s-lr4.7e-4-ent5.8e-4-c50 $O && python
  benchmarks/learning.py --maze i_maze --agents ff_a3c,nav_a3c --seeds 0 --steps 1000000 --out
  benchmarks/results/learning/i_maze-s-lr4.7e-4-ent5.8e-4-c50 $O agent.options.reward_clip=true
seeds: [0]
budget: 1000000 agent steps
verdict: >-
  AUC Nav A3C+D2 38.9 > Nav A3C* 22.0 > FF A3C* 18.3, the paper's order. Nav A3C+D2 leaves random
  within 0.1M agent steps, its entropy down to 0.44 over 0.25-0.5M, holds 46-73 per episode over
  0.4-0.75M, then falls to 15-27 from 0.8M to the end (final 17.1), its entropy back up to 1.1. Nav
  A3C* swings between 14 and 35 per 100k (final 18.8), FF A3C* climbs slowly to 22-25 (final 30.4).
