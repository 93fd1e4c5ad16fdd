"""The world's time scale: the scripted optimum is at least as fast as the paper's best agent.

Table 1 of the paper gives Nav A3C+D2's latency to later goals: 5.4 s on Static 1 and
2.5 s on the I-maze. The shortest-path controller plans on the true pose; a learned
agent cannot be faster, so a world where the controller is slower is on another scale
from DeepMind Lab's (docs/envs.md, "The world").
"""

from __future__ import annotations

import pytest

import navrl
from navrl.envs.controller import run_episode

PAPER_LATER_GOAL_S = {"static_small": 5.4, "i_maze": 2.5}
AGENT_STEPS_PER_S = 15  # 60 Hz clock, action repeat 4


@pytest.mark.parametrize("maze", sorted(PAPER_LATER_GOAL_S))
def test_scripted_seconds_per_goal_within_the_papers_latency(maze):
    env = navrl.make_env(maze, seed=0, width=16, height=16)
    episodes = [run_episode(env) for _ in range(2)]
    goals = sum(e["goals"] for e in episodes)
    seconds = sum(e["steps"] for e in episodes) / AGENT_STEPS_PER_S
    assert goals > 0 and seconds / goals <= PAPER_LATER_GOAL_S[maze]
