"""Report figures: top-k learning curves (paper, Figure 3) and the sorted AUC of all replicas (appendix).

One figure per maze, one colour per agent (the same colour in every figure of a
report). Learning curves: the mean of the agent's top k runs by AUC, thick, and
those k curves, thin, against agent steps (alignment: :mod:`navrl.report.groups`).
Robustness: every ranked run's AUC, sorted from the highest down. Drawn on
matplotlib's Agg canvas (no pyplot, no display); each figure is written in every
format asked for (PNG and SVG by default).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from navrl.report.groups import TOP_K, Group
from navrl.report.names import paper_name

FORMATS = ("png", "svg")
DPI = 120
SIZE_IN = (7.0, 4.2)


def maze_slug(maze: str) -> str:
    """A file-name-safe form of a maze name or layout path."""
    stem = Path(maze).stem if ("/" in maze or maze.endswith(".txt")) else maze
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", stem)


def agent_colours(groups: Sequence[Group]) -> dict[str, str]:
    """One matplotlib colour per agent label, stable across the figures of a report."""
    agents = sorted({g.agent for g in groups})
    return {a: f"C{i % 10}" for i, a in enumerate(agents)}


def _save(fig: Figure, stem: Path, formats: Sequence[str]) -> list[Path]:
    FigureCanvasAgg(fig)
    stem.parent.mkdir(parents=True, exist_ok=True)
    paths = []
    for fmt in formats:
        path = stem.with_suffix(f".{fmt}")
        fig.savefig(path, dpi=DPI, bbox_inches="tight")
        paths.append(path)
    return paths


def _label(ax, title: str, xlabel: str, ylabel: str) -> None:
    """Title, axis labels, a light grid, and a legend when something is labelled."""
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="best", fontsize="small")


def learning_curves(groups: Sequence[Group], maze: str, *, k: int = TOP_K,
                    colours: dict[str, str] | None = None) -> Figure:
    """Figure 3 style: per agent on ``maze``, the mean of its top ``k`` curves and the curves themselves."""
    colours = colours or agent_colours(groups)
    fig = Figure(figsize=SIZE_IN)
    ax = fig.add_subplot()
    for g in (g for g in groups if g.maze == maze):
        top = g.top(k)
        if not top:
            continue
        colour = colours[g.agent]
        for run in top:
            ax.plot(run.agent_steps, run.mean_return, color=colour, lw=0.8, alpha=0.35)
        x, y = g.mean_curve(k)
        label = f"{paper_name(g.agent)} (top {len(top)} of {len(g.ranked)})"
        if len(x):
            ax.plot(x, y, color=colour, lw=2.2, label=label)
        else:  # the top curves do not overlap: no mean to draw, still a legend entry
            ax.plot([], [], color=colour, lw=2.2, label=label)
    _label(ax, f"{maze}: mean of the top {k} runs by AUC (thick) and those runs (thin)", "agent steps",
           "mean episode return")
    return fig


def auc_robustness(groups: Sequence[Group], maze: str, *, colours: dict[str, str] | None = None) -> Figure:
    """The AUC of every replica of each agent on ``maze``, sorted by decreasing value."""
    colours = colours or agent_colours(groups)
    fig = Figure(figsize=SIZE_IN)
    ax = fig.add_subplot()
    for g in (g for g in groups if g.maze == maze):
        if not g.ranked:
            continue
        aucs = [r.auc for r in g.ranked]  # already best first
        ax.plot(range(1, len(aucs) + 1), aucs, marker="o", ms=3, lw=1.2, color=colours[g.agent],
                label=f"{paper_name(g.agent)} ({len(aucs)} runs)")
    _label(ax, f"{maze}: AUC of every replica, sorted", "replica (sorted by AUC)", "AUC (mean return over the curve)")
    return fig


def save_figures(groups: Sequence[Group], out: str | Path, *, k: int = TOP_K,
                 formats: Sequence[str] = FORMATS, kinds: Sequence[str] = ("curves", "auc_sorted")) -> list[Path]:
    """Writes ``<kind>_<maze>`` for every maze in ``groups`` and kind asked for; returns the files.

    ``kinds``: ``curves`` (the learning curves) and ``auc_sorted`` (the sorted AUC of all replicas).
    """
    out = Path(out)
    colours = agent_colours(groups)
    draw = {"curves": lambda maze: learning_curves(groups, maze, k=k, colours=colours),
            "auc_sorted": lambda maze: auc_robustness(groups, maze, colours=colours)}
    written: list[Path] = []
    for maze in sorted({g.maze for g in groups}):
        for kind in kinds:
            written += _save(draw[kind](maze), out / f"{kind}_{maze_slug(maze)}", formats)
    return written
