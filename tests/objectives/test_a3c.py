"""A3C loss against hand-computed n-step returns on a 5-step chunk (gamma = 0.9)."""

from __future__ import annotations

import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn
from torchrl.objectives import ValueEstimators

from navrl import keys
from navrl.objectives import A3CLoss

REWARDS = [1.0, 0.0, 2.0, 0.0, 1.0]
VALUES = [0.5, 0.4, 0.3, 0.2, 0.1]
BOOTSTRAP = 2.0  # V(s_5), the value of the state after the chunk

# G_4 = 1 + .9 * 2 = 2.8; G_3 = .9 * 2.8; G_2 = 2 + .9 * 2.52; G_1 = .9 * 4.268;
# G_0 = 1 + .9 * 3.8412
RETURNS = [4.45708, 3.8412, 4.268, 2.52, 2.8]
# Episode ends after step 2: G_2 = 2, G_1 = .9 * 2, G_0 = 1 + .9 * 1.8; steps 3-4 unchanged.
RETURNS_RESET = [2.62, 1.8, 2.0, 2.52, 2.8]
# Same, bootstrapping the truncated episode from V(final state) = 5: G_2 = 2 + .9 * 5 = 6.5.
RETURNS_TRUNCATED_BOOTSTRAP = [6.265, 5.85, 6.5, 2.52, 2.8]
# Rewards clipped to [-1, 1]: G_2 = 1 + .9 * 2.52 = 3.268, ...
RETURNS_CLIPPED = [3.64708, 2.9412, 3.268, 2.52, 2.8]
# Rewards scaled by 0.5 (the paper's earlier experiments): G_4 = .5 + .9 * 2 = 2.3, G_3 = 2.07, ...
RETURNS_SCALED = [2.81903, 2.5767, 2.863, 2.07, 2.3]
# Scaled by 0.6, then clipped: [.6, 0, 1 (not 1.2), 0, .6]; G_4 = 2.4, G_3 = 2.16, G_2 = 2.944, ...
RETURNS_SCALED_CLIPPED = [2.98464, 2.6496, 2.944, 2.16, 2.4]
# Episode ends at the last step: no bootstrap. G_4 = 1, G_3 = .9, G_2 = 2.81, ...
RETURNS_END = [3.2761, 2.529, 2.81, 0.9, 1.0]


def _chunk(done_at: int | None = None, terminated: bool = False) -> TensorDict:
    """A 5-step chunk whose value network is the identity on "obs": V("next" obs) is read off it."""
    done = torch.zeros(5, 1, dtype=torch.bool)
    if done_at is not None:
        done[done_at] = True
    next_obs = torch.full((5, 1), float("nan"))  # any V used where it must not be is NaN
    next_obs[4] = BOOTSTRAP
    if done_at == 2:
        next_obs[2] = 5.0
    return TensorDict(
        {
            keys.LOGITS: torch.zeros(5, 8, requires_grad=True),  # uniform policy: log pi = -log 8
            keys.STATE_VALUE: torch.tensor(VALUES).unsqueeze(-1).requires_grad_(),
            "action": torch.arange(5),
            "next": {
                "obs": next_obs,
                "reward": torch.tensor(REWARDS).unsqueeze(-1),
                "done": done,
                "terminated": done.clone() if terminated else torch.zeros_like(done),
            },
        },
        batch_size=[5],
    )


def _loss(**kwargs) -> A3CLoss:
    value_net = TensorDictModule(nn.Identity(), in_keys=["obs"], out_keys=[keys.STATE_VALUE])
    kwargs.setdefault("gamma", 0.9)
    return A3CLoss(value_net, **kwargs)


def _targets(loss: A3CLoss, td: TensorDict) -> list[float]:
    return loss.estimate(td.clone(False)).get(keys.VALUE_TARGET).squeeze(-1).tolist()


@pytest.mark.parametrize(
    "chunk, kwargs, expected",
    [
        (dict(), dict(), RETURNS),
        (dict(done_at=2), dict(), RETURNS_RESET),
        (dict(done_at=2), dict(truncation="bootstrap"), RETURNS_TRUNCATED_BOOTSTRAP),
        (dict(done_at=2, terminated=True), dict(truncation="bootstrap"), RETURNS_RESET),
        (dict(), dict(reward_clip=1.0), RETURNS_CLIPPED),
        (dict(), dict(reward_scale=0.5), RETURNS_SCALED),
        (dict(), dict(reward_scale=0.6, reward_clip=1.0), RETURNS_SCALED_CLIPPED),
        (dict(done_at=4), dict(), RETURNS_END),
    ],
    ids=["no-reset", "reset-cut", "reset-bootstrap", "terminated", "clipped", "scaled", "scaled-then-clipped",
         "end-at-chunk-end"],
)
def test_n_step_returns_by_hand(chunk, kwargs, expected):
    assert _targets(_loss(**kwargs), _chunk(**chunk)) == pytest.approx(expected, abs=1e-5)


