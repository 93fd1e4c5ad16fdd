"""Finding and reading run directories for reports (SPEC section 8; docs/sweeps.md).

A run directory is what ``navrl-train`` writes: ``train_config.json`` when it
starts, ``curve.csv`` as it goes, ``summary.json`` when it finishes,
``failed.json`` when a sweep trial crashed, ``eval.json`` once ``navrl-eval`` ran.
:func:`load_runs` finds every such directory under some roots (sweeps, several
sweeps, hand-made runs) and reads each into a :class:`RunRecord`; a directory that
cannot be read is skipped with a warning that names it and the fix.

AUC and final score come from :class:`navrl.train.curve.LearningCurve`, the code
that wrote them: a finished run's ``summary.json`` values are used as they are; a
run still in progress, or any run when a ``horizon`` is given, has them computed
from ``curve.csv`` (cut at the horizon) by that same class.
"""

from __future__ import annotations

import csv
import json
import logging
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from navrl.report.names import agent_label
from navrl.train.config import CONFIG_FILE
from navrl.train.curve import CURVE_COLUMNS, CURVE_FILE, SUMMARY_FILE, CurvePoint, LearningCurve

logger = logging.getLogger(__name__)

FAILED_FILE = "failed.json"
EVAL_FILE = "eval.json"
#: Any of these makes a directory a run directory (a trial that crashed early has only failed.json).
RUN_MARKERS = (CONFIG_FILE, CURVE_FILE, SUMMARY_FILE, FAILED_FILE)

RunStatus = Literal["finished", "in_progress", "failed"]


class RunError(ValueError):
    """A run directory that cannot be read; the message names the file and the fix."""


class NoRunsError(ValueError):
    """No readable run directory under the roots of a report."""


@dataclass
class RunRecord:
    """One run directory as a report sees it.

    Attributes:
        path: the run directory.
        agent: the agent's label, ``*`` appended for reward clipping (``nav_a3c*``).
        maze: the maze name (or layout path) it trained on.
        status: ``finished`` (``summary.json`` covers the budget), ``in_progress``,
            or ``failed`` (``failed.json`` newer than any summary).
        agent_steps: x of the curve: window ends in agent steps (windows with a
            finished episode only).
        mean_return: y of the curve at those steps.
        auc: area under the curve over its length (``LearningCurve.auc``); nan without episodes.
        final_score: ``LearningCurve.final_score``; nan without episodes.
        steps_done: agent steps trained so far (the summary's, else the curve's last window end).
        config: ``train_config.json`` (empty when the run has none).
        evaluation: ``eval.json``, or ``None``.
        error: ``failed.json``'s error, for a failed run.
    """

    path: Path
    agent: str
    maze: str
    status: RunStatus
    agent_steps: np.ndarray
    mean_return: np.ndarray
    auc: float
    final_score: float
    steps_done: int
    config: dict[str, Any] = field(default_factory=dict)
    evaluation: dict[str, Any] | None = None
    error: str | None = None

    @property
    def ranked(self) -> bool:
        """Whether the run takes part in top-k rankings: not failed and with an AUC."""
        return self.status != "failed" and math.isfinite(self.auc)


# ------------------------------------------------------------------ discovery
def find_run_dirs(roots: Iterable[str | Path]) -> list[Path]:
    """Every run directory at or under ``roots``, sorted; hidden folders and a run's own subfolders are not searched.

    Raises:
        NoRunsError: a root does not exist.
    """
    found: set[Path] = set()
    for root in roots:
        root = Path(root)
        if not root.is_dir():
            raise NoRunsError(f"{root} is not a directory; pass the directory of a sweep "
                              "(hydra.sweep.dir) or of navrl-train runs")
        for dirpath, dirnames, filenames in os.walk(root):
            if any(m in filenames for m in RUN_MARKERS):
                found.add(Path(dirpath))
                dirnames[:] = []  # checkpoints/, logs/, eval/ hold no runs
            else:
                dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
    return sorted(found, key=_natural_key)


