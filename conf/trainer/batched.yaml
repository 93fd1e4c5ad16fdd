# batched: synchronous A2C-style training, TorchRL MultiSyncCollector, one learner
# (docs/training.md). Budgets in agent steps; env steps = 4 x.
name: batched
total_steps: 300000
chunk_len: 20          # ours; paper (A3C): 50 or 75 per worker update. 8 x 20 = 160 steps per update
lr: 1e-3               # ours (paper's a3c range [1e-4, 5e-4]): one update per rows x chunk_len steps
anneal_lr: true
optimizer: rmsprop     # rmsprop (A3C's shared RMSProp) or adam (batched only)
rmsprop_alpha: 0.99
rmsprop_eps: 1e-5      # ours; A3C's 0.1 left the batched policy uniform for 60k steps on tiny
max_grad_norm: 40.0
loss_scale: chunk_sum  # sum the loss over the chunk's steps, as A3C does
num_workers: 2         # collector processes; null = CPU count
envs_per_worker: 4     # rows = num_workers x envs_per_worker
collector: sync        # sync (on-policy) or async
checkpoint_every: 25000
log_every: 10
device: cpu
