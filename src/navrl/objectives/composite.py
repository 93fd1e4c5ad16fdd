"""The agent's full objective: A3C plus beta-weighted auxiliary losses (paper, section 3).

    L = L_a3c + beta_d1 L_d1 + beta_d2 L_d2 + beta_l L_l (+ beta_r L_r)

:class:`CompositeLoss` runs the agent once over the chunk and hands the result
to every term; :func:`make_loss` picks the terms from the agent's config.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import torch
from tensordict import TensorDictBase
from tensordict.nn import TensorDictModule
from torch import nn
from torchrl.objectives import LossModule

from navrl import keys
from navrl.models.agents import Agent
from navrl.objectives.a3c import A3CLoss
from navrl.objectives.auxiliary import DepthLoss, LoopClosureLoss, RewardPredictionLoss


class CompositeLoss(LossModule):
    """Sums an :class:`A3CLoss` and auxiliary losses that share one forward pass of the agent.

    The output holds every term's ``loss_*`` entries (each already weighted) and
    diagnostics, so the total loss is ``sum(v for k, v in out.items() if k.startswith("loss_"))``
    (:meth:`total`).

    Args:
        network: the agent; run over the chunk in recurrent mode before the terms.
        a3c: the A3C term, built without its own ``network``.
        auxiliary: auxiliary terms reading the agent's outputs (and replay, for R).
    """

    def __init__(
        self, network: TensorDictModule, a3c: A3CLoss, auxiliary: Sequence[LossModule] = ()
    ) -> None:
        super().__init__()
        if a3c.network is not None:
            raise ValueError("build the A3C term without `network`: the composite runs it once")
        self.network = network
        self.a3c = a3c
        self.auxiliary = nn.ModuleList(auxiliary)

    @property
    def in_keys(self) -> list:
        return list(dict.fromkeys([*self.network.in_keys, *self.a3c.in_keys]))

    @property
    def out_keys(self) -> list:
        out = list(self.a3c.out_keys)
        for term in self.auxiliary:
            out.extend(term.out_keys)
        return out

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        tensordict = tensordict.clone(False)
        self.network(tensordict)
        out = self.a3c(tensordict)
        for term in self.auxiliary:
            out.update(term(tensordict))
        return out

    #: The A3C term's entries; every other ``loss_*`` entry is auxiliary.
    RL_TERMS = ("loss_objective", "loss_critic", "loss_entropy")

    @staticmethod
    def total(losses: TensorDictBase) -> torch.Tensor:
        """Sum of the ``loss_*`` entries of a loss output."""
        return sum(v for k, v in losses.items() if k.startswith("loss_"))

    @classmethod
    def split(cls, losses: TensorDictBase) -> tuple[torch.Tensor, torch.Tensor | None]:
        """The RL (A3C) part of :meth:`total` and the auxiliary part (``None`` without auxiliary terms)."""
        rl = sum(losses[k] for k in cls.RL_TERMS)
        aux = [v for k, v in losses.items() if k.startswith("loss_") and k not in cls.RL_TERMS]
        return rl, (sum(aux) if aux else None)


def make_loss(
    agent: Agent,
    *,
    gamma: float = 0.99,
    entropy_coeff: float = 5e-4,
    critic_coeff: float = 0.5,
    beta_d1: float = 3.33,
    beta_d2: float = 1.0,
    beta_l: float = 1.0,
    beta_r: float = 1.0,
    truncation: Literal["cut", "bootstrap"] = "cut",
    reward_batch_size: int = 32,
    reward_capacity: int = 500,
    seed: int = 0,
) -> CompositeLoss:
    """The loss for ``agent``: A3C plus the auxiliary terms its config names.

    Reward clipping to [-1, 1] follows ``agent.config.reward_clip`` (the "*"
    agents), reward scaling ``agent.config.reward_scale``; the depth loss kind follows ``agent.config.depth_loss``. The beta
    defaults are the low ends of the paper's sweep sets ({3.33, 10, 33} for D1,
    {1, 3.33, 10} for D2 and L); beta_r, not given in the paper, defaults to 1.

    Args:
        agent: from :func:`navrl.make_agent`.
        gamma, entropy_coeff, critic_coeff, truncation: see :class:`A3CLoss`.
        beta_d1, beta_d2, beta_l, beta_r: weights of the auxiliary terms.
        reward_batch_size, reward_capacity, seed: see :class:`RewardPredictionLoss`.
    """
    config = agent.config
    a3c = A3CLoss(
        agent.value,
        gamma=gamma,
        entropy_coeff=entropy_coeff,
        critic_coeff=critic_coeff,
        reward_clip=1.0 if config.reward_clip else None,
        reward_scale=config.reward_scale,
        truncation=truncation,
    )
    terms: list[LossModule] = []
    if config.depth_d1:
        d1 = DepthLoss(config.depth_loss, name="depth_d1", coeff=beta_d1)
        d1.set_keys(prediction=keys.PRED_DEPTH_D1)
        terms.append(d1)
    if config.depth_d2:
        d2 = DepthLoss(config.depth_loss, name="depth_d2", coeff=beta_d2)
        d2.set_keys(prediction=keys.PRED_DEPTH_D2)
        terms.append(d2)
    if config.loop_closure:
        terms.append(LoopClosureLoss(coeff=beta_l))
    if config.reward_prediction:
        terms.append(
            RewardPredictionLoss(
                agent.encoder.module,
                agent.heads["reward"],
                coeff=beta_r,
                capacity=reward_capacity,
                batch_size=reward_batch_size,
                seed=seed,
            )
        )
    return CompositeLoss(agent, a3c, terms)
