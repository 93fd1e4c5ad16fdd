date: 2026-12-16
world: earlier
question: >-
  In a 200k screen, does a tenth of the depth loss (beta_d2=0.1, below the paper's {1, 3.33, 10}) hurt or
  help Nav A3C+D2 on hidden_goal against the default 1?
changes: >-
  loss.beta_d2=0.1 (the default of the day: 1), 200k agent steps (trainer.total_steps=200000), Nav A3C+D2
  only; otherwise the batched defaults of 2026-12-16 (2 x 8 envs, chunks of 10, Adam 3e-4 annealed,
  entropy 1e-2, the sync collector, which the command pins).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0 --steps 200000
  --out benchmarks/results/learning/hidden_goal-s-beta_d2_0.1 trainer=batched trainer.collector=sync loss.beta_d2=0.1
seeds: [0]
budget: 200000 agent steps
verdict: >-
  It did not hurt: AUC 6.68, final 7.8, against 6.4 over the first 200k of the beta_d2=1 run
  (hidden_goal-300k), no take-off (5 x random, 14.4); the lead the 1M runs of hidden_goal-beta_d2_0.1 followed.
