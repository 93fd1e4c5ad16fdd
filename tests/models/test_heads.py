from __future__ import annotations

import torch

from navrl.models.heads import DepthHead, LoopClosureHead, RewardPredictionHead


def test_depth_head_classification_and_regression_shapes():
    x = torch.randn(2, 5, 256)
    cls = DepthHead(256, (4, 16), 8)
    reg = DepthHead(256, (4, 16), None)
    assert cls(x).shape == (2, 5, 4, 16, 8)
    assert reg(x).shape == (2, 5, 4, 16)
    # one hidden layer of 128 units (appendix B), then 64 x 8 logits or 64 values
    assert sum(p.numel() for p in cls.parameters()) == 256 * 128 + 128 + 128 * 512 + 512
    assert sum(p.numel() for p in reg.parameters()) == 256 * 128 + 128 + 128 * 64 + 64


def test_loop_closure_head_has_two_logits():
    head = LoopClosureHead(256)
    assert head(torch.randn(7, 256)).shape == (7, 2)
    assert sum(p.numel() for p in head.parameters()) == 256 * 128 + 128 + 128 * 2 + 2


def test_reward_head_reads_three_frames():
    head = RewardPredictionHead(conv_features=128, n_frames=3)
    assert head(torch.randn(4, 3, 128)).shape == (4, 3)
    assert head.mlp[0].in_features == 3 * 128
