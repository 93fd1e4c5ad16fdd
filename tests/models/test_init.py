"""The agents' initial parameters: orthogonal at each layer's gain, a uniform policy, an encoder that sees."""

from __future__ import annotations

import math

import pytest
import torch
from torch import nn

from navrl.models import make_agent
from navrl.models.init import POLICY_GAIN, RELU_GAIN


def _orthogonal_gain(weight: torch.Tensor) -> torch.Tensor:
    """The singular values of a weight flattened to (out, in): all equal to the gain when orthogonal."""
    return torch.linalg.svdvals(weight.detach().reshape(weight.shape[0], -1))


def test_layers_are_orthogonal_at_their_gains_with_zero_biases(fake_env) -> None:
    torch.manual_seed(0)
    agent = make_agent("nav_a3c_d2", fake_env)
    conv = [m for m in agent.encoder.module.modules() if isinstance(m, (nn.Conv2d, nn.Linear))]
    for layer in conv:
        assert torch.allclose(_orthogonal_gain(layer.weight), torch.tensor(RELU_GAIN), atol=1e-4)
        assert not layer.bias.any()
    assert torch.allclose(_orthogonal_gain(agent.policy_head.module.weight), torch.tensor(POLICY_GAIN), atol=1e-6)
    assert torch.allclose(_orthogonal_gain(agent.value_head.module.weight), torch.tensor(1.0), atol=1e-5)
    lstms = [m for m in agent.core.modules() if isinstance(m, nn.LSTM)]
    assert len(lstms) == 2
    for lstm in lstms:
        assert not lstm.bias_ih_l0.any() and not lstm.bias_hh_l0.any()
        assert torch.allclose(_orthogonal_gain(lstm.weight_hh_l0), torch.tensor(1.0), atol=1e-4)
    depth_out = agent.heads["depth_d2"].module.mlp[-1]
    assert torch.allclose(_orthogonal_gain(depth_out.weight), torch.tensor(1.0), atol=1e-4)


def test_the_encoder_sees_and_the_policy_starts_uniform(make_fake_env) -> None:
    """On the same images, the orthogonal encoder's features vary with the image far more than PyTorch's defaults'."""
    env = make_fake_env(width=84, height=84)
    pixels = torch.randint(0, 256, (64, 84, 84, 3), dtype=torch.uint8)
    spread = {}
    for init in ("orthogonal", "torch"):
        torch.manual_seed(0)
        agent = make_agent("ff_a3c", env, init=init)
        with torch.no_grad():
            features = agent.encoder.module(pixels)
            logits = agent.policy_head.module(features)
        spread[init] = float(features.std(0).mean())
        if init == "orthogonal":
            probs = torch.softmax(logits, -1)
            assert torch.allclose(probs, torch.full_like(probs, 1 / 8), atol=0.01)
    assert spread["orthogonal"] > 10 * spread["torch"]


def test_an_unknown_init_names_the_choices(fake_env) -> None:
    with pytest.raises(ValueError, match="'orthogonal'.*'torch'"):
        make_agent("nav_a3c", fake_env, init="xavier")


def test_torch_init_keeps_pytorch_defaults(fake_env) -> None:
    torch.manual_seed(0)
    agent = make_agent("nav_a3c", fake_env, init="torch")
    bias = agent.policy_head.module.bias
    assert bias.abs().max() <= 1 / math.sqrt(agent.policy_head.module.in_features) and bias.any()


def test_a_checkpoint_fits_the_agent_whatever_its_init(fake_env, tmp_path) -> None:
    """init only draws the starting weights: a run resumes and a test loads across it, not across other fields."""
    from navrl.train.checkpoint import CheckpointError, load_checkpoint, save_checkpoint

    agent = make_agent("nav_a3c", fake_env, init="torch")
    path = save_checkpoint(tmp_path / "last.pt", agent=agent, optimizer=torch.optim.Adam(agent.parameters()),
                           counters={"agent_steps": 0}, curve={})
    other = make_agent("nav_a3c", fake_env)
    other.load_state_dict(load_checkpoint(path, agent=other)["model"])
    assert all(torch.equal(a, b) for a, b in zip(agent.state_dict().values(), other.state_dict().values()))
    with pytest.raises(CheckpointError, match="written for agent"):
        load_checkpoint(path, agent=make_agent("nav_a3c", fake_env, lstm1_size=128))
