"""Every TensorDict key navrl reads or writes, declared once.

Observations the agent may see sit at the root of a step's TensorDict. Training
targets for the auxiliary losses live under ``TARGETS`` and ground truth used only
for labels, metrics and analysis under ``TRUTH``; neither enters a policy's
``in_keys``. The RGBD agent's depth input is an observation of its own,
``DEPTH_IMAGE``, which an env renders only when asked (``MazeConfig.depth_image``).
"""

from __future__ import annotations

# Observations (agent inputs).
PIXELS = "pixels"  # uint8 (H, W, 3), channels last, first-person RGB
VELOCITY = "velocity"  # float32 (6,), agent frame: forward, left, up, roll, pitch, yaw rates
PREV_ACTION = "prev_action"  # float32 (8,), one-hot a_{t-1}; zeros after a reset
PREV_REWARD = "prev_reward"  # float32 (1,), r_{t-1}; zero after a reset
DEPTH_IMAGE = "depth_image"  # float32 (H, W, 1) in [0, 1], planar depth / far range (only with depth_image)

# Action and TorchRL's standard step keys.
ACTION = "action"  # int64 (), index into navrl.envs.actions.ACTIONS
WORKER = "worker"  # int64 (), the collector worker that delivered the step (the async batched trainer)
POLICY_VERSION = "policy_version"  # int64 (), the learner's update count when the acting parameters were sent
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

# Agent outputs (navrl.models) and loss intermediates (navrl.objectives).
# Trunk activations.
FEATURES = "features"  # f_t, float32 (256,), the conv encoder's output
LSTM1 = "lstm1"  # Nav core, output of the first LSTM (64 or 128,)
LSTM1_INPUT = "lstm1_input"  # Nav core, [f_t, r_{t-1}]
LSTM2_INPUT = "lstm2_input"  # Nav core, [f_t, LSTM1 out, v_t, a_{t-1}]
HIDDEN = "hidden"  # h_t, float32 (256,), output of the top LSTM

# Recurrent state (read at the root, written under "next"; see LSTMModule).
RECURRENT_STATE_H = "recurrent_state_h"  # LSTM A3C
RECURRENT_STATE_C = "recurrent_state_c"
RECURRENT_STATE_H1 = "recurrent_state_h1"  # Nav A3C, first LSTM
RECURRENT_STATE_C1 = "recurrent_state_c1"
RECURRENT_STATE_H2 = "recurrent_state_h2"  # Nav A3C, second LSTM
RECURRENT_STATE_C2 = "recurrent_state_c2"

# Policy and value.
LOGITS = "logits"  # float32 (8,), unnormalised action log-probabilities
STATE_VALUE = "state_value"  # float32 (1,), V(s_t)
ADVANTAGE = "advantage"  # float32 (1,), n-step return minus V(s_t), detached
VALUE_TARGET = "value_target"  # float32 (1,), n-step return, detached

# Auxiliary predictions.
PREDICTIONS = "predictions"
PRED_DEPTH_D1 = (PREDICTIONS, "depth_d1")  # (4, 16, 8) logits, or (4, 16) for [MSE]
PRED_DEPTH_D2 = (PREDICTIONS, "depth_d2")
PRED_LOOP_CLOSURE = (PREDICTIONS, "loop_closure")  # (2,) logits
PRED_REWARD = (PREDICTIONS, "reward")  # (3,) logits: zero, positive, negative

# Reward-prediction replay items (UNREAL-style, one item per frame triple).
FRAMES = "frames"  # uint8 (3, H, W, 3), s_{t-2}, s_{t-1}, s_t
FRAME_FEATURES = "frame_features"  # float32 (3, conv features)
REWARD_CLASS = "reward_class"  # int64 (), class of r_{t+1}: 0 zero, 1 positive, 2 negative

__all__ = [name for name in dir() if name.isupper()]
