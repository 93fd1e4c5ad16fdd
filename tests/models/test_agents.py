from __future__ import annotations

import pytest
import torch
from torchrl.envs import TransformedEnv
from torchrl.envs.utils import check_env_specs
from torchrl.modules import set_recurrent_mode

from navrl import keys
from navrl.models import AGENTS, agent_config, make_agent

EXPECTED_HEADS = {
    "ff_a3c": set(),
    "lstm_a3c": set(),
    "nav_a3c": set(),
    "nav_a3c_d1": {"depth_d1"},
    "nav_a3c_d2": {"depth_d2"},
    "nav_a3c_d1d2": {"depth_d1", "depth_d2"},
    "nav_a3c_l": {"loop_closure"},
    "nav_a3c_d1l": {"depth_d1", "loop_closure"},
    "nav_a3c_d1d2l": {"depth_d1", "depth_d2", "loop_closure"},
    "nav_a3c_r": {"reward"},
    "nav_a3c_rd2": {"reward", "depth_d2"},
    "nav_a3c_rgbd": set(),
}


def _rollout(agent, env, steps):
    env = TransformedEnv(env, agent.make_transform())
    with torch.no_grad():
        return env.rollout(steps, agent.policy, break_when_any_done=False)


def test_the_table_holds_every_paper_agent():
    assert set(AGENTS) == set(EXPECTED_HEADS)


@pytest.mark.parametrize("name", sorted(AGENTS))
def test_outputs_match_the_env_specs(name, fake_env):
    torch.manual_seed(0)
    agent = make_agent(name, fake_env)
    assert set(agent.heads) == EXPECTED_HEADS[name]
    data = _rollout(agent, fake_env, 12)
    assert fake_env.action_spec.is_in(data[keys.ACTION][0])
    assert data[keys.ACTION].dtype == torch.int64 and data[keys.ACTION].shape == (12,)
    with torch.no_grad():
        out = agent(data.clone())
    assert out[keys.LOGITS].shape == (12, 8)
    assert out[keys.STATE_VALUE].shape == (12, 1)
    for head, key in [("depth_d1", keys.PRED_DEPTH_D1), ("depth_d2", keys.PRED_DEPTH_D2)]:
        if head in agent.heads:
            assert out[key].shape == (12, 4, 16, 8)
        else:
            assert key not in out.keys(True)
    if "loop_closure" in agent.heads:
        assert out[keys.PRED_LOOP_CLOSURE].shape == (12, 2)
    # No policy input is read from the ground-truth sub-dict.
    assert not any(isinstance(k, tuple) and k[0] == keys.TRUTH for k in agent.in_keys)


def test_transformed_env_passes_check_env_specs(make_fake_env):
    agent = make_agent("nav_a3c", make_fake_env())
    check_env_specs(TransformedEnv(make_fake_env(), agent.make_transform()))


def test_unused_heads_have_no_parameters(make_fake_env):
    env = make_fake_env()
    for name, expected in EXPECTED_HEADS.items():
        params = {
            n.split(".")[1]
            for n, _ in make_agent(name, env).named_parameters()
            if n.startswith("heads.")
        }
        assert params == expected, name


def test_unknown_names_fail_with_the_valid_ones(make_fake_env):
    with pytest.raises(ValueError) as err:
        make_agent("nav_a3c_d3", make_fake_env())
    for name in AGENTS:
        assert name in str(err.value)
    with pytest.raises(ValueError, match="unknown agent options"):
        agent_config("nav_a3c", lstm_size=3)


def test_star_and_overrides(make_fake_env):
    assert agent_config("nav_a3c*").reward_clip
    assert not agent_config("nav_a3c").reward_clip
    assert agent_config("nav_a3c_d1", reward_clip=True) == agent_config("nav_a3c_d1*")
    agent = make_agent("nav_a3c_d1*", make_fake_env(), depth_loss="regression", lstm1_size=128)
    assert agent.config.reward_clip and agent.core.module[1].lstm.hidden_size == 128
    with torch.no_grad():
        out = agent(_rollout(agent, make_fake_env(), 3))
    assert out[keys.PRED_DEPTH_D1].shape == (3, 4, 16)  # the [MSE] variant regresses 64 values
    with pytest.raises(ValueError, match="FF core"):
        agent_config("ff_a3c", depth_d2=True)


def test_sizes_come_from_the_specs(make_fake_env):
    agent = make_agent("nav_a3c", make_fake_env(width=48, height=40))
    conv = agent.encoder.module
    assert (conv.height, conv.width) == (40, 48)
    assert conv.conv_features == 32 * 3 * 4  # 40 -> 9 -> 3 rows, 48 -> 11 -> 4 columns


def test_paper_parameter_count_nav_a3c_84(make_fake_env):
    agent = make_agent("nav_a3c", make_fake_env(width=84, height=84))
    conv = (3 * 16 * 8 * 8 + 16) + (16 * 32 * 4 * 4 + 32)
    fc = 32 * 9 * 9 * 256 + 256
    lstm1 = 4 * 64 * (257 + 64) + 2 * 4 * 64  # input [f_t, r_{t-1}]
    lstm2 = 4 * 256 * (256 + 64 + 6 + 8 + 256) + 2 * 4 * 256
    heads = (256 * 8 + 8) + (256 + 1)
    assert (
        sum(p.numel() for p in agent.parameters()) == conv + fc + lstm1 + lstm2 + heads == 1_366_329
    )


def test_policy_and_value_share_the_agent_parameters(make_fake_env):
    agent = make_agent("nav_a3c_d2", make_fake_env())
    ids = {id(p) for p in agent.parameters()}
    assert {id(p) for p in agent.policy.parameters()} <= ids
    assert {id(p) for p in agent.value.parameters()} <= ids
    # Each parameter appears once in the state dict.
    assert len(agent.state_dict()) == len(list(agent.named_parameters())) + len(
        list(agent.named_buffers())
    )


def test_feed_forward_agent_needs_no_recurrent_state(make_fake_env):
    transform = make_agent("ff_a3c", make_fake_env()).make_transform()
    assert [type(t).__name__ for t in transform] == ["InitTracker"]


@pytest.mark.parametrize("name", ["lstm_a3c", "nav_a3c", "nav_a3c_d1d2l"])
def test_recurrent_mode_over_a_chunk_with_a_reset_equals_stepping(name, make_fake_env):
    torch.manual_seed(0)
    env = make_fake_env(episode_steps=10)
    agent = make_agent(name, env)
    # Slice so the chunk starts mid-episode (non-zero state) and holds two resets.
    data = _rollout(agent, env, 30)[5:]
    assert data[keys.IS_INIT][1:].any() and not data[keys.IS_INIT][0].any()
    with torch.no_grad():
        stepped = torch.stack([agent(data[t].clone()) for t in range(data.shape[0])])
        with set_recurrent_mode(True):
            recurrent = agent(data.clone())
    keys_to_check = [keys.LOGITS, keys.STATE_VALUE] + [
        k for k in (keys.PRED_DEPTH_D1, keys.PRED_DEPTH_D2, keys.PRED_LOOP_CLOSURE) if k in recurrent.keys(True)
    ]
    for key in keys_to_check:
        torch.testing.assert_close(recurrent[key], stepped[key], atol=1e-5, rtol=1e-5)
    # The rollout's own logits were produced step by step by the policy.
    torch.testing.assert_close(recurrent[keys.LOGITS], data[keys.LOGITS], atol=1e-5, rtol=1e-5)
