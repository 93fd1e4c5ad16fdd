date: 2026-12-13
world: earlier
question: Does training on tiny rise above a random policy within 150k agent steps, and which of the three agents learns it best?
changes: >-
  none from the defaults of its day (trainer=batched as it then was: the sync collector, 4 worlds per
  worker and chunks of 20, Adam 3e-4 annealed, entropy 1e-2, beta_d2 1; the sky still a skybox);
  learning.json's overrides are maze=tiny trainer=batched
command: python benchmarks/learning.py --maze tiny --agents nav_a3c_d2,nav_a3c,ff_a3c --seeds 0,1 --steps 150000 --out benchmarks/results/learning/tiny trainer=batched
seeds: [0, 1]
budget: 150000 agent steps
verdict: >-
  Every run rises above random (7.2) and ends at 6-12 x it (scripted 133), but not in the paper's order:
  FF A3C AUC 57.5, 52.6 (final 70.8, 82.9), Nav A3C 38.5, 34.1 (58.5, 50.9), Nav A3C+D2 29.8, 46.2
  (44.5, 65.4); tiny's goal is always in view, so a reactive policy suffices.
