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
  AUC Nav A3C+D2 31.9 > FF A3C* 22.5 > Nav A3C* 21.3; against sample 1, Nav A3C+D2 and Nav A3C*
  lower (44.2, 24.3), FF A3C* higher (18.4). Nav A3C+D2 climbs to 47 per episode at 0.9-1M (final 49.0), its entropy down to
  1.0. FF A3C* leaves random at 0.2M and climbs to 35 (final 38.2). Nav A3C* leaves random at 0.3M,
  holds 40-50 per episode over 0.8-0.95M, then falls back to random within 25k agent steps at 0.95M
  (final 8.8; its entropy back from 1.5 to 1.95 and a gradient norm of 64 just before), as Static 1's
  Nav A3C+D2 seed 1 did under a constant rate. FF A3C* ran in the same directory first (its
  checkpoint out of git), then the second command with --agents nav_a3c.
