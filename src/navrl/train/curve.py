"""The learning curve and its area (paper, appendix B; SPEC section 6).

"The score for each point of a training curve is the average over all the
episodes the model gets to finish in 5e4 environment steps" (appendix B): 5e4 env
steps are 12,500 agent steps at action repeat 4. :class:`LearningCurve` bins
finished episodes by the agent step at which they end, closes a window once
training has passed its end, and appends the point to ``curve.csv``
(``agent_steps, env_steps, episodes, mean_return``) as training goes.

AUC. The paper does not define it; its Table 1 and Table 2 AUCs are below the
final scores of the same runs and on the same scale (Static 1, Nav A3C+D2: AUC
104.3, score 119), which fits the area under the curve divided by its length —
the mean of the window means — and no unnormalised area (a sum over 2,000
windows of 1e8 env steps would be in the hundred-thousands). So
``auc = sum_w(mean_return_w * len_w) / sum_w(len_w)`` over the windows with at
least one finished episode, ``len_w`` their length in agent steps (all equal but
a partial last window). Windows without a finished episode are written with
``episodes = 0`` and ``mean_return = nan`` and are left out of the AUC.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from navrl.train.atomic import atomic_write_text

CURVE_FILE = "curve.csv"  # in a run directory: the learning curve, one row per window
SUMMARY_FILE = "summary.json"  # in a run directory: written by write_summary when the run finishes


def summary_path(run_dir: str | Path) -> Path:
    """``<run_dir>/summary.json``, written when a run finishes."""
    return Path(run_dir) / SUMMARY_FILE


logger = logging.getLogger(__name__)

#: The paper's window: 5e4 env steps, i.e. 12,500 agent steps at action repeat 4.
PAPER_WINDOW_ENV_STEPS = 50_000
CURVE_COLUMNS = ("agent_steps", "env_steps", "episodes", "mean_return")


@dataclass(frozen=True)
class CurvePoint:
    """One window of the curve: its end (in agent and env steps), episode count and mean return."""

    agent_steps: int
    env_steps: int
    episodes: int
    mean_return: float
    length: int  # agent steps the window spans (all equal but a partial last one)


class LearningCurve:
    """Mean return of the episodes finished in each window of agent steps, written incrementally.

    Args:
        path: the ``curve.csv`` to append to (created with a header), or ``None``.
        window: window length in agent steps (12,500 = the paper's 5e4 env steps).
        action_repeat: env steps per agent step, for the ``env_steps`` column.
    """

    def __init__(self, path: str | Path | None = None, *, window: int = 12_500, action_repeat: int = 4) -> None:
        if window <= 0:
            raise ValueError(f"window must be a positive number of agent steps, got {window}")
        self.path = None if path is None else Path(path)
        self.window = int(window)
        self.action_repeat = int(action_repeat)
        self.points: list[CurvePoint] = []
        self._start = 0  # agent step at which the open window starts
        self._returns: list[float] = []  # episodes finished in the open window
        self._finished = False

    # ------------------------------------------------------------ recording
    def start(self) -> None:
        """Creates ``curve.csv`` with its header if it is missing or empty (a run's first step)."""
        if self.path is not None and (not self.path.exists() or self.path.stat().st_size == 0):
            atomic_write_text(self.path, _csv_text([]))

    def restart(self) -> None:
        """Starts ``curve.csv`` afresh (a run that starts from step 0); warns when it drops rows."""
        if self.path is not None and self.path.exists() and self.path.stat().st_size > 0:
            with self.path.open() as f:
                rows = max(0, sum(1 for _ in f) - 1)
            if rows:
                logger.warning("%s: dropping %d rows of a run cut before its first checkpoint; "
                               "this run starts at agent step 0", self.path, rows)
            atomic_write_text(self.path, _csv_text([]))

    def add_episode(self, agent_step: int, episode_return: float) -> None:
        """Records an episode that finished at ``agent_step`` (global count of agent steps).

        An episode reported after its window closed (an asynchronous worker's late
        report) counts in the open window.
        """
        self.advance(agent_step - 1)
        self._returns.append(float(episode_return))

    def advance(self, agent_steps: int) -> None:
        """Closes (and writes) every window that ends at or before ``agent_steps``."""
        while agent_steps >= self._start + self.window:
            self._close(self._start + self.window)

    def finish(self, agent_steps: int) -> None:
        """Closes the windows up to ``agent_steps`` and a partial last window with episodes in it.

        Episodes reported after the last window closed at exactly ``agent_steps`` (an
        asynchronous worker's late report at the budget) have no window left to open:
        they count in the last one, as a late report counts in the open window.
        """
        self.advance(agent_steps)
        if self._returns and agent_steps > self._start:
            self._close(agent_steps)
        elif self._returns and self.points:
            self._merge_into_last()
        self._finished = True

    def _merge_into_last(self) -> None:
        last = self.points[-1]
        n = last.episodes + len(self._returns)
        total = (last.mean_return * last.episodes if last.episodes else 0.0) + sum(self._returns)
        self.points[-1] = replace(last, episodes=n, mean_return=total / n)
        self._returns = []
        if self.path is not None:  # one atomic rewrite, as on resume
            atomic_write_text(self.path, _csv_text(self.points))

    def _close(self, end: int) -> None:
        n = len(self._returns)
        mean = sum(self._returns) / n if n else math.nan
        point = CurvePoint(end, end * self.action_repeat, n, mean, end - self._start)
        self.points.append(point)
        self._start, self._returns = end, []
        self._write(point)
        logger.info("curve: %d agent steps, %d episodes, mean return %.2f", end, n, mean)

    def _write(self, point: CurvePoint) -> None:
        if self.path is None:
            return
        new = not self.path.exists() or self.path.stat().st_size == 0
        with self.path.open("a", newline="") as f:
            f.write(_csv_text([point], header=new))

    # ------------------------------------------------------------ metrics
    @property
    def auc(self) -> float:
        """Area under the curve over its length (see the module docstring); nan without episodes."""
        full = [p for p in self.points if p.episodes > 0]
        total = sum(p.length for p in full)
        return sum(p.mean_return * p.length for p in full) / total if total else math.nan

    @property
    def final_score(self) -> float:
        """Mean return of the last window with a finished episode; nan without episodes.

        A partial last window shorter than half a window (a batched run overshoots
        its budget by up to one batch) is passed over for the window before it: a
        few episodes in 80 steps are not a score.
        """
        full = [p for p in self.points if p.episodes > 0]
        if not full:
            return math.nan
        long_enough = [p for p in full if 2 * p.length >= self.window]
        return (long_enough or full)[-1].mean_return

    # ------------------------------------------------------------ checkpointing
    def state_dict(self) -> dict[str, Any]:
        """Plain lists and numbers (loadable with ``torch.load(weights_only=True)``)."""
        return {
            "window": self.window,
            "action_repeat": self.action_repeat,
            "points": [list(asdict(p).values()) for p in self.points],
            "start": self._start,
            "returns": list(self._returns),
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restores the curve; rewrites ``curve.csv`` to match it (dropping rows past the checkpoint)."""
        if int(state["window"]) != self.window:
            raise ValueError(f"checkpoint curve window {state['window']} != configured {self.window}")
        self.action_repeat = int(state["action_repeat"])
        self.points = [CurvePoint(int(a), int(e), int(n), float(m), int(ln)) for a, e, n, m, ln in state["points"]]
        self._start = int(state["start"])
        self._returns = [float(r) for r in state["returns"]]
        if self.path is not None:  # one atomic rewrite: a crash here leaves the old file
            atomic_write_text(self.path, _csv_text(self.points))


def _csv_text(points: list[CurvePoint], *, header: bool = True) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    if header:
        writer.writerow(CURVE_COLUMNS)
    for p in points:
        writer.writerow([p.agent_steps, p.env_steps, p.episodes, f"{p.mean_return:.6g}"])
    return out.getvalue()


def no_score_note(curve: LearningCurve, agent_steps: int) -> str | None:
    """Why a curve has no AUC or final score, in words (``None`` when it has them)."""
    if any(p.episodes > 0 for p in curve.points):
        return None
    return (f"no episode finished in {agent_steps} agent steps (all envs together), so the curve, whose "
            f"windows are {curve.window} agent steps, has no point and the run no AUC or final score: "
            f"train for longer (each env must finish an episode), e.g. trainer.total_steps={4 * curve.window}")


def write_summary(path: str | Path, curve: LearningCurve, *, agent_steps: int, wall_s: float,
                  **extra: Any) -> dict[str, Any]:
    """Writes ``summary.json`` (``auc``, ``final_score``, ``agent_steps``, ``wall_s`` and ``extra``).

    Without a finished episode ``auc`` and ``final_score`` are null and ``note`` says why.
    """
    note = no_score_note(curve, agent_steps)
    summary = {
        "auc": _json_float(curve.auc),
        "final_score": _json_float(curve.final_score),
        "agent_steps": int(agent_steps),
        "env_steps": int(agent_steps) * curve.action_repeat,
        "wall_s": round(float(wall_s), 3),
        "windows": len(curve.points),
        "window_agent_steps": curve.window,
        **extra,
        **({"note": note} if note else {}),
    }
    atomic_write_text(path, json.dumps(summary, indent=2) + "\n")
    return summary


def _json_float(x: float) -> float | None:
    return None if math.isnan(x) else float(x)
