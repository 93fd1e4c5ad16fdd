"""Reading run directories: statuses, AUC from the summary or the curve, horizons, broken runs."""

from __future__ import annotations

import json
import logging
import math

import numpy as np
import pytest

from navrl.report import NoRunsError, RunError, load_run, load_runs
from navrl.report.runs import find_run_dirs


def test_finished_run_reports_its_summary(tmp_path, make_run) -> None:
    run = load_run(make_run(tmp_path / "r", curve=[(100, 1.0), (200, 3.0)], auc=7.5, final_score=9.0))
    assert run.status == "finished" and run.agent == "nav_a3c_d2" and run.maze == "tiny"
    assert run.auc == 7.5 and run.final_score == 9.0 and run.steps_done == 200
    assert run.agent_steps.tolist() == [100, 200] and run.mean_return.tolist() == [1.0, 3.0]


def test_run_in_progress_has_the_auc_of_its_curve_so_far(tmp_path, make_run) -> None:
    # Windows of 100, 100, 100 and a partial 40 steps; the empty window (nan) counts nowhere.
    curve = [(100, 1.0), (200, float("nan")), (300, 2.0), (340, 4.0)]
    run = load_run(make_run(tmp_path / "r", curve=curve, total_steps=1000, finished=False))
    assert run.status == "in_progress" and run.steps_done == 340
    assert run.auc == pytest.approx((1.0 * 100 + 2.0 * 100 + 4.0 * 40) / 240)
    assert run.final_score == 2.0  # the partial last window is shorter than half a window
    assert run.agent_steps.tolist() == [100, 300, 340]


def test_a_summary_short_of_the_budget_is_a_run_still_going(tmp_path, make_run) -> None:
    path = make_run(tmp_path / "r", curve=[(100, 1.0), (200, 3.0)], total_steps=400, auc=99.0)
    run = load_run(path)
    assert run.status == "in_progress" and run.auc == pytest.approx(2.0)


def test_horizon_cuts_the_curve_and_recomputes_the_auc(tmp_path, make_run) -> None:
    path = make_run(tmp_path / "r", curve=[(100, 1.0), (200, 3.0), (300, 8.0)], auc=4.0)
    run = load_run(path, horizon=200)
    assert run.auc == pytest.approx(2.0) and run.final_score == 3.0 and run.agent_steps.tolist() == [100, 200]


def test_a_half_written_last_line_is_left_out(tmp_path, make_run) -> None:
    path = make_run(tmp_path / "r", curve=[(100, 1.0), (200, 3.0)], finished=False, total_steps=500)
    with (path / "curve.csv").open("a") as f:
        f.write("300,12")
    assert load_run(path).agent_steps.tolist() == [100, 200]


def test_failed_run_carries_its_error_and_is_not_ranked(tmp_path, make_run) -> None:
    run = load_run(make_run(tmp_path / "r", finished=False, failed="RuntimeError: boom"))
    assert run.status == "failed" and run.error == "RuntimeError: boom" and not run.ranked


def test_reward_clipping_makes_the_star_agent(tmp_path, make_run) -> None:
    assert load_run(make_run(tmp_path / "a", agent="nav_a3c", reward_clip=True)).agent == "nav_a3c*"
    assert load_run(make_run(tmp_path / "b", agent="nav_a3c")).agent == "nav_a3c"


def test_eval_json_is_read(tmp_path, make_run) -> None:
    run = load_run(make_run(tmp_path / "r", evaluation={"score": 12.0, "goals": 9, "episodes": 10}))
    assert run.evaluation == {"score": 12.0, "goals": 9, "episodes": 10}


def test_discovery_finds_runs_at_any_depth_and_skips_their_insides(tmp_path, make_run) -> None:
    for name in ("sweep/10", "sweep/2", "hand/run"):
        make_run(tmp_path / name)
    (tmp_path / "sweep/2/checkpoints").mkdir()
    make_run(tmp_path / "sweep/2/eval/nested")  # inside a run: not another run
    make_run(tmp_path / "sweep/.submitit/x")
    found = [p.relative_to(tmp_path).as_posix() for p in find_run_dirs([tmp_path])]
    assert found == ["hand/run", "sweep/2", "sweep/10"]


