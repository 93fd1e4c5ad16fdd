"""What a training run is: typed values, one place (SPEC section 4; paper appendix B).

Hydra's YAML (``navrl/conf``) fills :class:`TrainConfig`; the trainers read
nothing else. Budgets are in agent steps (the paper's "agent perceived steps";
env steps = ``action_repeat`` x agent steps).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Literal

import torch

TrainerName = Literal["batched", "a3c"]


@dataclass
class MazeSpec:
    """The env: a registered maze name (or layout path) and ``make_env`` overrides.

    Attributes:
        name: ``navrl.envs.maze_names()`` entry or a layout file path.
        options: ``make_env`` keywords (``width``, ``height``, ``episode_steps``,
            ``random_goal``, ``size``, ``layout_seed``, ...); ``None`` values are dropped.
    """

    name: str = "tiny"
    options: dict[str, Any] = field(default_factory=dict)

    def kwargs(self) -> dict[str, Any]:
        out = {k: v for k, v in self.options.items() if v is not None}
        if "size" in out:
            out["size"] = tuple(out["size"])
        if "depth_shape" in out:
            out["depth_shape"] = tuple(out["depth_shape"])
        return out


@dataclass
class AgentSpec:
    """The agent: a name of ``navrl.models.AGENTS`` (``*`` for reward clipping) and config overrides."""

    name: str = "nav_a3c"
    options: dict[str, Any] = field(default_factory=dict)


@dataclass
class TrainConfig:
    """Everything a trainer needs.

    Attributes:
        trainer: ``"batched"`` (synchronous, many envs, one learner) or ``"a3c"`` (asynchronous workers).
        total_steps: budget in agent steps (all envs together).
        chunk_len: steps per gradient chunk (the paper: 50 or 75, non-overlapping).
        lr: initial learning rate (paper: [1e-4, 5e-4]), annealed linearly to 0 if ``anneal_lr``.
        rmsprop_alpha, rmsprop_eps: A3C's shared RMSProp (0.99, 0.1).
        max_grad_norm: global gradient-norm clip (A3C's 40).
        loss_scale: ``"chunk_sum"`` multiplies the (mean) loss by ``chunk_len``, i.e. sums it
            over the chunk's steps as A3C does, the scale eps = 0.1 and the clip at 40 were
            tuned for; ``"mean"`` leaves it.
        num_workers: collector processes (batched) or A3C workers; ``None`` = CPU count.
        envs_per_worker: envs stepped together by one collector process (batched only).
        optimizer: ``"rmsprop"`` (A3C's shared RMSProp) or ``"adam"`` (torch's Adam,
            batched only; ``rmsprop_eps`` is then Adam's epsilon).
        collector: ``"sync"`` (``MultiSyncCollector``, on-policy) or ``"async"`` (batched only).
        loss: ``navrl.objectives.make_loss`` keywords (gamma, entropy_coeff, beta_d1, ...).
        seed: everything derives from it.
        curve_window: learning-curve window in agent steps (12,500 = 5e4 env steps).
        checkpoint_every: agent steps between checkpoints (one more at the end).
        log_every: updates between logger writes.
        progress: show a progress bar.
        logger: TorchRL logger type (``csv``, ``tensorboard``, ``wandb``, ``mlflow``) or ``""``.
        logger_options: extra keywords of that logger.
        device: the learner's torch device (batched only): ``"cpu"``, ``"cuda"``, ``"cuda:1"``, ...,
            or ``"auto"`` (CUDA when there is one). Collector workers act on the CPU.
    """

    maze: MazeSpec = field(default_factory=MazeSpec)
    agent: AgentSpec = field(default_factory=AgentSpec)
    trainer: TrainerName = "batched"
    total_steps: int = 100_000
    chunk_len: int = 50
    lr: float = 2e-4
    anneal_lr: bool = True
    optimizer: Literal["rmsprop", "adam"] = "rmsprop"
    rmsprop_alpha: float = 0.99
    rmsprop_eps: float = 0.1
    max_grad_norm: float = 40.0
    loss_scale: Literal["chunk_sum", "mean"] = "chunk_sum"
    num_workers: int | None = 2
    envs_per_worker: int = 4
    collector: Literal["sync", "async"] = "sync"
    loss: dict[str, Any] = field(default_factory=dict)
    seed: int = 0
    curve_window: int = 12_500
    checkpoint_every: int = 25_000
    log_every: int = 10
    progress: bool = True
    logger: str = "csv"
    logger_options: dict[str, Any] = field(default_factory=dict)
    device: str = "cpu"

    def __post_init__(self) -> None:
        if isinstance(self.maze, dict):
            self.maze = MazeSpec(**self.maze)
        if isinstance(self.agent, dict):
            self.agent = AgentSpec(**self.agent)
        if self.trainer not in ("batched", "a3c"):
            raise ValueError(f"unknown trainer {self.trainer!r}; expected 'batched' or 'a3c'")
        if self.total_steps <= 0 or self.chunk_len <= 0:
            raise ValueError("total_steps and chunk_len must be positive")
        if self.loss_scale not in ("chunk_sum", "mean"):
            raise ValueError(f"loss_scale must be 'chunk_sum' or 'mean', got {self.loss_scale!r}")
        if self.device != "auto":
            try:
                torch.device(self.device)
            except (RuntimeError, TypeError) as err:
                raise ValueError(f"device {self.device!r} is not a torch device; use cpu, cuda, cuda:N or auto") from err
        if self.trainer == "a3c" and self.device not in ("cpu", "auto"):
            raise ValueError(f"device={self.device!r} is for trainer=batched; a3c's Hogwild workers share CPU memory")
        if self.optimizer not in ("rmsprop", "adam"):
            raise ValueError(f"optimizer must be 'rmsprop' or 'adam', got {self.optimizer!r}")
        if self.optimizer == "adam" and self.trainer == "a3c":
            raise ValueError("optimizer=adam is for trainer=batched; a3c shares RMSProp statistics across workers")
        if self.collector not in ("sync", "async"):
            raise ValueError(f"collector must be 'sync' or 'async', got {self.collector!r}")

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> TrainConfig:
        """From a plain mapping (e.g. a resolved Hydra config); unknown keys fail with the valid ones."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = set(values) - names
        if unknown:
            raise ValueError(f"unknown training option(s) {sorted(unknown)}; valid: {sorted(names)}")
        return cls(**values)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def from_conf(conf: dict[str, Any]) -> TrainConfig:
    """A :class:`TrainConfig` from the resolved ``navrl/conf`` tree (``OmegaConf.to_container``).

    The tree is ``{maze: {name, options}, agent: {name, options}, trainer: {name, ...},
    logger: {kind, options}, loss: {...}, seed, curve_window, progress}``.
    """
    conf = dict(conf)
    trainer = dict(conf.pop("trainer"))
    log = dict(conf.pop("logger", {"kind": "csv", "options": {}}))
    conf.pop("hydra", None)
    values = {
        **conf,
        **{k: v for k, v in trainer.items() if k != "name"},
        "trainer": trainer["name"],
        "logger": log.get("kind") or "",
        "logger_options": dict(log.get("options") or {}),
    }
    return TrainConfig.from_dict(values)


def compose(overrides: list[str] | tuple[str, ...] = ()) -> TrainConfig:
    """The :class:`TrainConfig` that ``navrl-train OVERRIDES...`` would run (Hydra's compose API).

    For scripts and benchmarks outside a Hydra app: it fails if Hydra is already
    initialised in this process (inside ``navrl-train``, use the app's config).
    """
    from hydra import compose as hydra_compose
    from hydra import initialize_config_module
    from omegaconf import OmegaConf

    with initialize_config_module(config_module="navrl.conf", version_base="1.3"):
        conf = hydra_compose(config_name="config", overrides=list(overrides))
    return from_conf(OmegaConf.to_container(conf, resolve=True))
