date: 2026-12-21
world: dmlab
question: Does Nav A3C+D2 take off sooner on hidden_goal on DeepMind Lab's scale than on the earlier world (hidden_goal-chunk40-envs4, seed 0 take-off 0.33M, AUC 27.3)?
changes: experiment=hidden_goal's trainer (trainer=batched, sync collector, chunks of 40 over 4 envs), 1M agent steps, on DeepMind Lab's scale (2026-12-21)
command: python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --steps 1000000 --seeds 0 --out benchmarks/results/learning/hidden_goal-dmlab trainer=batched trainer.collector=sync trainer.chunk_len=40 trainer.envs_per_worker=2
seeds: [0]
budget: 1000000 agent steps
verdict: "Seed 0 takes off at 338k against 325k on the earlier world (the bar: 5 x random, 30.25 against 14.35) but reaches half of the scripted score sooner (512k against 638k); AUC 65.8 against 27.3, final 109.0 (80 % of scripted 137) against 54.6 (77 %); before_after.md"
