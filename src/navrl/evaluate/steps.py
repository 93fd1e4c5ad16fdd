"""Per-step records of the test episodes on disk: ``steps.npz`` (``navrl-eval save_steps=true``).

Everything :class:`~navrl.evaluate.episodes.Episode` holds except the frames, for
analyses beyond ``eval.json`` without running the agent again. Step arrays of all
episodes are concatenated along time (``lengths`` splits them back); per-episode
values (``seed``, ``goal_cell``) have one entry per episode; depth predictions are
stored as float16 under ``depth_pred.<head>``. About 5 kB per agent step for Nav
A3C with D1, D2 and L (some 150 MB for 100 episodes of 300 steps, before
compression).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from navrl.evaluate.episodes import Episode
from navrl.train.atomic import atomic_write

PER_EPISODE = ("seed", "goal_cell")
SKIPPED = ("frames", "fruit_states", "depth_pred")
DEPTH_PREFIX = "depth_pred."


def save_steps(path: str | Path, episodes: list[Episode]) -> Path:
    """Writes ``episodes`` (not their frames) as one compressed ``.npz``, atomically."""
    arrays: dict[str, np.ndarray] = {"lengths": np.array([len(e) for e in episodes])}
    for name in PER_EPISODE:
        arrays[name] = np.array([getattr(e, name) for e in episodes], dtype=np.int64)
    for f in dataclasses.fields(Episode):
        if f.name in PER_EPISODE or f.name in SKIPPED:
            continue
        values = [getattr(e, f.name) for e in episodes]
        if all(v is not None for v in values):
            arrays[f.name] = np.concatenate(values)
    for head in episodes[0].depth_pred if episodes else ():
        arrays[DEPTH_PREFIX + head] = np.concatenate([e.depth_pred[head] for e in episodes]).astype(np.float16)
    return atomic_write(path, lambda f: np.savez_compressed(f, **arrays))


def load_steps(path: str | Path) -> list[Episode]:
    """The episodes :func:`save_steps` wrote (depth predictions back as float32)."""
    with np.load(path) as data:
        bounds = np.cumsum(data["lengths"])[:-1]
        names = [f.name for f in dataclasses.fields(Episode) if f.name not in PER_EPISODE + SKIPPED]
        split = {n: np.split(data[n], bounds) for n in names if n in data}
        heads = {k[len(DEPTH_PREFIX):]: np.split(data[k].astype(np.float32), bounds)
                 for k in data if k.startswith(DEPTH_PREFIX)}
        return [Episode(seed=int(data["seed"][i]), goal_cell=int(data["goal_cell"][i]),
                        **{n: v[i] for n, v in split.items()}, depth_pred={h: v[i] for h, v in heads.items()})
                for i in range(len(data["lengths"]))]
