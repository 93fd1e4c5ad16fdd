"""The paper's named agents as data, and :func:`make_agent` that builds one for an env's specs.

An agent is an :class:`AgentConfig` (which core, which auxiliary heads, which
losses); :data:`AGENTS` maps the paper's names (section 4, Table 1, appendix C)
to configs. :func:`make_agent` sizes every part from the env's specs, so the
image size, depth-target shape and action count follow the env.
"""

from __future__ import annotations

import dataclasses
import typing
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import torch
from tensordict import TensorDictBase
from tensordict.nn import (
    InteractionType,
    TensorDictModule,
    TensorDictModuleBase,
    TensorDictSequential,
)
from torch import nn
from torchrl.envs import Compose, InitTracker, Transform
from torchrl.modules import ProbabilisticActor
from torchrl.modules.utils import get_primers_from_module

from navrl import keys
from navrl.models.actor import Actor
from navrl.models.cores import make_lstm_core, make_nav_core
from navrl.models.encoder import make_encoder
from navrl.models.heads import DepthHead, LoopClosureHead, RewardPredictionHead
from navrl.models.init import Init, init_parameters

Core = Literal["ff", "lstm", "nav"]
DepthLossKind = Literal["classification", "regression"]

#: Heads that run on every step of the trunk; the reward head runs on replayed frames.
STEP_HEADS = ("depth_d1", "depth_d2", "loop_closure")


@dataclass(frozen=True)
class AgentConfig:
    """What an agent is made of (paper, Fig. 2 and section 4).

    Attributes:
        core: ``"ff"`` (FF A3C), ``"lstm"`` (LSTM A3C) or ``"nav"`` (stacked Nav A3C).
        depth_d1: depth prediction from f_t (D1).
        depth_d2: depth prediction from the top LSTM's h_t (D2).
        loop_closure: loop-closure prediction from h_t (L).
        reward_prediction: UNREAL reward prediction from replayed frames (R).
        rgbd: depth as a fourth input channel instead of a loss (appendix C.2).
        depth_loss: ``"classification"`` (8 bands) or ``"regression"`` (the [MSE] variant).
        lstm1_size: units of the Nav core's first LSTM (64 or 128).
        reward_clip: clip rewards to [-1, 1] in the A3C loss (the paper's "*" agents).
        reward_scale: multiply rewards by this factor in the A3C loss, before any
            clipping; the paper's earlier ("*") experiments drew it from {0.3, 0.5}
            (appendix B). ``None`` (the default) leaves them as they are.
        init: ``"orthogonal"`` (:func:`~navrl.models.init.init_parameters`) or
            ``"torch"`` (PyTorch's defaults, which every run before 2026-12-25 used).
    """

    core: Core
    depth_d1: bool = False
    depth_d2: bool = False
    loop_closure: bool = False
    reward_prediction: bool = False
    rgbd: bool = False
    depth_loss: DepthLossKind = "classification"
    lstm1_size: int = 64
    reward_clip: bool = False
    reward_scale: float | None = None
    init: Init = "orthogonal"

    def __post_init__(self) -> None:
        if self.init not in typing.get_args(Init):
            raise ValueError(f"unknown init {self.init!r}; expected 'orthogonal' (the default) or 'torch' "
                             f"(PyTorch's defaults, as runs before 2026-12-25 had)")
        if self.reward_scale is not None and not (isinstance(self.reward_scale, (int, float))
                                                  and self.reward_scale > 0):
            raise ValueError(f"reward_scale must be a positive number (the paper's 0.3 or 0.5) or None, "
                             f"got {self.reward_scale!r}")
        if self.core not in ("ff", "lstm", "nav"):
            raise ValueError(f"unknown core {self.core!r}; expected 'ff', 'lstm' or 'nav'")
        if self.depth_loss not in ("classification", "regression"):
            raise ValueError(f"unknown depth_loss {self.depth_loss!r}")
        if self.core == "ff" and (self.depth_d2 or self.loop_closure):
            raise ValueError("D2 and L read the LSTM hidden state; the FF core has none")
        if self.rgbd and self.reward_prediction:
            raise ValueError("reward prediction replays RGB frames only; not with rgbd inputs")

    @property
    def env_options(self) -> dict[str, Any]:
        """``make_env`` options the agent's inputs need: the depth image for RGBD."""
        return {"depth_image": True} if self.rgbd else {}


#: AgentConfig fields that only draw an agent's starting weights: a checkpoint of the
#: agent fits whatever they are, so resuming and loading ignore them.
STARTING_ONLY = ("init",)


