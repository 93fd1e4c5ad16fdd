"""Gymnasium view of the maze envs, for users outside TorchRL (issue 2).

``MazeGymEnv`` wraps a ``MazeEnv``: the agent's observations (``pixels``,
``velocity``, ``prev_action``, ``prev_reward``) form a ``Dict`` observation, the
auxiliary targets and the ground truth travel in ``info`` under ``"targets"`` and
``"truth"`` (the same names as in ``navrl.keys``), as numpy arrays. Episodes end only
by truncation, as in the paper. ``register_envs()`` registers every maze of
``navrl.envs.registry.MAZES`` under its ``gym_id``::

    import gymnasium, navrl
    env = gymnasium.make("navrl/Tiny-v0", width=32, height=32)
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
import torch
from gymnasium import spaces
from tensordict import TensorDict

from navrl import keys
from navrl.envs.actions import NUM_ACTIONS
from navrl.envs.make import make_env
from navrl.envs.maze_env import MazeEnv
from navrl.envs.registry import MAZES

_AGENT_KEYS = (keys.PIXELS, keys.VELOCITY, keys.PREV_ACTION, keys.PREV_REWARD)
_ENTRY_POINT = "navrl.envs.gym:MazeGymEnv"


class MazeGymEnv(gymnasium.Env):
    """A ``MazeEnv`` behind the Gymnasium API (Mirowski et al., 2017, section 4).

    Args:
        maze: a registered maze name, ``"procedural"`` or a layout file path, as for
            ``navrl.make_env``; ignored when ``env`` is given.
        render_mode: ``None`` or ``"rgb_array"`` (the first-person view).
        env: an existing ``MazeEnv`` to wrap instead of building one.
        **make_env_kwargs: forwarded to ``navrl.make_env`` (``width``, ``height``,
            ``action_repeat``, ``episode_steps``, ``random_goal``, ``size``, ...).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 15}

    def __init__(self, maze: str = "static_small", *, render_mode: str | None = None, env: MazeEnv | None = None,
                 **make_env_kwargs: Any) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r} is not supported; use None or 'rgb_array'")
        self.render_mode = render_mode
        self.env = env if env is not None else make_env(maze, **make_env_kwargs)
        cfg = self.env.config
        # An agent step is action_repeat ticks of the 60 Hz clock.
        self.metadata = {**self.metadata, "render_fps": 60 // cfg.action_repeat}
        self.observation_space = spaces.Dict(
            {
                keys.PIXELS: spaces.Box(0, 255, (cfg.height, cfg.width, 3), dtype=np.uint8),
                keys.VELOCITY: spaces.Box(-np.inf, np.inf, (6,), dtype=np.float32),
                keys.PREV_ACTION: spaces.Box(0.0, 1.0, (NUM_ACTIONS,), dtype=np.float32),
                keys.PREV_REWARD: spaces.Box(-np.inf, np.inf, (1,), dtype=np.float32),
            }
        )
        self.action_space = spaces.Discrete(NUM_ACTIONS)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start an episode; a ``seed`` reseeds the wrapped env, so equal seeds give equal episodes."""
        super().reset(seed=seed)
        if seed is not None:
            self.env.set_seed(seed)
        return self._split(self.env.reset())

    def step(self, action: int) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in {self.action_space}")
        out = self.env.step(TensorDict({keys.ACTION: torch.tensor(int(action))}, batch_size=()))
        nxt = out.get("next")
        obs, info = self._split(nxt)
        reward = float(nxt.get(keys.REWARD))
        truncated = bool(nxt.get(keys.TRUNCATED))
        return obs, reward, False, truncated, info

    def render(self) -> np.ndarray | None:
        if self.render_mode == "rgb_array":
            return self.env.render_view()
        return None

    def close(self) -> None:
        if not self.env.is_closed:
            self.env.close()
        super().close()

    @staticmethod
    def _split(td: TensorDict) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        obs = {key: td.get(key).numpy() for key in _AGENT_KEYS}
        info = {keys.TARGETS: td.get(keys.TARGETS).numpy(), keys.TRUTH: td.get(keys.TRUTH).numpy()}
        return obs, info


def register_envs() -> None:
    """Register every maze of the registry under its ``gym_id``; calling it again does nothing."""
    registry = gymnasium.envs.registration.registry
    for name, entry in MAZES.items():
        if entry.gym_id not in registry:
            gymnasium.register(id=entry.gym_id, entry_point=_ENTRY_POINT, kwargs={"maze": name},
                               disable_env_checker=False)
