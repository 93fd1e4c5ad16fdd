"""Table 1 (training and evaluation columns), Table 2, the run table, and the paper's agent names."""

from __future__ import annotations

import pytest

from navrl.report import group_runs, load_runs
from navrl.report.beside import table1_beside_markdown
from navrl.report.names import agent_label, paper_name
from navrl.report.tables import run_rows, table1_markdown, table1_rows, table2_markdown, table2_rows

EVAL = {"score": 122.0, "goals": 97, "episodes": 100, "latency_first_s": 5.94, "latency_later_s": 5.36,
        "position_accuracy": 0.954, "loop_closure_f1": 0.83, "score_pct_scripted": 101.7}


@pytest.mark.parametrize(("label", "name"), [
    ("ff_a3c*", "FF A3C*"), ("lstm_a3c", "LSTM A3C"), ("nav_a3c*", "Nav A3C*"), ("nav_a3c_d2", "Nav A3C+D2"),
    ("nav_a3c_d1l*", "Nav A3C*+D1L"), ("nav_a3c_d1d2l", "Nav A3C+D1D2L"), ("my_agent", "my_agent"),
])
def test_paper_names(label, name) -> None:
    assert paper_name(label) == name


def test_agent_label_marks_reward_clipping_once() -> None:
    assert agent_label("nav_a3c", {"reward_clip": True}) == "nav_a3c*"
    assert agent_label("nav_a3c*", {"reward_clip": True}) == "nav_a3c*"
    assert agent_label("nav_a3c", {}) == "nav_a3c"


@pytest.fixture
def groups(tmp_path, make_run):
    for i, auc in enumerate([10.0, 20.0, 30.0, 40.0, 50.0, 60.0]):
        make_run(tmp_path / "d2" / str(i), agent="nav_a3c_d2", auc=auc, final_score=2 * auc,
                 evaluation=EVAL if auc == 60.0 else None)
    make_run(tmp_path / "d2" / "6", agent="nav_a3c_d2", auc=999.0, evaluation={"score": 1.0},
             failed="RuntimeError: boom")
    make_run(tmp_path / "star" / "0", agent="nav_a3c", reward_clip=True, auc=7.0, final_score=8.0)
    make_run(tmp_path / "big" / "0", agent="nav_a3c_d2", maze="static_small", auc=104.3, final_score=119.0)
    return group_runs(load_runs([tmp_path]))


def test_table1_training_columns_are_top5_means(groups) -> None:
    rows = {(r["maze"], r["agent"]): r for r in table1_rows(groups, human={"tiny": 160.0})}
    d2 = rows[("tiny", "nav_a3c_d2")]
    assert d2["runs"] == 6 and d2["auc"] == pytest.approx(40.0) and d2["score"] == pytest.approx(80.0)
    assert d2["pct_human"] == pytest.approx(50.0) and d2["best_run"].endswith("d2/5")
    assert rows[("static_small", "nav_a3c_d2")]["pct_human"] is None  # no human score given for it


def test_table1_evaluation_columns_come_from_the_top_auc_run(groups) -> None:
    rows = {(r["maze"], r["agent"]): r for r in table1_rows(groups)}
    d2 = rows[("tiny", "nav_a3c_d2")]
    assert d2["eval_score"] == 122.0 and d2["eval_goals"] == 97 and d2["eval_episodes"] == 100
    assert d2["eval_position_accuracy"] == 0.954 and d2["eval_loop_closure_f1"] == 0.83
    assert rows[("tiny", "nav_a3c*")]["eval_score"] is None  # no eval.json


def test_table1_markdown_in_the_papers_form(groups) -> None:
    text = table1_markdown(table1_rows(groups, human={"tiny": 160.0}))
    lines = text.splitlines()
    assert lines[0] == ("| Maze | Agent | Runs | AUC (top 5) | Score (top 5) | % Human | Goals | Position Acc | "
                        "Latency 1:>1 | Score (eval) | % Scripted |")
    assert lines[2] == "| **static_small** | Nav A3C+D2 | 1 | 104.3 | 119.0 | — | — | — | — | — | — |"
    assert lines[3] == "| **tiny** | Nav A3C* | 1 | 7.0 | 8.0 | 5 | — | — | — | — | — |"
    assert lines[4] == "|  | Nav A3C+D2 | 6 | 40.0 | 80.0 | 50 | 97/100 | 95.4 | 5.9s:5.4s | 122.0 | 102 |"


