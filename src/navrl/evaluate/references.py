"""Reference scores per maze: a uniform-random policy and the scripted shortest-path controller.

Both run on the evaluation's own seeds through the same recording and metric code
as the agent (:func:`navrl.evaluate.episodes.record_episode`,
:func:`navrl.evaluate.latency.episodes_summary`). The controller's score stands in
for the paper's human score (its "% Human"; the human scores were taken on
DeepMind Lab's mazes, not ours). Results are cached in a JSON file, keyed by
maze, the layout's content, env options, seeds and navrl version, since they cost
env time only (an edited layout file is measured again).
"""

from __future__ import annotations

import hashlib
import json
import logging
import time
from pathlib import Path
from typing import Any

import torch

import navrl
from navrl.envs.actions import NUM_ACTIONS
from navrl.envs.controller import ShortestPathController
from navrl.evaluate.episodes import UniformRandomPolicy, record_episode
from navrl.evaluate.latency import episodes_summary
from navrl.train.atomic import atomic_write_text

log = logging.getLogger(__name__)

REFERENCES = ("random", "scripted")


def reference_key(maze: str, env_kwargs: dict[str, Any], seeds: list[int]) -> str:
    """The cache key of a reference measurement (the layout by the SHA-256 of its rows)."""
    env = navrl.make_env(maze, **env_kwargs)  # compiles the model only: no GL context, no step
    # The rows and how they lie in the world (cell notation or squares of a size).
    text = "\n".join(env.layout.rows) + f"\n@square_size {env.layout.square_size}"
    layout = hashlib.sha256(text.encode()).hexdigest()[:16]
    env.close()
    return json.dumps({"maze": maze, "layout": layout, "options": env_kwargs, "seeds": seeds,
                       "navrl": navrl.__version__}, sort_keys=True, default=str)


def measure_reference(kind: str, maze: str, env_kwargs: dict[str, Any], seeds: list[int]) -> dict:
    """Score, goals and latencies of reference ``kind`` (``random`` or ``scripted``) over ``seeds``."""
    env = navrl.make_env(maze, seed=seeds[0] if seeds else 0, **env_kwargs)
    try:
        t0 = time.monotonic()
        episodes = []
        for seed in seeds:
            if kind == "random":
                policy = UniformRandomPolicy(NUM_ACTIONS, torch.Generator().manual_seed(seed))
            elif kind == "scripted":
                policy = ShortestPathController(env)
            else:
                raise ValueError(f"unknown reference {kind!r}; use one of {REFERENCES}")
            episodes.append(record_episode(env, policy, seed=seed))
        summary = episodes_summary(episodes)
        summary["wall_s"] = round(time.monotonic() - t0, 2)
        return summary
    finally:
        env.close()


def reference_scores(maze: str, env_kwargs: dict[str, Any], seeds: list[int], *,
                     cache: str | Path | None = None) -> dict[str, dict]:
    """Both references, read from ``cache`` when it holds them for these settings, else measured (and cached)."""
    key = reference_key(maze, env_kwargs, seeds)
    stored: dict = {}
    path = Path(cache) if cache is not None else None
    if path is not None and path.is_file():
        try:
            stored = json.loads(path.read_text())
        except json.JSONDecodeError:
            log.warning("ignoring unreadable reference cache %s", path)
            stored = {}
    if key in stored and set(REFERENCES) <= set(stored[key]):
        log.info("references for %s from %s", maze, path)
        return {k: stored[key][k] for k in REFERENCES}
    out = {}
    for kind in REFERENCES:
        out[kind] = measure_reference(kind, maze, env_kwargs, seeds)
        log.info("reference %s on %s: score %.2f, goals %d/%d (%.1f s)", kind, maze, out[kind]["score"],
                 out[kind]["goals"], out[kind]["episodes"], out[kind]["wall_s"])
    if path is not None:
        stored[key] = out
        atomic_write_text(path, json.dumps(stored, indent=2) + "\n")
    return out
