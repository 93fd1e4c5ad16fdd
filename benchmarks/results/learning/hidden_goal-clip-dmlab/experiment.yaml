date: 2026-12-21
world: dmlab
question: >-
  Do the paper's clipped baselines (Nav A3C*, FF A3C*) take off sooner on hidden_goal on DeepMind
  Lab's scale than on the earlier world (hidden_goal-clip-chunk40-envs4, seed 0), and does the paper's
  order with Nav A3C+D2 (hidden_goal-dmlab) hold on the new world? And on second seeds (2026-12-25,
  for the paper-tables protocol; seed 0 has no checkpoint), how do they test? And on third seeds
  (2026-12-25), where the spreads of FF A3C* and Nav A3C+D2 overlapped?
changes: >-
  experiment=hidden_goal's trainer (trainer=batched, sync collector, chunks of 40 over 4 envs), rewards
  clipped (agent.options.reward_clip=true), 1M agent steps, on DeepMind Lab's scale; Nav A3C* and
  FF A3C* seed 0, then seeds 1 and 2 of each
command: >-
  python benchmarks/learning.py --maze hidden_goal --agents nav_a3c --steps 1000000 --seeds 0,1,2
  --out benchmarks/results/learning/hidden_goal-clip-dmlab trainer=batched trainer.collector=sync
  trainer.chunk_len=40 trainer.envs_per_worker=2 agent.options.reward_clip=true && python
  benchmarks/learning.py --maze hidden_goal --agents ff_a3c --steps 1000000 --seeds 0,1,2 --out
  benchmarks/results/learning/hidden_goal-clip-dmlab trainer=batched trainer.collector=sync
  trainer.chunk_len=40 trainer.envs_per_worker=2 agent.options.reward_clip=true && for r in nav_a3c-clip-seed1 nav_a3c-clip-seed2 ff_a3c-clip-seed1 ff_a3c-clip-seed2; do navrl-eval
  run_dir=benchmarks/results/learning/hidden_goal-clip-dmlab/$r episodes=100 video=false human=null; done
compare: >-
  python benchmarks/before_after.py benchmarks/results/learning/hidden_goal-clip-chunk40-envs4
  benchmarks/results/learning/hidden_goal-clip-dmlab --out
  benchmarks/results/learning/hidden_goal-clip-dmlab/before_after.md
seeds: [0, 1, 2]
budget: 1000000 agent steps
verdict: >-
  Both baselines take off sooner than on the earlier world: Nav A3C* seed 0 at 250k against 525k
  (half of the scripted score at 338k against 850k; AUC 81.9 against 18.6, final 121.8, 89 % of
  scripted 137, against 37.2), FF A3C* seed 0 at 312k against 638k (half scripted at 425k against
  never; AUC 74.3 against 10.6, final 109.0, 80 %, against 20.5) (before_after.md). On one seed each
  the paper's order does not hold on the new world: Nav A3C* 81.9 > FF A3C* 74.3 > Nav A3C+D2 65.8
  (hidden_goal-dmlab). Nav A3C* seed 1: take-off at 250k, half of scripted at 362k, AUC 85.8,
  final 137.3 (100 % of scripted); mean AUC over two seeds Nav A3C* 83.9 against Nav A3C+D2's 72.9
  (65.8, 80.0), so on two seeds each the clipped LSTM agent leads hidden_goal on this world. Tested
  (nav_a3c-clip-seed1/eval.json; random 5.94 and scripted 139.5 on the test seeds): goals 100/100,
  13.7 goals per episode, score 139.8 (100 % of scripted), latency 2.06 s : 2.11 s, position
  accuracy 76.6 %. FF A3C* seed 1 takes off later than seed 0: at 500k against 312k, half of scripted at 688k
  against 425k, AUC 44.5, final 91.2 (67 % of scripted), 14.9 and 74.1 per episode over its two
  half-millions, the entropy from 2.05 to 1.56 over its four quarter-millions, its gradient norm
  (mean per quarter-million 12, 26, 53, 87) rising with the return but no update skipped; mean AUC
  over two seeds FF A3C* 59.4 (74.3, 44.5), so on two seeds each the order is Nav A3C* 83.9 > Nav
  A3C+D2 72.9 > FF A3C* 59.4: the memoryless agent last, as in the paper, the clipped LSTM agent
  first. Tested (ff_a3c-clip-seed1/eval.json, Table 1's, seed 0 having no checkpoint): goals 100/100,
  9.6 goals per episode, score 98.5 (71 % of scripted), latency 2.96 s : 2.90 s, position accuracy
  75.1 % from its conv features. Third seeds, since FF A3C*'s two (74.3, 44.5) lay on either side of
  Nav A3C+D2's (65.8, 80.0): FF A3C* seed 2 takes off at 438k, half of scripted at 525k, AUC 60.8,
  final 123.6; tested (ff_a3c-clip-seed2/eval.json, its best AUC with a checkpoint, so Table 1's):
  goals 100/100, 11.4 goals per episode, score 116.8 (84 % of scripted), latency 2.37 s : 2.46 s,
  position accuracy 74.1 %. Nav A3C+D2's seed 2 (hidden_goal-dmlab, AUC 87.6) then lay above both
  Nav A3C* seeds, so Nav A3C* got a third too: seed 2 takes off at 188k, half of scripted at 275k,
  AUC 95.1, final 139.0 (101 % of scripted), 61.3 and 128.9 per episode over its two
  half-millions; tested (nav_a3c-clip-seed2/eval.json, its best AUC, so Table 1's): goals 100/100, 13.4 goals per episode, score 136.7 (98 % of scripted), latency 2.08 s : 2.15 s, position accuracy 77.8 %. Mean
  AUC over three seeds each: Nav A3C* 87.6 (81.9, 85.8, 95.1) > Nav A3C+D2 77.8 (65.8, 80.0,
  87.6) > FF A3C* 59.9 (74.3, 44.5, 60.8). The memoryless agent is last, as in the paper; the
  clipped LSTM agent leads the one with depth prediction, which differs from it both in its depth
  loss and in its unclipped rewards, so these runs do not say which of the two costs it the
  lead.
