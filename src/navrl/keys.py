"""Every TensorDict key navrl reads or writes, declared once.

Observations the agent may see sit at the root of a step's TensorDict. Training
targets for the auxiliary losses live under ``TARGETS`` and ground truth used only
for labels, metrics and analysis under ``TRUTH``; neither enters a policy's
``in_keys`` (the RGBD agent, which takes depth as an input, is the one exception).
"""

from __future__ import annotations

# Observations (agent inputs).
PIXELS = "pixels"  # uint8 (H, W, 3), channels last, first-person RGB
VELOCITY = "velocity"  # float32 (6,), agent frame: forward, left, up, roll, pitch, yaw rates
PREV_ACTION = "prev_action"  # float32 (8,), one-hot a_{t-1}; zeros after a reset
PREV_REWARD = "prev_reward"  # float32 (1,), r_{t-1}; zero after a reset

# Action and TorchRL's standard step keys.
ACTION = "action"  # int64 (), index into navrl.envs.actions.ACTIONS
REWARD = "reward"
DONE = "done"
TERMINATED = "terminated"
TRUNCATED = "truncated"
IS_INIT = "is_init"

# Auxiliary targets.
TARGETS = "targets"
DEPTH = (TARGETS, "depth")  # float32 (4, 16) in [0, 1], planar depth / far range
DEPTH_CLASS = (TARGETS, "depth_class")  # int64 (4, 16) in [0, 8)
LOOP_CLOSURE = (TARGETS, "loop_closure")  # int64 (1,), 1 on a loop closure

# Ground truth for analysis.
TRUTH = "truth"
POSITION = (TRUTH, "position")  # float32 (2,), x, y in squares (column, row axes)
HEADING = (TRUTH, "heading")  # float32 (1,), yaw in radians, 0 along +x
CELL = (TRUTH, "cell")  # int64 (), square index row * n_cols + col
POSITION_CLASS = (TRUTH, "position_class")  # int64 (), index on the position-decoding grid
GOAL_CELL = (TRUTH, "goal_cell")  # int64 (), square index of the goal, -1 if none
GOAL_REACHED = (TRUTH, "goal_reached")  # bool (1,), the goal was reached on this step
RESPAWNED = (TRUTH, "respawned")  # bool (1,), the agent was respawned on this step
FRUIT_EATEN = (TRUTH, "fruit_eaten")  # bool (1,), a fruit was collected on this step

__all__ = [name for name in dir() if name.isupper()]
