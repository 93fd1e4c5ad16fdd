date: 2026-12-18
world: earlier
question: Do experiment=hidden_goal's chunks (40 agent steps over 2 envs per worker, 4 envs in all) help on tiny, enough to become the batched default?
changes: >-
  chunks of 40 over 2 envs per worker instead of 10 over 8 (trainer.chunk_len=40
  trainer.envs_per_worker=2); otherwise the batched defaults (async collector, beta_d2 0.1)
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2,nav_a3c,ff_a3c --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny-chunk40-envs4 trainer=batched trainer.chunk_len=40 trainer.envs_per_worker=2
seeds: [0, 1]
budget: 150000 agent steps
verdict: >-
  Mixed, so the default stays at chunks of 10: mean AUC FF A3C 51.6 (54.8, 48.4) against the defaults' 41.9,
  Nav A3C+D2 31.8 (35.9, 27.7) against 27.7, Nav A3C 23.4 (23.5, 23.3) against 32.7, its seed 1 falling
  back to a final 18.8 (tiny-final for the defaults).
