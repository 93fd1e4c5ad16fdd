"""Recording test episodes: what the agent computed at every step, seeded and reproducible."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torchrl.envs import TransformedEnv

import navrl
from navrl.evaluate.episodes import AgentActor, UniformRandomPolicy, episode_seeds, record_episode

STEPS = 120  # env steps: 30 agent steps


def _env(agent_name: str):
    env = navrl.make_env("tiny", seed=0, width=32, height=32, episode_steps=STEPS)
    torch.manual_seed(0)
    agent = navrl.make_agent(agent_name, env)
    agent.eval()
    return TransformedEnv(env, agent.make_transform()), agent


def test_episode_seeds_are_reproducible_distinct_and_apart_from_training_seeds() -> None:
    seeds = episode_seeds(0, 50)
    assert seeds == episode_seeds(0, 50) and len(set(seeds)) == 50
    assert episode_seeds(0, 10) == seeds[:10] and not set(episode_seeds(1, 50)) & set(seeds)
    assert min(seeds) > 10_000  # training envs use seed * 1_000_003 + small offsets


def test_agent_episode_records_every_agent_output() -> None:
    env, agent = _env("nav_a3c_d1d2l")
    e = record_episode(env, AgentActor(agent, "sample", torch.Generator().manual_seed(1)), seed=5)
    n = STEPS // 4
    assert len(e) == n and e.env_clock.tolist() == list(range(4, STEPS + 1, 4))
    assert e.hidden.shape == (n, 256) and e.cell_state.shape == (n, 256) and e.value.shape == (n,)
    assert np.allclose(e.policy.sum(-1), 1.0, atol=1e-5) and e.policy.shape == (n, 8)
    assert e.depth_pred["depth_d1"].shape == e.depth_pred["depth_d2"].shape == (n, 4, 16, 8)
    assert e.loop_prob.shape == (n,) and ((0 <= e.loop_prob) & (e.loop_prob <= 1)).all()
    assert e.depth.shape == (n, 4, 16) and e.depth_class.max() < 8 and e.positions.shape == (n, 2)
    assert e.respawned[0] and e.goal_cell >= 0 and e.frames is None
    # h_t changes with the observations and c_t is the LSTM's state after step t, not h_t.
    assert not np.allclose(e.hidden[0], e.hidden[-1]) and not np.allclose(e.cell_state, e.hidden)
    env.close()


def test_same_seed_same_episode_other_seed_other_episode() -> None:
    env, agent = _env("lstm_a3c")

    def run(seed: int):
        return record_episode(env, AgentActor(agent, "sample", torch.Generator().manual_seed(seed)), seed=seed)

    a, b, c = run(7), run(7), run(8)
    assert np.array_equal(a.actions, b.actions) and np.allclose(a.positions, b.positions)
    assert np.allclose(a.hidden, b.hidden) and np.allclose(a.value, b.value)
    assert a.positions.shape != c.positions.shape or not np.allclose(a.positions, c.positions)
    assert a.cell_state.shape == (len(a), 256)  # LSTM A3C: the one LSTM's c_t
    env.close()


def test_greedy_policy_takes_the_most_likely_action_and_ff_records_f_t() -> None:
    env, agent = _env("ff_a3c")
    e = record_episode(env, AgentActor(agent, "greedy"), seed=2, frames=True)
    assert np.array_equal(e.actions, e.policy.argmax(-1))
    assert e.cell_state is None and e.hidden.shape == (len(e), 256)  # FF A3C: f_t, no LSTM
    assert e.frames.shape == (len(e), 32, 32, 3) and e.frames.dtype == np.uint8
    assert len(e.fruit_states) == len(e)
    env.close()


def test_unknown_policy_mode_names_the_valid_ones() -> None:
    env, agent = _env("ff_a3c")
    with pytest.raises(ValueError, match="'sample' or 'greedy'"):
        AgentActor(agent, "argmax")
    env.close()


def test_uniform_random_reference_uses_every_action() -> None:
    env = navrl.make_env("tiny", seed=0, width=32, height=32, episode_steps=800)
    e = record_episode(env, UniformRandomPolicy(8, torch.Generator().manual_seed(0)), seed=1)
    counts = np.bincount(e.actions, minlength=8)
    assert len(e) == 200 and (counts > 10).all() and e.value is None and e.hidden is None
    env.close()
