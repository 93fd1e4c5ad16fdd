"""``make_report`` and ``navrl-report`` on synthetic run trees with known curves."""

from __future__ import annotations

import csv

import pytest

from navrl.cli.report import main
from navrl.report import make_report


def _tree(root, make_run) -> None:
    """Two agents on tiny (6 and 2 runs) and one on static_small; one run in progress, one failed."""
    for i in range(6):  # mean_return i + 1 at every window: AUC i + 1
        level = float(i + 1)
        make_run(root / "sweep_d2" / str(i), curve=[(100, level), (200, level), (300, level)])
    make_run(root / "sweep_d2" / "6", finished=False, failed="RuntimeError: boom")
    make_run(root / "ff" / "a", agent="ff_a3c", curve=[(100, 2.0), (200, 4.0)])
    make_run(root / "ff" / "b", agent="ff_a3c", curve=[(100, 0.0)], finished=False, total_steps=400)
    make_run(root / "big" / "0", maze="static_small", curve=[(100, 1.0)])


def _csv(path):
    with path.open() as f:
        return list(csv.DictReader(f))


def test_report_writes_figures_and_tables_with_known_values(tmp_path, make_run) -> None:
    _tree(tmp_path / "runs", make_run)
    report = make_report([tmp_path / "runs"], tmp_path / "out", human={"tiny": 8.0})
    out = tmp_path / "out"
    for name in ("curves_tiny", "auc_sorted_tiny", "curves_static_small", "auc_sorted_static_small"):
        png, svg = (out / f"{name}.png").read_bytes(), (out / f"{name}.svg").read_text()
        assert png.startswith(b"\x89PNG") and len(png) > 5_000 and "<svg" in svg
    table1 = {(r["maze"], r["agent"]): r for r in _csv(out / "table1.csv")}
    d2 = table1[("tiny", "nav_a3c_d2")]
    assert float(d2["auc"]) == pytest.approx(4.0) and float(d2["score"]) == pytest.approx(4.0)  # mean of 2..6
    assert float(d2["pct_human"]) == pytest.approx(50.0) and d2["runs"] == "6" and d2["eval_score"] == ""
    ff = table1[("tiny", "ff_a3c")]
    assert ff["runs"] == "2" and float(ff["auc"]) == pytest.approx((3.0 + 0.0) / 2)  # in progress counts
    assert _csv(out / "table2.csv")[1] == {"maze": "tiny", "ff_a3c": "1.5", "nav_a3c_d2": "4.0"}
    runs = _csv(out / "runs.csv")
    assert len(runs) == 10 and sum(r["status"] == "failed" for r in runs) == 1
    assert "## Table 1" in report.markdown and "![tiny: top-5 learning curves](curves_tiny.png)" in report.markdown
    assert (out / "report.md").read_text() == report.markdown and len(report.files) == 15
    # the paper's Table 1 value beside ours where it ran the maze and agent: Nav A3C+D2 on Static 1
    paper = (out / "paper.md").read_text()
    assert "| **Static 1** | Nav A3C+D2 | 1 | 1.0 (104.3) | 1.0 (119) | — (100/100) |" in paper
    assert "| **tiny** | FF A3C | 2 | 1.5 | 2.0 | — |" in paper  # not the paper's maze: ours alone


def test_top5_mean_curve_is_drawn_from_the_known_curves(tmp_path, make_run) -> None:
    _tree(tmp_path / "runs", make_run)
    report = make_report([tmp_path / "runs"], tmp_path / "out", formats=["png"])
    d2 = next(g for g in report.groups if (g.maze, g.agent) == ("tiny", "nav_a3c_d2"))
    grid, mean = d2.mean_curve()
    assert grid.tolist() == [100, 200, 300] and mean.tolist() == [4.0, 4.0, 4.0]
    assert not (tmp_path / "out" / "curves_tiny.svg").exists()


