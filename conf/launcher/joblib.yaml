# @package _global_
# joblib: parallel trials on one machine (loky processes). As many trials at once
# as fit the cores: cores // trainer.num_workers (navrl.sweep.parallel_trials), so
# trainer=a3c with num_workers=null (all cores) runs one at a time. Override with
# hydra.launcher.n_jobs=N.
defaults:
  - override /hydra/launcher: joblib

hydra:
  launcher:
    n_jobs: ${navrl.parallel_trials:${trainer.num_workers}}
  sweeper:
    n_jobs: ${hydra.launcher.n_jobs}   # a batch of trials is what runs at once
