date: 2026-12-18
world: earlier
question: >-
  With a tenth of that D1 weight (beta_d1=0.0333), does Nav A3C+D1D2 learn hidden_goal on seed 1, and
  sooner than Nav A3C+D2 alone (take-off 0.35M)?
changes: >-
  Agent nav_a3c_d1d2 with loss.beta_d1=0.0333 (default 3.33), beta_d2 at the batched 0.1, the sync
  collector (trainer.collector=sync); 1M agent steps (trainer.total_steps=1000000).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d1d2 --seeds 1 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-d1d2-beta_d1_0.033 trainer=batched
  trainer.collector=sync loss.beta_d1=0.0333
seeds: [1]
budget: 1000000 agent steps
verdict: >-
  It learns, but later: take-off 0.66M against Nav A3C+D2's 0.35M, AUC 11.2 and final 29.4 against
  35.8 and 57.7; a D1 head does not help on hidden_goal at either weight tried.
