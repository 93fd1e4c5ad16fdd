"""Score, goals and latency 1:>1 from goal times (Table 1), on hand-made and on recorded episodes."""

from __future__ import annotations

import numpy as np
import pytest

import navrl
from navrl.envs.controller import ShortestPathController
from navrl.evaluate.episodes import ENV_HZ, record_episode
from navrl.evaluate.latency import episode_latencies, episodes_summary, latency_summary, score_summary


def test_episode_latencies_are_first_goal_then_gaps_between_goals() -> None:
    first, later = episode_latencies([10.0, 2.0, 5.0])  # unsorted on purpose
    assert first == 2.0 and later == [3.0, 5.0]
    assert episode_latencies([]) == (None, [])


def test_latency_summary_pools_later_goals_and_skips_goalless_episodes() -> None:
    out = latency_summary([[2.0, 5.0, 10.0], [1.0], []])
    assert out["latency_first_s"] == pytest.approx(1.5)  # (2 + 1) / 2: the goal-less episode counts nowhere
    assert out["latency_later_s"] == pytest.approx(4.0)  # (3 + 5) / 2
    assert (out["latency_first_n"], out["latency_later_n"]) == (2, 2)
    none = latency_summary([[], []])
    assert none["latency_first_s"] is None and none["latency_later_s"] is None


def test_score_summary_counts_episodes_with_a_goal() -> None:
    out = score_summary([30.0, 10.0, 2.0, 0.0], [3, 1, 0, 0])
    assert out["episodes"] == 4 and out["goals"] == 2 and out["goals_fraction"] == 0.5
    assert out["score"] == pytest.approx(10.5) and out["goals_per_episode"] == pytest.approx(1.0)


def test_episodes_at_known_goal_steps_give_known_latencies(tiny_layout, episode_factory, tiny_walks) -> None:
    walk = np.concatenate(tiny_walks * 6)[:200]
    # 4 env steps per agent step: a goal at step t lands at env step 4 (t + 1).
    a = episode_factory(tiny_layout, walk, goal_steps=[29, 74, 149])  # 120, 300, 600 env steps: 2 s, 5 s, 10 s
    b = episode_factory(tiny_layout, walk, goal_steps=[14])  # 60 env steps: 1 s
    c = episode_factory(tiny_layout, walk)
    out = episodes_summary([a, b, c])
    assert out["latency_first_s"] == pytest.approx(1.5) and out["latency_later_s"] == pytest.approx(4.0)
    assert out["goals"] == 2 and out["episodes"] == 3 and out["score"] == pytest.approx(40 / 3)
    assert a.segments.tolist()[:31] == [0] * 30 + [1]


def test_a_respawn_that_cuts_an_action_repeat_short_counts_its_env_steps(tiny_layout, episode_factory,
                                                                           tiny_walks) -> None:
    # The goal is reached on the second env step of agent step 2: the clock reads 10, not 12.
    clock = np.array([4, 8, 10, 14, 18])
    e = episode_factory(tiny_layout, tiny_walks[0][:5], goal_steps=[2], env_clock=clock)
    assert e.goal_times_s.tolist() == pytest.approx([10 / ENV_HZ])
    assert e.respawned.tolist() == [True, False, False, True, False]


def test_recorded_scripted_episode_has_a_consistent_env_clock() -> None:
    env = navrl.make_env("tiny", seed=0, width=32, height=32, episode_steps=600)
    episode = record_episode(env, ShortestPathController(env), seed=3)
    env.close()
    steps = np.diff(np.concatenate([[0], episode.env_clock]))
    assert episode.env_clock[-1] == 600 and steps.max() == 4 and steps.min() >= 1
    assert (steps[steps < 4] > 0).all() and set(np.flatnonzero(steps < 4)) <= set(episode.goal_steps) | {len(steps) - 1}
    assert len(episode.goal_steps) >= 2 and episode.score == pytest.approx(10 * len(episode.goal_steps))
    # Every observation after a goal is a respawn, and only those (plus the reset).
    assert np.flatnonzero(episode.respawned).tolist() == [0, *(episode.goal_steps + 1)]
    first, later = episode_latencies(episode.goal_times_s)
    assert first == pytest.approx(episode.env_clock[episode.goal_steps[0]] / ENV_HZ)
    assert later == pytest.approx(np.diff(episode.env_clock[episode.goal_steps]) / ENV_HZ)
