"""The composed loss of every agent: its terms, its weights, and a gradient for every parameter."""

from __future__ import annotations

import pytest
import torch
from torchrl.collectors import Collector
from torchrl.envs import SerialEnv, TransformedEnv
from torchrl.modules import set_recurrent_mode

from navrl import keys
from navrl.models import AGENTS, make_agent
from navrl.objectives import A3CLoss, CompositeLoss, make_loss

LOSS_TERMS = {
    "ff_a3c": set(),
    "lstm_a3c": set(),
    "nav_a3c": set(),
    "nav_a3c_d1": {"loss_depth_d1"},
    "nav_a3c_d2": {"loss_depth_d2"},
    "nav_a3c_d1d2": {"loss_depth_d1", "loss_depth_d2"},
    "nav_a3c_l": {"loss_loop_closure"},
    "nav_a3c_d1l": {"loss_depth_d1", "loss_loop_closure"},
    "nav_a3c_d1d2l": {"loss_depth_d1", "loss_depth_d2", "loss_loop_closure"},
    "nav_a3c_r": {"loss_reward_prediction"},
    "nav_a3c_rd2": {"loss_reward_prediction", "loss_depth_d2"},
    "nav_a3c_rgbd": set(),
}
A3C_TERMS = {"loss_objective", "loss_critic", "loss_entropy"}


def _chunks(agent, make_fake_env, rows: int = 2, steps: int = 16):
    """``rows`` chunks of ``steps`` steps, each with an episode end inside (episodes of 10)."""
    data = []
    for seed in range(rows):
        env = TransformedEnv(make_fake_env(seed=seed), agent.make_transform())
        with torch.no_grad():
            data.append(env.rollout(steps + seed, agent.policy, break_when_any_done=False)[seed:])
    return torch.stack(data)


@pytest.mark.parametrize(
    "name, overrides",
    [(name, {}) for name in sorted(AGENTS)]
    + [("nav_a3c_d1*", {"depth_loss": "regression"}), ("nav_a3c_d1d2l", {"lstm1_size": 128})],
)
def test_every_parameter_gets_a_gradient_from_the_composed_loss(name, overrides, make_fake_env):
    torch.manual_seed(0)
    agent = make_agent(name, make_fake_env(), **overrides)
    loss = make_loss(agent)
    out = loss(_chunks(agent, make_fake_env))
    assert {k for k in out.keys() if k.startswith("loss_")} == A3C_TERMS | LOSS_TERMS[
        name.rstrip("*")
    ]
    CompositeLoss.total(out).backward()
    missing = [
        n for n, p in agent.named_parameters() if p.grad is None or not p.grad.abs().sum() > 0
    ]
    assert not missing
    assert all(not v.requires_grad for k, v in out.items() if not k.startswith("loss_"))


def test_betas_weight_the_auxiliary_terms(make_fake_env):
    torch.manual_seed(0)
    agent = make_agent("nav_a3c_d1d2l", make_fake_env())
    data = _chunks(agent, make_fake_env)
    low = make_loss(agent, beta_d1=3.33, beta_d2=1.0, beta_l=1.0)(data)
    high = make_loss(agent, beta_d1=33.0, beta_d2=10.0, beta_l=3.33)(data)
    assert high["loss_depth_d1"].item() == pytest.approx(
        low["loss_depth_d1"].item() * 33 / 3.33, rel=1e-5
    )
    assert high["loss_depth_d2"].item() == pytest.approx(low["loss_depth_d2"].item() * 10, rel=1e-5)
    assert high["loss_loop_closure"].item() == pytest.approx(
        low["loss_loop_closure"].item() * 3.33, rel=1e-5
    )
    assert high["loss_objective"].item() == pytest.approx(low["loss_objective"].item(), rel=1e-6)
    # the unweighted diagnostics do not change
    assert high["depth_d2_cross_entropy"].item() == pytest.approx(
        low["depth_d2_cross_entropy"].item()
    )


