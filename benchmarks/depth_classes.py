"""Depth-class calibration: octiles of normalised depth, and the class histogram.

``python benchmarks/depth_classes.py [--poses N] [--steps N] [--out PATH]`` pools the
4 x 16 normalised depth values seen from uniformly random poses on the free space of
static_small and static_large (the views of an agent exploring the maze), reports
their octiles (the edges in ``navrl.envs.labels.DEPTH_EDGES`` were set from them) and
the class histogram under the current edges, both for those poses and for
uniform-random-action rollouts (which spend most steps against a wall).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import torch

import navrl
from navrl import keys
from navrl.envs.labels import DEPTH_EDGES, depth_classes
from navrl.envs.mjcf import AGENT_RADIUS

MAZES = ("static_small", "static_large")


def random_pose_depth(maze: str, poses: int, seed: int) -> np.ndarray:
    env = navrl.make_env(maze, seed=seed, width=16, height=16)
    env.reset()  # places the world's geoms, which the rays test against
    rng = np.random.default_rng(seed)
    # Cells only (in cell notation openings and corners are points on the cells' edges),
    # the agent's centre at least its radius from the cell's edges.
    squares = env.layout.geometry.notation == "squares"
    floor = [(r, c) for r, c in env.layout.floor if squares or (r % 2 and c % 2)]
    margin = 0.5 - AGENT_RADIUS
    values = []
    for _ in range(poses):
        x, y = env.layout.to_world(*floor[rng.integers(len(floor))])
        x, y = x + rng.uniform(-margin, margin), y + rng.uniform(-margin, margin)
        values.append(env.depth_at(x, y, rng.uniform(-math.pi, math.pi)).ravel())
    env.close()
    return np.concatenate(values)


def random_policy_depth(maze: str, steps: int, seed: int) -> np.ndarray:
    env = navrl.make_env(maze, seed=seed, width=16, height=16)
    torch.manual_seed(seed)
    td = env.rollout(steps, break_when_any_done=False)
    env.close()
    return td.get(("next", *keys.DEPTH)).numpy().ravel()


def histogram(depth: np.ndarray) -> list[float]:
    counts = np.bincount(depth_classes(depth), minlength=len(DEPTH_EDGES) - 1)
    return np.round(counts / depth.size, 4).tolist()


def run(poses: int = 4000, steps: int = 2000, out: str | None = None) -> dict:
    posed = np.concatenate([random_pose_depth(m, poses, 0) for m in MAZES])
    rolled = np.concatenate([random_policy_depth(m, steps, 0) for m in MAZES])
    result = {
        "mazes": list(MAZES),
        "octile_edges_random_poses": [0.0, *np.round(np.quantile(posed, np.arange(1, 8) / 8), 3).tolist(), 1.0],
        "current_edges": list(DEPTH_EDGES),
        "class_fractions_random_poses": histogram(posed),
        "class_fractions_random_policy": histogram(rolled),
        "samples": {"random_poses": int(posed.size), "random_policy": int(rolled.size)},
    }
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(json.dumps(result, indent=2))
    return result


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=4000)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--out", default="benchmarks/results/depth_classes.json")
    args = parser.parse_args()
    print(json.dumps(run(args.poses, args.steps, args.out), indent=2))
