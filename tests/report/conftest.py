"""Synthetic run directories with known curves, in the format ``navrl-train`` writes (SPEC section 8)."""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import pytest

from navrl.train.curve import CURVE_COLUMNS


def write_run(path: Path, *, agent: str = "nav_a3c_d2", maze: str = "tiny",
              curve: Sequence[tuple[int, float]] = ((100, 1.0), (200, 2.0)), window: int = 100,
              total_steps: int | None = None, finished: bool = True, auc: float | None = None,
              final_score: float | None = None, reward_clip: bool = False, lr: float = 2e-4,
              loss: dict[str, Any] | None = None, evaluation: dict[str, Any] | None = None,
              failed: str | None = None, maze_options: dict[str, Any] | None = None) -> Path:
    """A run directory: ``train_config.json``, ``curve.csv`` (one episode per window unless the mean is nan),
    ``summary.json`` when ``finished`` (AUC and score as given, default the plain mean and the last point),
    ``eval.json`` and ``failed.json`` when given."""
    path.mkdir(parents=True, exist_ok=True)
    end = curve[-1][0] if curve else 0
    total_steps = end if total_steps is None else total_steps
    config = {
        "maze": {"name": maze, "options": maze_options or {"width": 32, "height": 32}},
        "agent": {"name": agent, "options": {"lstm1_size": 64, "reward_clip": reward_clip}},
        "trainer": "a3c", "total_steps": total_steps, "chunk_len": 50, "lr": lr, "seed": 0,
        "loss": loss or {"entropy_coeff": 5e-4, "beta_d1": 3.33, "beta_d2": 1.0, "beta_l": 1.0, "beta_r": 1.0},
        "curve_window": window,
    }
    (path / "train_config.json").write_text(json.dumps(config))
    lines = [",".join(CURVE_COLUMNS)]
    for steps, mean in curve:
        episodes = 0 if mean != mean else 1
        lines.append(f"{steps},{4 * steps},{episodes},{mean:.6g}")
    (path / "curve.csv").write_text("\n".join(lines) + "\n")
    if finished:
        means = [m for _, m in curve if m == m]
        summary = {"auc": auc if auc is not None else sum(means) / len(means),
                   "final_score": final_score if final_score is not None else means[-1],
                   "agent_steps": end, "env_steps": 4 * end, "wall_s": 1.0, "windows": len(curve),
                   "window_agent_steps": window, "trainer": "a3c", "agent": agent, "maze": maze}
        (path / "summary.json").write_text(json.dumps(summary))
    if evaluation is not None:
        (path / "eval.json").write_text(json.dumps(evaluation))
    if failed is not None:
        (path / "failed.json").write_text(json.dumps({"error": failed, "traceback": "", "overrides": []}))
    return path


@pytest.fixture
def make_run() -> Callable[..., Path]:
    """``make_run(path, **options)``: see :func:`write_run`."""
    return write_run
