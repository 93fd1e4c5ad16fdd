# navrl-train: one training run (SPEC sections 4, 5). Values only; the wiring is
# navrl.train.config.TrainConfig.from_conf and navrl.train.train.
defaults:
  - maze: tiny
  - trainer: batched
  - logger: csv
  # sweep above agent: sweep/random64 picks search_space/${agent}, an interpolation
  # Hydra resolves only in this order (tests/train/test_sweep_conf.py); its
  # override of the trainer wins over trainer above and loses to the command line.
  - sweep: none
  - agent: nav_a3c_d2
  # experiment: a named, documented set of the choices above (conf/experiment/)
  - experiment: none
  - _self_

seed: 0
curve_window: 12500    # agent steps per learning-curve point (5e4 env steps)
progress: true
loss:                  # navrl.objectives.make_loss keywords; entropy_coeff and beta_d2 come with the trainer
  gamma: 0.99
  critic_coeff: 0.5
  beta_d1: 3.33        # {3.33, 10, 33}
  beta_l: 1.0          # {1, 3.33, 10}
  beta_r: 1.0
  truncation: cut

hydra:
  run:
    dir: runs/${maze.name}/${agent.name}/${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: multirun/${maze.name}/${agent.name}/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