def test_the_agent_runs_once_per_chunk(make_fake_env):
    agent = make_agent("nav_a3c_d1d2l", make_fake_env())
    data = _chunks(agent, make_fake_env)
    calls = []
    agent.encoder.register_forward_hook(lambda module, args, out: calls.append(out.batch_size))
    make_loss(agent)(data)
    # one pass over the [2, 16] chunk, one over the 2 bootstrap states
    assert calls == [torch.Size([2, 16]), torch.Size([2])]


def test_star_agents_clip_rewards(make_fake_env):
    assert make_loss(make_agent("nav_a3c*", make_fake_env())).a3c.reward_clip == 1.0
    assert make_loss(make_agent("nav_a3c", make_fake_env())).a3c.reward_clip is None


def test_the_input_chunk_is_left_untouched(make_fake_env):
    agent = make_agent("nav_a3c_d2", make_fake_env())
    data = _chunks(agent, make_fake_env)
    before = data.clone()
    make_loss(agent)(data)
    assert set(data.keys(True, True)) == set(before.keys(True, True))
    assert (data == before).all()


def test_collector_batches_train_and_replay_the_collected_steps(make_fake_env):
    torch.manual_seed(0)
    agent = make_agent("nav_a3c_d1d2l", make_fake_env())
    env = TransformedEnv(SerialEnv(2, make_fake_env), agent.make_transform())
    collector = Collector(env, agent.policy, frames_per_batch=32, total_frames=64)
    loss = make_loss(agent)
    try:
        for data in collector:  # the second batch starts mid-episode
            assert data.batch_size == (2, 16)
            with torch.no_grad(), set_recurrent_mode(True):
                replayed = agent(data.clone())
            torch.testing.assert_close(replayed[keys.LOGITS], data[keys.LOGITS], atol=1e-5, rtol=1e-5)
            out = loss(data)
            assert torch.isfinite(CompositeLoss.total(out))
    finally:
        collector.shutdown()


def test_a3c_alone_equals_the_composite_a3c_terms(make_fake_env):
    torch.manual_seed(0)
    agent = make_agent("nav_a3c_l", make_fake_env())
    data = _chunks(agent, make_fake_env)
    composite = make_loss(agent)(data)
    alone = A3CLoss(agent.value, network=agent, entropy_coeff=5e-4, critic_coeff=0.5)(data)
    for key in A3C_TERMS:
        assert alone[key].item() == pytest.approx(composite[key].item(), rel=1e-6)
    with pytest.raises(ValueError, match="runs it once"):
        CompositeLoss(agent, A3CLoss(agent.value, network=agent))


@pytest.mark.parametrize("name", ["lstm_a3c", "nav_a3c"])
def test_the_loss_runs_the_core_over_the_chunk_from_its_first_state(name, make_fake_env):
    # TorchRL's LossModule runs forward in recurrent mode: the stored state is read
    # at the chunk's first step only (later steps get theirs from the LSTM), so the
    # gradient flows back through time.
    agent = make_agent(name, make_fake_env())
    data = _chunks(agent, make_fake_env, rows=1, steps=8)  # episode start at step 0 only
    state_keys = [k for k in data.keys() if isinstance(k, str) and k.startswith("recurrent_state")]
    perturbed = data.clone()
    for k in state_keys:
        perturbed[k][:, 1:] += 1.0
    loss = make_loss(agent)
    torch.testing.assert_close(loss(perturbed)["loss_objective"], loss(data)["loss_objective"])


@pytest.mark.parametrize("name, clip, scale", [("nav_a3c", None, None), ("nav_a3c*", 1.0, None),
                                              ("nav_a3c", None, 0.3)])
def test_reward_clip_and_scale_reach_the_a3c_term(name, clip, scale, make_fake_env):
    agent = make_agent(name, make_fake_env(), **({"reward_scale": scale} if scale else {}))
    a3c = next(m for m in make_loss(agent).modules() if isinstance(m, A3CLoss))
    assert (None if a3c.reward_clip is None else float(a3c.reward_clip)) == clip
    assert (None if a3c.reward_scale is None else float(a3c.reward_scale)) == pytest.approx(scale)
