"""Take-off steps: hand-computed on toy curves, and as ``runs.csv`` and ``navrl-report`` show them."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from navrl.cli.report import main
from navrl.report import make_report
from navrl.envs.registry import known_scores
from navrl.report.takeoff import takeoff_step, takeoff_threshold

GRID = np.arange(1, 11) * 12_500  # ten 12.5k windows


def test_takeoff_is_the_first_trailing_mean_over_the_threshold() -> None:
    values = np.array([0, 0, 0, 0, 20, 20, 20, 20, 20, 20], dtype=float)
    # At 62.5k the trailing 50k (25k..62.5k] holds 0, 0, 0, 20: mean 5; at 75k 0, 0, 20, 20: mean 10.
    assert takeoff_step(GRID, values, 10.0) == 75_000
    assert takeoff_step(GRID, values, 10.01) == 87_500  # 0, 20, 20, 20: 15
    assert takeoff_step(GRID, values, 20.0) == 100_000
    assert takeoff_step(GRID, values, 20.01) is None


def test_one_lucky_window_counts_for_a_quarter_and_the_first_span_is_not_a_takeoff() -> None:
    lucky = np.array([0, 0, 0, 0, 30, 0, 0, 0, 0, 0], dtype=float)
    assert takeoff_step(GRID, lucky, 10.0) is None  # 30 / 4 = 7.5 at best
    early = np.full(10, 50.0)
    assert takeoff_step(GRID, early, 10.0) == 50_000  # the first end with 50k behind it
    assert takeoff_step(GRID, early, 10.0, span=12_500) == 12_500


def test_windows_without_episodes_are_left_out_of_the_mean() -> None:
    steps = np.array([12_500, 25_000, 62_500, 75_000])  # 37.5k and 50k had no finished episode
    values = np.array([0.0, 0.0, 30.0, 30.0])
    assert takeoff_step(steps, values, 15.0) == 62_500  # (12.5k, 62.5k] holds 0 and 30
    assert takeoff_step(steps, values, 15.0 + 1e-9) == 75_000


def test_threshold_is_a_multiple_of_the_registered_random_score() -> None:
    assert takeoff_threshold("hidden_goal") == pytest.approx(5 * known_scores("hidden_goal")[0])
    assert takeoff_threshold("tiny", 2.0) == pytest.approx(2 * 10.0)  # tiny's random score: 10.0
    assert takeoff_threshold("layouts/mine.txt") is None
    assert takeoff_step(GRID, np.full(10, 99.0), None) is None


def _runs_csv(path):
    with path.open() as f:
        return {r["path"].rsplit("/", 1)[-1]: r for r in csv.DictReader(f)}


def test_runs_csv_has_the_takeoff_of_each_run(tmp_path, make_run) -> None:
    # tiny's random score is 10.0: five times it is 50.
    make_run(tmp_path / "runs" / "learns", curve=[(25_000, 0.0), (50_000, 60.0), (75_000, 60.0), (100_000, 60.0)],
             window=25_000)
    make_run(tmp_path / "runs" / "flat", curve=[(25_000, 8.0), (50_000, 8.0)], window=25_000)
    make_run(tmp_path / "runs" / "mine", maze="layouts/mine.txt", curve=[(50_000, 99.0), (100_000, 99.0)])
    make_report([tmp_path / "runs"], tmp_path / "out", formats=["png"])
    rows = _runs_csv(tmp_path / "out" / "runs.csv")
    assert rows["learns"]["takeoff_steps"] == "75000"  # (25k, 75k] holds 60, 60; at 50k 0 and 60 give 30
    assert rows["flat"]["takeoff_steps"] == "" and rows["mine"]["takeoff_steps"] == ""
    main([str(tmp_path / "runs"), "--out", str(tmp_path / "half"), "--formats", "svg", "--takeoff-factor", "2.5"])
    assert _runs_csv(tmp_path / "half" / "runs.csv")["learns"]["takeoff_steps"] == "50000"  # 30 >= 25


def test_takeoff_factor_must_be_positive(tmp_path, make_run, capsys) -> None:
    with pytest.raises(SystemExit):
        main([str(tmp_path), "--takeoff-factor", "0"])
    assert "--takeoff-factor must be a positive multiple" in capsys.readouterr().err
    make_run(tmp_path / "runs" / "a")
    with pytest.raises(ValueError, match="takeoff_factor"):
        make_report([tmp_path / "runs"], tmp_path / "out", takeoff_factor=-1.0)
