"""The scripted shortest-path controller: plans, clearances, and scores in every maze."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

import navrl
from navrl import keys
from navrl.envs.controller import ShortestPathController, run_episode
from navrl.envs.layout import parse_layout
from navrl.envs.maze_env import MazeConfig, MazeEnv
from navrl.envs.registry import MAZES

# Agent steps of travel per square at full speed (2.5 squares/s, 15 agent steps/s).
STEPS_PER_SQUARE = 60 / 4 / 2.5


def make(maze: str, agent_steps: int, seed: int = 0, **kwargs) -> MazeEnv:
    """A 32 x 32 px env whose episode lasts about ``agent_steps`` agent steps."""
    return navrl.make_env(maze, seed=seed, width=32, height=32, episode_steps=4 * agent_steps, **kwargs)


def drive(env: MazeEnv, controller: ShortestPathController) -> dict:
    """One episode; per goal reach, its agent steps over those of the shortest path at full speed + 20."""
    td = env.reset()
    start = env.layout.to_square(*env.pose[:2])
    t0, slowness, contacts, steps = 0, [], 0, 0
    while True:
        td = env.step(controller(td)).get("next")
        steps += 1
        contacts += env.data.ncon > 0
        if bool(td.get(keys.GOAL_REACHED)):
            shortest = controller._distance_field(env.goal_square)[start] * STEPS_PER_SQUARE
            slowness.append((steps - t0) / (shortest + 20))
            start, t0 = env.layout.to_square(*env.pose[:2]), steps
        if bool(td.get(keys.DONE)):
            return {"goals": len(slowness), "slowness": slowness, "contact_frac": contacts / steps}


# (maze, agent steps, goals at least). The controller's counts at seed 0 are about
# twice these: tiny 26 / 600 steps, static_small 6 / 900, random_goal_small 5 / 600,
# random_goal_large 3 / 900, i_maze 5 / 600, static_large 4 / 1200 (11 / 2700).
GOAL_MAZES = [
    ("tiny", 300, 6),
    ("static_small", 900, 3),
    ("random_goal_small", 600, 3),
    ("random_goal_large", 900, 2),
    ("i_maze", 600, 3),
    ("static_large", 1200, 3),
    ("hidden_goal", 450, 4),
]


@pytest.mark.parametrize(("maze", "agent_steps", "min_goals"), GOAL_MAZES)
def test_collects_the_goal_repeatedly_near_the_shortest_path(maze, agent_steps, min_goals):
    env = make(maze, agent_steps)
    out = drive(env, ShortestPathController(env))
    assert out["goals"] >= min_goals
    # Beyond travel at full speed a reach costs the first turn (at most half a turn,
    # ~18 agent steps) and slowing for corners: measured at most 1.15 (static_large, seeds 0-2).
    assert max(out["slowness"]) < 1.3
    assert out["contact_frac"] < 0.02  # it steers clear of walls instead of sliding along them


def test_every_registered_goal_mazes_is_covered():
    goal_mazes = {name for name in MAZES if navrl.make_env(name, width=16, height=16).layout.goal_candidates}
    assert goal_mazes == {maze for maze, _, _ in GOAL_MAZES}


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_procedural_mazes(seed):
    env = navrl.make_env("procedural", size=(4, 6), layout_seed=seed, seed=seed, width=32, height=32,
                         episode_steps=4 * 300)
    out = drive(env, ShortestPathController(env))
    assert out["goals"] >= 3  # 4-10 at seeds 0-5
    assert max(out["slowness"]) < 1.3


def test_seek_avoid_collects_apples_and_avoids_lemons():
    env = make("seek_avoid", 300)
    out = run_episode(env)
    assert out["goals"] == 0
    assert out["fruit"] >= 12  # steps with a fruit eaten; all of them apples here
    assert out["score"] == out["fruit"]  # no lemon: every fruit step was worth +1


def test_stairway_to_melon_reaches_the_melon():
    env = make("stairway_to_melon", 300)
    td = env.reset()
    controller = ShortestPathController(env)
    rewards = []
    for _ in range(300):
        td = env.step(controller(td)).get("next")
        rewards.append(float(td.get(keys.REWARD)))
    rewards = np.array(rewards)
    # The melon (+10, 29 squares away behind an unavoidable lemon) beats the apples per
    # square of path; each run to it costs the lemon.
    assert (rewards == 10).sum() >= 2
    assert (rewards == -1).sum() <= (rewards == 10).sum() + 1  # one lemon per trip, the last unfinished
    assert rewards.sum() >= 15


def test_beats_a_uniform_random_policy_on_tiny():
    for seed in range(2):
        env = make("tiny", 300, seed=seed)
        random_score = float(env.rollout(400, break_when_any_done=True)["next", keys.REWARD].sum())
        scripted = run_episode(make("tiny", 300, seed=seed))
        assert scripted["score"] >= 60
        assert scripted["score"] >= random_score + 50


def test_is_a_torchrl_policy_and_run_episode_agrees_with_rollout():
    env = make("tiny", 200)
    rollout = env.rollout(1000, policy=ShortestPathController(env), break_when_any_done=True)
    assert rollout[keys.ACTION].dtype == torch.int64
    assert env.action_spec.is_in(rollout[keys.ACTION][0])
    assert bool(rollout["next", keys.DONE][-1])
    reached = torch.nonzero(rollout["next", keys.GOAL_REACHED].squeeze(-1)).squeeze(-1).tolist()
    env.set_seed(0)
    out = run_episode(env)
    assert out["goal_steps"] == reached
    assert out["goals"] == len(reached) >= 3
    assert out["score"] == pytest.approx(float(rollout["next", keys.REWARD].sum()))
    assert out["steps"] == rollout.shape[0]


def test_plans_reach_every_goal_candidate_from_every_spawn():
    for name in MAZES:
        env = navrl.make_env(name, width=16, height=16)
        controller = ShortestPathController(env)
        walls = env.layout.walls
        for goal in env.layout.goal_candidates:
            for spawn in env.layout.spawns:
                path = controller.path(spawn, goal)
                assert path[0] == spawn and path[-1] == goal
                for (r0, c0), (r1, c1) in zip(path, path[1:]):
                    assert max(abs(r1 - r0), abs(c1 - c0)) == 1 and not walls[r1, c1]
                    # A diagonal step never cuts a wall corner.
                    assert not (walls[r0, c1] or walls[r1, c0])


LAYOUT = """\
@square_size 1
#######
#P....#
#.###.#
#....G#
#######
"""


def test_path_and_clearance_on_a_hand_built_layout():
    env = MazeEnv(parse_layout(LAYOUT), MazeConfig(width=16, height=16), seed=0)
    controller = ShortestPathController(env)
    # Both ways round the block are 6 squares; the block forbids every diagonal.
    dist = controller._distance_field((3, 5))
    assert dist[1, 1] == pytest.approx(6.0)
    assert np.isinf(dist[2, 2])
    # World (x, y): square (1, 1) has centre (1.5, 3.5); the block fills x in [2, 5], y in [2, 3].
    points = np.array([[1.5, 3.5], [1.3, 3.5], [1.5, 2.5], [1.8, 2.8], [1.8, 3.2], [2.5, 2.5]])
    np.testing.assert_allclose(controller.clearance_at(points), [0.5, 0.3, 0.5, 0.2, math.hypot(0.2, 0.2), 0.0],
                               atol=1e-9)
    # From the spawn the goal is out of sight: the waypoint is the far end of the first
    # straight leg (either way round), not the goal and not the next square.
    assert controller.waypoint(1.5, 3.5, (3, 5)) in {(5.5, 3.5), (1.5, 1.5)}
