# hidden_goal: navrl.make_env options; null keeps the maze's default (README, Mazes).
name: hidden_goal
options:
  width: 84
  height: 84
  episode_steps: null  # env steps (60 Hz)
