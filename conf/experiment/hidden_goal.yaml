# @package _global_
# hidden_goal: the trainer of the hidden_goal runs where the paper's order showed on the
# earlier, thick-walled world (on DeepMind Lab's scale, three seeds each, Nav A3C* leads
# and FF A3C* trails: benchmarks/results/learning/hidden_goal-clip-dmlab),
# 1M agent steps with `trainer=batched` and chunks of 40 over 4 envs: the
# defaults' 160 agent steps per update, the LSTMs trained through 40 steps instead of
# 10 (docs/experiments.md#2026-12-18-hidden_goal-and-tiny--chunks-of-40-over-4-envs).
# The paper's baselines add agent.options.reward_clip=true.
defaults:
  - override /maze: hidden_goal
  - override /trainer: batched

trainer:
  total_steps: 1000000
  chunk_len: 40          # batched: 10
  envs_per_worker: 2     # batched: 8; 2 workers x 2 envs x 40 steps = 160 agent steps per update
  collector: sync        # batched: async; on-policy and repeatable, as the runs were
loss:
  entropy_coeff: 1e-2    # batched: 3e-2 since 2026-12-25; the runs had 1e-2
agent:
  options:
    init: torch          # the runs' initialisation (the default is orthogonal since 2026-12-25)
