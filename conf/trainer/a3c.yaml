# @package _global_
# a3c: the paper's asynchronous trainer, Hogwild workers with shared RMSProp
# (docs/training.md). Budgets in agent steps; env steps = 4 x. The file also sets
# the loss weights that go with this optimiser.
trainer:
  name: a3c
  total_steps: 100000
  chunk_len: 50          # paper: 50 or 75
  lr: 2e-4               # paper's range [1e-4, 5e-4]
  anneal_lr: true
  optimizer: rmsprop     # A3C's shared RMSProp (adam is batched only)
  rmsprop_alpha: 0.99
  rmsprop_eps: 0.1
  max_grad_norm: 40.0
  loss_scale: chunk_sum
  num_workers: null      # null = CPU count (paper: 16)
  envs_per_worker: 1     # unused by a3c: one env per worker
  collector: sync        # unused by a3c
  aux_update: joint      # a3c: joint only
  checkpoint_every: 25000
  log_every: 10
  device: cpu            # Hogwild workers share CPU memory: cpu only
loss:
  entropy_coeff: 5e-4    # paper's range [1e-4, 1e-3]
  beta_d2: 1.0           # paper's {1, 3.33, 10}
