"""One trial of a hyperparameter sweep (SPEC section 5; docs/sweeps.md).

``navrl-train -m sweep=random64`` runs each trial through :func:`run_trial`, which
adds to a plain training run what a sweep of 64 needs:

- **Continuation.** A trial whose run directory already holds a finished run of
  the same configuration returns that run's AUC without training again; an
  unfinished one resumes from its checkpoint (``navrl.train`` does that). Rerunning
  a sweep with the same ``hydra.sweep.dir`` therefore continues it: the seeded
  random sampler draws the same samples in the same order, so trial ``k`` meets
  its own run directory ``<sweep dir>/k`` again.
- **Failures.** A trial that raises writes ``failed.json`` (error and traceback)
  into its run directory and raises on, so that Hydra's launcher records the job
  as failed and the Optuna sweeper marks the trial ``FAIL`` and goes on with the
  others (``max_failure_rate: 1.0`` in ``conf/sweep/random64.yaml``).

It also holds the OmegaConf resolvers the launcher configs use to size parallel
trials (``conf/launcher/``), registered by :func:`register_resolvers`, and the
Hydra callback that writes ``<sweep dir>/trials.csv`` when a sweep ends
(:class:`TrialsSummary`).
"""

from __future__ import annotations

import json
import logging
import math
import multiprocessing
import os
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig, OmegaConf

from navrl.report.runs import CONFIG_FILE, FAILED_FILE, SUMMARY_FILE
from navrl.train import TrainConfig, from_conf, train

logger = logging.getLogger(__name__)

TRIALS_FILE = "trials.csv"

#: Options a continued trial may change without it becoming another trial: a larger
#: budget trains the finished trials further; the others do not affect learning.
CONTINUABLE_OPTIONS = frozenset({"total_steps", "progress", "log_every", "checkpoint_every", "logger",
                                 "logger_options", "max_worker_restarts"})


class TrialMismatchError(RuntimeError):
    """The trial's run directory holds a run of another configuration."""


