"""What a training run is: typed values, one place (SPEC section 4; paper appendix B).

Hydra's YAML (``navrl/conf``) fills :class:`TrainConfig`; the trainers read
nothing else. Budgets are in agent steps (the paper's "agent perceived steps";
env steps = ``action_repeat`` x agent steps).
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal

import torch

TrainerName = Literal["batched", "a3c"]


#: The file a run directory stores its :class:`TrainConfig` in (``to_dict``, as JSON).
CONFIG_FILE = "train_config.json"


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
        collector: ``"sync"`` (``MultiSyncCollector``, on-policy) or ``"async"``
            (``MultiAsyncCollector``: collection overlaps the update, which takes one
            chunk from each worker; the policy lag is in ``summary.json``; batched only).
        aux_update: ``"joint"`` steps the optimiser once on the sum of the RL and auxiliary
            losses; ``"separate"`` (batched only) takes one step on the RL loss and another,
            with an optimiser of its own, on the auxiliary losses, as the paper's workers
            applied the auxiliary gradients as updates of their own (appendix: "about twice
            as many gradient updates"). Agents without auxiliary losses are unaffected.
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
        max_nonfinite_updates: updates in a row with a NaN/inf loss term or gradient that are
            skipped before training stops (with a checkpoint of the last finite parameters).
        max_worker_restarts: how many times a run replaces dead collector or A3C worker
            processes (re-seeding their envs) before it stops with a checkpoint.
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
    envs_per_worker: int = 8
    collector: Literal["sync", "async"] = "sync"
    aux_update: Literal["joint", "separate"] = "joint"
    loss: dict[str, Any] = field(default_factory=dict)
    seed: int = 0
    curve_window: int = 12_500
    checkpoint_every: int = 25_000
    log_every: int = 10
    progress: bool = True
    logger: Literal["", "csv", "tensorboard", "wandb", "mlflow"] = "csv"
    logger_options: dict[str, Any] = field(default_factory=dict)
    device: str = "cpu"
    max_nonfinite_updates: int = 10
    max_worker_restarts: int = 3

    def __post_init__(self) -> None:
        if isinstance(self.maze, dict):
            self.maze = MazeSpec(**self.maze)
        if isinstance(self.agent, dict):
            self.agent = AgentSpec(**self.agent)
        _check_types(self)
        _check_ranges(self)
        _check_loss(self.loss)
        _check_names(self)

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> TrainConfig:
        """From a plain mapping (e.g. a resolved Hydra config); unknown keys fail with the valid ones."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = set(values) - names
        if unknown:
            raise ValueError(f"unknown training option(s) {sorted(unknown)}; valid: {sorted(names)}")
        return cls(**values)

    def env_kwargs(self) -> dict[str, Any]:
        """The maze's ``make_env`` options and what the agent's inputs need (the RGBD agent's depth image)."""
        from navrl.models.agents import agent_config

        return {**self.maze.kwargs(), **agent_config(self.agent.name, **self.agent.options).env_options}

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def _where(name: str) -> str:
    """Where a field is set in the ``navrl/conf`` tree, for error messages."""
    special = {"trainer": "trainer.name", "logger": "logger.kind", "logger_options": "logger.options"}
    top = {"maze", "agent", "loss", "seed", "curve_window", "progress"}
    return special.get(name, name if name in top else f"trainer.{name}")


def _check_types(cfg: Any, where: Callable[[str], str] = _where) -> None:
    """Each field of a dataclass against its annotation: a string where a number belongs fails here, naming the key."""
    hints = typing.get_type_hints(type(cfg))
    for f in dataclasses.fields(cfg):
        value, hint = getattr(cfg, f.name), hints[f.name]
        if not _is_instance(value, hint):
            expected = _describe(hint)
            raise ValueError(f"{where(f.name)} must be {expected}, got {value!r} ({type(value).__name__})")


def _is_instance(value: Any, hint: Any) -> bool:
    origin = typing.get_origin(hint)
    if origin is Literal:
        return value in typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        return any(_is_instance(value, h) for h in typing.get_args(hint))
    if hint is type(None):
        return value is None
    if hint is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if origin is not None:
        return isinstance(value, origin)
    return isinstance(value, hint)


def _describe(hint: Any) -> str:
    origin = typing.get_origin(hint)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in typing.get_args(hint))
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_describe(h) for h in typing.get_args(hint))
    if hint is type(None):
        return "null"
    names = {int: "an integer", float: "a number", bool: "true or false", str: "a string", dict: "a mapping"}
    return names.get(origin or hint, getattr(hint, "__name__", str(hint)))


