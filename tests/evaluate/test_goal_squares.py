"""Goals and latency per goal square, on hand-made I-maze episodes with known answers."""

from __future__ import annotations

import pytest

from navrl.evaluate.goal_squares import by_goal_square, goal_square
from tests.evaluate.conftest import corridor_walk

NW, SE = (1, 1), (9, 13)  # two of the I-maze's four alcoves


def test_episodes_are_split_by_the_square_of_their_goal(i_maze_layout, episode_factory) -> None:
    walk = corridor_walk(i_maze_layout, [(5, c) for c in range(3, 12)], steps_per_square=10)  # 81 steps
    # 4 env steps per agent step at 60 Hz: a goal at agent step t lands at (t + 1) / 15 s.
    nw_twice = episode_factory(i_maze_layout, walk, goal_steps=[14, 44], goal_square=NW)  # 1 s, then 2 s later
    nw_never = episode_factory(i_maze_layout, walk, goal_square=NW)
    se_once = episode_factory(i_maze_layout, walk, goal_steps=[29], goal_square=SE)  # 2 s
    out = by_goal_square(i_maze_layout, [se_once, nw_twice, nw_never])
    assert [e["goal_square"] for e in out] == [list(NW), list(SE)]  # row-major, whatever the episode order
    nw, se = out
    assert (nw["episodes"], nw["found"], nw["goals_per_episode"]) == (2, 1, 1.0)
    assert nw["latency_first_s"] == pytest.approx(1.0) and nw["latency_later_s"] == pytest.approx(2.0)
    assert (se["episodes"], se["found"], se["goals_per_episode"]) == (1, 1, 1.0)
    assert se["latency_first_s"] == pytest.approx(2.0) and se["latency_later_s"] is None
    assert goal_square(i_maze_layout, se_once) == list(SE)


def test_an_episode_without_a_goal_square_counts_nowhere(i_maze_layout, episode_factory) -> None:
    walk = corridor_walk(i_maze_layout, [(5, 3), (5, 4)])
    no_goal = episode_factory(i_maze_layout, walk, goal_square=NW)
    no_goal.goal_cell = -1  # as record_episode leaves it on a maze without a goal
    assert goal_square(i_maze_layout, no_goal) is None
    assert by_goal_square(i_maze_layout, [no_goal]) == []