def test_goals_without_episodes_and_half_latencies(tmp_path, make_run) -> None:
    make_run(tmp_path / "r", evaluation={"goals": 3, "latency_first_s": 2.0, "latency_later_s": None})
    (row,) = table1_rows(group_runs(load_runs([tmp_path])))
    line = table1_markdown([row]).splitlines()[2]
    assert "| 3 |" in line and "2.0s:—" in line


def test_table2_is_auc_by_maze_and_agent(groups) -> None:
    agents, rows = table2_rows(groups)
    assert agents == ["nav_a3c*", "nav_a3c_d2"]
    assert rows == [{"maze": "static_small", "nav_a3c*": None, "nav_a3c_d2": pytest.approx(104.3)},
                    {"maze": "tiny", "nav_a3c*": pytest.approx(7.0), "nav_a3c_d2": pytest.approx(40.0)}]
    assert table2_markdown(agents, rows).splitlines() == [
        "| Maze | Nav A3C* | Nav A3C+D2 |", "|---|---|---|",
        "| **static_small** | — | **104.3** |", "| **tiny** | 7.0 | **40.0** |"]


def test_run_table_ranks_runs_and_shows_only_the_agents_weights(groups) -> None:
    rows = [r for r in run_rows(groups) if r["maze"] == "tiny"]
    d2 = [r for r in rows if r["agent"] == "nav_a3c_d2"]
    assert [r["rank"] for r in d2] == [1, 2, 3, 4, 5, 6, None]
    assert [r["auc"] for r in d2[:2]] == [60.0, 50.0]
    assert d2[-1]["status"] == "failed" and d2[-1]["error"] == "RuntimeError: boom"
    assert (d2[0]["beta_d1"], d2[0]["beta_d2"], d2[0]["beta_l"]) == (None, 1.0, None)
    star = next(r for r in rows if r["agent"] == "nav_a3c*")
    assert star["reward_clip"] is True and star["beta_d2"] is None and star["lr"] == 2e-4


def test_test_columns_fall_back_to_the_best_evaluated_run_and_say_so(tmp_path, make_run) -> None:
    # the best run's checkpoint is gone (not kept in git): the second has the evaluation
    make_run(tmp_path / "ff" / "seed0", agent="ff_a3c", maze="i_maze", reward_clip=True, auc=38.6)
    make_run(tmp_path / "ff" / "seed1", agent="ff_a3c", maze="i_maze", reward_clip=True, auc=33.5, evaluation=EVAL)
    make_run(tmp_path / "ff" / "seed2", agent="ff_a3c", maze="i_maze", reward_clip=True, auc=30.0,
             evaluation={"score": 1.0})
    (group,) = group_runs(load_runs([tmp_path]))
    assert group.best.path.name == "seed0" and group.evaluated.path.name == "seed1"
    (row,) = table1_rows([group])
    assert row["best_run"].endswith("seed0") and row["eval_run"].endswith("seed1") and row["eval_rank"] == 2
    assert row["eval_score"] == 122.0 and row["eval_goals"] == 97
    note = ("- I-Maze, FF A3C*: the test columns are of `seed1`, rank 2 of 3 by AUC; "
            "the runs above it have no `eval.json`.")
    assert table1_beside_markdown([row]).splitlines()[-1] == note
    assert table1_markdown([row]).splitlines()[-1] == note.replace("I-Maze", "i_maze")


def test_no_note_when_the_best_run_is_the_evaluated_one(groups) -> None:
    rows = table1_rows(groups)
    assert [r["eval_rank"] for r in rows] == [None, None, 1]
    assert table1_markdown(rows).splitlines()[-1].startswith("|  | Nav A3C+D2 | 6 |")
