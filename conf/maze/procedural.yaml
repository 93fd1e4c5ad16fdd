# procedural: navrl.make_env options; null keeps the maze's default (README, Mazes).
name: procedural
options:
  width: 84
  height: 84
  episode_steps: null  # env steps (60 Hz)
  size: [5, 10]  # cells (rows, cols)
  layout_seed: 0
