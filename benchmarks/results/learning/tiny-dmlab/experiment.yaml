date: 2026-12-21
world: dmlab
question: Does learning on tiny come sooner on DeepMind Lab's scale (thin walls, 3.2 cells/s) than on the earlier thick-walled world (tiny-final)?
changes: none from the defaults (trainer=batched); the world is DeepMind Lab's scale (2026-12-21)
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2,nav_a3c,ff_a3c --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny-dmlab
compare: python benchmarks/before_after.py benchmarks/results/learning/tiny-final benchmarks/results/learning/tiny-dmlab --out benchmarks/results/learning/tiny-dmlab/before_after.md
seeds: [0, 1]
budget: 150000 agent steps
verdict: Take-off sooner on 5 of 6 runs and AUC higher on 5 of 6 (before_after.md); Nav A3C+D2 now leads tiny (AUC 66.1, 64.0) where it was last (22.9, 32.6).