def test_horizon_truncates_every_curve(tmp_path, make_run) -> None:
    make_run(tmp_path / "runs" / "a", curve=[(100, 1.0), (200, 9.0)])
    report = make_report([tmp_path / "runs"], tmp_path / "out", horizon=100, formats=["png"])
    assert report.groups[0].mean_auc() == 1.0
    assert "the first 100 agent steps of each curve" in report.markdown


def test_cli_writes_the_report(tmp_path, make_run, capsys) -> None:
    _tree(tmp_path / "runs", make_run)
    main([str(tmp_path / "runs" / "sweep_d2"), str(tmp_path / "runs" / "big"), "--out", str(tmp_path / "out"),
          "--top", "3", "--formats", "svg"])
    printed = capsys.readouterr().out
    assert "| **tiny** | Nav A3C+D2 | 6 | 5.0 |" in printed and "wrote 11 files" in printed
    assert (tmp_path / "out" / "curves_tiny.svg").exists() and not (tmp_path / "out" / "curves_tiny.png").exists()


def test_cli_errors_name_the_problem(tmp_path, capsys) -> None:
    with pytest.raises(SystemExit) as exit_:
        main([str(tmp_path), "--out", str(tmp_path / "out")])
    assert exit_.value.code == 2 and "no run directory under" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main([str(tmp_path), "--human", "tiny:100"])
    assert "--human takes MAZE=SCORE" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main([str(tmp_path), "--top", "0"])
    assert "--top must be at least 1" in capsys.readouterr().err


def _recording(path, maze: str, scores: list[float], complete: list[bool]) -> None:
    from navrl.play.record import HumanEpisode, write_session

    episodes = [HumanEpisode(seed=i, complete=c, actions=[4], rewards=[s], trajectory=[[0, 0, 0], [0, 0, 0]],
                             goal_times_s=[], env_steps=4, map_shown=False, started="2026-12-16T00:00:00")
                for i, (s, c) in enumerate(zip(scores, complete))]
    write_session(path, maze, {}, episodes)


def test_human_references_from_recordings_beside_typed_scores(tmp_path, make_run, capsys) -> None:
    _tree(tmp_path / "runs", make_run)
    _recording(tmp_path / "human" / "tiny" / "a.json", "tiny", [6.0, 10.0, 99.0], [True, True, False])
    _recording(tmp_path / "human" / "big.json", "static_small", [4.0], [True])
    out = tmp_path / "out"
    # A folder of recordings gives every maze in it (only complete episodes count: tiny 8, static_small 4).
    main([str(tmp_path / "runs"), "--out", str(out), "--formats", "svg", "--human-dir", str(tmp_path / "human")])
    table1 = {(r["maze"], r["agent"]): r for r in _csv(out / "table1.csv")}
    assert float(table1[("tiny", "nav_a3c_d2")]["pct_human"]) == pytest.approx(50.0)
    assert float(table1[("static_small", "nav_a3c_d2")]["pct_human"]) == pytest.approx(25.0)
    # --human wins over the folder: a typed number, or recordings of that maze.
    main([str(tmp_path / "runs"), "--out", str(out), "--formats", "svg", "--human-dir", str(tmp_path / "human"),
          "--human", "tiny=16", "--human", f"static_small={tmp_path / 'human' / 'big.json'}"])
    table1 = {(r["maze"], r["agent"]): r for r in _csv(out / "table1.csv")}
    assert float(table1[("tiny", "nav_a3c_d2")]["pct_human"]) == pytest.approx(25.0)
    assert float(table1[("static_small", "nav_a3c_d2")]["pct_human"]) == pytest.approx(25.0)
    with pytest.raises(SystemExit):
        main([str(tmp_path / "runs"), "--out", str(out), "--human", f"static_small={tmp_path / 'human' / 'tiny'}"])
    assert "no complete navrl-play episode on static_small" in capsys.readouterr().err
