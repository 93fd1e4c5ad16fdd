"""``BatchedMazeEnv``: N maze worlds stepped as one TorchRL env of batch size ``[N]``.

A ``SerialEnv`` of N ``MazeEnv``\\ s runs TorchRL's step machinery (spec checks,
``_step_proc_data``, TensorDict updates and indexing) once per world and then
stacks N TensorDicts. Here each world (a ``MazeEnv`` holding its own ``MjModel``,
``MjData``, camera and generator) writes its step into row ``i`` of shared numpy
arrays and the env wraps them in one TensorDict, so the machinery runs once per N
agent steps. A world that is not reset in a partial reset keeps its row of the last
step (TorchRL then keeps the input's values for it anyway).

Seeding follows ``SerialEnv``: world ``i`` is seeded with the seed that world
``i - 1``'s ``set_seed`` returned, so ``BatchedMazeEnv`` with seed ``s`` repeats
``SerialEnv(N, make_env).set_seed(s)`` bit for bit (``tests/envs/test_batched.py``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch
from tensordict import TensorDictBase
from torchrl.envs import EnvBase

from navrl import keys
from navrl.envs.maze_env import MazeEnv
from navrl.envs.observation import StepArrays


class BatchedMazeEnv(EnvBase):
    """N maze worlds of one task, stepped together (batch size ``[N]``).

    Args:
        worlds: the ``MazeEnv``\\ s, all of the same layout and ``MazeConfig``.
        seed: seeds the worlds in turn, as ``SerialEnv.set_seed`` does; ``None`` keeps theirs.
    """

    batch_locked = True

    def __init__(self, worlds: Sequence[MazeEnv], *, seed: int | None = None) -> None:
        if not worlds:
            raise ValueError("a batched maze env needs at least one world")
        first = worlds[0]
        for w in worlds[1:]:
            if w.config != first.config or w.layout.rows != first.layout.rows:
                raise ValueError("every world of a BatchedMazeEnv must have the same layout and MazeConfig")
        super().__init__(device="cpu", batch_size=torch.Size([len(worlds)]))
        self.worlds = list(worlds)
        self.config = first.config
        self.layout = first.layout
        self.episode_steps = first.episode_steps
        n = torch.Size([len(worlds)])
        self.observation_spec = first.observation_spec.expand(n).clone()
        self.action_spec = first.action_spec.expand(*n, *first.action_spec.shape).clone()
        self.reward_spec = first.reward_spec.expand(*n, *first.reward_spec.shape).clone()
        self.done_spec = first.full_done_spec.expand(n).clone()
        self._last: StepArrays | None = None
        if seed is not None:
            self.set_seed(seed)

    @property
    def num_envs(self) -> int:
        return len(self.worlds)

    def set_seed(self, seed: int | None = None, static_seed: bool = False) -> int | None:
        """Seeds the worlds in turn; returns the next seed (as ``SerialEnv`` does)."""
        for world in self.worlds:
            seed = world.set_seed(seed, static_seed=static_seed)
        return seed

    def _set_seed(self, seed: int | None) -> None:  # set_seed seeds each world itself
        self.set_seed(seed)

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        mask = None if tensordict is None else tensordict.get("_reset", None)
        if mask is None or self._last is None:
            reset = range(self.num_envs)
            out = self.worlds[0]._arrays(self.num_envs)
        else:
            reset = np.flatnonzero(mask.reshape(self.num_envs, -1).any(-1).numpy()).tolist()
            out = self._last.copy()
            out.flags[:] = False  # the worlds not reset are not done either (else TorchRL would reset them)
        for i in reset:
            self.worlds[i]._reset_world(out, i)
        self._last = out
        return out.tensordict(single=False, step=False, truth=self.config.truth)

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        actions = tensordict.get(keys.ACTION).tolist()
        out = self.worlds[0]._arrays(self.num_envs)
        for i, (world, action) in enumerate(zip(self.worlds, actions)):
            world._step_world(int(action), out, i)
        self._last = out
        return out.tensordict(single=False, step=True, truth=self.config.truth)

    def close(self, *, raise_if_closed: bool = True) -> None:
        for world in self.worlds:
            world.close(raise_if_closed=False)
        super().close(raise_if_closed=raise_if_closed)
