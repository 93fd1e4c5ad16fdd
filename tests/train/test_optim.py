"""Shared RMSProp against a hand computation (A3C's update, eps inside the square root)."""

from __future__ import annotations

import math

import pytest
import torch

from navrl.train.optim import SharedRMSprop, annealed_lr, set_lr


def test_two_steps_match_hand_computation() -> None:
    p = torch.nn.Parameter(torch.tensor([1.0, -2.0]))
    opt = SharedRMSprop([p], lr=0.1, alpha=0.9, eps=0.1)
    # Step 1, grad (2, -1): g = 0.1 * (4, 1) = (0.4, 0.1);
    # theta = (1 - 0.1 * 2 / sqrt(0.5), -2 + 0.1 * 1 / sqrt(0.2)).
    p.grad = torch.tensor([2.0, -1.0])
    opt.step()
    expected = [1 - 0.2 / math.sqrt(0.5), -2 + 0.1 / math.sqrt(0.2)]
    assert p.detach().tolist() == pytest.approx(expected, rel=1e-6)
    # Step 2, grad (1, 3): g = 0.9 * (0.4, 0.1) + 0.1 * (1, 9) = (0.46, 0.99).
    p.grad = torch.tensor([1.0, 3.0])
    opt.step()
    expected = [expected[0] - 0.1 * 1 / math.sqrt(0.56), expected[1] - 0.1 * 3 / math.sqrt(1.09)]
    assert p.detach().tolist() == pytest.approx(expected, rel=1e-6)
    assert opt.state[p]["square_avg"].tolist() == pytest.approx([0.46, 0.99], rel=1e-6)
    assert int(opt.state[p]["step"]) == 2


def test_defaults_are_a3c_and_state_is_shared() -> None:
    p = torch.nn.Parameter(torch.zeros(3))
    opt = SharedRMSprop([p]).share_memory()
    group = opt.param_groups[0]
    assert (group["alpha"], group["eps"]) == (0.99, 0.1)
    assert opt.state[p]["square_avg"].is_shared()
    # Round trip through state_dict keeps the statistics.
    p.grad = torch.ones(3)
    opt.step()
    other = SharedRMSprop([torch.nn.Parameter(torch.zeros(3))])
    other.load_state_dict(opt.state_dict())
    assert next(iter(other.state.values()))["square_avg"].tolist() == pytest.approx([0.01] * 3)


def test_linear_annealing() -> None:
    assert annealed_lr(1e-3, 0, 100) == pytest.approx(1e-3)
    assert annealed_lr(1e-3, 25, 100) == pytest.approx(7.5e-4)
    assert annealed_lr(1e-3, 150, 100) == 0.0
    p = torch.nn.Parameter(torch.zeros(1))
    opt = SharedRMSprop([p], lr=1.0)
    set_lr(opt, 0.5)
    assert opt.param_groups[0]["lr"] == 0.5