def _natural_key(path: Path) -> list[Any]:
    """Sorts ``sweep/2`` before ``sweep/10``."""
    return [int(p) if p.isdigit() else p for p in path.parts]


# ------------------------------------------------------------------ reading
def _read_json(path: Path, fix: str) -> dict[str, Any] | None:
    if not path.is_file():
        return None
    try:
        value = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise RunError(f"{path} is not valid JSON ({err}); {fix}") from err
    if not isinstance(value, dict):
        raise RunError(f"{path} holds {type(value).__name__}, not a JSON object; {fix}")
    return value


def read_curve(path: Path) -> list[CurvePoint]:
    """The windows of ``curve.csv`` with their lengths (differences of consecutive window ends).

    A last line without its newline is a row being appended by a running trainer
    and is left out; any other unreadable row is an error.

    Raises:
        RunError: a wrong header or a row that is not numbers.
    """
    fix = "delete the file to report the run from summary.json only, or retrain the run"
    try:
        text = path.read_text()
    except OSError as err:
        raise RunError(f"{path} cannot be read ({err})") from err
    lines = text.splitlines(keepends=True)
    if lines and not lines[-1].endswith("\n"):
        lines = lines[:-1]
    rows = list(csv.reader(lines))
    if not rows:
        return []
    header = [h.strip() for h in rows[0]]
    missing = [c for c in CURVE_COLUMNS if c not in header]
    if missing:
        raise RunError(f"{path} lacks the column(s) {missing} (header {header}); a curve.csv starts with "
                       f"{','.join(CURVE_COLUMNS)}; {fix}")
    col = {c: header.index(c) for c in CURVE_COLUMNS}
    points: list[CurvePoint] = []
    start = 0
    for n, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        try:
            end = int(float(row[col["agent_steps"]]))
            env = int(float(row[col["env_steps"]]))
            episodes = int(float(row[col["episodes"]]))
            mean = float(row[col["mean_return"]])
        except (IndexError, ValueError) as err:
            raise RunError(f"{path}, line {n}: {row} is not a row of numbers ({err}); {fix}") from err
        if end <= start:
            raise RunError(f"{path}, line {n}: agent_steps {end} does not follow {start}; {fix}")
        points.append(CurvePoint(end, env, episodes, mean, end - start))
        start = end
    return points


def curve_metrics(points: Sequence[CurvePoint], window: int) -> tuple[float, float]:
    """``(auc, final_score)`` of these windows, computed by :class:`LearningCurve` itself."""
    curve = LearningCurve(None, window=window)
    curve.points = list(points)
    return curve.auc, curve.final_score


def _finite(x: Any) -> float:
    return math.nan if x is None else float(x)