def test_rows_of_a_batch_are_independent():
    td = torch.stack([_chunk(), _chunk(done_at=2)])
    out = _loss().estimate(td.clone(False))
    torch.testing.assert_close(
        out[keys.VALUE_TARGET].squeeze(-1), torch.tensor([RETURNS, RETURNS_RESET])
    )
    advantage = torch.tensor([RETURNS, RETURNS_RESET]) - torch.tensor(VALUES)
    torch.testing.assert_close(out[keys.ADVANTAGE].squeeze(-1), advantage)
    assert not out[keys.ADVANTAGE].requires_grad and not out[keys.VALUE_TARGET].requires_grad


def test_loss_terms_by_hand():
    loss = _loss(entropy_coeff=0.01, critic_coeff=0.5)
    td = _chunk(done_at=2)
    out = loss(td)
    advantage = torch.tensor(RETURNS_RESET) - torch.tensor(VALUES)
    log8 = math.log(8)
    assert out["loss_objective"].item() == pytest.approx(log8 * advantage.mean().item(), rel=1e-5)
    assert out["entropy"].item() == pytest.approx(log8, rel=1e-6)
    assert out["loss_entropy"].item() == pytest.approx(-0.01 * log8, rel=1e-5)
    assert out["loss_critic"].item() == pytest.approx(
        0.5 * (0.5 * advantage**2).mean().item(), rel=1e-5
    )
    assert not any(v.requires_grad for k, v in out.items() if not k.startswith("loss_"))


def test_advantage_is_detached_in_the_policy_term():
    td = _chunk()
    _loss()(td)["loss_objective"].backward()
    assert td[keys.STATE_VALUE].grad is None
    # d/dlogits of -mean(log pi(a) A) for a uniform policy: (softmax - onehot(a)) * A / T
    advantage = torch.tensor(RETURNS) - torch.tensor(VALUES)
    expected = (torch.full((5, 8), 1 / 8) - torch.eye(8)[:5]) * advantage.unsqueeze(-1) / 5
    torch.testing.assert_close(td[keys.LOGITS].grad, expected)


def test_value_gradient_is_the_regression_on_the_returns():
    td = _chunk()
    _loss(critic_coeff=0.5)(td)["loss_critic"].backward()
    # d/dV of 0.5 * mean(0.5 (G - V)^2) = -0.5 (G - V) / T
    expected = -0.5 * (torch.tensor(RETURNS) - torch.tensor(VALUES)) / 5
    torch.testing.assert_close(td[keys.STATE_VALUE].grad.squeeze(-1), expected)
    assert td[keys.LOGITS].grad is None


def test_coefficients_are_buffers_and_schedulable():
    loss = _loss(entropy_coeff=0.01, critic_coeff=0.5)
    buffers = dict(loss.named_buffers())
    assert buffers["entropy_coeff"].item() == pytest.approx(0.01)
    loss.entropy_coeff = 0.002
    assert dict(loss.named_buffers())["entropy_coeff"].item() == pytest.approx(0.002)


def test_set_keys_renames_inputs():
    loss = _loss()
    loss.set_keys(logits="pi", value="v")
    loss.value_network = TensorDictModule(nn.Identity(), in_keys=["obs"], out_keys=["v"])
    td = _chunk()
    td.rename_key_(keys.LOGITS, "pi")
    td.rename_key_(keys.STATE_VALUE, "v")
    out = loss(td)
    assert out["value_target"].item() == pytest.approx(sum(RETURNS) / 5, rel=1e-5)


def test_gae_with_lambda_one_equals_the_n_step_returns():
    td = _chunk(done_at=2)
    gae = _loss().make_value_estimator(ValueEstimators.GAE, lmbda=1.0)
    assert _targets(gae, td) == pytest.approx(RETURNS_RESET, abs=1e-5)


def test_existing_advantage_is_used_as_given():
    td = _chunk()
    td.set(keys.ADVANTAGE, torch.ones(5, 1))
    td.set(keys.VALUE_TARGET, torch.ones(5, 1))
    out = _loss()(td)
    assert out["loss_objective"].item() == pytest.approx(math.log(8), rel=1e-6)
