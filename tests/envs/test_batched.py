"""BatchedMazeEnv: N worlds as one env, equal to N single envs step for step."""

from __future__ import annotations

from functools import partial

import pytest
import torch
from torchrl.collectors import Collector
from torchrl.envs import ParallelEnv, SerialEnv, TransformedEnv
from torchrl.envs.utils import check_env_specs

import navrl
from navrl import keys
from navrl.envs.batched import BatchedMazeEnv

SMALL = {"width": 16, "height": 16}


def _rollout(env, actions: torch.Tensor):
    """``len(actions)`` steps of ``step_and_maybe_reset`` with the given actions, stacked on time."""
    td = env.reset()
    out = []
    for a in actions:
        td[keys.ACTION] = a
        data, td = env.step_and_maybe_reset(td)
        out.append(data.clone())
    return torch.stack(out, -1)


def test_specs_and_shapes():
    env = navrl.make_env("static_small", num_envs=3, seed=0, **SMALL)
    assert isinstance(env, BatchedMazeEnv) and env.batch_size == (3,)
    check_env_specs(env, seed=0)
    td = env.rand_step(env.reset())
    assert td[keys.PIXELS].shape == (3, 16, 16, 3)
    assert td["next", keys.REWARD].shape == (3, 1)
    assert td["next", keys.DEPTH_CLASS].shape == (3, 4, 16)
    assert td["next", keys.CELL].shape == (3,)
    no_truth = navrl.make_env("tiny", num_envs=2, seed=0, truth=False, **SMALL)
    check_env_specs(no_truth, seed=0)
    assert keys.TRUTH not in no_truth.reset().keys()


@pytest.mark.parametrize("maze", ["tiny", "random_goal_small", "seek_avoid"])
def test_equals_serial_env_of_single_envs(maze):
    """Frames, rewards, targets, truth, done flags and partial resets: the same bits as SerialEnv."""
    n, steps = 3, 420
    options = {**SMALL, "episode_steps": 600}  # 150 agent steps: several resets, out of step by respawns
    serial = SerialEnv(n, partial(navrl.make_env, maze, **options))
    serial.set_seed(7)
    batched = navrl.make_env(maze, num_envs=n, **options)
    assert batched.set_seed(7) == serial.set_seed(7)  # the same next seed, as SerialEnv chains them
    actions = torch.randint(0, 8, (steps, n), generator=torch.Generator().manual_seed(0))
    a, b = _rollout(serial, actions), _rollout(batched, actions)
    assert set(a.keys(True, True)) == set(b.keys(True, True))
    for key in a.keys(True, True):
        assert torch.equal(a[key], b[key]), key
    done = b["next", keys.DONE].squeeze(-1)
    assert done.sum() >= n * 2
    if maze == "tiny":  # random agents reach tiny's goal: respawns cut action repeats short,
        ends = {tuple(row.nonzero().flatten().tolist()) for row in done}  # so episodes end out of step
        assert len(ends) > 1
    serial.close()
    batched.close()


def test_seeds():
    actions = torch.randint(0, 8, (60, 2), generator=torch.Generator().manual_seed(1))
    one = _rollout(navrl.make_env("tiny", num_envs=2, seed=3, **SMALL), actions)
    same = _rollout(navrl.make_env("tiny", num_envs=2, seed=3, **SMALL), actions)
    other = _rollout(navrl.make_env("tiny", num_envs=2, seed=4, **SMALL), actions)
    assert torch.equal(one[keys.PIXELS], same[keys.PIXELS])
    assert not torch.equal(one[keys.PIXELS], other[keys.PIXELS])
    # The worlds differ from each other (seeded in turn, not all with one seed).
    assert not torch.equal(one[keys.TRUTH, "position"][0], one[keys.TRUTH, "position"][1])


def test_in_collector_and_parallel_env_with_agent_transforms():
    env = navrl.make_env("tiny", num_envs=2, seed=0, width=32, height=32)
    agent = navrl.make_agent("nav_a3c_d2", env)
    tenv = TransformedEnv(env, agent.make_transform())
    check_env_specs(tenv, seed=0)
    collector = Collector(tenv, agent.actor, frames_per_batch=40, total_frames=80, split_trajs=False)
    batches = list(collector)
    collector.shutdown()
    assert [b.batch_size for b in batches] == [torch.Size([2, 20])] * 2
    assert batches[0][keys.IS_INIT][:, 0].all()
    assert batches[1]["next", keys.RECURRENT_STATE_H2].abs().sum() > 0

    maker = partial(navrl.make_env, "tiny", num_envs=2, **SMALL)
    parallel = ParallelEnv(2, maker)
    serial = SerialEnv(2, maker)
    parallel.set_seed(5)
    serial.set_seed(5)
    actions = torch.randint(0, 8, (30, 2, 2), generator=torch.Generator().manual_seed(2))
    p, s = _rollout(parallel, actions), _rollout(serial, actions)
    assert p.batch_size == (2, 2, 30)
    assert torch.equal(p[keys.PIXELS], s[keys.PIXELS])
    parallel.close()


def test_bad_worlds_and_counts():
    a = navrl.make_env("tiny", **SMALL)
    b = navrl.make_env("tiny", width=24, height=24)
    with pytest.raises(ValueError, match="same layout and MazeConfig"):
        BatchedMazeEnv([a, b])
    with pytest.raises(ValueError, match="at least one world"):
        BatchedMazeEnv([])
    with pytest.raises(ValueError, match="num_envs must be a positive integer"):
        navrl.make_env("tiny", num_envs=0)
