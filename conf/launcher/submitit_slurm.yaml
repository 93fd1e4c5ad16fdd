# @package _global_
# submitit_slurm: each trial a Slurm job (one array per batch). Set trainer.num_workers:
# it is the CPUs a trial asks for (navrl.sweep.trial_cpus fails on null). Site options
# go on the command line: hydra.launcher.partition=..., hydra.launcher.account=...,
# hydra.launcher.setup='[". /path/venv/bin/activate"]'.
defaults:
  - override /hydra/launcher: submitit_slurm

hydra:
  launcher:
    cpus_per_task: ${navrl.trial_cpus:${trainer.num_workers}}
    timeout_min: 1440
    mem_gb: 16
    array_parallelism: 64
  sweeper:
    n_jobs: 64           # the whole sweep in one array; Slurm queues what does not fit
