"""Agent x maze groups of runs, their top-k by AUC and the mean top-k curve (paper, section 5; SPEC section 6).

"In each case we ran 64 experiments with randomly sampled hyper-parameters ...
The mean over the top 5 runs as well as the top 5 curves are plotted."

Curves of different lengths (runs in progress, other budgets, a partial last
window) are aligned on agent steps. The mean curve of the top k lives on the
union of their window ends, from the latest first point to the *shortest* of
them, each curve interpolated linearly between its own points there: every point
of the mean averages exactly k curves, and no curve is extended past its end.
With the same window and budget (a finished sweep) the grid is each run's own
window ends and nothing is interpolated.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from navrl.report.runs import RunRecord

logger = logging.getLogger(__name__)

#: The paper's summary of a sweep: the mean over its top 5 runs.
TOP_K = 5


@dataclass
class Group:
    """The runs of one agent on one maze.

    Attributes:
        maze: the maze name.
        agent: the agent label (``*`` for reward clipping).
        ranked: the runs with an AUC that did not fail, best AUC first.
        others: failed runs and runs without a finished episode (not ranked).
    """

    maze: str
    agent: str
    ranked: list[RunRecord] = field(default_factory=list)
    others: list[RunRecord] = field(default_factory=list)

    @property
    def runs(self) -> int:
        """Every run of the group, ranked or not."""
        return len(self.ranked) + len(self.others)

    def top(self, k: int = TOP_K) -> list[RunRecord]:
        """The ``k`` runs with the highest AUC (fewer when the group has fewer)."""
        return self.ranked[:k]

    @property
    def best(self) -> RunRecord | None:
        """The run with the highest AUC: the one the paper evaluates."""
        return self.ranked[0] if self.ranked else None

    @property
    def evaluated(self) -> RunRecord | None:
        """The highest-AUC run with an ``eval.json``: the one whose evaluation Table 1 shows.

        Usually :attr:`best`; a lower one when the best has no evaluation (a
        finished run's checkpoint is not kept in git, so it cannot be evaluated on
        another machine). ``None`` when no ranked run has one.
        """
        return next((r for r in self.ranked if r.evaluation is not None), None)

    def mean_auc(self, k: int = TOP_K) -> float:
        """Mean AUC of the top ``k``; nan without ranked runs."""
        top = self.top(k)
        return float(np.mean([r.auc for r in top])) if top else math.nan

    def mean_score(self, k: int = TOP_K) -> float:
        """Mean final score of the top ``k`` (the training curve's last window); nan without any."""
        scores = [r.final_score for r in self.top(k) if math.isfinite(r.final_score)]
        return float(np.mean(scores)) if scores else math.nan

    def mean_curve(self, k: int = TOP_K) -> tuple[np.ndarray, np.ndarray]:
        """``(agent_steps, mean_return)`` of the mean of the top ``k`` curves (module docstring)."""
        return mean_curve([(r.agent_steps, r.mean_return) for r in self.top(k)])


def mean_curve(curves: Iterable[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    """Pointwise mean of curves ``(x, y)`` over their common span of x (module docstring).

    Returns:
        Empty arrays when there is no curve or the curves do not overlap.
    """
    curves = [(np.asarray(x, float), np.asarray(y, float)) for x, y in curves if len(x)]
    if not curves:
        return np.zeros(0), np.zeros(0)
    lo = max(x[0] for x, _ in curves)
    hi = min(x[-1] for x, _ in curves)
    grid = np.unique(np.concatenate([x for x, _ in curves]))
    grid = grid[(grid >= lo) & (grid <= hi)]
    if grid.size == 0:
        return np.zeros(0), np.zeros(0)
    ys = np.stack([np.interp(grid, x, y) for x, y in curves])
    return grid, ys.mean(axis=0)


def group_runs(runs: Iterable[RunRecord]) -> list[Group]:
    """Runs grouped by (maze, agent), sorted by maze then agent; within a group best AUC first.

    A group that mixes maze options (image size, episode length, ...) is kept
    together, with a warning naming the options: its runs are not comparable.
    """
    groups: dict[tuple[str, str], Group] = {}
    for run in runs:
        group = groups.setdefault((run.maze, run.agent), Group(run.maze, run.agent))
        (group.ranked if run.ranked else group.others).append(run)
    for group in groups.values():
        group.ranked.sort(key=lambda r: -r.auc)
        options = {", ".join(f"{k}={v}" for k, v in sorted(((r.config.get("maze") or {}).get("options") or {}).items()))
                   for r in group.ranked + group.others if r.config}
        if len(options) > 1:
            logger.warning("%s on %s mixes maze options (%s): its runs may not be comparable",
                           group.agent, group.maze, "; ".join(sorted(options)))
    return [groups[key] for key in sorted(groups)]
