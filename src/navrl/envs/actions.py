"""The 8 discrete actions of the paper (section 4) as actuator commands.

Each action is ``(forward, strafe_left, turn_left)`` in ``[-1, 1]``, scaled by the
actuators' gears to the agent's maximum speed and turn rate.
"""

from __future__ import annotations

import numpy as np

ACTION_NAMES = (
    "look_left",
    "look_right",
    "strafe_left",
    "strafe_right",
    "forward",
    "backward",
    "forward_look_left",
    "forward_look_right",
)
ACTIONS = np.array(
    [
        (0.0, 0.0, 1.0),
        (0.0, 0.0, -1.0),
        (0.0, 1.0, 0.0),
        (0.0, -1.0, 0.0),
        (1.0, 0.0, 0.0),
        (-1.0, 0.0, 0.0),
        (1.0, 0.0, 1.0),
        (1.0, 0.0, -1.0),
    ]
)
NUM_ACTIONS = len(ACTION_NAMES)
