# @package _global_
# random64: the paper's sweep (SPEC section 5; paper appendix B): 64 trials of
# Optuna's random sampler, maximising the AUC the task function returns.
#   navrl-train -m sweep=random64 maze=static_small agent=nav_a3c_d2
# The auxiliary weights come from search_space/<agent>.yaml (only the heads the
# agent has); the launcher from launcher/ (basic, joblib, submitit_local,
# submitit_slurm). docs/sweeps.md: continuation, failures, reports.
defaults:
  - /search_space: ${agent}
  - /launcher: basic
  - _self_
  # The paper's space (lr for RMSProp, entropy 1e-4..1e-3, chunks of 50/75) is
  # A3C's; trainer=batched on the command line still wins.
  - override /trainer: a3c
  - override /hydra/sweeper: optuna
  - override /hydra/sweeper/sampler: random

hydra:
  sweep:
    # Rerunning with this directory as hydra.sweep.dir continues the sweep (docs/sweeps.md).
    dir: multirun/${maze.name}/${agent.name}/random64-${now:%Y-%m-%d_%H-%M-%S}
  sweeper:
    direction: maximize
    n_trials: 64
    # A crashed trial is recorded as failed (and its run dir gets failed.json);
    # the others go on.
    max_failure_rate: 1.0
    sampler:
      seed: 0            # the same seed draws the same 64 samples: continuation relies on it
    params:
      trainer.lr: tag(log, interval(1e-4, 5e-4))
      loss.entropy_coeff: tag(log, interval(1e-4, 1e-3))
      trainer.chunk_len: choice(50, 75)
  callbacks:
    trials:              # <sweep dir>/trials.csv when the sweep ends
      _target_: navrl.sweep.TrialsSummary
  hydra_logging:
    loggers:
      alembic:           # imported by Optuna; logs every plugin it sets up
        level: WARNING
