"""The paper's Table 1 and Table 2 from groups of runs, and a table of every run (SPEC section 6).

Table 1 ("Comparison of four agent architectures"): per maze and agent, the mean
over the top k runs of AUC, Score (the learning curve's final score) and % Human
(where a human score for the maze is given), and for the highest-AUC run with an
``eval.json`` (``navrl-eval``) its columns: Goals (episodes with at least one
goal, of N), Position Acc, Latency 1:>1 and Score, plus that score as % of the
scripted controller's when ``eval.json`` holds it; ``eval_rank`` says where that
run ranks by AUC (1: the best, as in the paper) and :func:`eval_rank_notes` says
so in words when it is not the best. A missing ``eval.json`` or value is shown as
an em dash. Table 2: mean top-k AUC, maze x agent.

Each table is a list of rows (dicts keyed by column name): :func:`to_markdown`
and :func:`write_csv` print them. CSV holds the numbers as they are, Markdown
rounds them the way the paper does.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from navrl.report.groups import TOP_K, Group
from navrl.report.names import paper_name
from navrl.report.runs import RunRecord
from navrl.report.takeoff import TAKEOFF_FACTOR, takeoff_step, takeoff_threshold

MISSING = "—"
#: Auxiliary head (``AgentConfig`` field) -> its loss weight (``loss.*``, ``make_loss`` keyword).
HEAD_WEIGHTS = {"depth_d1": "beta_d1", "depth_d2": "beta_d2", "loop_closure": "beta_l",
                "reward_prediction": "beta_r"}

TABLE1_COLUMNS = ("maze", "agent", "agent_name", "runs", "auc", "score", "pct_human", "best_run", "eval_run",
                  "eval_rank", "eval_goals", "eval_episodes", "eval_position_accuracy", "eval_latency_first_s",
                  "eval_latency_later_s", "eval_score", "eval_score_pct_scripted", "eval_score_pct_human",
                  "eval_loop_closure_f1")
RUN_COLUMNS = ("maze", "agent", "rank", "status", "auc", "final_score", "takeoff_steps", "agent_steps", "trainer",
               "seed", "lr", "entropy_coeff", "chunk_len", "beta_d1", "beta_d2", "beta_l", "beta_r", "reward_clip",
               "total_steps", "path", "error")


# ------------------------------------------------------------------ rows
def _num(x: Any) -> float | None:
    if x is None or isinstance(x, bool):
        return None
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def eval_columns(evaluation: Mapping[str, Any] | None) -> dict[str, Any]:
    """The ``eval_*`` columns of Table 1 from an ``eval.json`` (``None`` where absent)."""
    e = evaluation or {}
    return {
        "eval_goals": _num(e.get("goals")),
        "eval_episodes": _num(e.get("episodes")),
        "eval_position_accuracy": _num(e.get("position_accuracy")),
        "eval_latency_first_s": _num(e.get("latency_first_s")),
        "eval_latency_later_s": _num(e.get("latency_later_s")),
        "eval_score": _num(e.get("score")),
        "eval_score_pct_scripted": _num(e.get("score_pct_scripted")),
        "eval_score_pct_human": _num(e.get("score_pct_human")),
        "eval_loop_closure_f1": _num(e.get("loop_closure_f1")),
    }


def table1_rows(groups: Sequence[Group], *, k: int = TOP_K,
                human: Mapping[str, float] | None = None) -> list[dict[str, Any]]:
    """One row per group: mean top-``k`` AUC and score, % Human, and the best evaluated run's evaluation.

    Args:
        groups: from :func:`navrl.report.groups.group_runs`.
        k: how many top runs are averaged (the paper: 5).
        human: human (or other reference) score per maze name; % Human where given.
    """
    rows = []
    for g in groups:
        score = _num(g.mean_score(k))
        ref = _num((human or {}).get(g.maze))
        best, tested = g.best, g.evaluated
        rows.append({
            "maze": g.maze, "agent": g.agent, "agent_name": paper_name(g.agent), "runs": len(g.ranked),
            "auc": _num(g.mean_auc(k)), "score": score,
            "pct_human": 100.0 * score / ref if score is not None and ref else None,
            "best_run": str(best.path) if best else None,
            "eval_run": str(tested.path) if tested else None,
            "eval_rank": g.ranked.index(tested) + 1 if tested else None,
            **eval_columns(tested.evaluation if tested else None),
        })
    return rows


def eval_rank_notes(rows: Sequence[Mapping[str, Any]], *, name: Callable[[str], str] = str) -> str:
    """Markdown under Table 1: one item per row whose evaluated run is not its highest-AUC run, else ``""``.

    ``name`` prints a maze (``maze_name`` for the paper's names).
    """
    notes = [f"- {name(r['maze'])}, {r['agent_name']}: the test columns are of `{Path(r['eval_run']).name}`, "
             f"rank {r['eval_rank']} of {r['runs']} by AUC; the runs above it have no `eval.json`.\n"
             for r in rows if r.get("eval_rank") not in (None, 1)]
    return "\n" + "".join(notes) if notes else ""


def table2_rows(groups: Sequence[Group], *, k: int = TOP_K) -> tuple[list[str], list[dict[str, Any]]]:
    """Mean top-``k`` AUC, one row per maze and one column per agent label.

    Returns:
        ``(agents, rows)``: the agent labels in column order, and rows with
        ``maze`` and one AUC (or ``None``) per agent.
    """
    agents = sorted({g.agent for g in groups})
    rows: dict[str, dict[str, Any]] = {}
    for g in groups:
        rows.setdefault(g.maze, {"maze": g.maze, **dict.fromkeys(agents)})[g.agent] = _num(g.mean_auc(k))
    return agents, [rows[m] for m in sorted(rows)]


def _weights(run: RunRecord) -> dict[str, Any]:
    """The run's auxiliary weights, only for the heads its agent has (all when the agent is unknown)."""
    from navrl.models.agents import agent_config

    loss = run.config.get("loss") or {}
    try:
        config = agent_config(run.agent)
        heads = [h for h in HEAD_WEIGHTS if getattr(config, h)]
    except ValueError:
        heads = list(HEAD_WEIGHTS)
    return {w: loss.get(w) if h in heads else None for h, w in HEAD_WEIGHTS.items()}


def run_rows(groups: Sequence[Group], *, takeoff_factor: float = TAKEOFF_FACTOR) -> list[dict[str, Any]]:
    """Every run, ranked ones first by AUC within their group, with its take-off step, hyperparameters and status.

    ``takeoff_steps`` is :func:`navrl.report.takeoff.takeoff_step` at ``takeoff_factor`` x the maze's random score.
    """
    rows = []
    for g in groups:
        threshold = takeoff_threshold(g.maze, takeoff_factor)
        for rank, run in [(i + 1, r) for i, r in enumerate(g.ranked)] + [(None, r) for r in g.others]:
            c = run.config
            rows.append({
                "maze": g.maze, "agent": g.agent, "rank": rank, "status": run.status,
                "auc": _num(run.auc), "final_score": _num(run.final_score),
                "takeoff_steps": takeoff_step(run.agent_steps, run.mean_return, threshold),
                "agent_steps": run.steps_done,
                "trainer": c.get("trainer"), "seed": c.get("seed"), "lr": c.get("lr"),
                "entropy_coeff": (c.get("loss") or {}).get("entropy_coeff"), "chunk_len": c.get("chunk_len"),
                **_weights(run),
                "reward_clip": run.agent.endswith("*"), "total_steps": c.get("total_steps"),
                "path": str(run.path), "error": run.error,
            })
    return rows


# ------------------------------------------------------------------ printing
def write_csv(path: str | Path, rows: Sequence[Mapping[str, Any]], columns: Sequence[str]) -> Path:
    """Writes ``rows`` as CSV with these columns (empty cells for ``None``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(columns)
        for row in rows:
            writer.writerow(["" if row.get(c) is None else row.get(c) for c in columns])
    return path


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A GitHub Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def fmt(x: float | None, digits: int = 1, unit: str = "") -> str:
    """A number as the paper prints it, or an em dash."""
    return MISSING if x is None else f"{x:.{digits}f}{unit}"


def goals_cell(row: Mapping[str, Any]) -> str:
    """Table 1's Goals of a row: ``goals/episodes``."""
    goals, episodes = row["eval_goals"], row["eval_episodes"]
    if goals is None:
        return MISSING
    return f"{goals:.0f}/{episodes:.0f}" if episodes is not None else f"{goals:.0f}"


def latency_cell(row: Mapping[str, Any]) -> str:
    """Table 1's Latency 1:>1 of a row: ``first:later`` seconds."""
    first, later = row["eval_latency_first_s"], row["eval_latency_later_s"]
    if first is None and later is None:
        return MISSING
    return f"{fmt(first, 1, 's')}:{fmt(later, 1, 's')}"


def table1_markdown(rows: Sequence[Mapping[str, Any]], *, k: int = TOP_K) -> str:
    """Table 1 in the paper's columns: mean over the top k, then the highest-AUC evaluated run's evaluation."""
    header = ["Maze", "Agent", "Runs", f"AUC (top {k})", f"Score (top {k})", "% Human",
              "Goals", "Position Acc", "Latency 1:>1", "Score (eval)", "% Scripted"]
    body, last_maze = [], None
    for r in rows:
        acc = r["eval_position_accuracy"]
        body.append([
            f"**{r['maze']}**" if r["maze"] != last_maze else "", r["agent_name"], str(r["runs"]),
            fmt(r["auc"]), fmt(r["score"]), fmt(r["pct_human"], 0),
            goals_cell(r), fmt(None if acc is None else 100.0 * acc), latency_cell(r),
            fmt(r["eval_score"]), fmt(r["eval_score_pct_scripted"], 0),
        ])
        last_maze = r["maze"]
    return markdown_table(header, body) + eval_rank_notes(rows)


def table2_markdown(agents: Sequence[str], rows: Sequence[Mapping[str, Any]]) -> str:
    """Table 2: mean top-k AUC per maze (rows) and agent (columns), the best of each row in bold."""
    body = [[f"**{r['maze']}**", *auc_cells(agents, r)] for r in rows]
    return markdown_table(["Maze", *[paper_name(a) for a in agents]], body)


def auc_cells(agents: Sequence[str], row: Mapping[str, Any]) -> list[str]:
    """A Table 2 row's AUC per agent, the row's best in bold (when there are several agents)."""
    values = [row[a] for a in agents]
    best = max((v for v in values if v is not None), default=None)
    return [MISSING if v is None else (f"**{v:.1f}**" if v == best and len(agents) > 1 else f"{v:.1f}")
            for v in values]
