# @package _global_
# static1: Nav A3C+D2 on static_small (the paper's Static 1) as it learned here, 3M
# agent steps with `trainer=batched` and two changes to its defaults (docs/training.md,
# "Learning on static_small"). Both seeds passed half of the scripted score.
defaults:
  - override /maze: static_small
  - override /trainer: batched

trainer:
  total_steps: 3000000
  anneal_lr: false       # batched anneals to 0 by default; held constant here
loss:
  entropy_coeff: 3e-3    # batched: 1e-2, which held the policy near uniform on static_small
