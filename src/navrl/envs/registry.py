"""Registered mazes: name -> layout file and task settings (SPEC section 2)."""

from __future__ import annotations

import dataclasses
from importlib import resources
from pathlib import Path

from navrl.envs.layout import Layout, load_layout


@dataclasses.dataclass(frozen=True)
class MazeEntry:
    """A registered maze: its layout file, goal rule, episode length, Gymnasium id and reference scores.

    ``random_score`` and ``scripted_score`` are the mean return per episode of a
    uniform-random policy and of the scripted controller at the default options,
    as ``benchmarks/learning.py`` measures them (docs/envs.md#reference-scores);
    runs print their final score beside them.
    """

    layout_file: str
    random_goal: bool
    episode_steps: int
    gym_id: str
    random_score: float | None = None
    scripted_score: float | None = None


MAZES: dict[str, MazeEntry] = {
    "static_small": MazeEntry("static_small.txt", False, 3600, "navrl/StaticSmall-v0", 3.69, 143.9),
    "random_goal_small": MazeEntry("static_small.txt", True, 3600, "navrl/RandomGoalSmall-v0", 6.82, 164.7),
    "static_large": MazeEntry("static_large.txt", False, 9000, "navrl/StaticLarge-v0", 1.6, 256.0),
    "random_goal_large": MazeEntry("static_large.txt", True, 9000, "navrl/RandomGoalLarge-v0", 3.95, 277.0),
    "i_maze": MazeEntry("i_maze.txt", True, 3600, "navrl/IMaze-v0", 8.85, 277.3),
    "seek_avoid": MazeEntry("seek_avoid.txt", False, 1200, "navrl/SeekAvoid-v0", 0.57, 13.9),
    "stairway_to_melon": MazeEntry("stairway_to_melon.txt", False, 3600, "navrl/StairwayToMelon-v0", 8.0, 78.4),
    "tiny": MazeEntry("tiny.txt", False, 1200, "navrl/Tiny-v0", 10.0, 140.0),
    "hidden_goal": MazeEntry("hidden_goal.txt", False, 1800, "navrl/HiddenGoal-v0", 6.05, 137.0),
}
PROCEDURAL = "procedural"
# Episode length of procedural mazes scales with their cell count: 72 env steps per
# cell gives Static 1's 3600 steps for its 5 x 10 cells.
PROCEDURAL_STEPS_PER_CELL = 72


def maze_names() -> list[str]:
    """Every registered name (plus ``procedural``)."""
    return [*MAZES, PROCEDURAL]


def known_scores(maze: str) -> tuple[float | None, float | None]:
    """The (random, scripted) reference scores of a registered maze; ``(None, None)`` for others."""
    entry = MAZES.get(maze)
    return (entry.random_score, entry.scripted_score) if entry else (None, None)


def layout_path(name: str) -> Path:
    """Path of a registered maze's layout file inside the installed package."""
    return Path(str(resources.files("navrl.assets") / "mazes" / MAZES[name].layout_file))


def resolve_layout(maze: str | Path | Layout) -> tuple[Layout, MazeEntry | None]:
    """The layout of a registered name, a layout file path, or a ``Layout`` itself."""
    if isinstance(maze, Layout):
        return maze, None
    if isinstance(maze, str) and maze in MAZES:
        return load_layout(layout_path(maze)), MAZES[maze]
    path = Path(maze)
    if path.suffix or path.exists() or "/" in str(maze):
        return load_layout(path), None
    raise ValueError(
        f"unknown maze {maze!r}: use one of {', '.join(maze_names())} or a path to a layout file"
    )
