date: 2026-12-21
world: dmlab
question: >-
  Does Nav A3C+D2 take off sooner on hidden_goal on DeepMind Lab's scale than on the earlier world
  (hidden_goal-chunk40-envs4, seed 0 take-off 0.33M, AUC 27.3)? And on a second seed (2026-12-25,
  for the paper-tables protocol; seed 0 has no checkpoint), how does it test? And a third seed
  (2026-12-25), where FF A3C*'s spread on hidden_goal-clip-dmlab overlapped its own?
changes: experiment=hidden_goal's trainer (trainer=batched, sync collector, chunks of 40 over 4 envs), 1M agent steps, on DeepMind Lab's scale (2026-12-21)
command: python benchmarks/learning.py --maze hidden_goal --agents nav_a3c_d2 --steps 1000000 --seeds 0,1,2 --out benchmarks/results/learning/hidden_goal-dmlab trainer=batched trainer.collector=sync trainer.chunk_len=40 trainer.envs_per_worker=2 && for r in nav_a3c_d2-seed1 nav_a3c_d2-seed2; do navrl-eval run_dir=benchmarks/results/learning/hidden_goal-dmlab/$r episodes=100 video=false human=null; done
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  Seed 0 takes off at 338k against 325k on the earlier world (the bar: 5 x random, 30.25 against
  14.35) but reaches half of the scripted score sooner (512k against 638k); AUC 65.8 against 27.3,
  final 109.0 (80 % of scripted 137) against 54.6 (77 %); before_after.md. Seed 1 learns sooner
  still: take-off at 238k, half of scripted at 350k, AUC 80.0, final 117.9 (86 %), the entropy
  from 1.38 to 0.67 over its two half-millions; mean AUC over the two seeds 72.9. Tested
  (nav_a3c_d2-seed1/eval.json; random 5.94 and scripted 139.5 on the test seeds): goals 100/100,
  11.9 goals per episode, score 121.5 (87 % of scripted), latency 2.66 s to the first goal and
  2.36 s to later ones, position accuracy 81.0 %, depth accuracy 50.6 %. Seed 1 ran beside the test
  suite for its first 175k agent steps. Seed 2 learns soonest: take-off at 150k, half of scripted at 250k,
  57.6 and 117.7 per episode over its two half-millions, AUC 87.6, final 125.5 (92 %); mean AUC
  over the three seeds 77.8 (65.8, 80.0, 87.6). Its gradient norm, like seed 1's, is far above the
  clip of 40 throughout (mean 351 over the first quarter-million, 935 over the last; every update
  clipped, none skipped) and it holds its policy under the annealed rate. Tested (nav_a3c_d2-seed2/eval.json, the best AUC,
  so Table 1's): goals 100/100, 12.0 goals per episode, score 123.3 (88 % of scripted), latency
  2.53 s : 2.36 s, position accuracy 83.0 %, depth accuracy 49.6 %.
