"""Agent x maze groups: top 5 by AUC, their mean, and the mean curve over curves of different lengths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from navrl.report import group_runs, load_runs, mean_curve


def test_top5_mean_auc_and_score_of_a_sweep(tmp_path, make_run) -> None:
    for i in range(8):  # AUC i + 1, final score 10 * (i + 1)
        make_run(tmp_path / "sweep" / str(i), curve=[(100, 1.0)], auc=float(i + 1), final_score=10.0 * (i + 1))
    (group,) = group_runs(load_runs([tmp_path]))
    assert (group.maze, group.agent, group.runs) == ("tiny", "nav_a3c_d2", 8)
    assert [r.auc for r in group.top()] == [8.0, 7.0, 6.0, 5.0, 4.0]
    assert group.mean_auc() == pytest.approx(6.0) and group.mean_score() == pytest.approx(60.0)
    assert group.best.path.name == "7" and group.mean_auc(k=2) == pytest.approx(7.5)


def test_groups_split_by_maze_and_agent_and_leave_failures_unranked(tmp_path, make_run) -> None:
    make_run(tmp_path / "a", agent="nav_a3c", auc=1.0)
    make_run(tmp_path / "b", agent="nav_a3c", reward_clip=True, auc=2.0)
    make_run(tmp_path / "c", agent="nav_a3c", maze="static_small", auc=3.0)
    make_run(tmp_path / "d", agent="nav_a3c", auc=50.0, failed="ValueError: bad")
    make_run(tmp_path / "e", agent="nav_a3c", curve=[(100, float("nan"))], finished=False, total_steps=200)
    groups = {(g.maze, g.agent): g for g in group_runs(load_runs([tmp_path]))}
    assert sorted(groups) == [("static_small", "nav_a3c"), ("tiny", "nav_a3c"), ("tiny", "nav_a3c*")]
    plain = groups[("tiny", "nav_a3c")]
    assert [r.path.name for r in plain.ranked] == ["a"] and sorted(r.path.name for r in plain.others) == ["d", "e"]
    assert plain.mean_auc() == 1.0  # the failed run's 50 does not count


def test_mean_curve_of_equal_grids_is_the_pointwise_mean() -> None:
    x = np.array([100, 200, 300])
    grid, y = mean_curve([(x, np.array([1.0, 2.0, 3.0])), (x, np.array([3.0, 4.0, 11.0]))])
    assert grid.tolist() == [100, 200, 300] and y.tolist() == [2.0, 3.0, 7.0]


def test_mean_curve_stops_at_the_shortest_curve() -> None:
    long = (np.array([100, 200, 300, 400]), np.array([1.0, 1.0, 1.0, 1.0]))
    short = (np.array([100, 200]), np.array([3.0, 5.0]))
    grid, y = mean_curve([long, short])
    assert grid.tolist() == [100, 200] and y.tolist() == [2.0, 3.0]


def test_mean_curve_interpolates_other_windows_on_the_union_of_steps() -> None:
    a = (np.array([100, 200, 300]), np.array([0.0, 10.0, 20.0]))
    b = (np.array([150, 300]), np.array([4.0, 4.0]))
    grid, y = mean_curve([a, b])
    # From b's first point to the shared end; a at 150 is 5.0 by interpolation.
    assert grid.tolist() == [150, 200, 300] and y.tolist() == [4.5, 7.0, 12.0]


def test_mean_curve_of_nothing_is_empty() -> None:
    grid, y = mean_curve([])
    assert grid.size == 0 and y.size == 0
    grid, y = mean_curve([(np.array([100]), np.array([1.0])), (np.array([200, 300]), np.array([1.0, 2.0]))])
    assert grid.size == 0


def test_group_mean_curve_uses_the_top_runs_only(tmp_path, make_run) -> None:
    make_run(tmp_path / "best", curve=[(100, 4.0), (200, 6.0)], auc=5.0)
    make_run(tmp_path / "second", curve=[(100, 2.0), (200, 2.0), (300, 2.0)], auc=2.0)
    make_run(tmp_path / "worst", curve=[(100, -50.0), (200, -50.0)], auc=-50.0)
    (group,) = group_runs(load_runs([tmp_path]))
    grid, y = group.mean_curve(k=2)
    assert grid.tolist() == [100, 200] and y.tolist() == [3.0, 4.0]


def test_group_without_ranked_runs_has_no_mean(tmp_path, make_run) -> None:
    make_run(tmp_path / "crashed", failed="RuntimeError: no episode finished")
    (group,) = group_runs(load_runs([tmp_path]))
    assert group.best is None and math.isnan(group.mean_auc()) and math.isnan(group.mean_score())
    assert group.mean_curve()[0].size == 0


def test_group_mixing_maze_options_is_warned_about(tmp_path, make_run, caplog) -> None:
    make_run(tmp_path / "small", maze_options={"width": 32, "height": 32})
    make_run(tmp_path / "large", maze_options={"width": 84, "height": 84})
    with caplog.at_level("WARNING", logger="navrl.report.groups"):
        (group,) = group_runs(load_runs([tmp_path]))
    assert group.runs == 2 and "height=32, width=32; height=84, width=84" in caplog.text
