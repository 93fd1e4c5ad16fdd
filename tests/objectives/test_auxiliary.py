"""Depth, loop-closure and reward-prediction losses against hand-computed values."""

from __future__ import annotations

import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn

from navrl import keys
from navrl.models.encoder import ConvEncoder
from navrl.models.heads import RewardPredictionHead
from navrl.objectives import (
    DepthLoss,
    LoopClosureLoss,
    RewardPredictionLoss,
    reward_class,
)


def _depth_chunk() -> TensorDict:
    # 2 steps; class 0 has logit ln 2, the 7 others 0, so p(0) = 2/9 and p(k) = 1/9.
    logits = torch.zeros(2, 4, 16, 8)
    logits[..., 0] = math.log(2)
    labels = torch.zeros(2, 4, 16, dtype=torch.long)
    labels[:, 2:] = 1  # half the pixels are band 1
    depth = torch.full((2, 4, 16), 0.25)
    depth[:, 2:] = 1.0
    return TensorDict(
        {keys.PRED_DEPTH_D2: logits, keys.DEPTH_CLASS: labels, keys.DEPTH: depth}, batch_size=[2]
    )


def test_depth_classification_by_hand():
    loss = DepthLoss("classification", name="depth_d2", coeff=3.0)
    loss.set_keys(prediction=keys.PRED_DEPTH_D2)
    out = loss(_depth_chunk())
    cross_entropy = (math.log(9 / 2) + math.log(9)) / 2  # mean over pixels of -log p(label)
    assert out["depth_d2_cross_entropy"].item() == pytest.approx(cross_entropy, rel=1e-5)
    assert out["loss_depth_d2"].item() == pytest.approx(3.0 * cross_entropy, rel=1e-5)
    assert out["depth_d2_accuracy"].item() == pytest.approx(0.5)  # argmax is band 0


def test_depth_regression_by_hand():
    td = _depth_chunk()
    td.set(keys.PRED_DEPTH_D2, torch.full((2, 4, 16), 0.5))
    loss = DepthLoss("regression", name="depth_d2")
    loss.set_keys(prediction=keys.PRED_DEPTH_D2)
    out = loss(td)
    assert out["loss_depth_d2"].item() == pytest.approx((0.25**2 + 0.5**2) / 2)
    assert out["depth_d2_mae"].item() == pytest.approx((0.25 + 0.5) / 2)


def test_loop_closure_by_hand():
    # p(loop) = 3/4 at steps 0, 1, 3 and 1/4 at step 2; labels 1, 0, 1, 1.
    logits = torch.tensor([[0, math.log(3)], [0, math.log(3)], [math.log(3), 0], [0, math.log(3)]])
    td = TensorDict(
        {keys.PRED_LOOP_CLOSURE: logits, keys.LOOP_CLOSURE: torch.tensor([[1], [0], [1], [1]])},
        batch_size=[4],
    )
    out = LoopClosureLoss(coeff=2.0)(td)
    cross_entropy = (2 * -math.log(0.75) + 2 * -math.log(0.25)) / 4
    assert out["loss_loop_closure"].item() == pytest.approx(2.0 * cross_entropy, rel=1e-5)
    # predicted 1, 1, 0, 1 against 1, 0, 1, 1: tp 2, fp 1, fn 1
    assert (
        out["loop_closure_tp"].item(),
        out["loop_closure_fp"].item(),
        out["loop_closure_fn"].item(),
    ) == (2, 1, 1)
    assert out["loop_closure_precision"].item() == pytest.approx(2 / 3)
    assert out["loop_closure_recall"].item() == pytest.approx(2 / 3)


def test_reward_classes():
    assert reward_class(torch.tensor([-2.0, 0.0, 0.5, 10.0])).tolist() == [2, 0, 1, 1]


def _frames_chunk(
    steps: int, rewarding_every: int | None = None, done_at: tuple[int, ...] = ()
) -> TensorDict:
    """Frame t (< 256) is filled with the value t.

    Rewards: +1 at t = 10, 10 + k, ... and -1 at t = 30, 30 + 2k, ... (k = ``rewarding_every``).
    """
    pixels = (
        torch.arange(steps, dtype=torch.uint8)
        .view(1, steps, 1, 1, 1)
        .expand(1, steps, 32, 32, 3)
        .clone()
    )
    reward = torch.zeros(1, steps, 1)
    if rewarding_every:
        reward[:, 10::rewarding_every] = 1.0
        reward[:, 30 :: rewarding_every * 2] = -1.0
    done = torch.zeros(1, steps, 1, dtype=torch.bool)
    for t in done_at:
        done[:, t] = True
    return TensorDict(
        {keys.PIXELS: pixels, "next": {keys.REWARD: reward, keys.DONE: done}}, batch_size=[1, steps]
    )


def _reward_loss(**kwargs) -> RewardPredictionLoss:
    encoder = ConvEncoder(32, 32)
    head = TensorDictModule(
        RewardPredictionHead(encoder.conv_features), in_keys=[keys.FRAME_FEATURES], out_keys=[keys.PRED_REWARD]
    )
    return RewardPredictionLoss(encoder, head, **kwargs)


def test_triples_stay_within_an_episode():
    td = _frames_chunk(6, done_at=(2,))
    td["next", keys.REWARD][0, 5] = -3.0
    items = _reward_loss().triples(td)
    # triples ending at t = 2 and t = 5; those ending at 3 and 4 straddle the episode end at 2
    assert items[keys.FRAMES][:, :, 0, 0, 0].tolist() == [[0, 1, 2], [3, 4, 5]]
    assert items[keys.REWARD_CLASS].tolist() == [0, 2]


def test_sampling_is_half_rewarding_with_rare_rewards():
    loss = _reward_loss(batch_size=200, seed=1)
    td = _frames_chunk(250, rewarding_every=40)  # 6 + 3 of 248 triples are followed by a reward
    loss.extend(td)
    assert len(loss.rewarding) == 9 and len(loss.non_rewarding) == 239
    for _ in range(3):
        batch = loss.sample()
        assert (batch[keys.REWARD_CLASS] != 0).sum().item() == 100
        # rewarding samples are real rewarding triples: the last frame is at a rewarding step
        last = batch[keys.FRAMES][:, -1, 0, 0, 0].long()
        rewarding = batch[keys.REWARD_CLASS] != 0
        assert (td["next", keys.REWARD][0, last[rewarding], 0] != 0).all()


def test_sampling_falls_back_to_one_buffer():
    loss = _reward_loss(batch_size=10)
    loss.extend(_frames_chunk(12))
    assert len(loss.rewarding) == 0
    assert (loss.sample()[keys.REWARD_CLASS] == 0).all()
    with pytest.raises(RuntimeError, match="empty"):
        _reward_loss().sample()


def test_reward_prediction_loss_by_hand():
    class Uniform(nn.Module):
        def forward(self, features):
            return features.sum((-1, -2), keepdim=False).unsqueeze(-1).mul(0).expand(-1, 3)

    encoder = ConvEncoder(32, 32)
    head = TensorDictModule(Uniform(), in_keys=[keys.FRAME_FEATURES], out_keys=[keys.PRED_REWARD])
    loss = RewardPredictionLoss(encoder, head, coeff=2.0, batch_size=8)
    out = loss(_frames_chunk(40, rewarding_every=10))
    assert out["loss_reward_prediction"].item() == pytest.approx(2.0 * math.log(3), rel=1e-6)
    assert out["reward_prediction_rewarding_fraction"].item() == pytest.approx(0.5)
