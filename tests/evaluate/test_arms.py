"""The first arm entered after each (re)spawn, on hand-made I-maze walks with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from navrl.evaluate.arms import arm_choice, corridor_row, first_arms
from tests.evaluate.conftest import corridor_walk


def _walk(layout, *legs):
    """One path through the squares of ``legs`` (each a list of squares), as positions."""
    squares = [sq for leg in legs for sq in leg]
    return corridor_walk(layout, squares, steps_per_square=2)


WEST, EAST = 3, 11  # the I-maze's arm columns; the corridor is row 5
NW_GOAL = (1, 1)


def _to_nw_via_sw(layout):
    """From the middle spawn west, down the south-west arm and back, then up to the north-west alcove."""
    return _walk(layout, [(5, c) for c in range(7, WEST, -1)], [(r, WEST) for r in range(5, 10)],
                 [(r, WEST) for r in range(8, 0, -1)], [(1, 2), NW_GOAL])


def _to_nw_directly(layout):
    """From the east spawn west along the corridor and straight up to the north-west alcove."""
    return _walk(layout, [(5, c) for c in range(9, WEST, -1)], [(r, WEST) for r in range(5, 0, -1)],
                 [(1, 2), NW_GOAL])


def test_the_i_maze_has_a_corridor_row_and_other_mazes_do_not(i_maze_layout, tiny_layout) -> None:
    assert corridor_row(i_maze_layout) == 5
    assert corridor_row(tiny_layout) is None


def test_first_arm_of_each_segment(i_maze_layout, episode_factory) -> None:
    a, b = _to_nw_via_sw(i_maze_layout), _to_nw_directly(i_maze_layout)
    ep = episode_factory(i_maze_layout, np.concatenate([a, b]), goal_steps=[len(a) - 1, len(a) + len(b) - 1],
                         goal_square=NW_GOAL)
    # Segment 0 enters the south-west arm first, segment 1 the north-west; segment 2 is empty.
    assert first_arms(ep, 5, i_maze_layout)[:2] == [(False, False), (True, False)]


def test_an_agent_that_returns_enters_the_goals_arm_after_each_goal(i_maze_layout, episode_factory) -> None:
    a, b = _to_nw_via_sw(i_maze_layout), _to_nw_directly(i_maze_layout)
    episodes = [episode_factory(i_maze_layout, np.concatenate([a, b, b]),
                                goal_steps=[len(a) - 1, len(a) + len(b) - 1, len(a) + 2 * len(b) - 1],
                                goal_square=NW_GOAL, seed=s) for s in range(2)]
    out = arm_choice(i_maze_layout, episodes)
    assert out["arm_choice_reason"] is None
    # The first segments entered the wrong arm on the right side; the later ones the goal's arm.
    assert out["arm_choice_first"] == 0.0 and out["side_choice_first"] == 1.0
    assert out["arm_choice_later"] == 1.0 and out["side_choice_later"] == 1.0
    assert (out["arm_choice_first_n"], out["arm_choice_later_n"]) == (2, 4)


def test_a_wrong_side_and_a_segment_that_stays_in_the_corridor(i_maze_layout, episode_factory) -> None:
    a = _to_nw_directly(i_maze_layout)
    east = _walk(i_maze_layout, [(5, c) for c in range(7, EAST + 1)], [(r, EAST) for r in range(4, 0, -1)])
    stay = _walk(i_maze_layout, [(5, c) for c in range(5, 10)])
    episodes = [episode_factory(i_maze_layout, np.concatenate([a, east]), goal_steps=[len(a) - 1],
                                goal_square=NW_GOAL),
                episode_factory(i_maze_layout, np.concatenate([a, stay]), goal_steps=[len(a) - 1],
                                goal_square=NW_GOAL)]
    out = arm_choice(i_maze_layout, episodes)
    assert out["arm_choice_first"] == 1.0
    assert out["arm_choice_later"] == 0.0 and out["side_choice_later"] == 0.0
    assert out["arm_choice_later_n"] == 1  # the corridor-only segment counts nowhere


def test_other_mazes_say_why_there_is_no_arm_choice(tiny_layout, episode_factory, tiny_walks) -> None:
    out = arm_choice(tiny_layout, [episode_factory(tiny_layout, tiny_walks[0], goal_steps=[3])])
    assert out["arm_choice_later"] is None and out["arm_choice_later_n"] == 0
    assert "not I-maze-shaped" in out["arm_choice_reason"]


def test_each_goal_arm_weighs_the_same_so_a_fixed_first_arm_scores_a_quarter(i_maze_layout, episode_factory) -> None:
    # No memory: every segment turns west and up the north-west arm first, whatever the goal.
    # The episode whose goal is there reaches it three times, the others once each.
    leg = _walk(i_maze_layout, [(5, c) for c in range(7, WEST - 1, -1)], [(r, WEST) for r in range(4, 0, -1)])
    goals = [NW_GOAL, (9, 1), (1, 13), (9, 13)]
    episodes = []
    for i, goal in enumerate(goals):
        n_goals = 4 if goal == NW_GOAL else 2
        episodes.append(episode_factory(i_maze_layout, np.concatenate([leg] * n_goals), goal_square=goal,
                                        goal_steps=[(k + 1) * len(leg) - 1 for k in range(n_goals)], seed=i))
    out = arm_choice(i_maze_layout, episodes)
    # Pooled, 3 of the 6 later segments would enter the goal's arm first; per goal arm it is 1, 0, 0, 0.
    assert out["arm_choice_later"] == pytest.approx(0.25) and out["arm_choice_first"] == pytest.approx(0.25)
    assert out["side_choice_later"] == pytest.approx(0.5)
    assert out["arm_choice_later_n"] == 6


def test_an_episode_without_a_goal_cell_says_so(i_maze_layout, episode_factory) -> None:
    episode = episode_factory(i_maze_layout, _to_nw_directly(i_maze_layout), goal_square=NW_GOAL)
    episode.goal_cell = -1
    out = arm_choice(i_maze_layout, [episode])
    assert out["arm_choice_first"] is None and out["arm_choice_reason"] == "an episode has no goal to choose an arm for"
