"""Procedural labmaze layouts: sizes, markers, validity and seeding."""

from __future__ import annotations

import random

import numpy as np
import pytest

from navrl.envs.layout import Layout
from navrl.envs.procedural import make_procedural_layout

SIZES = [(2, 2), (2, 7), (3, 5), (5, 10), (9, 15), (12, 4)]


def same(a: Layout, b: Layout) -> bool:
    return a.rows == b.rows and np.array_equal(a.regions, b.regions) and a.position_grid == b.position_grid


@pytest.mark.parametrize(("rows", "cols"), SIZES)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_valid_dmlab_cell_maze(rows, cols, seed):
    layout = make_procedural_layout(rows, cols, seed)
    assert layout.shape == (2 * rows + 1, 2 * cols + 1)
    assert layout.position_grid == (rows, cols)
    assert layout.name == f"procedural_{rows}x{cols}_s{seed}"
    walls = layout.walls
    assert walls[0].all() and walls[-1].all() and walls[:, 0].all() and walls[:, -1].all()
    assert not walls[1::2, 1::2].any()  # every cell is open
    # One connected maze: every open square is reachable from the first spawn.
    assert layout.reachable_from(layout.spawns[0]).sum() == len(layout.floor)
    assert len(layout.goals) == 1
    assert layout.goals[0] in layout.goal_candidates
    assert layout.regions.min() >= 0 and layout.regions.max() <= 26


def test_default_marker_counts_grow_with_the_maze():
    small = make_procedural_layout(2, 2, 0)
    assert (len(small.spawns), len(small.goal_candidates), len(small.fruit)) == (1, 1, 0)
    medium = make_procedural_layout(5, 10, 0)
    assert (len(medium.spawns), len(medium.goal_candidates), len(medium.fruit)) == (6, 6, 8)
    large = make_procedural_layout(9, 15, 0)
    assert (len(large.spawns), len(large.goal_candidates), len(large.fruit)) == (8, 10, 12)
    assert {kind for *_, kind in large.fruit} == {"apple"}


def test_explicit_marker_counts():
    layout = make_procedural_layout(4, 6, 3, n_spawns=3, n_goal_candidates=5, n_apples=2)
    assert len(layout.spawns) == 3
    assert len(layout.goals) == 1 and len(layout.goal_candidates) == 5
    assert len(layout.fruit) == 2
    markers = layout.spawns + layout.goal_candidates + [(r, c) for r, c, _ in layout.fruit]
    assert len(set(markers)) == 10  # on distinct squares


def test_same_seed_same_maze():
    for rows, cols in [(5, 10), (9, 15)]:
        assert same(make_procedural_layout(rows, cols, 7), make_procedural_layout(rows, cols, 7))


def test_other_seeds_other_mazes():
    layouts = [make_procedural_layout(5, 10, seed) for seed in range(8)]
    assert len({layout.rows for layout in layouts}) == 8
    # Not only the markers move: the corridors differ too.
    assert len({layout.walls.tobytes() for layout in layouts}) == 8


def test_global_random_state_is_not_used():
    random.seed(1)
    np.random.seed(1)
    a = make_procedural_layout(5, 10, 11)
    random.seed(2)
    np.random.seed(2)
    b = make_procedural_layout(5, 10, 11)
    assert same(a, b)
    state = np.random.get_state()[1].copy()
    make_procedural_layout(5, 10, 12)
    assert np.array_equal(np.random.get_state()[1], state)


def test_labmaze_options_are_passed_on():
    def cycles(layout: Layout) -> int:
        floor = ~layout.walls
        edges = (floor[:, :-1] & floor[:, 1:]).sum() + (floor[:-1] & floor[1:]).sum()
        return int(edges - floor.sum() + 1)

    for seed in range(3):
        options = {"max_rooms": 1, "room_min_size": 3, "room_max_size": 3}
        tree = make_procedural_layout(9, 15, seed, extra_connection_probability=0.0, **options)
        loopy = make_procedural_layout(9, 15, seed, extra_connection_probability=0.3, **options)
        # One 3 x 3 room holds 4 square-cycles; without extra openings the rest is a tree.
        assert cycles(tree) == 4
        assert cycles(loopy) > 4
        assert len(np.unique(tree.regions)) == 2  # the room and the default region
        assert len(np.unique(make_procedural_layout(9, 15, seed, max_rooms=8).regions)) == 9


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"rows": 1, "cols": 5}, "rows=1: a procedural maze needs an integer of at least 2 cells"),
        ({"rows": 5, "cols": 0}, "cols=0"),
        ({"rows": 2.5, "cols": 5}, r"rows=2\.5"),
        ({"rows": True, "cols": 5}, "rows=True"),
        ({"rows": 2, "cols": 2, "n_apples": 50}, r"do not fit on the \d+ floor squares of a 2 x 2 maze"),
        ({"rows": 5, "cols": 5, "n_spawns": 0}, "n_spawns=0: must be at least 1"),
        ({"rows": 5, "cols": 5, "n_goal_candidates": 0}, "n_goal_candidates=0"),
        ({"rows": 5, "cols": 5, "n_apples": -1}, "n_apples=-1: must be at least 0"),
    ],
)
def test_bad_arguments(kwargs, message):
    with pytest.raises(ValueError, match=message):
        make_procedural_layout(seed=0, **kwargs)
