# The results directories behind docs/results.md and the README's results table, per maze
# (python benchmarks/results_doc.py). Every directory: one configuration, on DeepMind Lab's scale.
# The paper's mazes first, in its tables' order, then ours.
i_maze: [i_maze-best]
static_small: [static_small-dmlab, static_small-clip-dmlab]
random_goal_small: [random_goal_small-dmlab]
tiny: [tiny-dmlab]
hidden_goal: [hidden_goal-dmlab, hidden_goal-clip-dmlab]
