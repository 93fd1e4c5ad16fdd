date: 2026-12-21
world: dmlab
question: >-
  Does learning on tiny come sooner on DeepMind Lab's scale (thin walls, 3.2 cells/s) than on the
  earlier thick-walled world (tiny-final)? And with seeds 2 and 3 added (2026-12-25, for the
  paper-tables protocol, seeds 0 and 1 having no checkpoint), how does each agent's best run with a
  checkpoint test?
changes: none from the defaults (trainer=batched); the world is DeepMind Lab's scale (2026-12-21)
command: >-
  T=benchmarks/results/learning/tiny-dmlab; python benchmarks/learning.py --maze tiny --agents
  nav_a3c_d2,nav_a3c,ff_a3c --seeds 0,1,2,3 --steps 150000 --out $T && for r in nav_a3c_d2-seed2
  nav_a3c-seed2 ff_a3c-seed2; do navrl-eval run_dir=$T/$r episodes=100 video=false human=null; done
compare: python benchmarks/before_after.py benchmarks/results/learning/tiny-final benchmarks/results/learning/tiny-dmlab --out benchmarks/results/learning/tiny-dmlab/before_after.md
seeds: [0, 1, 2, 3]
budget: 150000 agent steps
verdict: >-
  Take-off sooner on 5 of 6 runs and AUC higher on 5 of 6 (before_after.md, seeds 0 and 1); Nav
  A3C+D2 now leads tiny (AUC 66.1, 64.0) where it was last (22.9, 32.6). Over the four seeds the
  mean AUC is Nav A3C+D2 64.5 (66.1, 64.0, 65.2, 62.5) > FF A3C 61.3 (37.3, 72.7, 69.1, 66.2) > Nav
  A3C 60.9 (57.4, 60.1, 64.9, 61.1), the three within FF A3C's spread (its seed 0 a late
  starter); finals 75-90, 57-82 and 68-95 (random 10.0, scripted 140.0). Tested (navrl-eval
  episodes=100; random 13.3 and scripted 147.0 on the test seeds), each agent's best AUC with a
  checkpoint: every run reaches the goal in 100 of 100 episodes; Nav A3C+D2 seed 2 (its second
  AUC) score 82.7, latency 2.26 s : 2.21 s, position accuracy 83.4 %; Nav A3C seed 2 (its first)
  83.3, 2.22 s : 2.19 s, 83.6 %; FF A3C seed 2 (its second) 92.7, 2.06 s : 1.99 s, 76.9 %. tiny's
  goal is at the junction, straight down an arm from every spawn, so the first goal and the later ones take
  the same time: a maze for seeing learning within minutes, not for memory.
