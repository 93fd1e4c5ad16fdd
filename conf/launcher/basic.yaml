# @package _global_
# basic: Hydra's sequential launcher, one trial after the other in this process.
# The launcher group belongs to sweep=random64 (it sets the Optuna sweeper's batch);
# for a plain `-m` grid use hydra/launcher=... directly (docs/sweeps.md).
defaults:
  - override /hydra/launcher: basic

hydra:
  sweeper:
    n_jobs: 1            # trials asked of Optuna per batch