def load_run(path: str | Path, *, horizon: int | None = None) -> RunRecord:
    """Reads one run directory.

    Args:
        path: the run directory.
        horizon: cut the curve at this many agent steps and compute AUC and score
            over what is left (``None``: the whole curve, the summary's values).

    Raises:
        RunError: a corrupt file, or neither ``train_config.json`` nor ``summary.json``
            saying which agent and maze the run is.
    """
    path = Path(path)
    config = _read_json(path / CONFIG_FILE, "restore it from the run's .hydra/ or retrain the run") or {}
    summary = _read_json(path / SUMMARY_FILE, "delete it (a rerun of the trial rewrites it) or retrain the run")
    failed = _read_json(path / FAILED_FILE, "delete it: it only records a crash")
    evaluation = _read_json(path / EVAL_FILE, "rerun navrl-eval on the run, or delete the file")
    points = read_curve(path / CURVE_FILE) if (path / CURVE_FILE).is_file() else []

    # train_config.json names them; a summary without it, or failed.json of a trial that died first, too.
    agent = config.get("agent") or (failed or {}).get("agent") or {}
    agent_name = agent.get("name") if isinstance(agent, dict) else None
    maze = config.get("maze") or (failed or {}).get("maze") or {}
    maze_name = maze.get("name") if isinstance(maze, dict) else None
    agent_name = agent_name or (summary or {}).get("agent")
    maze_name = maze_name or (summary or {}).get("maze")
    if not agent_name or not maze_name:
        raise RunError(f"{path} does not say which agent and maze it trained (no {CONFIG_FILE}, and no agent "
                       f"and maze in {SUMMARY_FILE} or {FAILED_FILE}); it is not a navrl-train run directory: "
                       "move it out of the tree or retrain it")
    options = agent.get("options", {}) if isinstance(agent, dict) else {}

    window = int((summary or {}).get("window_agent_steps") or config.get("curve_window") or 12_500)
    budget = config.get("total_steps")
    curve_end = points[-1].agent_steps if points else 0
    summary_steps = int(summary["agent_steps"]) if summary and "agent_steps" in summary else None
    finished = summary_steps is not None and summary_steps >= curve_end and (budget is None or summary_steps >= budget)
    if failed is not None and (summary is None or _mtime(path / FAILED_FILE) >= _mtime(path / SUMMARY_FILE)):
        status: RunStatus = "failed"
    else:
        status = "finished" if finished else "in_progress"

    if horizon is not None:
        points = [p for p in points if p.agent_steps <= horizon]
    if status == "finished" and horizon is None and summary is not None and "auc" in summary:
        auc, score = _finite(summary.get("auc")), _finite(summary.get("final_score"))
    else:
        auc, score = curve_metrics(points, window)
    steps_done = summary_steps if status == "finished" and summary_steps is not None else curve_end
    shown = [p for p in points if p.episodes > 0 and math.isfinite(p.mean_return)]
    return RunRecord(
        path=path, agent=agent_label(agent_name, options), maze=str(maze_name), status=status,
        agent_steps=np.array([p.agent_steps for p in shown], dtype=np.int64),
        mean_return=np.array([p.mean_return for p in shown], dtype=np.float64),
        auc=auc, final_score=score, steps_done=int(steps_done), config=config, evaluation=evaluation,
        error=(failed or {}).get("error") if status == "failed" else None,
    )


def _mtime(path: Path) -> float:
    return path.stat().st_mtime if path.exists() else -math.inf


def load_runs(roots: Iterable[str | Path], *, horizon: int | None = None,
              finished_only: bool = False) -> list[RunRecord]:
    """Every readable run under ``roots``; unreadable ones are skipped with a warning naming them.

    Args:
        roots: directories to search (a sweep, several sweeps, hand-made runs).
        horizon: see :func:`load_run`.
        finished_only: leave out runs still in progress.

    Raises:
        NoRunsError: no run directory under the roots, or none readable.
    """
    roots = [Path(r) for r in roots]
    dirs = find_run_dirs(roots)
    if not dirs:
        raise NoRunsError(f"no run directory under {', '.join(map(str, roots))}: a run directory holds "
                          f"{', '.join(RUN_MARKERS)} (navrl-train writes them); pass a sweep's directory "
                          "(hydra.sweep.dir) or a folder of runs")
    runs, skipped = [], []
    for d in dirs:
        try:
            run = load_run(d, horizon=horizon)
        except RunError as err:
            logger.warning("skipping run %s: %s", d, err)
            skipped.append(str(err))
            continue
        if finished_only and run.status == "in_progress":
            logger.info("leaving out %s: still in progress (%d agent steps)", d, run.steps_done)
            continue
        runs.append(run)
    if not runs:
        raise NoRunsError(f"none of the {len(dirs)} run directories under {', '.join(map(str, roots))} could be "
                          f"reported: " + "; ".join(skipped or ["all are still in progress (drop --finished-only)"]))
    return runs