def _check_ranges(cfg: TrainConfig) -> None:
    def positive(name: str, allow_zero: bool = False) -> None:
        value = getattr(cfg, name)
        ok = math.isfinite(value) and (value >= 0 if allow_zero else value > 0)
        if not ok:
            bound = "non-negative" if allow_zero else "positive"
            raise ValueError(f"{_where(name)} must be a finite {bound} number, got {value!r}")

    for name in ("total_steps", "chunk_len", "lr", "rmsprop_eps", "max_grad_norm", "envs_per_worker",
                 "curve_window", "checkpoint_every", "log_every", "max_nonfinite_updates"):
        positive(name)
    for name in ("seed", "max_worker_restarts"):
        positive(name, allow_zero=True)
    if not 0.0 <= cfg.rmsprop_alpha < 1.0:
        raise ValueError(f"trainer.rmsprop_alpha must lie in [0, 1), got {cfg.rmsprop_alpha!r}")
    if cfg.num_workers is not None and cfg.num_workers < 1:
        raise ValueError(f"trainer.num_workers must be at least 1 (or null for the CPU count), got {cfg.num_workers}")
    if cfg.device != "auto":
        try:
            torch.device(cfg.device)
        except (RuntimeError, TypeError) as err:
            raise ValueError(f"trainer.device {cfg.device!r} is not a torch device; use cpu, cuda, cuda:N or auto") from err
    if cfg.trainer == "a3c" and cfg.device not in ("cpu", "auto"):
        raise ValueError(f"device={cfg.device!r} is for trainer=batched; a3c's Hogwild workers share CPU memory")
    if cfg.aux_update == "separate" and cfg.trainer == "a3c":
        raise ValueError("trainer.aux_update=separate is for trainer=batched; a3c's workers take one joint step")
    if cfg.optimizer == "adam" and cfg.trainer == "a3c":
        raise ValueError("optimizer=adam is for trainer=batched; a3c shares RMSProp statistics across workers")


def _check_loss(loss: dict[str, Any]) -> None:
    """``loss`` keys against ``make_loss``'s keywords; weights non-negative, gamma in [0, 1]."""
    from navrl.objectives import make_loss

    params = inspect.signature(make_loss).parameters
    valid = [n for n, p in params.items() if p.kind is inspect.Parameter.KEYWORD_ONLY and n != "seed"]
    unknown = sorted(set(loss) - set(valid))
    if unknown:
        raise ValueError(f"unknown loss option(s) {unknown}; valid: {valid}")
    for name, value in loss.items():
        default = params[name].default
        if isinstance(default, (int, float)) and not isinstance(default, bool):
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
                raise ValueError(f"loss.{name} must be a finite number, got {value!r}")
            if value < 0:
                raise ValueError(f"loss.{name} must be non-negative, got {value!r}")
    if not 0.0 <= loss.get("gamma", 0.99) <= 1.0:
        raise ValueError(f"loss.gamma must lie in [0, 1], got {loss['gamma']!r}")
    if loss.get("truncation", "cut") not in ("cut", "bootstrap"):
        raise ValueError(f"loss.truncation must be 'cut' or 'bootstrap', got {loss['truncation']!r}")


def _check_names(cfg: TrainConfig) -> None:
    """The agent and the maze exist (before any process starts or env is built)."""
    from pathlib import Path

    from navrl.envs import maze_names
    from navrl.envs.maze_env import MazeConfig
    from navrl.models.agents import agent_config

    # Unknown name or option: ValueError listing the valid ones; then each option's type.
    _check_types(agent_config(cfg.agent.name, **cfg.agent.options), lambda k: f"agent.options.{k}")
    name = cfg.maze.name
    if name not in maze_names() and not Path(name).is_file():
        raise ValueError(f"unknown maze {name!r}: use one of {', '.join(maze_names())} or the path of a layout file")
    env_options = {k: v for k, v in cfg.maze.kwargs().items() if k not in ("size", "layout_seed")}
    unknown = set(env_options) - {f.name for f in dataclasses.fields(MazeConfig)}
    if unknown:
        raise ValueError(f"unknown maze.options {sorted(unknown)}; valid: size, layout_seed (procedural) and "
                         f"{', '.join(f.name for f in dataclasses.fields(MazeConfig))}")
    try:
        maze = MazeConfig(**env_options)  # its own range checks
    except (TypeError, ValueError) as err:
        raise ValueError(f"maze.options: {err}") from err
    _check_types(maze, lambda k: f"maze.options.{k}")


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
