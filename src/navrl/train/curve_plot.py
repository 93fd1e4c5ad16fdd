"""``curve.png``: one run's learning curve against the maze's random and scripted references.

Drawn on matplotlib's Agg canvas (no pyplot, no display) at the end of a run, from
the same points as ``curve.csv``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from navrl.train.curve import CurvePoint


def plot_curve(points: Sequence[CurvePoint], path: str | Path, *, title: str, window: int,
               random_score: float | None = None, scripted_score: float | None = None) -> Path:
    """Writes the curve (mean return per window against agent steps) with the reference lines; returns ``path``."""
    fig = Figure(figsize=(6.4, 3.8), dpi=110)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    shown = [p for p in points if p.episodes > 0 and not math.isnan(p.mean_return)]
    if shown:
        ax.plot([p.agent_steps for p in shown], [p.mean_return for p in shown], marker=".", label="this run")
    else:
        ax.text(0.5, 0.5, "no episode finished yet", ha="center", va="center", transform=ax.transAxes)
    if scripted_score is not None:
        ax.axhline(scripted_score, color="black", linestyle=":", label=f"scripted controller ({scripted_score:.1f})")
    if random_score is not None:
        ax.axhline(random_score, color="black", linestyle="--", label=f"uniform random ({random_score:.1f})")
    ax.set_title(title)
    ax.set_xlabel("agent steps")
    ax.set_ylabel(f"mean return per episode\n(windows of {window} agent steps)")
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path)
    return path