@pytest.mark.parametrize(("name", "content", "expect"), [
    ("summary.json", "{not json", "summary.json is not valid JSON"),
    ("curve.csv", "steps,return\n1,2\n", "lacks the column(s)"),
    ("curve.csv", "agent_steps,env_steps,episodes,mean_return\n100,400,one,2\n", "line 2"),
    ("train_config.json", "[1, 2]", "not a JSON object"),
])
def test_broken_file_names_itself_and_the_fix(tmp_path, make_run, name, content, expect) -> None:
    path = make_run(tmp_path / "r")
    (path / name).write_text(content)
    with pytest.raises(RunError, match="r/" + name.replace(".", r"\.")) as err:
        load_run(path)
    assert expect in str(err.value)
    assert any(word in str(err.value) for word in ("delete", "retrain", "restore"))


def test_run_without_agent_or_maze_is_refused(tmp_path) -> None:
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "summary.json").write_text(json.dumps({"auc": 1.0}))
    with pytest.raises(RunError, match="which agent and maze"):
        load_run(tmp_path / "r")


def test_load_runs_skips_broken_runs_with_a_warning(tmp_path, make_run, caplog) -> None:
    make_run(tmp_path / "good", curve=[(100, 5.0)])
    bad = make_run(tmp_path / "bad")
    (bad / "summary.json").write_text("{")
    with caplog.at_level(logging.WARNING, logger="navrl.report.runs"):
        runs = load_runs([tmp_path])
    assert [r.path.name for r in runs] == ["good"] and runs[0].auc == 5.0
    assert "skipping run" in caplog.text and str(bad) in caplog.text


def test_finished_only_leaves_out_runs_in_progress(tmp_path, make_run) -> None:
    make_run(tmp_path / "done")
    make_run(tmp_path / "going", finished=False, total_steps=10_000)
    assert [r.path.name for r in load_runs([tmp_path], finished_only=True)] == ["done"]
    assert len(load_runs([tmp_path])) == 2


def test_empty_tree_and_missing_root_say_what_to_pass(tmp_path, make_run) -> None:
    with pytest.raises(NoRunsError, match="no run directory under .*hydra.sweep.dir"):
        load_runs([tmp_path])
    with pytest.raises(NoRunsError, match="is not a directory"):
        load_runs([tmp_path / "nowhere"])
    bad = make_run(tmp_path / "bad")
    (bad / "curve.csv").write_text("x\n")
    with pytest.raises(NoRunsError, match="none of the 1 run directories"):
        load_runs([tmp_path])


def test_summary_auc_matches_the_curve_the_trainer_wrote(tmp_path) -> None:
    """The AUC recomputed from curve.csv (LearningCurve's own formula) equals the trainer's summary."""
    from navrl.train.curve import LearningCurve, write_summary

    curve = LearningCurve(tmp_path / "r" / "curve.csv", window=100)
    (tmp_path / "r").mkdir()
    for step, ret in [(30, 1.0), (90, 3.0), (150, 2.0), (260, 7.0), (330, 5.0)]:
        curve.add_episode(step, ret)
    curve.finish(340)
    write_summary(tmp_path / "r" / "summary.json", curve, agent_steps=340, wall_s=1.0, agent="ff_a3c", maze="tiny")
    finished = load_run(tmp_path / "r")
    recomputed = load_run(tmp_path / "r", horizon=10_000)
    assert finished.auc == curve.auc and math.isclose(recomputed.auc, curve.auc, rel_tol=1e-6)
    assert np.allclose(recomputed.mean_return, [2.0, 2.0, 7.0, 5.0])


def test_trial_that_died_before_training_is_reported_from_failed_json(tmp_path) -> None:
    (tmp_path / "3").mkdir()
    (tmp_path / "3" / "failed.json").write_text(json.dumps({
        "error": "ValueError: trainer.lr must be positive", "maze": {"name": "tiny", "options": {}},
        "agent": {"name": "nav_a3c", "options": {"reward_clip": True}}}))
    (run,) = load_runs([tmp_path])
    assert (run.status, run.agent, run.maze, run.error) == ("failed", "nav_a3c*", "tiny",
                                                            "ValueError: trainer.lr must be positive")
    assert math.isnan(run.auc) and run.steps_done == 0
