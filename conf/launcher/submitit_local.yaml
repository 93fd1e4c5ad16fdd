# @package _global_
# submitit_local: each trial a separate process through submitit's local executor
# (what submitit_slurm does on a cluster, on this machine). A batch of trials runs
# at once: cores // trainer.num_workers of them (navrl.sweep.parallel_trials).
defaults:
  - override /hydra/launcher: submitit_local

hydra:
  launcher:
    timeout_min: 1440
  sweeper:
    n_jobs: ${navrl.parallel_trials:${trainer.num_workers}}
