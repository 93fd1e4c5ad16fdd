date: 2026-12-16
world: earlier
question: How do the three agents rank on tiny with the final batched defaults (async collector, 8 worlds per worker, chunks of 10, beta_d2 0.1 for Nav A3C+D2)?
changes: >-
  none from the defaults of its day (trainer=batched); the Nav A3C+D2 rows were rerun on 2026-12-17 after
  the config fix, with beta_d2 0.1 (their first rows, with beta_d2 1, are in tiny-final-beta_d2_1)
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2,nav_a3c,ff_a3c --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny-final trainer=batched
compare: python benchmarks/before_after.py benchmarks/results/learning/tiny-final benchmarks/results/learning/tiny-dmlab
seeds: [0, 1]
budget: 150000 agent steps
verdict: >-
  tiny's order again, FF A3C first: mean AUC FF A3C 41.9 (43.4, 40.5; final 73.3, 70.4), Nav A3C 32.7
  (34.5, 31.0; 59.4, 25.0), Nav A3C+D2 27.7 (22.9, 32.6; 47.7, 56.7); take-off at 5 x random
  (tiny-dmlab/before_after.md) FF A3C 100k, 100k, Nav A3C 125k, 125k, Nav A3C+D2 never, 138k.
