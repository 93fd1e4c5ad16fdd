"""The advantage actor-critic loss over a chunk (Mnih et al., 2016; paper section 3, appendix B).

For a chunk of T steps the target of step t is the n-step return

    G_t = r_t + gamma r_{t+1} + ... + gamma^{T-1-t} r_{T-1} + gamma^{T-t} V(s_T),

bootstrapped from the value of the state after the chunk and cut at episode
ends. The returns come from TorchRL's :class:`~torchrl.objectives.value.TD1Estimator`
fed with precomputed values (the shared trunk is evaluated once per chunk, not
once per estimator call). The loss terms:

    loss_objective = -mean(log pi(a_t | s_t) * A_t)      (A_t = G_t - V(s_t), detached)
    loss_entropy   = -entropy_coeff * mean(H[pi(. | s_t)])
    loss_critic    = critic_coeff * mean(0.5 * (G_t - V(s_t))^2)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule
from tensordict.utils import NestedKey
from torchrl.modules import set_recurrent_mode
from torchrl.objectives import LossModule, ValueEstimators
from torchrl.objectives.utils import default_value_kwargs
from torchrl.objectives.value import GAE, TD1Estimator, TDLambdaEstimator

from navrl import keys

_ESTIMATORS = {
    ValueEstimators.TD1: TD1Estimator,
    ValueEstimators.TDLambda: TDLambdaEstimator,
    ValueEstimators.GAE: GAE,
}


class A3CLoss(LossModule):
    """A3C loss: policy gradient with a detached advantage, entropy bonus and value regression.

    The input is a chunk TensorDict of batch shape ``[*B, T]`` (time last) as a
    collector writes it. With ``network`` given, the loss first runs it over the
    chunk (in recurrent mode) to get the logits and V(s_t) with gradients;
    without it, those must already be in the input (the composite loss runs the
    agent once for all its losses). ``value_network`` is evaluated, without
    gradient and one step at a time, on the ``"next"`` state of the last step of
    each row to bootstrap the returns, using the recurrent state the chunk ended in.

    Args:
        value_network: computes V(s) from one step (``agent.value``).

    Keyword Args:
        network: module that writes logits and V over a chunk (``agent``), or ``None``.
        gamma: discount (0.99).
        entropy_coeff: weight of the entropy bonus (swept in [1e-4, 1e-3]).
        critic_coeff: weight of the value loss.
        reward_clip: clip rewards to [-reward_clip, reward_clip] before the returns
            (1.0 for the paper's "*" agents); ``None`` for no clipping.
        reward_scale: multiply rewards by this before clipping (the paper's earlier
            experiments: 0.3 or 0.5); ``None`` for none.
        truncation: ``"cut"`` treats every episode end as terminal, as A3C does
            with a time limit; ``"bootstrap"`` bootstraps truncated (not terminated)
            episodes from V of their final state.
        reduction: ``"mean"`` (default) or ``"sum"`` over the batch and time.

    Returns (forward):
        ``loss_objective``, ``loss_critic``, ``loss_entropy`` and detached
        diagnostics ``entropy``, ``advantage``, ``value_target``, ``explained_variance``.
    """

    @dataclass
    class _AcceptedKeys:
        """Configurable TensorDict keys (``set_keys(name=key)``).

        Attributes:
            advantage: where the advantage is read or written.
            value_target: where the n-step return is read or written.
            value: V(s_t), written by the networks.
            logits: the policy's logits.
            action: the action taken.
            reward, done, terminated: TorchRL step keys, read under ``"next"``.
            is_init: the episode-start marker set to ``False`` for bootstrap states.
        """

        advantage: NestedKey = keys.ADVANTAGE
        value_target: NestedKey = keys.VALUE_TARGET
        value: NestedKey = keys.STATE_VALUE
        logits: NestedKey = keys.LOGITS
        action: NestedKey = keys.ACTION
        reward: NestedKey = keys.REWARD
        done: NestedKey = keys.DONE
        terminated: NestedKey = keys.TERMINATED
        is_init: NestedKey = keys.IS_INIT

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys
    default_value_estimator = ValueEstimators.TD1
    _schedulable_buffers = frozenset({"entropy_coeff", "critic_coeff"})

    def __init__(
        self,
        value_network: TensorDictModule,
        *,
        network: TensorDictModule | None = None,
        gamma: float = 0.99,
        entropy_coeff: float = 5e-4,
        critic_coeff: float = 0.5,
        reward_clip: float | None = None,
        reward_scale: float | None = None,
        truncation: Literal["cut", "bootstrap"] = "cut",
        reduction: Literal["mean", "sum"] = "mean",
    ) -> None:
        super().__init__()
        if truncation not in ("cut", "bootstrap"):
            raise ValueError(f"truncation must be 'cut' or 'bootstrap', got {truncation!r}")
        self.value_network = value_network
        self.network = network
        self.gamma = gamma
        self.truncation = truncation
        self.reduction = reduction
        self.register_coeff_buffer("entropy_coeff", entropy_coeff)
        self.register_coeff_buffer("critic_coeff", critic_coeff)
        self.register_coeff_buffer("reward_clip", reward_clip)
        self.register_coeff_buffer("reward_scale", reward_scale)

    @property
    def in_keys(self) -> list[NestedKey]:
        k = self.tensor_keys
        return [k.action, ("next", k.reward), ("next", k.done), ("next", k.terminated)]

    @property
    def out_keys(self) -> list[NestedKey]:
        return [
            "loss_objective",
            "loss_critic",
            "loss_entropy",
            "entropy",
            "advantage",
            "value_target",
            "explained_variance",
        ]

    def make_value_estimator(
        self, value_type: ValueEstimators | None = None, **hyperparams
    ) -> A3CLoss:
        """Builds the return estimator (TD(1), i.e. n-step returns, by default; TD(lambda) or GAE).

        The estimator gets no value network: the loss hands it V(s_t) and V(s_{t+1}).
        """
        if value_type is None:
            value_type = self.default_value_estimator
        if value_type not in _ESTIMATORS:
            raise NotImplementedError(f"A3CLoss supports {list(_ESTIMATORS)}, not {value_type}")
        self.value_type = value_type
        hp = dict(default_value_kwargs(value_type))
        hp.update(gamma=self.gamma, differentiable=False)
        hp.update(hyperparams)
        self._value_estimator = _ESTIMATORS[value_type](value_network=None, **hp)
        self._forward_value_estimator_keys()
        return self

    def _bootstrap_values(self, tensordict: TensorDictBase) -> torch.Tensor:
        """V(s_{t+1}) for every step of the chunk, detached.

        Inside the chunk it is the next step's V(s_t); at the chunk end (and at
        truncations in ``"bootstrap"`` mode) the value network evaluated on
        ``"next"``; zero after an episode end (the estimator ignores it there).
        """
        k = self.tensor_keys
        value = tensordict.get(k.value).detach()
        next_value = torch.zeros_like(value)
        next_value[..., :-1, :] = value[..., 1:, :]
        done = tensordict.get(("next", k.done)).squeeze(-1)
        terminated = tensordict.get(("next", k.terminated), done.unsqueeze(-1)).squeeze(-1)
        need = torch.zeros_like(done)
        need[..., -1] = True
        if self.truncation == "bootstrap":
            need = need | (done & ~terminated)
        else:
            need = need & ~done
        need = need & ~terminated
        if need.any():
            states = tensordict.get("next")[need]
            states.set(
                k.is_init, torch.zeros(*states.shape, 1, dtype=torch.bool, device=value.device)
            )
            with torch.no_grad(), set_recurrent_mode(False):
                states = self.value_network(states)
            next_value[need] = states.get(k.value).to(next_value.dtype)
        return next_value

    def estimate(self, tensordict: TensorDictBase) -> TensorDictBase:
        """Writes the detached advantage and n-step return into ``tensordict``; returns it."""
        k = self.tensor_keys
        done = tensordict.get(("next", k.done))
        terminated = tensordict.get(("next", k.terminated), done)
        reward = tensordict.get(("next", k.reward))
        if self.reward_scale is not None:
            reward = reward * self.reward_scale
        if self.reward_clip is not None:
            reward = reward.clamp(-self.reward_clip, self.reward_clip)
        with torch.no_grad():
            next_value = self._bootstrap_values(tensordict)
        data = TensorDict(
            {
                k.value: tensordict.get(k.value).detach(),
                "next": {
                    k.value: next_value,
                    k.reward: reward,
                    k.done: done,
                    # "cut": every episode end is terminal for the returns.
                    k.terminated: terminated if self.truncation == "bootstrap" else done,
                },
            },
            batch_size=tensordict.batch_size,
            device=tensordict.device,
        )
        self.value_estimator(data)
        tensordict.set(k.advantage, data.get(k.advantage))
        tensordict.set(k.value_target, data.get(k.value_target))
        return tensordict

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        k = self.tensor_keys
        tensordict = tensordict.clone(False)
        if self.network is not None:
            self.network(tensordict)
        if tensordict.get(k.advantage, None) is None:
            self.estimate(tensordict)
        advantage = tensordict.get(k.advantage).detach()
        target = tensordict.get(k.value_target).detach()
        value = tensordict.get(k.value)
        dist = torch.distributions.Categorical(logits=tensordict.get(k.logits))
        log_prob = dist.log_prob(tensordict.get(k.action)).unsqueeze(-1)
        entropy = dist.entropy().unsqueeze(-1)

        loss_objective = self._reduce_loss(-(log_prob * advantage), tensordict)
        loss_entropy = -self.entropy_coeff * self._reduce_loss(entropy, tensordict)
        loss_critic = self.critic_coeff * self._reduce_loss(
            0.5 * (target - value).pow(2), tensordict
        )
        with torch.no_grad():
            explained = 1 - (target - value).var() / target.var().clamp_min(1e-8)
        return TensorDict(
            {
                "loss_objective": loss_objective,
                "loss_critic": loss_critic,
                "loss_entropy": loss_entropy,
                "entropy": entropy.detach().mean(),
                "advantage": advantage.mean(),
                "value_target": target.mean(),
                "explained_variance": explained.detach(),
            },
            batch_size=[],
        )
