"""A run directory and the pieces both trainers share (SPEC sections 4 and 8).

:class:`Run` owns what a run leaves on disk — ``curve.csv`` (its header from the
first step), ``summary.json``, ``curve.png``, ``checkpoints/last.pt``, the TorchRL
logger's scalars — and the counters; it
resumes from the last checkpoint when there is one. :func:`make_train_env` builds
the training env of one process (the maze worlds, the agent's ``InitTracker`` and
recurrent-state primers, and a ``RewardSum`` for episode returns); it is a
module-level function so collectors can pickle it into their worker processes.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import sys
import time
from pathlib import Path
from typing import Any

import torch
from torchrl.envs import Compose, EnvBase, RewardSum, Transform, TransformedEnv
from torchrl.record.loggers import Logger, get_logger
from tqdm import tqdm

import navrl
from navrl.envs.registry import known_scores
from navrl.models import Agent, make_agent
from navrl.models.agents import agent_config, same_agent_fields
from navrl.train.atomic import atomic_write_text, remove_stale_temporaries
from navrl.train.checkpoint import (
    CheckpointError,
    checkpoint_path,
    load_checkpoint,
    save_checkpoint,
    set_rng_state,
    with_defaults,
)
from navrl.train.config import CONFIG_FILE, TrainConfig
from navrl.train.curve import CURVE_FILE, LearningCurve, summary_path, write_summary
from navrl.train.curve_plot import plot_curve
from navrl.train.deliveries import DeliveryStats
from navrl.train.guard import NonFiniteGuard
from navrl.train.signals import GracefulStop, TrainingInterrupted, prepare_worker_process

logger = logging.getLogger(__name__)

EPISODE_RETURN = "episode_reward"  # RewardSum's default out key


def make_train_env(maze: str, seed: int, env_kwargs: dict[str, Any], transform: Transform, *,
                   num_envs: int | None = None) -> EnvBase:
    """The training env of one process: ``make_env`` + the agent's transform + ``RewardSum``.

    With ``num_envs`` it is one :class:`~navrl.envs.batched.BatchedMazeEnv` of that many
    worlds (seeded in turn from ``seed``, as ``SerialEnv.set_seed`` would), so TorchRL's
    step machinery and the transforms run once per batched step. Training envs leave
    out the ``truth`` sub-dict unless ``env_kwargs`` asks for it: neither the loss nor
    the curve reads it.

    Args:
        maze: registered name or layout path.
        seed: the env's (first world's) seed.
        env_kwargs: ``make_env`` keywords.
        transform: ``agent.make_transform()`` (cloned here, so one instance serves many envs).
        num_envs: worlds stepped as one env; ``None`` for a single ``MazeEnv``.
    """
    base = navrl.make_env(maze, seed=seed, num_envs=num_envs, **{"truth": False, **env_kwargs})
    parts = transform.transforms if isinstance(transform, Compose) else [transform]
    return TransformedEnv(base, Compose(*[t.clone() for t in parts], RewardSum()))


def make_worker_env(maze: str, seed: int, env_kwargs: dict[str, Any], transform: Transform,
                    num_envs: int | None = None) -> EnvBase:
    """:func:`make_train_env` in a collector worker process (which first ignores SIGINT and binds its life to the trainer's)."""
    prepare_worker_process()
    return make_train_env(maze, seed, env_kwargs, transform, num_envs=num_envs)


#: Settings a resumed run must share with the run it continues (the curve and the weights depend on them).
RESUME_KEYS = ("maze", "agent", "trainer", "optimizer", "aux_update", "curve_window")


def _resolved(key: str, value: Any) -> Any:
    """A setting as it takes effect: an agent's full config, a maze without its ``null`` (default) options."""
    try:
        if key == "agent":
            return same_agent_fields(dataclasses.asdict(agent_config(value["name"], **(value.get("options") or {}))))
        if key == "maze":
            return {"name": value["name"], "options": {k: v for k, v in (value.get("options") or {}).items()
                                                       if v is not None}}
    except (TypeError, ValueError, KeyError):  # not a readable setting: compare as written
        pass
    return value


def env_seed(seed: int, stream: int, index: int) -> int:
    """Seed of env ``index`` in the ``stream``-th (re)start of a run seeded ``seed``."""
    return seed * 1_000_003 + stream * 10_007 + index


def build_agent(cfg: TrainConfig) -> tuple[Agent, int]:
    """The agent sized for the configured env, and the env's action repeat."""
    probe = navrl.make_env(cfg.maze.name, seed=0, **cfg.env_kwargs())
    try:
        agent = make_agent(cfg.agent.name, probe, **cfg.agent.options)
        return agent, probe.config.action_repeat
    finally:
        probe.close()


def resolve_workers(n: int | None) -> int:
    """``None`` -> the CPU count."""
    return max(1, os.cpu_count() or 1) if n is None else int(n)


class Run:
    """The run directory, counters, curve, logger and checkpoints of one training run.

    Args:
        run_dir: where everything goes; resumed from ``checkpoints/last.pt`` if present.
        cfg: the configuration (written to ``train_config.json``).
        agent: the (learner's or shared) agent.
        optimizer: its optimiser.
        action_repeat: env steps per agent step, for the curve.
        trainer: the trainer's name, stored in checkpoints.
    """

    def __init__(self, run_dir: str | Path, cfg: TrainConfig, agent: Agent, optimizer: torch.optim.Optimizer,
                 *, action_repeat: int, trainer: str) -> None:
        self.dir = Path(run_dir)
        self.cfg, self.agent, self.optimizer, self.trainer = cfg, agent, optimizer, trainer
        self.curve = LearningCurve(self.dir / CURVE_FILE, window=cfg.curve_window, action_repeat=action_repeat)
        self.agent_steps = 0
        self.updates = 0
        self.episodes = 0
        self.stream = 0  # how many times this run's envs were (re)started: resumes and worker restarts; seeds them
        self.worker_restarts = 0
        self.deliveries = DeliveryStats()  # the batched trainer's chunks and policy lag
        self.guard = NonFiniteGuard(cfg.max_nonfinite_updates)
        self.stop = GracefulStop()
        self.wall_s = 0.0
        self._last_checkpoint = 0
        self.resumed = self._maybe_resume()
        # Written before any worker starts: an unwritable run directory fails here, with the fix.
        atomic_write_text(self.dir / CONFIG_FILE, json.dumps(cfg.to_dict(), indent=2, default=str) + "\n")
        self.curve.start()
        self.last_return: float | None = None  # of the last finished episode, for the progress bar
        self.logger = self._make_logger()
        self._t0 = time.monotonic()
        self._bar = tqdm(total=cfg.total_steps, initial=min(self.agent_steps, cfg.total_steps), unit="step",
                         desc=f"{trainer} {cfg.agent.name}@{cfg.maze.name}", disable=not cfg.progress,
                         dynamic_ncols=True, file=sys.stderr, smoothing=0.1)

    # ------------------------------------------------------------ resume
    def _maybe_resume(self) -> bool:
        path = checkpoint_path(self.dir)
        remove_stale_temporaries(path.parent)  # a write that a kill interrupted; last.pt is intact
        if not path.exists():
            self._refuse_finished_without_checkpoint(path)
            self.curve.restart()  # rows of a run cut before its first checkpoint belong to no run now
            return False
        payload = load_checkpoint(path, agent=self.agent)
        self._check_same_run(path, payload["extra"].get("config"))
        self.agent.load_state_dict(payload["model"])
        try:
            self.optimizer.load_state_dict(payload["optimizer"])
        except (ValueError, KeyError) as err:
            raise CheckpointError(f"{path}: the optimiser state does not fit trainer.optimizer="
                                  f"{self.cfg.optimizer} ({err}); resume with the optimiser the run used") from err
        c = payload["counters"]
        self.agent_steps, self.updates, self.episodes = c["agent_steps"], c["updates"], c["episodes"]
        self.stream = c.get("stream", 0) + 1
        self.worker_restarts = c.get("worker_restarts", 0)
        self.guard.skipped = c.get("skipped_updates", 0)
        self.deliveries = DeliveryStats.from_counters(c)
        self.wall_s = float(payload["extra"].get("wall_s", 0.0))
        self._last_checkpoint = self.agent_steps
        self.curve.load_state_dict(payload["curve"])
        set_rng_state(payload["rng"])
        logger.info("resumed %s at %d agent steps (%d updates)", path, self.agent_steps, self.updates)
        return True

    def _refuse_finished_without_checkpoint(self, path: Path) -> None:
        """A ``summary.json`` without ``last.pt`` is a finished run (a clone of its results, or a
        deleted checkpoint): training it again would start over and overwrite its curve and summary."""
        summary = summary_path(self.dir)
        if summary.exists():
            raise CheckpointError(
                f"{self.dir} holds a finished run ({summary.name}) but no checkpoint ({path}), so it cannot be "
                f"resumed or extended, and training here would start over on top of its curve.csv and "
                f"summary.json: train in a new run directory, restore {path.name} to {path.parent}, or move the "
                f"old run's files away to start this one afresh")

    def _check_same_run(self, path: Path, saved: dict[str, Any] | None) -> None:
        if not saved:
            return
        now = json.loads(json.dumps(self.cfg.to_dict(), default=str))
        saved = with_defaults(saved, TrainConfig)  # settings added since the run was saved read as defaults
        differ = [k for k in RESUME_KEYS if _resolved(k, saved.get(k)) != _resolved(k, now.get(k))]
        if differ:
            detail = "; ".join(f"{k}: {saved.get(k)!r} in the run, {now.get(k)!r} now" for k in differ)
            raise CheckpointError(f"{path} belongs to another run ({detail}); resume with the run's settings "
                                  f"(its train_config.json) or train in a new run directory")
        changed = sorted(k for k in now if k not in RESUME_KEYS + ("total_steps", "progress")
                         and saved.get(k) != now.get(k))
        if changed:
            logger.warning("resuming %s with changed settings: %s", self.dir,
                           ", ".join(f"{k}={saved.get(k)!r}->{now[k]!r}" for k in changed))

    @property
    def done(self) -> bool:
        return self.agent_steps >= self.cfg.total_steps

    def _make_logger(self) -> Logger | None:
        kind = self.cfg.logger
        if not kind:
            return None
        options = dict(self.cfg.logger_options)
        if kind in ("csv", "tensorboard"):
            options.setdefault("log_dir", str(self.dir / "logs"))
        try:
            return get_logger(kind, logger_name=str(self.dir / "logs"), experiment_name="train", **options)
        except ImportError as err:  # the logger's package is an optional extra
            raise RuntimeError(f"logger={kind} needs a package this environment lacks ({err}); "
                               f"pip install 'navrl[{kind}]', or use logger=csv") from err

    # ------------------------------------------------------------ recording
    def add_episode(self, agent_step: int, episode_return: float) -> None:
        self.curve.add_episode(agent_step, episode_return)
        self.episodes += 1
        self.last_return = float(episode_return)

    def advance(self, steps: int) -> None:
        """Counts ``steps`` more agent steps (all envs together)."""
        self.agent_steps += steps
        self.curve.advance(self.agent_steps)
        self._bar.update(max(0, min(steps, self.cfg.total_steps - self._bar.n)))

    def log(self, scalars: dict[str, float]) -> None:
        """Writes scalars (every loss term and diagnostic) to the logger, at the current agent step."""
        elapsed = self.elapsed
        scalars = {**scalars, "agent_steps_per_s": self.agent_steps / max(elapsed, 1e-9),
                   "episodes": float(self.episodes), "skipped_updates": float(self.guard.skipped),
                   "worker_restarts": float(self.worker_restarts)}
        if self.logger is not None:
            for name, value in scalars.items():
                self.logger.log_scalar(name, float(value), step=self.agent_steps)
        if self.last_return is not None:  # nothing to show before the first episode ends
            self._bar.set_postfix(last_episode=f"{self.last_return:.1f}", refresh=False)

    @property
    def elapsed(self) -> float:
        return self.wall_s + time.monotonic() - self._t0

    def maybe_checkpoint(self, *, force: bool = False) -> None:
        if force or self.agent_steps - self._last_checkpoint >= self.cfg.checkpoint_every:
            self.checkpoint()

    def checkpoint(self) -> Path:
        self._last_checkpoint = self.agent_steps
        counters = {"agent_steps": self.agent_steps, "updates": self.updates, "episodes": self.episodes,
                    "stream": self.stream, "worker_restarts": self.worker_restarts,
                    "skipped_updates": self.guard.skipped, **self.deliveries.counters()}
        config = json.loads(json.dumps(self.cfg.to_dict(), default=str))
        return save_checkpoint(checkpoint_path(self.dir), agent=self.agent, optimizer=self.optimizer,
                               counters=counters, curve=self.curve.state_dict(),
                               extra={"trainer": self.trainer, "wall_s": self.elapsed, "config": config})

    def interrupted(self) -> TrainingInterrupted:
        """After a SIGTERM/SIGINT: a checkpoint, and the exception that ends the run (raise it)."""
        path = self.checkpoint()
        self._bar.close()
        error = TrainingInterrupted(self.stop.signum or 15, self.agent_steps, path)
        logger.warning("%s", error)
        return error

    def worker_died(self, error: BaseException) -> bool:
        """A worker process died: ``True`` to restart it (re-seeded), or checkpoint and ``False`` to stop.

        Counts restarts against ``max_worker_restarts``; a stop that a signal asked
        for is no death to restart (Slurm's SIGTERM reaches the workers too).
        """
        if self.stop.requested:
            return False
        if self.worker_restarts >= self.cfg.max_worker_restarts:
            self.checkpoint()
            logger.error("a worker died again (%s) after %d restarts; stopping with a checkpoint at %d agent steps",
                         error, self.worker_restarts, self.agent_steps)
            return False
        self.worker_restarts += 1
        self.stream += 1
        logger.warning("a worker died (%s); restarting with re-seeded envs (%d of %d restarts)",
                       error, self.worker_restarts, self.cfg.max_worker_restarts)
        return True

    def finish(self) -> dict[str, Any]:
        """Final checkpoint (before the partial last window is closed, so a resume continues it) and summary."""
        self.checkpoint()
        self.curve.finish(self.agent_steps)
        self._bar.close()
        if self.logger is not None and hasattr(self.logger, "experiment") and hasattr(self.logger.experiment, "save"):
            self.logger.experiment.save()
        random_score, scripted_score = known_scores(self.cfg.maze.name)
        summary = write_summary(summary_path(self.dir), self.curve, agent_steps=self.agent_steps,
                                wall_s=self.elapsed, trainer=self.trainer, agent=self.cfg.agent.name,
                                maze=self.cfg.maze.name, updates=self.updates, episodes=self.episodes,
                                skipped_updates=self.guard.skipped, worker_restarts=self.worker_restarts,
                                random_score=random_score, scripted_score=scripted_score,
                                **(self.deliveries.summary() if self.trainer == "batched" else {}))
        plot_curve(self.curve.points, self.dir / "curve.png", window=self.curve.window,
                   title=f"{self.cfg.agent.name} on {self.cfg.maze.name} ({self.trainer}, seed {self.cfg.seed})",
                   random_score=random_score, scripted_score=scripted_score)
        if "note" in summary:
            logger.warning("%s", summary["note"])
        logger.info("finished: %s", summary)
        return summary


def record_episodes(run: Run, data: Any, steps_before: int) -> None:
    """Adds the episodes that end in a ``[rows, T]`` chunk to the curve.

    Step ``t`` of the chunk (all rows together) ends at agent step
    ``steps_before + rows * (t + 1)``.
    """
    done = data.get(("next", "done")).squeeze(-1)
    if not done.any():
        return
    rows = done.shape[0]
    returns = data.get(("next", EPISODE_RETURN)).squeeze(-1)
    for r, t in done.nonzero().tolist():
        run.add_episode(steps_before + rows * (t + 1), float(returns[r, t]))


def loss_scalars(losses: Any) -> dict[str, float]:
    """Every scalar entry of a loss output (``loss_*`` terms and diagnostics)."""
    return {k: float(v.detach()) for k, v in losses.items() if v.numel() == 1}

