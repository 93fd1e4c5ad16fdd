"""``make_report``: a directory of runs in, the paper's figures and tables out (SPEC section 6; docs/sweeps.md).

Writes into ``out``:

- ``curves_<maze>.png|svg``: top-k learning curves per agent (Figure 3 style);
- ``auc_sorted_<maze>.png|svg``: the sorted AUC of every replica per agent;
- ``table1.md|csv``: Table 1's training columns (mean over the top k) and the
  evaluation of each group's highest-AUC run with an ``eval.json``;
- ``table2.md|csv``: mean top-k AUC, maze x agent;
- ``runs.csv``: every run with its hyperparameters, status, AUC, take-off step and rank;
- ``paper.md``: Tables 1 and 2 again, the paper's value beside each of ours
  (:mod:`navrl.report.beside`) for the mazes and agents the paper ran;
- ``report.md``: the two tables and the figures, ready to paste into a README.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from navrl.report.beside import table1_beside_markdown, table2_beside_markdown
from navrl.report.figures import FORMATS, maze_slug, save_figures
from navrl.report.groups import TOP_K, Group, group_runs
from navrl.report.paper import BUDGET_STEPS
from navrl.report.runs import load_runs
from navrl.report.takeoff import TAKEOFF_FACTOR
from navrl.report.tables import (
    RUN_COLUMNS,
    TABLE1_COLUMNS,
    run_rows,
    table1_markdown,
    table1_rows,
    table2_markdown,
    table2_rows,
    write_csv,
)

logger = logging.getLogger(__name__)


@dataclass
class Report:
    """What :func:`make_report` read and wrote.

    Attributes:
        groups: the agent x maze groups.
        files: every file written.
        markdown: the content of ``report.md``.
    """

    groups: list[Group]
    files: list[Path] = field(default_factory=list)
    markdown: str = ""


def make_report(roots: Iterable[str | Path], out: str | Path, *, k: int = TOP_K, horizon: int | None = None,
                human: Mapping[str, float] | None = None, finished_only: bool = False,
                formats: Sequence[str] = FORMATS, takeoff_factor: float = TAKEOFF_FACTOR) -> Report:
    """Reads every run under ``roots`` and writes the figures and tables into ``out``.

    Args:
        roots: directories holding runs (a sweep, several sweeps, hand-made runs).
        out: output directory.
        k: top runs averaged per group (the paper: 5).
        horizon: cut every curve at this many agent steps (AUC and score over that span).
        human: human score per maze, for Table 1's % Human.
        finished_only: leave out runs still in progress.
        formats: figure formats.
        takeoff_factor: ``runs.csv``'s take-off is this multiple of the maze's random score.

    Raises:
        NoRunsError: no readable run under ``roots``.
        ValueError: ``k``, ``horizon`` or ``takeoff_factor`` not positive.
    """
    if k < 1:
        raise ValueError(f"k (top runs per group) must be at least 1, got {k}")
    if horizon is not None and horizon < 1:
        raise ValueError(f"horizon must be a positive number of agent steps, got {horizon}")
    if not takeoff_factor > 0:
        raise ValueError(f"takeoff_factor (multiple of the random score) must be positive, got {takeoff_factor}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runs = load_runs(roots, horizon=horizon, finished_only=finished_only)
    groups = group_runs(runs)
    for g in groups:
        if g.others:
            logger.warning("%s on %s: %d run(s) not ranked (failed, or no finished episode): %s", g.agent,
                           g.maze, len(g.others), ", ".join(str(r.path) for r in g.others))
    report = Report(groups)

    rows1 = table1_rows(groups, k=k, human=human)
    agents, rows2 = table2_rows(groups, k=k)
    report.files += [
        write_csv(out / "runs.csv", run_rows(groups, takeoff_factor=takeoff_factor), RUN_COLUMNS),
        write_csv(out / "table1.csv", rows1, TABLE1_COLUMNS),
        write_csv(out / "table2.csv", rows2, ["maze", *agents]),
    ]
    md1, md2 = table1_markdown(rows1, k=k), table2_markdown(agents, rows2)
    paper = "\n".join([
        "# Beside the paper\n",
        f"Ours (mean of the top {k} runs by AUC; the test columns: the highest-AUC run with an eval.json) and, "
        "in parentheses, the paper's (Mirowski et al., 2017: the top 5 of 64 samples, up to "
        f"{BUDGET_STEPS / 1e6:.0f}M agent steps).\n",
        "## Table 1\n", table1_beside_markdown(rows1),
        "## Table 2: AUC\n", table2_beside_markdown(agents, rows2)])
    for name, text in (("table1.md", md1), ("table2.md", md2), ("paper.md", paper)):
        (out / name).write_text(text)
        report.files.append(out / name)
    report.files += save_figures(groups, out, k=k, formats=formats)

    report.markdown = _report_markdown(groups, md1, md2, k=k, horizon=horizon, formats=formats)
    (out / "report.md").write_text(report.markdown)
    report.files.append(out / "report.md")
    logger.info("report of %d runs in %d groups: %s", len(runs), len(groups), out)
    return report


def _report_markdown(groups: Sequence[Group], md1: str, md2: str, *, k: int, horizon: int | None,
                     formats: Sequence[str]) -> str:
    n_runs = sum(g.runs for g in groups)
    span = f"the first {horizon} agent steps of each curve" if horizon else "each run's whole curve"
    parts = [
        "# Results\n",
        f"{n_runs} runs in {len(groups)} agent x maze groups; AUC and score over {span}, "
        f"mean of the top {k} runs by AUC (Runs: ranked runs per group).\n",
        "## Table 1\n", md1,
        "## Table 2: AUC\n", md2,
    ]
    fmt = "png" if "png" in formats else (formats[0] if formats else None)
    if fmt:
        parts.append("## Figures\n")
        for maze in sorted({g.maze for g in groups}):
            slug = maze_slug(maze)
            parts.append(f"![{maze}: top-{k} learning curves](curves_{slug}.{fmt})\n")
            parts.append(f"![{maze}: sorted AUC of all replicas](auc_sorted_{slug}.{fmt})\n")
    return "\n".join(parts)

