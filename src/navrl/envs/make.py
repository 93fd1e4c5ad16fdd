"""``make_env``: a ``MazeEnv`` from a maze name or layout file (SPEC section 8)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from navrl.envs.batched import BatchedMazeEnv
from navrl.envs.layout import Layout
from navrl.envs.maze_env import MazeConfig, MazeEnv
from navrl.envs.registry import PROCEDURAL, PROCEDURAL_STEPS_PER_CELL, resolve_layout

_CONFIG_FIELDS = {f.name for f in dataclasses.fields(MazeConfig)}


def make_env(maze: str | Path | Layout = "static_small", *, seed: int | None = None, num_envs: int | None = None,
             size: tuple[int, int] = (5, 10), layout_seed: int = 0, **overrides) -> MazeEnv | BatchedMazeEnv:
    """Build the maze env: one world, or ``num_envs`` of them stepped as one env.

    Args:
        maze: a registered name (``navrl.envs.registry.maze_names()``), ``"procedural"``,
            a path to a layout file, or a ``Layout``.
        seed: seed of the env's generator; with ``num_envs``, of the first world, the
            others seeded in turn as ``SerialEnv.set_seed`` does.
        num_envs: build a :class:`~navrl.envs.batched.BatchedMazeEnv` of this many
            worlds (batch size ``[num_envs]``) instead of one ``MazeEnv``.
        size: cells (rows, cols) of a procedural maze.
        layout_seed: labmaze seed of a procedural maze.
        **overrides: any ``MazeConfig`` field: ``width``, ``height``, ``action_repeat``,
            ``episode_steps``, ``random_goal``, ``depth_shape``, ...
    """
    unknown = set(overrides) - _CONFIG_FIELDS
    if unknown:
        raise TypeError(f"unknown env override(s) {sorted(unknown)}; valid: {sorted(_CONFIG_FIELDS)}")
    if maze == PROCEDURAL:
        from navrl.envs.procedural import make_procedural_layout

        layout = make_procedural_layout(size[0], size[1], layout_seed)
        defaults = {"random_goal": True, "episode_steps": PROCEDURAL_STEPS_PER_CELL * size[0] * size[1]}
    else:
        layout, entry = resolve_layout(maze)
        defaults = {} if entry is None else {"random_goal": entry.random_goal, "episode_steps": entry.episode_steps}
    config = MazeConfig(**{**defaults, **overrides})
    if num_envs is None:
        return MazeEnv(layout, config, seed=seed)
    if not isinstance(num_envs, int) or isinstance(num_envs, bool) or num_envs <= 0:
        raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}")
    return BatchedMazeEnv([MazeEnv(layout, config) for _ in range(num_envs)], seed=seed)
