date: 2026-12-21
world: dmlab
question: >-
  Does Nav A3C+D2 learn the paper's I-maze (the goal in one of four alcoves, the same all episode)
  within 2M agent steps with trainer=batched's defaults, and does it return to the goal faster than it
  first finds it (the paper: 8.8 s to the first goal, 2.5 s to later ones)?
changes: >-
  none from the defaults (trainer=batched, the async collector, chunks of 10 over 16 envs, entropy
  1e-2, the rate annealed) but the budget, 2M agent steps; the maze's agents of the paper-tables
  protocol share this configuration (the * agents in i_maze-clip-dmlab add reward clipping)
command: >-
  python benchmarks/learning.py --maze i_maze --agents nav_a3c_d2 --seeds 0 --steps 2000000 --out
  benchmarks/results/learning/i_maze-dmlab trainer=batched
seeds: [0]
budget: 2000000 agent steps
verdict: >-
  Running: seed 0 started 2026-12-21; the same command resumes it from its checkpoint.
