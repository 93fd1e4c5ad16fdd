# @package _global_
# No sweep: Hydra's basic sweeper (a `-m` grid over comma lists). random64 is the
# paper's 64-sample random search (docs/sweeps.md).
