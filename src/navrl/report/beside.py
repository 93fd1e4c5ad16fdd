"""Tables 1 and 2 with the paper's value beside each of ours: ``ours (paper)`` in every cell.

The rows are :func:`navrl.report.tables.table1_rows` and ``table2_rows``; the paper's
values come from :mod:`navrl.report.paper`. A cell whose maze or agent the paper did
not run shows ours alone; a value we lack is an em dash.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from navrl.report.names import paper_name
from navrl.report.paper import MAZES, TABLE1, paper_auc
from navrl.report.tables import auc_cells, eval_rank_notes, fmt, goals_cell, latency_cell, markdown_table


def maze_name(maze: str) -> str:
    """The paper's name of a maze (``static_small`` -> ``Static 1``), else navrl's."""
    return MAZES.get(maze, maze)


def cell(ours: str, paper: str | None) -> str:
    """``ours (paper)``, or ``ours`` when the paper gives nothing to put beside it."""
    return ours if paper is None else f"{ours} ({paper})"


def _paper(x: float | None, digits: int = 1) -> str | None:
    """The paper's value as :func:`fmt` prints ours, or ``None`` when it gives none."""
    return None if x is None else fmt(x, digits)


def table1_beside_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """Table 1's columns for each row, the paper's value in parentheses where it has one.

    AUC and Score are the means over the row's ranked runs (``rows`` from
    ``table1_rows`` with ``k`` at least the number of runs) and the paper's over its
    top 5; the test columns are the highest-AUC run's ``eval.json`` (the next
    run's when the best has none, as a note under the table says) against the
    paper's best agent over 100 episodes. Nav A3C* has no row in the paper's Table 1:
    its AUC comes from Table 2.
    """
    header = ["Maze", "Agent", "Runs", "AUC", "Score", "Goals", "Position Acc", "Latency 1:>1", "Score (test)",
              "% Scripted (test)"]
    body, last = [], None
    for r in rows:
        p = TABLE1.get((r["maze"], r["agent"]))
        acc = r["eval_position_accuracy"]
        body.append([
            f"**{maze_name(r['maze'])}**" if r["maze"] != last else "",
            paper_name(r["agent"]), str(r["runs"]),
            cell(fmt(r["auc"]), _paper(paper_auc(r["maze"], r["agent"]))),
            cell(fmt(r["score"]), _paper(p.score if p else None, 0)),
            cell(goals_cell(r), f"{p.goals}/100" if p else None),
            cell(fmt(None if acc is None else 100.0 * acc), _paper(p.position_acc if p else None)),
            cell(latency_cell(r), f"{p.latency_first_s:.1f}s:{p.latency_later_s:.1f}s" if p else None),
            cell(fmt(r["eval_score"]), _paper(p.eval_score if p else None, 0)),
            fmt(r["eval_score_pct_scripted"], 0),
        ])
        last = r["maze"]
    return markdown_table(header, body) + eval_rank_notes(rows, name=maze_name)


def table2_beside_markdown(agents: Sequence[str], rows: Sequence[Mapping[str, Any]]) -> str:
    """Table 2: mean AUC per maze and agent, the paper's beside it, our best of each row in bold."""
    body = [[f"**{maze_name(r['maze'])}**",
             *(cell(ours, _paper(paper_auc(r["maze"], agent))) for agent, ours in zip(agents, auc_cells(agents, r)))]
            for r in rows]
    return markdown_table(["Maze", *[paper_name(a) for a in agents]], body)
