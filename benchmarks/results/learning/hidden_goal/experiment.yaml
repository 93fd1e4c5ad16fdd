date: 2026-12-16
world: earlier
question: >-
  Does every agent learn hidden_goal (the goal out of sight from 12 of 14 spawns) within 1M agent steps,
  and do the three rank as in the paper (Nav A3C+D2 > Nav A3C > FF A3C)?
changes: >-
  Only the budget, 1M agent steps (trainer.total_steps=1000000), on the batched defaults of 2026-12-16:
  2 workers x 8 envs, chunks of 10, Adam 3e-4 annealed, entropy 1e-2, the sync collector and beta_d2=1
  for Nav A3C+D2 (train_config.json). Nav A3C and FF A3C seeds 1 and 2 ran after async became the default
  and name trainer.collector=sync. The command pins trainer.collector=sync and loss.beta_d2=1, which
  today's batched defaults (async, 0.1) would change.
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --seeds 0,1 --steps 1000000
  --out benchmarks/results/learning/hidden_goal trainer=batched trainer.collector=sync loss.beta_d2=1;
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c,ff_a3c --seeds 0,1,2 --steps 1000000
  --out benchmarks/results/learning/hidden_goal trainer=batched trainer.collector=sync
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  Every seed-0 run learns (finals 17.2, 30.7, 31.0 against random 2.87, scripted 70.6), but not in the
  paper's order: mean AUC FF A3C 15.3 (14.9, 13.8, 17.3), Nav A3C+D2 with beta_d2=1 12.8 (9.8, 15.8; two
  seeds), Nav A3C 10.6 (15.7, 5.2, 10.9), whose seeds 1 and 2 end under 5 x random (13.0, 9.9); take-off
  0.34-0.90M (Nav A3C+D2 0.79M, 0.54M). Nav A3C+D2 was rerun with beta_d2=0.1 in hidden_goal-beta_d2_0.1,
  which replaced these two rows in the three-seed table.