# ---------------------------------------------------------------- resolvers
def available_cores() -> int:
    """CPU cores this process may use (its affinity mask where the OS has one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # macOS, Windows
        return max(1, os.cpu_count() or 1)


def parallel_trials(num_workers: int | None, cores: int | None = None) -> int:
    """How many trials run at once on one machine without oversubscribing its cores.

    Each trial runs ``num_workers`` busy processes (A3C workers, or the batched
    trainer's collectors, whose learner waits while they collect); ``None`` means
    one per core, i.e. the whole machine.

    Args:
        num_workers: ``trainer.num_workers`` (``None`` = the CPU count).
        cores: the machine's cores; default :func:`available_cores`.

    Returns:
        ``max(1, cores // num_workers)``.
    """
    cores = available_cores() if cores is None else int(cores)
    per_trial = cores if num_workers is None else int(num_workers)
    if per_trial <= 0:
        raise ValueError(f"trainer.num_workers must be positive or null, got {num_workers}")
    return max(1, cores // per_trial)


def trial_cpus(num_workers: int | None) -> int:
    """CPUs one trial asks a cluster scheduler for: ``trainer.num_workers``, which must be set.

    On a cluster node the CPU count is the node's, not the allocation's, so the
    default ``null`` (one worker per core) cannot size a job.
    """
    if num_workers is None:
        raise ValueError("launcher=submitit_slurm needs trainer.num_workers set (the CPUs each trial "
                         "asks Slurm for), e.g. trainer.num_workers=16")
    return int(num_workers)


RESOLVERS: dict[str, Callable[..., Any]] = {
    "navrl.parallel_trials": parallel_trials,
    "navrl.trial_cpus": trial_cpus,
}


def register_resolvers() -> None:
    """Registers the ``navrl.*`` OmegaConf resolvers of ``conf/launcher/`` (idempotent)."""
    for name, fn in RESOLVERS.items():
        if not OmegaConf.has_resolver(name):
            OmegaConf.register_new_resolver(name, fn)


# ---------------------------------------------------------------- trials
def spawn_from_loky_worker() -> None:
    """Lets a trial inside a joblib (loky) worker start its own worker processes.

    A loky worker's default start method is ``"loky"``, which a spawned child
    cannot set up (``ValueError: cannot find context for 'loky'``): the A3C
    workers and the collector processes of a trial died at birth under
    ``launcher=joblib``. Spawn is what loky does underneath; only the loky
    worker's own default changes, never the launcher's.
    """
    if multiprocessing.get_start_method(allow_none=True) == "loky":
        multiprocessing.set_start_method("spawn", force=True)


def _plain(cfg: TrainConfig) -> dict[str, Any]:
    """``cfg`` as ``train_config.json`` stores it (JSON types)."""
    return json.loads(json.dumps(cfg.to_dict(), default=str))


def _read_json(path: Path) -> dict[str, Any] | None:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def finished_summary(run_dir: str | Path, cfg: TrainConfig) -> dict[str, Any] | None:
    """The summary of a finished run of ``cfg`` in ``run_dir``, or ``None`` if it is still to (re)train.

    Raises:
        TrialMismatchError: ``run_dir`` holds a run whose ``train_config.json``
            differs from ``cfg`` in more than :data:`CONTINUABLE_OPTIONS`.
    """
    run_dir = Path(run_dir)
    stored = _read_json(run_dir / CONFIG_FILE)
    if stored is None:
        return None
    current = _plain(cfg)
    differ = sorted(k for k in set(stored) | set(current)
                    if k not in CONTINUABLE_OPTIONS and stored.get(k) != current.get(k))
    if differ:
        raise TrialMismatchError(
            f"{run_dir} holds a run with other values of {differ}: this is not the same sweep. "
            "Continue a sweep with the overrides it was started with (a trial's .hydra/overrides.yaml), "
            "or start a new one in a fresh hydra.sweep.dir")
    summary = _read_json(run_dir / SUMMARY_FILE)
    if summary is None or summary.get("auc") is None or int(summary.get("agent_steps", 0)) < cfg.total_steps:
        return None
    return summary


def record_failure(run_dir: str | Path, err: BaseException, *, overrides: list[str] | None = None,
                   values: dict[str, Any] | None = None) -> Path:
    """Writes ``failed.json`` into ``run_dir``: error type and message, traceback, time, overrides, and the
    trial's ``maze`` and ``agent`` (from ``values``), so that a trial that died before ``train_config.json``
    is still reported (``navrl.report``)."""
    path = Path(run_dir) / FAILED_FILE
    path.parent.mkdir(parents=True, exist_ok=True)
    record = {
        "error": f"{type(err).__name__}: {err}",
        "traceback": "".join(traceback.format_exception(err)),
        "time": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "overrides": list(overrides or []),
        **{k: (values or {}).get(k) for k in ("maze", "agent") if isinstance((values or {}).get(k), dict)},
    }
    path.write_text(json.dumps(record, indent=2) + "\n")
    return path


def run_trial(values: dict[str, Any], run_dir: str | Path, *, overrides: list[str] | None = None,
              train_fn: Callable[[TrainConfig, str | Path], dict[str, Any]] = train) -> float:
    """Runs (or continues, or skips) one sweep trial and returns its AUC.

    Args:
        values: the resolved ``navrl/conf`` tree of the trial (``from_conf`` input).
        run_dir: the trial's run directory (``<hydra.sweep.dir>/<job num>``).
        overrides: the trial's command-line overrides, stored with a failure.
        train_fn: the trainer (``navrl.train.train``; a test may pass a stand-in).

    Returns:
        The run's AUC.

    Raises:
        TrialMismatchError: the run directory holds another configuration's run
            (nothing is written: that run is not this trial's).
        Exception: whatever training raised, after ``failed.json`` is written; a
            run in which no episode finished raises ``RuntimeError`` (it has no AUC).
    """
    run_dir = Path(run_dir)
    spawn_from_loky_worker()
    try:
        cfg = from_conf(values)
    except Exception as err:
        record_failure(run_dir, err, overrides=overrides, values=values)
        raise
    done = finished_summary(run_dir, cfg)
    if done is not None:
        logger.info("trial %s finished before (AUC %.4g at %d agent steps): not trained again",
                    run_dir, done["auc"], done["agent_steps"])
        (run_dir / FAILED_FILE).unlink(missing_ok=True)
        return float(done["auc"])
    try:
        summary = train_fn(cfg, run_dir)
        auc = summary.get("auc")
        if auc is None or math.isnan(float(auc)):
            raise RuntimeError(f"no episode finished in {summary.get('agent_steps')} agent steps, so the run "
                               "has no AUC; raise trainer.total_steps above one episode")
    except Exception as err:
        path = record_failure(run_dir, err, overrides=overrides, values=values)
        logger.error("trial %s failed (%s: %s); recorded in %s", run_dir, type(err).__name__, err, path)
        raise
    (run_dir / FAILED_FILE).unlink(missing_ok=True)
    return float(auc)


# ---------------------------------------------------------------- the sweep's summary
class TrialsSummary(Callback):
    """Hydra callback (``conf/sweep/random64.yaml``): ``trials.csv`` in the sweep directory when the sweep ends.

    One row per trial (``navrl.report.tables.RUN_COLUMNS``: status, AUC, final
    score, the sampled hyperparameters, the error of a failed one), ranked by AUC,
    and a log line with the mean AUC of the top 5. ``navrl-report <sweep dir>``
    makes the figures and tables.
    """

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        from navrl.report import NoRunsError, group_runs, load_runs
        from navrl.report.tables import RUN_COLUMNS, run_rows, write_csv

        sweep_dir = Path(str(config.hydra.sweep.dir))
        try:
            groups = group_runs(load_runs([sweep_dir]))
        except NoRunsError as err:
            logger.warning("no trials.csv: %s", err)
            return
        path = write_csv(sweep_dir / TRIALS_FILE, run_rows(groups), RUN_COLUMNS)
        for g in groups:
            logger.info("%s on %s: %d trials ranked, %d not (failed or no finished episode); mean AUC of the "
                        "top %d: %.4g", g.agent, g.maze, len(g.ranked), len(g.others), len(g.top()), g.mean_auc())
        logger.info("wrote %s; navrl-report %s makes the figures and tables", path, sweep_dir)
