# @package _global_
# static1: Nav A3C+D2 on static_small (the paper's Static 1), 3M agent steps with
# `trainer=batched` and two changes to its defaults, chosen on the earlier world
# (docs/experiments.md#2026-12-17-static_small-static-1--a-weaker-entropy-bonus-and-the-learned-agent-tested).
# On DeepMind Lab's scale two seeds of three end near the paper's score (finals 122
# and 117; paper 119) and the third loses its policy late in the run
# (benchmarks/results/learning/static_small-dmlab).
defaults:
  - override /maze: static_small
  - override /trainer: batched

trainer:
  total_steps: 3000000
  anneal_lr: false       # batched anneals to 0 by default; held constant here
loss:
  entropy_coeff: 3e-3    # batched: 3e-2 (1e-2 when these runs were made), which held the policy near uniform on static_small
agent:
  options:
    init: torch          # the runs' initialisation (the default is orthogonal since 2026-12-25)
