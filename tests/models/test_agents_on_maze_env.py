"""Every agent on the real maze env: specs, a collected chunk, and gradients everywhere."""

from __future__ import annotations

import pytest
import torch
from torchrl.envs import TransformedEnv
from torchrl.envs.utils import check_env_specs

import navrl
from navrl import keys
from navrl.models import AGENTS
from navrl.objectives import CompositeLoss, make_loss


@pytest.mark.parametrize("name", sorted(AGENTS))
def test_agent_trains_on_the_maze_env(name):
    torch.manual_seed(0)
    base = navrl.make_env("tiny", seed=0, width=32, height=32, episode_steps=48, **AGENTS[name].env_options)
    agent = navrl.make_agent(name, base)
    env = TransformedEnv(base, agent.make_transform())
    check_env_specs(env, seed=0)
    with torch.no_grad():
        data = env.rollout(20, agent.policy, break_when_any_done=False)  # an episode end at step 12
    assert data["next", keys.DONE].any()
    assert data[keys.ACTION].shape == (20,) and env.action_spec.is_in(data[keys.ACTION][0])
    out = make_loss(agent)(data.unsqueeze(0))
    CompositeLoss.total(out).backward()
    # Reward prediction learns from its replay, which a 20-step chunk without reward
    # cannot fill with rewarding frames; the fake-env tests cover its gradients.
    reward_head_only = AGENTS[name].reward_prediction
    missing_ok = {n for n, _ in agent.named_parameters() if reward_head_only and "reward" in n}
    missing = [n for n, p in agent.named_parameters()
               if (p.grad is None or not p.grad.abs().sum() > 0) and n not in missing_ok]
    assert not missing


def test_the_rgbd_agent_asks_for_the_depth_image():
    with pytest.raises(ValueError, match="nav_a3c_rgbd takes the depth image as an input: make its env with "
                                         "depth_image=True"):
        navrl.make_agent("nav_a3c_rgbd", navrl.make_env("tiny", width=32, height=32))
    assert AGENTS["nav_a3c_rgbd"].env_options == {"depth_image": True} and AGENTS["nav_a3c"].env_options == {}
