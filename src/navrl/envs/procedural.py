"""Procedural mazes of any size from labmaze, seeded.

Sizes count maze *cells*, DeepMind-Lab style: ``rows x cols`` cells are a
``(2 * rows + 1) x (2 * cols + 1)`` character layout with cells on odd rows and
columns (SPEC section 2). labmaze draws the corridors and rooms; spawns, goal
candidates and apples are then placed on distinct floor squares with a numpy
generator, and the result goes through :func:`navrl.envs.layout.parse_layout` so a
procedural maze is validated exactly like a layout file.
"""

from __future__ import annotations

import labmaze
import numpy as np

from navrl.envs.layout import Layout, parse_layout


def make_procedural_layout(
    rows: int,
    cols: int,
    seed: int,
    *,
    max_rooms: int = 4,
    room_min_size: int = 3,
    room_max_size: int = 5,
    extra_connection_probability: float = 0.05,
    n_spawns: int | None = None,
    n_goal_candidates: int | None = None,
    n_apples: int | None = None,
) -> Layout:
    """A random ``rows x cols``-cell maze, a pure function of its arguments.

    Args:
        rows, cols: maze cells (at least 2 each); the layout is
            ``(2 * rows + 1) x (2 * cols + 1)`` characters.
        seed: the only source of randomness (labmaze's seed is drawn from it).
        max_rooms, room_min_size, room_max_size: labmaze's room options (room sizes
            in characters, odd).
        extra_connection_probability: labmaze's chance of extra openings, which
            make loops so that a maze has more than one route.
        n_spawns, n_goal_candidates, n_apples: marker counts; by default they grow
            with the number of cells. The first goal candidate is the static goal
            ``G``, the rest are ``g``.

    Returns:
        The parsed :class:`~navrl.envs.layout.Layout`, named
        ``procedural_{rows}x{cols}_s{seed}``, with the cell grid as position grid.
    """
    for label, value in (("rows", rows), ("cols", cols)):
        if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < 2:
            raise ValueError(f"{label}={value!r}: a procedural maze needs an integer of at least 2 cells")
    rows, cols = int(rows), int(cols)
    n_cells = rows * cols
    n_spawns = _count("n_spawns", n_spawns, min(8, max(1, n_cells // 8)), minimum=1)
    n_goal_candidates = _count("n_goal_candidates", n_goal_candidates, min(10, max(1, n_cells // 8)), minimum=1)
    n_apples = _count("n_apples", n_apples, min(12, n_cells // 6), minimum=0)

    rng = np.random.default_rng(seed)
    maze = labmaze.RandomMaze(
        height=2 * rows + 1,
        width=2 * cols + 1,
        max_rooms=max_rooms,
        room_min_size=room_min_size,
        room_max_size=room_max_size,
        extra_connection_probability=extra_connection_probability,
        simplify=False,  # keep every corridor: the maze fills its rectangle, as in DMLab
        random_seed=int(rng.integers(2**31 - 1)),
    )
    grid = np.where(np.asarray(maze.entity_layer) == "*", "#", ".")
    # labmaze can let a room that spans the whole maze overwrite the outer wall
    # (seen on 2 x 2 cells); the border is always wall here.
    grid[[0, -1], :] = "#"
    grid[:, [0, -1]] = "#"
    floor = np.argwhere(grid == ".")
    n_markers = n_spawns + n_goal_candidates + n_apples
    if n_markers > len(floor):
        raise ValueError(
            f"{n_markers} markers (spawns, goal candidates, apples) do not fit on the "
            f"{len(floor)} floor squares of a {rows} x {cols} maze; ask for fewer")
    chosen = floor[rng.permutation(len(floor))[:n_markers]]
    marks = ["P"] * n_spawns + ["G"] + ["g"] * (n_goal_candidates - 1) + ["A"] * n_apples
    for (r, c), mark in zip(chosen, marks):
        grid[r, c] = mark

    variations = np.asarray(maze.variations_layer)
    text = "\n".join(
        [f"@position_grid {rows}x{cols}"]
        + ["".join(row) for row in grid]
        + [""]
        + ["".join(row) for row in variations]
    )
    name = f"procedural_{rows}x{cols}_s{seed}"
    return parse_layout(text, name=name, source=f"<{name}>")


def _count(label: str, value: int | None, default: int, *, minimum: int) -> int:
    if value is None:
        return default
    if value < minimum:
        raise ValueError(f"{label}={value!r}: must be at least {minimum}")
    return int(value)
