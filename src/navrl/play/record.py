"""Recorded human episodes: the JSON file ``navrl-play`` writes, reading it back, and replaying it.

One file per session (default ``runs/human/<maze>/<time>.json``)::

    {"format": "navrl-human-1", "maze": "static_small", "env_options": {...},
     "episodes": [{"seed": 0, "complete": true, "score": 23.0, "goals": 2,
                   "goal_times_s": [...], "latency_first_s": ..., "latency_later_s": [...],
                   "env_steps": 3600, "actions": [...], "rewards": [...],
                   "trajectory": [[x, y, yaw], ...], "map_shown": false, "started": "..."}]}

``trajectory`` has one pose more than ``actions`` (the start). The whole file is
rewritten atomically after each episode, so a crash loses at most the episode
being played. An episode ended early (Escape) is kept with ``complete: false`` and
left out of the human score, which is the mean score of the complete episodes.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Any

import torch
from tensordict import TensorDict

from navrl import keys
from navrl.evaluate.latency import episode_latencies
from navrl.train.atomic import atomic_write_text

FORMAT = "navrl-human-1"


@dataclasses.dataclass
class HumanEpisode:
    """One played episode."""

    seed: int
    complete: bool
    actions: list[int]
    rewards: list[float]
    trajectory: list[list[float]]  # (x, y, yaw) at the start and after every step
    goal_times_s: list[float]  # seconds on the 60 Hz clock from the start to each goal
    env_steps: int
    map_shown: bool
    started: str

    @property
    def score(self) -> float:
        return float(sum(self.rewards))

    def to_dict(self) -> dict[str, Any]:
        first, later = episode_latencies(self.goal_times_s)
        return {"seed": self.seed, "complete": self.complete, "score": self.score, "goals": len(self.goal_times_s),
                "goal_times_s": self.goal_times_s, "latency_first_s": first, "latency_later_s": later,
                "env_steps": self.env_steps, "actions": self.actions, "rewards": self.rewards,
                "trajectory": self.trajectory, "map_shown": self.map_shown, "started": self.started}


def write_session(path: str | Path, maze: str, env_options: dict[str, Any], episodes: list[HumanEpisode]) -> Path:
    """Writes (atomically, whole) the session file with every finished episode."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {"format": FORMAT, "maze": maze, "env_options": env_options,
               "episodes": [e.to_dict() for e in episodes]}
    atomic_write_text(path, json.dumps(payload, indent=1) + "\n")
    return path


def read_session(path: str | Path) -> dict[str, Any]:
    """A session file's contents; a file that is not one fails naming it and why."""
    path = Path(path)
    try:
        payload = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise ValueError(f"{path} is not a readable navrl-play recording: {err}") from err
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise ValueError(f"{path} is not a navrl-play recording (expected format {FORMAT!r})")
    return payload


def session_files(path: str | Path) -> list[Path]:
    """The recording itself, or every ``*.json`` under a folder (sorted)."""
    path = Path(path)
    if path.is_dir():
        return sorted(path.rglob("*.json"))
    if path.is_file():
        return [path]
    raise FileNotFoundError(f"no navrl-play recording at {path}")


def human_references(path: str | Path) -> dict[str, dict[str, Any]]:
    """Per maze played under ``path`` (a file or a folder): the mean score of its complete episodes.

    Each value is ``{"score", "episodes", "files"}``; mazes with no complete episode are left out.
    """
    found: dict[str, tuple[list[float], list[str]]] = {}
    for file in session_files(path):
        payload = read_session(file)
        done = [e["score"] for e in payload["episodes"] if e["complete"]]
        if done:
            scores, files = found.setdefault(payload["maze"], ([], []))
            scores.extend(done)
            files.append(str(file))
    return {maze: {"score": sum(s) / len(s), "episodes": len(s), "files": f} for maze, (s, f) in found.items()}


def human_reference(path: str | Path, maze: str) -> dict[str, Any] | None:
    """:func:`human_references` of one maze, or ``None`` when no complete episode was played on it."""
    return human_references(path).get(maze)


def replay(maze: str, env_options: dict[str, Any], episode: dict[str, Any]) -> tuple[list[float], list[list[float]]]:
    """Steps the env from the episode's seed with its actions: the rewards and the trajectory it gives."""
    import navrl

    env = navrl.make_env(maze, seed=episode["seed"], **env_options)
    try:
        td = env.reset()
        rewards, trajectory = [], [list(map(float, env.pose))]
        for action in episode["actions"]:
            td.set(keys.ACTION, torch.tensor(action))
            out = env.step(td)["next"]
            rewards.append(float(out[keys.REWARD]))
            trajectory.append(list(map(float, env.pose)))
            td = TensorDict(out.exclude(keys.REWARD, keys.DONE, keys.TERMINATED, keys.TRUNCATED), batch_size=[])
        return rewards, trajectory
    finally:
        env.close()
