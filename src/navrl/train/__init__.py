"""Training: the paper's asynchronous A3C and a synchronous batched trainer (SPEC section 4).

``train(cfg, run_dir)`` runs the configured trainer and returns the run's
summary (``auc``, ``final_score``, ``agent_steps``, ``wall_s``, ...).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from navrl.train.atomic import RunDirError
from navrl.train.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from navrl.train.config import AgentSpec, MazeSpec, TrainConfig, compose, from_conf
from navrl.train.curve import LearningCurve, write_summary
from navrl.train.guard import NonFiniteLossError
from navrl.train.optim import SharedRMSprop, annealed_lr
from navrl.train.signals import TrainingInterrupted, WorkerFailure


def train(cfg: TrainConfig, run_dir: str | Path) -> dict[str, Any]:
    """Trains with ``cfg.trainer`` (``"batched"`` or ``"a3c"``); resumes from ``run_dir`` if it holds a checkpoint.

    Raises:
        TrainingInterrupted: SIGTERM/SIGINT; a checkpoint was written (exit status 128 + signal).
        NonFiniteLossError: ``max_nonfinite_updates`` NaN/inf updates in a row; checkpoint written.
        WorkerFailure: workers died more than ``max_worker_restarts`` times; checkpoint written.
        RunDirError: the run directory cannot be written; the previous checkpoint is kept.
        CheckpointError: the run directory's checkpoint is corrupt or belongs to another run.
    """
    if cfg.trainer == "a3c":
        from navrl.train.a3c import train_a3c

        return train_a3c(cfg, run_dir)
    from navrl.train.batched import train_batched

    return train_batched(cfg, run_dir)


__all__ = [
    "AgentSpec",
    "CheckpointError",
    "LearningCurve",
    "MazeSpec",
    "NonFiniteLossError",
    "RunDirError",
    "SharedRMSprop",
    "TrainConfig",
    "TrainingInterrupted",
    "WorkerFailure",
    "annealed_lr",
    "compose",
    "from_conf",
    "load_checkpoint",
    "save_checkpoint",
    "train",
    "write_summary",
]
