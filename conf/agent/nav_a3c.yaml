# nav_a3c: navrl.make_agent options (AgentConfig fields); docs/agents.md lists the agents.
name: nav_a3c
options:
  lstm1_size: 64
  reward_clip: false  # true: the paper's '*' version
  reward_scale: null  # 0.3 or 0.5: the paper's earlier experiments (scaled, then clipped if reward_clip)
  init: orthogonal    # initial parameters; torch: PyTorch's defaults, as every run before 2026-12-25 (docs/agents.md)
