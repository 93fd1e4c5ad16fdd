date: 2026-12-16
world: earlier
question: Does the async collector (trainer.collector=async, each update on every worker's rows) learn tiny as well per agent step as the sync collector?
changes: >-
  trainer.collector=async (the batched default was then sync; 8 worlds per worker, chunks of 10);
  Nav A3C+D2 ran with beta_d2 1, as conf/config.yaml then forced (overrides trainer=batched
  trainer.collector=async trainer.total_steps=150000)
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2 --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny-async trainer=batched trainer.collector=async
seeds: [0, 1]
budget: 150000 agent steps
verdict: >-
  Yes: AUC 48.1 and 46.2, final 70.0 and 69.6, against sync's 55.8 and 42.4, 69.7 and 66.9 (mean AUC 47.1
  against 49.1; docs/performance.md); with its 5-15 % speed gain async became the batched default.
