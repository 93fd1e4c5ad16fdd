maze:
  name: tiny
  options:
    width: 84
    height: 84
    episode_steps: null
trainer:
  name: batched
  total_steps: 150000
  chunk_len: 10
  lr: 0.0003
  anneal_lr: true
  optimizer: adam
  rmsprop_alpha: 0.99
  rmsprop_eps: 1.0e-05
  max_grad_norm: 40.0
  loss_scale: chunk_sum
  num_workers: 2
  envs_per_worker: 8
  collector: async
  aux_update: joint
  checkpoint_every: 25000
  log_every: 10
  device: cpu
loss:
  entropy_coeff: 0.03
  beta_d2: 0.1
  gamma: 0.99
  critic_coeff: 0.5
  beta_d1: 3.33
  beta_l: 1.0
  beta_r: 1.0
  truncation: cut
logger:
  kind: csv
  options: {}
agent:
  name: nav_a3c_d2
  options:
    lstm1_size: 64
    reward_clip: false
    reward_scale: null
    init: orthogonal
seed: 1
curve_window: 12500
progress: false
