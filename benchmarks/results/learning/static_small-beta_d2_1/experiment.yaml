date: 2026-12-17
world: earlier
question: Does Nav A3C+D2 learn Static 1 (static_small) within 3M agent steps with the batched defaults (meant to be beta_d2 0.1)? The second attempt, seed 0 again.
changes: >-
  none on the command line, but conf/config.yaml's loss block, composed last, overrode batched's beta_d2 0.1
  with 1 (fixed in 770a6d6); cut at 1.09M of 3M; to rebuild it on a fixed tree add loss.beta_d2=1
command: python benchmarks/learning.py --maze static_small --agents nav_a3c_d2 --seeds 0 --steps 3000000 --out benchmarks/results/learning/static_small-beta_d2_1 trainer=batched loss.beta_d2=1
seeds: [0]
budget: 3000000 agent steps planned; cut at 1087500
verdict: >-
  superseded: it ran with beta_d2 1 through the config bug; static_small holds the beta_d2 0.1 run. As measured,
  250k window means 3.1, 2.8, 3.4, 4.2 and 6.4 over 1-1.09M, far below the 29.1 mark (no AUC: the run never finished).
