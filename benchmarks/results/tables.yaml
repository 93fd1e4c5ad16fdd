# The results directories behind docs/results.md and the README's results table, per maze
# (python benchmarks/results_doc.py). Every directory: one configuration, on DeepMind Lab's scale.
tiny: [tiny-dmlab]
hidden_goal: [hidden_goal-dmlab, hidden_goal-clip-dmlab]
static_small: [static_small-dmlab]
