"""What one agent step of N worlds writes: a few numpy arrays, and the TensorDict over them.

``MazeEnv`` (one world) and ``BatchedMazeEnv`` (N worlds) write each world's
observation, targets, truth and step flags into row ``i`` of the same arrays and
wrap them once, so a batched step builds one TensorDict for all N worlds rather
than N TensorDicts that are then stacked. Small entries are slices of three arrays
(floats, ints, flags): one allocation each per step, not one tensor per scalar.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase

from navrl import keys
from navrl.envs.actions import NUM_ACTIONS

_CPU = torch.device("cpu")

# Columns of StepArrays.floats, .ints and .flags.
F_VELOCITY, F_PREV_REWARD, F_POSITION, F_HEADING, F_REWARD = slice(0, 6), 6, slice(7, 9), 9, 10
I_LOOP, I_CELL, I_POSITION_CLASS, I_GOAL_CELL = 0, 1, 2, 3
B_GOAL, B_RESPAWNED, B_FRUIT, B_DONE, B_TERMINATED, B_TRUNCATED = range(6)


@dataclasses.dataclass
class StepArrays:
    """Row ``i`` holds world ``i``'s step (``MazeEnv._sense`` writes it)."""

    pixels: np.ndarray  # uint8 (N, H, W, 3)
    depth: np.ndarray  # float32 (N, rows, cols)
    depth_class: np.ndarray  # int64 (N, rows, cols)
    one_hot: np.ndarray  # float32 (N, actions): a_{t-1}
    floats: np.ndarray  # float32 (N, 11): velocity (6), r_{t-1}, x, y, heading, reward
    ints: np.ndarray  # int64 (N, 4): loop closure, cell, position class, goal cell
    flags: np.ndarray  # bool (N, 6): goal, respawned, fruit, done, terminated, truncated
    depth_image: np.ndarray | None = None  # float32 (N, H, W, 1), when the env renders it

    @classmethod
    def empty(cls, n: int, height: int, width: int, depth_shape: tuple[int, int], *,
              depth_image: bool = False) -> StepArrays:
        return cls(
            depth_image=np.empty((n, height, width, 1), dtype=np.float32) if depth_image else None,
            pixels=np.empty((n, height, width, 3), dtype=np.uint8),
            depth=np.empty((n, *depth_shape), dtype=np.float32),
            depth_class=np.empty((n, *depth_shape), dtype=np.int64),
            one_hot=np.zeros((n, NUM_ACTIONS), dtype=np.float32),
            floats=np.empty((n, 11), dtype=np.float32),
            ints=np.empty((n, 4), dtype=np.int64),
            flags=np.zeros((n, 6), dtype=bool),
        )

    def copy(self) -> StepArrays:
        return StepArrays(**{f.name: None if getattr(self, f.name) is None else getattr(self, f.name).copy()
                             for f in dataclasses.fields(self)})

    def tensordict(self, *, single: bool, step: bool, truth: bool) -> TensorDictBase:
        """The step as a TensorDict: batch ``[N]``, or ``[]`` with ``single`` (row 0).

        Args:
            single: one world: drop the leading dimension.
            step: include reward and the done flags (a step's output, not a reset's).
            truth: include the ``truth`` sub-dict (ground truth for analysis).
        """
        t = {f.name: torch.from_numpy(getattr(self, f.name)) for f in dataclasses.fields(self)
             if getattr(self, f.name) is not None}
        if single:
            t = {k: v[0] for k, v in t.items()}
        batch = torch.Size([]) if single else torch.Size([self.pixels.shape[0]])
        floats, ints, flags = t["floats"], t["ints"], t["flags"]
        targets = TensorDict._new_unsafe(
            {
                keys.DEPTH[1]: t["depth"],
                keys.DEPTH_CLASS[1]: t["depth_class"],
                keys.LOOP_CLOSURE[1]: ints[..., I_LOOP:I_LOOP + 1],
            },
            batch_size=batch, device=_CPU,
        )
        out = {
            keys.PIXELS: t["pixels"],
            keys.VELOCITY: floats[..., F_VELOCITY],
            keys.PREV_ACTION: t["one_hot"],
            keys.PREV_REWARD: floats[..., F_PREV_REWARD:F_PREV_REWARD + 1],
            keys.TARGETS: targets,
        }
        if "depth_image" in t:
            out[keys.DEPTH_IMAGE] = t["depth_image"]
        if truth:
            out[keys.TRUTH] = TensorDict._new_unsafe(
                {
                    keys.POSITION[1]: floats[..., F_POSITION],
                    keys.HEADING[1]: floats[..., F_HEADING:F_HEADING + 1],
                    keys.CELL[1]: ints[..., I_CELL],
                    keys.POSITION_CLASS[1]: ints[..., I_POSITION_CLASS],
                    keys.GOAL_CELL[1]: ints[..., I_GOAL_CELL],
                    keys.GOAL_REACHED[1]: flags[..., B_GOAL:B_GOAL + 1],
                    keys.RESPAWNED[1]: flags[..., B_RESPAWNED:B_RESPAWNED + 1],
                    keys.FRUIT_EATEN[1]: flags[..., B_FRUIT:B_FRUIT + 1],
                },
                batch_size=batch, device=_CPU,
            )
        if step:
            out.update({
                keys.REWARD: floats[..., F_REWARD:F_REWARD + 1],
                keys.DONE: flags[..., B_DONE:B_DONE + 1],
                keys.TERMINATED: flags[..., B_TERMINATED:B_TERMINATED + 1],
                keys.TRUNCATED: flags[..., B_TRUNCATED:B_TRUNCATED + 1],
            })
        # On the env's device already: TorchRL's step would otherwise cast (copy) it.
        return TensorDict._new_unsafe(out, batch_size=batch, device=_CPU)
