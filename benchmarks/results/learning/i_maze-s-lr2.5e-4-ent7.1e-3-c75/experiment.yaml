date: 2026-12-24
world: dmlab
question: >-
  The I-maze screen, sample 4 of 4: how far do Nav A3C+D2, Nav A3C* and FF A3C* get in 1M agent steps
  with lr 2.5e-4, entropy 7.1e-3 and chunks of 75?
changes: >-
  trainer=batched over 2 x 2 envs with the rate held constant; lr, entropy and chunk length drawn
  (docs/experiments.md, "2026-12-24: the I-maze screen")
command: >-
  O="trainer=batched trainer.anneal_lr=false trainer.envs_per_worker=2 trainer.lr=2.5e-4
  loss.entropy_coeff=7.1e-3 trainer.chunk_len=75"; python benchmarks/learning.py --maze i_maze --agents
  nav_a3c_d2 --seeds 0 --steps 1000000 --out benchmarks/results/learning/i_maze-s-lr2.5e-4-ent7.1e-3-c75 $O && python
  benchmarks/learning.py --maze i_maze --agents ff_a3c,nav_a3c --seeds 0 --steps 1000000 --out
  benchmarks/results/learning/i_maze-s-lr2.5e-4-ent7.1e-3-c75 $O agent.options.reward_clip=true
seeds: [0]
budget: 1000000 agent steps
verdict: >-
  Nav A3C+D2 first again, the two clipped agents the lowest of the screen: AUC Nav A3C+D2 34.6 > Nav
  A3C* 18.1 > FF A3C* 16.5 (finals 28.2, 38.2, 21.5). Nav A3C+D2 climbs to 46-59 per 100k agent steps
  over 0.3-0.8M, then falls to 22-27 over the last 0.2M, its entropy rising from 1.05 (0.25-0.5M) to
  1.75 (0.75-1M). The strongest entropy bonus of the four holds both clipped agents near uniform
  (entropy 1.96 and 1.89 over the last 250k; uniform is 2.08) until 0.8M, after which they climb (FF
  A3C* 27-28 per 100k, Nav A3C* 28-32). FF A3C* was cut at 572k agent steps by a session's end and
  resumed from its checkpoint.
