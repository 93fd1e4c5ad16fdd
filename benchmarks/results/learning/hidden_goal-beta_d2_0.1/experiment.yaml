date: 2026-12-16
world: earlier
question: >-
  Does Nav A3C+D2 learn hidden_goal better with a tenth of the depth loss (beta_d2=0.1, below the paper's
  {1, 3.33, 10}) than with 1 (hidden_goal), and how far apart do its seeds fall?
changes: >-
  A tenth of the depth loss, loss.beta_d2=0.1 (the default of the day was 1; batched took 0.1 as its
  default after seed 2), 1M agent steps (trainer.total_steps=1000000), the sync collector (the default
  for seeds 0-2; seeds 3 and 4, run on 2026-12-17 after async became the default, name
  trainer.collector=sync); otherwise the batched defaults (2 x 8 envs, chunks of 10, Adam 3e-4 annealed,
  entropy 1e-2).
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0,1,2,3,4 --steps 1000000
  --out benchmarks/results/learning/hidden_goal-beta_d2_0.1 trainer=batched trainer.collector=sync loss.beta_d2=0.1
compare: >-
  C=benchmarks/results/learning/hidden_goal-clip; navrl-report benchmarks/results/learning/hidden_goal-beta_d2_0.1
  $C/ff_a3c-clip-seed{0,1,2} $C/nav_a3c-clip-seed{0,1,2} --out benchmarks/results/learning/hidden_goal-report
  --finished-only
seeds: [0, 1, 2, 3, 4]
budget: 1000000 agent steps
verdict: >-
  Yes: every seed ends above every beta_d2=1 run (AUC 16.2, 35.8, 29.6, 19.7, 24.6, mean 25.2, sd 7.8,
  against 9.8 and 15.8; finals 49.6, 57.7, 56.4, 44.1, 46.6, 62-82 % of scripted 70.6, against 17.2 and
  32.2), so batched's default became 0.1; the spread is when each seed takes off (0.60M, 0.35M, 0.34M,
  0.38M, 0.46M).