def same_agent_fields(config: dict[str, Any]) -> dict[str, Any]:
    """An ``AgentConfig`` as a dict, without the :data:`STARTING_ONLY` fields."""
    return {k: v for k, v in config.items() if k not in STARTING_ONLY}


#: The paper's agents. The reward-clipped "*" versions are the same configs with
#: ``reward_clip=True`` (``make_agent("nav_a3c*", env)`` or ``reward_clip=True``).
AGENTS: Mapping[str, AgentConfig] = {
    "ff_a3c": AgentConfig(core="ff"),
    "lstm_a3c": AgentConfig(core="lstm"),
    "nav_a3c": AgentConfig(core="nav"),
    "nav_a3c_d1": AgentConfig(core="nav", depth_d1=True),
    "nav_a3c_d2": AgentConfig(core="nav", depth_d2=True),
    "nav_a3c_d1d2": AgentConfig(core="nav", depth_d1=True, depth_d2=True),
    "nav_a3c_l": AgentConfig(core="nav", loop_closure=True),
    "nav_a3c_d1l": AgentConfig(core="nav", depth_d1=True, loop_closure=True),
    "nav_a3c_d1d2l": AgentConfig(core="nav", depth_d1=True, depth_d2=True, loop_closure=True),
    "nav_a3c_r": AgentConfig(core="nav", reward_prediction=True),
    "nav_a3c_rd2": AgentConfig(core="nav", reward_prediction=True, depth_d2=True),
    "nav_a3c_rgbd": AgentConfig(core="nav", rgbd=True),
}


def agent_config(name: str, **overrides: Any) -> AgentConfig:
    """The config of a named agent; a trailing ``*`` sets ``reward_clip=True``.

    Raises:
        ValueError: for an unknown name (the message lists the valid ones) or override.
    """
    base = name[:-1] if name.endswith("*") else name
    if base not in AGENTS:
        raise ValueError(
            f"unknown agent {name!r}; valid names are {', '.join(AGENTS)} "
            "(append '*' for reward clipping)"
        )
    config = AGENTS[base]
    if name.endswith("*"):
        config = dataclasses.replace(config, reward_clip=True)
    unknown = set(overrides) - {f.name for f in dataclasses.fields(AgentConfig)}
    if unknown:
        raise ValueError(f"unknown agent options {sorted(unknown)}")
    return dataclasses.replace(config, **overrides)


class Agent(TensorDictModuleBase):
    """Encoder -> core -> policy, value and auxiliary heads, evaluated in one pass.

    Calling the agent on a TensorDict writes f_t, h_t, the policy logits, V(s_t)
    and every per-step auxiliary prediction; losses call it over a chunk under
    ``set_recurrent_mode(True)``. For acting, :attr:`policy` is a
    :class:`~torchrl.modules.ProbabilisticActor` (categorical over the logits)
    and :attr:`value` computes V alone; both share this module's parameters.

    Attributes:
        name: the agent's name.
        config: its :class:`AgentConfig`.
        encoder: the conv encoder (a ``TensorDictModule`` around ``ConvEncoder``).
        core: the recurrent core, or ``None`` for FF A3C.
        policy_head, value_head: linear heads on the top representation.
        heads: the auxiliary heads this agent uses, by name (``depth_d1``,
            ``depth_d2``, ``loop_closure``, ``reward``); no others exist.
    """

    def __init__(
        self,
        name: str,
        config: AgentConfig,
        encoder: TensorDictModule,
        core: TensorDictSequential | None,
        policy_head: TensorDictModule,
        value_head: TensorDictModule,
        heads: Mapping[str, TensorDictModule],
        action_spec: Any = None,
    ) -> None:
        super().__init__()
        self.name = name
        self.config = config
        self.encoder = encoder
        self.core = core
        self.policy_head = policy_head
        self.value_head = value_head
        self.heads = nn.ModuleDict(dict(heads))
        trunk = [encoder] + ([core] if core is not None else [])
        step_heads = [self.heads[k] for k in STEP_HEADS if k in self.heads]
        # Views over the same submodules. They are kept out of the module tree
        # (as TorchRL's value estimators keep their value network) so that
        # parameters and state_dict entries are not listed twice.
        self.__dict__["_network"] = TensorDictSequential(
            *trunk, policy_head, value_head, *step_heads
        )
        self.__dict__["policy"] = ProbabilisticActor(
            TensorDictSequential(*trunk, policy_head),
            in_keys=[keys.LOGITS],
            out_keys=[keys.ACTION],
            spec=action_spec,
            distribution_class=torch.distributions.Categorical,
            default_interaction_type=InteractionType.RANDOM,
        )
        self.__dict__["value"] = TensorDictSequential(*trunk, value_head)
        self.__dict__["actor"] = Actor(self)
        self.in_keys = self._network.in_keys
        self.out_keys = self._network.out_keys

    policy: ProbabilisticActor
    value: TensorDictSequential
    #: The policy for collectors: same parameters and actions, only the action and next recurrent state written.
    actor: Actor

    @property
    def recurrent(self) -> bool:
        return self.core is not None

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        return self._network(tensordict)

    def make_transform(self) -> Transform:
        """``InitTracker`` plus the recurrent-state primers the env needs to run this agent."""
        primers = get_primers_from_module(self.policy, warn=False)
        transforms: list[Transform] = [InitTracker(init_key=keys.IS_INIT)]
        if isinstance(primers, Compose):
            transforms.extend(primers.transforms)
        elif primers is not None:
            transforms.append(primers)
        return Compose(*transforms)


