"""navrl: the agents of "Learning to Navigate in Complex Environments" on MuJoCo and TorchRL.

Importing navrl chooses headless EGL rendering when ``MUJOCO_GL`` is unset: MuJoCo
reads the variable once, when it is first imported, and these machines have no
display. Set ``MUJOCO_GL`` yourself (``osmesa``, ``glfw``) to choose otherwise.

It also shortens TorchRL's wait for a collector worker to acknowledge new weights
(``WEIGHT_SYNC_TIMEOUT``, read when TorchRL is first imported) from 60 s to 10 s,
unless set: a healthy worker answers in milliseconds, and a worker that Slurm's
SIGTERM killed must not hold the trainer's checkpoint past Slurm's kill deadline
(``KillWait``, 30 s by default).
"""

import os as _os

_os.environ.setdefault("MUJOCO_GL", "egl")
_os.environ.setdefault("WEIGHT_SYNC_TIMEOUT", "10")

from navrl import keys  # noqa: E402
from navrl.envs import make_env  # noqa: E402
from navrl.envs.gym import register_envs as _register_envs  # noqa: E402
from navrl.models import make_agent  # noqa: E402

# Gymnasium convention (as ale_py): importing the package registers its env ids.
_register_envs()

__version__ = "0.2.0"
__all__ = ["keys", "make_agent", "make_env"]
