"""The Gymnasium registration and wrapper of the maze envs."""

from __future__ import annotations

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import navrl
from navrl import keys
from navrl.envs.gym import MazeGymEnv, register_envs
from navrl.envs.registry import MAZES

SMALL = {"width": 32, "height": 32}


def test_env_checker_passes():
    env = MazeGymEnv("tiny", render_mode="rgb_array", **SMALL)
    with warnings.catch_warnings():
        # TorchRL's Unbounded velocity and reward specs map to infinite Box bounds.
        warnings.filterwarnings("ignore", message=".*infinity.*")
        check_env(env, skip_render_check=False)
    env.close()


@pytest.mark.parametrize("name", list(MAZES))
def test_every_registered_id_makes(name):
    env = gymnasium.make(MAZES[name].gym_id, **SMALL)
    obs, info = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert obs[keys.PIXELS].shape == (32, 32, 3)
    assert env.action_space == gymnasium.spaces.Discrete(8)
    env.close()


def test_register_is_idempotent():
    ids = set(gymnasium.envs.registration.registry)
    register_envs()
    register_envs()
    assert set(gymnasium.envs.registration.registry) == ids
    assert {entry.gym_id for entry in MAZES.values()} <= ids
    assert navrl is not None  # the import registered them


def _rollout(env: gymnasium.Env, seed: int, n: int = 12) -> list[dict]:
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for t in range(n):
        obs, *_ = env.step((3 * t) % 8)
        out.append(obs)
    return out


def test_same_seed_same_observations_other_seed_differs():
    env = gymnasium.make("navrl/Tiny-v0", **SMALL)
    a, b, c = _rollout(env, 3), _rollout(env, 3), _rollout(env, 4)
    for x, y in zip(a, b):
        for key in x:
            np.testing.assert_array_equal(x[key], y[key])
    assert any(not np.array_equal(x[keys.PIXELS], z[keys.PIXELS]) for x, z in zip(a, c))
    env.close()


def test_info_carries_targets_and_truth():
    env = gymnasium.make("navrl/Tiny-v0", **SMALL)
    _, info = env.reset(seed=0)
    _, reward, terminated, truncated, info = env.step(4)
    targets, truth = info[keys.TARGETS], info[keys.TRUTH]
    assert targets[keys.DEPTH[1]].shape == (4, 16) and targets[keys.DEPTH[1]].dtype == np.float32
    assert ((0 <= targets[keys.DEPTH[1]]) & (targets[keys.DEPTH[1]] <= 1)).all()
    assert targets[keys.DEPTH_CLASS[1]].shape == (4, 16)
    assert set(np.unique(targets[keys.DEPTH_CLASS[1]])) <= set(range(8))
    assert targets[keys.LOOP_CLOSURE[1]].shape == (1,)
    assert truth[keys.POSITION[1]].shape == (2,)
    assert isinstance(reward, float) and terminated is False and truncated is False
    env.close()


def test_truncates_at_episode_end_never_terminates():
    env = gymnasium.make("navrl/Tiny-v0", episode_steps=20, **SMALL)  # 5 agent steps
    env.reset(seed=0)
    flags = [env.step(0)[2:4] for _ in range(5)]
    assert flags == [(False, False)] * 4 + [(False, True)]
    env.close()


def test_render_is_first_person_view():
    env = gymnasium.make("navrl/Tiny-v0", render_mode="rgb_array", **SMALL)
    obs, _ = env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (32, 32, 3) and frame.dtype == np.uint8
    np.testing.assert_array_equal(frame, obs[keys.PIXELS])
    env.close()