def _n_classes(spec: Any) -> int:
    n = getattr(spec, "n", None)
    if n is None:
        n = getattr(getattr(spec, "space", None), "n", None)
    if n is None:  # a Bounded integer spec in [0, n)
        n = int(spec.space.high.max()) + 1
    return int(n)


def make_agent(name: str, env: Any, **overrides: Any) -> Agent:
    """Builds the named agent for ``env``'s specs (SPEC section 8).

    Only ``env.observation_spec`` and ``env.action_spec`` are read: the image
    size from ``pixels``, the depth-target shape and band count from the
    ``targets`` entries, the velocity size and the number of actions.

    Args:
        name: one of :data:`AGENTS`, optionally with a trailing ``*`` (reward clipping).
        env: a TorchRL env (batched or not) or anything with those two specs.
        **overrides: :class:`AgentConfig` fields, e.g. ``lstm1_size=128`` or
            ``depth_loss="regression"``.
    """
    config = agent_config(name, **overrides)
    obs = env.observation_spec
    if config.rgbd and keys.DEPTH_IMAGE not in obs.keys():
        raise ValueError(f"{name} takes the depth image as an input: make its env with depth_image=True "
                         f"(navrl.make_env(..., depth_image=True); navrl-train and navrl-eval do so)")
    height, width = obs[keys.PIXELS].shape[-3:-1]
    depth_shape = tuple(obs[keys.DEPTH].shape[-2:])
    n_bands = _n_classes(obs[keys.DEPTH_CLASS])
    velocity_size = obs[keys.VELOCITY].shape[-1]
    action_spec = getattr(env, "action_spec_unbatched", None)
    if action_spec is None:
        action_spec = env.action_spec
    n_actions = _n_classes(action_spec)

    encoder = make_encoder(height, width, depth_channel=config.rgbd)
    features = encoder.module.features
    if config.core == "ff":
        core, top_key, top_size = None, keys.FEATURES, features
    elif config.core == "lstm":
        core, top_key, top_size = make_lstm_core(features), keys.HIDDEN, 256
    else:
        core = make_nav_core(
            features, lstm1_size=config.lstm1_size, velocity_size=velocity_size, n_actions=n_actions
        )
        top_key, top_size = keys.HIDDEN, 256

    n_classes = n_bands if config.depth_loss == "classification" else None
    heads: dict[str, TensorDictModule] = {}
    if config.depth_d1:
        heads["depth_d1"] = TensorDictModule(
            DepthHead(features, depth_shape, n_classes), in_keys=[keys.FEATURES], out_keys=[keys.PRED_DEPTH_D1]
        )
    if config.depth_d2:
        heads["depth_d2"] = TensorDictModule(
            DepthHead(top_size, depth_shape, n_classes), in_keys=[top_key], out_keys=[keys.PRED_DEPTH_D2]
        )
    if config.loop_closure:
        heads["loop_closure"] = TensorDictModule(
            LoopClosureHead(top_size), in_keys=[top_key], out_keys=[keys.PRED_LOOP_CLOSURE]
        )
    if config.reward_prediction:
        heads["reward"] = TensorDictModule(
            RewardPredictionHead(encoder.module.conv_features),
            in_keys=[keys.FRAME_FEATURES],
            out_keys=[keys.PRED_REWARD],
        )
    policy_head, value_head = nn.Linear(top_size, n_actions), nn.Linear(top_size, 1)
    if config.init == "orthogonal":
        init_parameters(encoder.module, core, policy_head, value_head, [h.module for h in heads.values()])
    return Agent(
        name,
        config,
        encoder,
        core,
        policy_head=TensorDictModule(policy_head, in_keys=[top_key], out_keys=[keys.LOGITS]),
        value_head=TensorDictModule(value_head, in_keys=[top_key], out_keys=[keys.STATE_VALUE]),
        heads=heads,
        action_spec=action_spec,
    )
