"""Reference scores of every registered maze: a uniform-random policy and the scripted controller.

``python benchmarks/references.py [--mazes a b ...] [--out benchmarks/results/references.json]``
measures, per maze at its default options, the mean return per episode of uniform-random
actions (40 episodes, 20 on the large mazes; seed 0) and of the scripted shortest-path
controller (10 episodes), with ``benchmarks/learning.py``'s ``random_return`` and
``scripted_return``, and the controller's seconds per goal. These are the values
``navrl.envs.registry.MAZES`` registers (``random_score``, ``scripted_score``).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from learning import random_return, scripted_return  # noqa: E402

import navrl  # noqa: E402
from navrl.envs.controller import run_episode  # noqa: E402
from navrl.envs.registry import MAZES, resolve_layout  # noqa: E402

LARGE = ("static_large", "random_goal_large")


def seconds_per_goal(maze: str, episodes: int, *, seed: int = 0) -> float | None:
    """Episode seconds (60 Hz clock) per goal reached by the scripted controller; None without a goal."""
    env = navrl.make_env(maze, seed=seed)
    steps, goals = 0, 0
    for _ in range(episodes):
        result = run_episode(env)
        steps, goals = steps + result["steps"], goals + result["goals"]
    seconds = steps * env.config.action_repeat / 60
    env.close()
    return seconds / goals if goals else None


def measure(maze: str) -> dict:
    start = time.perf_counter()
    random_episodes = 20 if maze in LARGE else 40
    row = {"random_score": round(random_return(maze, random_episodes), 2), "random_episodes": random_episodes,
           "scripted_score": round(scripted_return(maze, 10), 1), "scripted_episodes": 10}
    if MAZES[maze].random_goal or resolve_layout(maze)[0].goals:
        row["scripted_seconds_per_goal"] = round(seconds_per_goal(maze, 4), 2)
    row["wall_s"] = round(time.perf_counter() - start, 1)
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mazes", nargs="+", default=list(MAZES))
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/references.json"))
    args = parser.parse_args()
    result = json.loads(args.out.read_text()) if args.out.exists() else {}
    for maze in args.mazes:
        result[maze] = measure(maze)
        print(maze, result[maze], flush=True)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(result, indent=2) + "\n")  # after every maze: a cut run keeps its rows


if __name__ == "__main__":
    main()
