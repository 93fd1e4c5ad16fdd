# @package _global_
# batched: A2C-style training, TorchRL multi-process collectors (async by default), one learner
# (docs/training.md). Budgets in agent steps; env steps = 4 x. The file also sets
# the loss weights that go with this optimiser (the loss block's only
# trainer-dependent values).
trainer:
  name: batched
  total_steps: 150000
  chunk_len: 10          # ours; paper (A3C): 50 or 75 per worker update. 16 x 10 = 160 steps per update
                         # on hidden_goal 40 over 4 envs learned Nav A3C+D2 sooner and the baselines later:
                         # experiment=hidden_goal sets them (docs/experiments.md#2026-12-18-hidden_goal-and-tiny--chunks-of-40-over-4-envs)
  lr: 3e-4               # ours, for Adam (the paper's RMSProp range is [1e-4, 5e-4])
  anneal_lr: true
  optimizer: adam        # ours (docs/training.md, "Defaults"); rmsprop = A3C's shared RMSProp
  rmsprop_alpha: 0.99    # RMSProp only
  rmsprop_eps: 1e-5      # the optimiser's epsilon (Adam's or RMSProp's)
  max_grad_norm: 40.0
  loss_scale: chunk_sum  # sum the loss over the chunk's steps, as A3C does
  num_workers: 2         # collector processes; null = CPU count
  envs_per_worker: 8     # rows = num_workers x envs_per_worker; one batched env (and policy call) per worker
  collector: async       # async: collection overlaps the update (one chunk per worker; lag in summary.json); sync: on-policy, repeatable
  aux_update: joint      # joint: one step on RL + auxiliary losses; separate: a step each, own optimisers
  checkpoint_every: 25000
  log_every: 10
  device: cpu            # the learner: cpu, cuda, cuda:N or auto (CUDA when present); workers act on the CPU
loss:
  entropy_coeff: 3e-2    # ours: with 5e-4 the policy collapsed onto a wall-pressing behaviour; with 1e-2
                         # (the default until 2026-12-25) the first command learned on 8 of 10 seeds, with
                         # 3e-2 on every one (docs/experiments.md#2026-12-25-the-first-command--why-seeds-fail-on-tiny-and-the-fix);
                         # on static_small 3e-3 (and anneal_lr: false) learned where 1e-2 did not, and did
                         # worse on tiny: experiment=static1 sets them
                         # (docs/experiments.md#2026-12-17-to-12-18-the-static-1-settings-on-tiny-and-hidden_goal)
  beta_d2: 0.1           # ours, below the paper's {1, 3.33, 10}: learned hidden_goal far better
                         # (docs/experiments.md#2026-12-16-hidden_goal--the-depth-losss-weight-three-seeds-each)
