"""The agents' initial parameters: orthogonal weights scaled for each layer's role.

PyTorch's default initialisation (uniform, about 1/sqrt(3) of the variance a
ReLU layer needs) shrinks the signal at every layer of the encoder: on ``tiny``
the untrained encoder's features vary across the observations of a rollout by
0.004-0.009 on average (``benchmarks/init_spread.py``), while the Nav core's other
inputs (velocity, the previous action and reward) are of order one. An untrained agent is then nearly
blind, its first updates shape a policy of velocity and previous action, and
whether vision takes over in time depends on the draw of the encoder's weights
(docs/experiments.md, the first command's narrative).

:func:`init_parameters` applies the scheme of OpenAI Baselines and CleanRL
(``layer_init``): orthogonal weights with gain sqrt(2) for layers followed by a
ReLU, 1 for the value output, 0.01 for the policy logits (an initial policy
uniform in every state), orthogonal LSTM weights, and zero biases. The paper
(appendix B) does not say how its networks were initialised.
"""

from __future__ import annotations

import math
from typing import Literal

from torch import nn

Init = Literal["orthogonal", "torch"]

RELU_GAIN = math.sqrt(2.0)
POLICY_GAIN = 0.01
VALUE_GAIN = 1.0


def _layer(layer: nn.Module, gain: float) -> None:
    nn.init.orthogonal_(layer.weight, gain)
    if layer.bias is not None:
        nn.init.zeros_(layer.bias)


def _relu_stack(module: nn.Module, *, output_gain: float | None = None) -> None:
    """Every conv and linear layer of ``module`` at the ReLU gain; its last one at ``output_gain`` if given."""
    layers = [m for m in module.modules() if isinstance(m, (nn.Conv2d, nn.Linear))]
    for i, layer in enumerate(layers):
        last = i == len(layers) - 1
        _layer(layer, output_gain if last and output_gain is not None else RELU_GAIN)


def _lstm(lstm: nn.LSTM) -> None:
    for name, value in lstm.named_parameters():
        if name.startswith("weight"):
            nn.init.orthogonal_(value, 1.0)
        else:
            nn.init.zeros_(value)


def init_parameters(encoder: nn.Module, core: nn.Module | None, policy_head: nn.Linear,
                    value_head: nn.Linear, heads: list[nn.Module]) -> None:
    """Initialises an agent's modules in place (the module docstring's scheme).

    Args:
        encoder: the conv encoder (every layer is followed by a ReLU).
        core: the recurrent core (its ``nn.LSTM``\\ s), or ``None`` for FF.
        policy_head: the linear layer of the policy logits.
        value_head: the linear layer of V(s).
        heads: the auxiliary heads (hidden layers ReLU, output layers at gain 1).
    """
    _relu_stack(encoder)
    if core is not None:
        for module in core.modules():
            if isinstance(module, nn.LSTM):
                _lstm(module)
    _layer(policy_head, POLICY_GAIN)
    _layer(value_head, VALUE_GAIN)
    for head in heads:
        _relu_stack(head, output_gain=1.0)
