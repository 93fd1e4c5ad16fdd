date: 2026-12-16
world: earlier
question: How does Nav A3C+D2 do on tiny with the final batched defaults? (tiny-final's first Nav A3C+D2 rows, which turned out to have run with beta_d2 1)
changes: >-
  none on the command line, but conf/config.yaml's loss block, composed last, overrode batched's
  beta_d2 0.1 with 1 (fixed in 770a6d6); the runs were made into tiny-final and moved here; to rebuild them
  on a fixed tree add loss.beta_d2=1
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2 --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny-final-beta_d2_1 trainer=batched loss.beta_d2=1
seeds: [0, 1]
budget: 150000 agent steps
verdict: >-
  superseded: these runs had beta_d2 1 through the config bug, and tiny-final's Nav A3C+D2 rows were rerun
  with 0.1. As measured (summary.json), AUC 33.2 and 44.3, final 46.5 and 69.8, above the 0.1 reruns'
  22.9 and 32.6: on tiny the weaker depth loss costs (mean 43.0 with tiny-async's beta_d2 1 runs, against 27.7).
