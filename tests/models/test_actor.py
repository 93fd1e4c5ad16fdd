"""Actor: the collection policy gives the agent policy's actions and recurrent states."""

from __future__ import annotations

import pytest
import torch
from tensordict.nn import InteractionType, set_interaction_type
from torchrl.envs import TransformedEnv

import navrl
from navrl import keys
from navrl.models.agents import agent_config

SMALL = {"width": 32, "height": 32}


@pytest.mark.parametrize("name", ["ff_a3c", "lstm_a3c", "nav_a3c_d2", "nav_a3c_rgbd"])
def test_same_rollout_as_the_policy(name):
    """Same seed, same actions; the recurrent states agree to float rounding, across resets."""
    rollouts = []
    agent = None
    for which in ("policy", "actor"):
        env = navrl.make_env("tiny", num_envs=2, seed=0, episode_steps=160, **SMALL,
                             **agent_config(name).env_options)
        agent = agent or navrl.make_agent(name, env)
        tenv = TransformedEnv(env, agent.make_transform())
        torch.manual_seed(0)
        rollouts.append(tenv.rollout(50, getattr(agent, which), break_when_any_done=False))
    policy, actor = rollouts
    assert policy[keys.IS_INIT].sum() > 2  # episodes of 40 agent steps: a reset inside the rollout
    assert torch.equal(policy[keys.ACTION], actor[keys.ACTION])
    for key in actor["next"].keys():
        if key.startswith("recurrent_state"):
            torch.testing.assert_close(actor["next", key], policy["next", key], atol=1e-5, rtol=1e-5)
            assert actor["next", key].abs().sum() > 0
    # Only what collection needs: no activations.
    assert keys.FEATURES in policy.keys() and keys.FEATURES not in actor.keys()


def test_shares_parameters_and_is_greedy_when_asked():
    env = navrl.make_env("tiny", seed=0, **SMALL)
    agent = navrl.make_agent("nav_a3c", env)
    assert {id(p) for p in agent.actor.parameters()} <= {id(p) for p in agent.parameters()}
    td = TransformedEnv(env, agent.make_transform()).reset()
    with torch.no_grad(), set_interaction_type(InteractionType.DETERMINISTIC):
        greedy = agent.actor(td.clone())[keys.ACTION]
        logits = agent(td.clone())[keys.LOGITS]
    assert greedy == logits.argmax(-1)
    with torch.no_grad():
        agent.policy_head.module.bias.add_(torch.tensor([0, 0, 0, 0, 100.0, 0, 0, 0]))
        assert agent.actor(td.clone())[keys.ACTION] == 4  # the agent's new weights, not a copy
