"""Training: the paper's asynchronous A3C and a synchronous batched trainer (SPEC section 4).

``train(cfg, run_dir)`` runs the configured trainer and returns the run's
summary (``auc``, ``final_score``, ``agent_steps``, ``wall_s``, ...).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from navrl.train.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from navrl.train.config import AgentSpec, MazeSpec, TrainConfig, compose, from_conf
from navrl.train.curve import LearningCurve, write_summary
from navrl.train.optim import SharedRMSprop, annealed_lr


def train(cfg: TrainConfig, run_dir: str | Path) -> dict[str, Any]:
    """Trains with ``cfg.trainer`` (``"batched"`` or ``"a3c"``); resumes from ``run_dir`` if it holds a checkpoint."""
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
    "SharedRMSprop",
    "TrainConfig",
    "annealed_lr",
    "compose",
    "from_conf",
    "load_checkpoint",
    "save_checkpoint",
    "train",
    "write_summary",
]
