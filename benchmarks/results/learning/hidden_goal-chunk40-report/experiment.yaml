date: 2026-12-18
world: earlier
question: >-
  With chunks of 40 over 4 envs for all three agents (the paper's pairs: Nav A3C+D2 unclipped, the
  baselines clipped), does hidden_goal meet target 1 - Nav A3C+D2 > Nav A3C* > FF A3C* by mean AUC,
  the D2 gap larger than the seeds' spread, every final at least 5 x random?
changes: >-
  Report only (no runs of its own): Nav A3C+D2 from hidden_goal-chunk40-envs4 and Nav A3C*, FF A3C*
  from hidden_goal-clip-chunk40-envs4, all with trainer.collector=sync trainer.chunk_len=40
  trainer.envs_per_worker=2 (the baselines also agent.options.reward_clip=true), 1M agent steps.
command: >-
  L=benchmarks/results/learning; navrl-report $L/hidden_goal-chunk40-envs4
  $L/hidden_goal-clip-chunk40-envs4 --out $L/hidden_goal-chunk40-report --finished-only
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  Yes, target 1 is met: mean AUC Nav A3C+D2 32.1 > Nav A3C* 20.0 > FF A3C* 13.2 (table2.md), every
  seed of each agent above every seed of the next, D2's lead 12.0 against its sd 5.6, lowest final
  20.5 (FF A3C* seed 0, 7 x random); take-offs 0.21-0.33M, 0.36-0.55M and 0.59-0.64M (runs.csv).
