"""The learning curve's windows and AUC, and checkpoint round trips and errors."""

from __future__ import annotations

import csv
import json
import math

import pytest
import torch

from navrl.train.checkpoint import CheckpointError, load_checkpoint, save_checkpoint, set_rng_state
from navrl.train.curve import LearningCurve, write_summary
from navrl.train.optim import SharedRMSprop


def test_curve_windows_auc_and_csv(tmp_path) -> None:
    curve = LearningCurve(tmp_path / "curve.csv", window=100, action_repeat=4)
    curve.add_episode(50, 2.0)
    curve.add_episode(100, 4.0)  # ends exactly at the window's end: first window
    curve.add_episode(150, 10.0)
    curve.advance(350)  # closes (100, 200] and the empty (200, 300]
    curve.add_episode(380, 20.0)
    curve.finish(350 + 50)  # partial last window (300, 400] of length 100
    rows = list(csv.DictReader((tmp_path / "curve.csv").open()))
    assert [r["agent_steps"] for r in rows] == ["100", "200", "300", "400"]
    assert [r["env_steps"] for r in rows] == ["400", "800", "1200", "1600"]
    assert [int(r["episodes"]) for r in rows] == [2, 1, 0, 1]
    assert float(rows[0]["mean_return"]) == 3.0 and math.isnan(float(rows[2]["mean_return"]))
    assert curve.auc == pytest.approx((3 + 10 + 20) / 3)
    assert curve.final_score == 20.0
    summary = write_summary(tmp_path / "summary.json", curve, agent_steps=400, wall_s=1.5)
    on_disk = json.loads((tmp_path / "summary.json").read_text())
    assert on_disk == summary and on_disk["auc"] == pytest.approx(11.0)


def test_partial_window_weighs_by_length() -> None:
    curve = LearningCurve(window=100)
    curve.add_episode(10, 0.0)
    curve.add_episode(120, 30.0)
    curve.finish(150)
    assert curve.auc == pytest.approx((0 * 100 + 30 * 50) / 150)
    assert curve.final_score == 30.0  # half a window counts as a score


def test_a_short_partial_last_window_is_not_the_final_score() -> None:
    curve = LearningCurve(window=100)
    curve.add_episode(50, 10.0)
    curve.add_episode(105, 90.0)  # 3 agent steps into the window (100, 200]
    curve.finish(108)
    assert [p.agent_steps for p in curve.points] == [100, 108]
    assert curve.final_score == 10.0
    assert curve.auc == pytest.approx((10 * 100 + 90 * 8) / 108)


def test_a_late_report_after_the_last_window_closed_at_the_budget_counts_in_it(tmp_path) -> None:
    curve = LearningCurve(tmp_path / "curve.csv", window=100)
    curve.add_episode(60, 2.0)
    curve.advance(200)  # the budget: windows (0, 100] and (100, 200] close
    curve.add_episode(190, 8.0)  # a worker's episode that ended in (100, 200], reported after
    curve.add_episode(200, 10.0)
    curve.finish(200)
    rows = list(csv.DictReader((tmp_path / "curve.csv").open()))
    assert [(r["agent_steps"], r["episodes"], r["mean_return"]) for r in rows] == [("100", "1", "2"), ("200", "2", "9")]
    assert sum(p.episodes for p in curve.points) == 3 and curve.final_score == 9.0


def test_restart_drops_the_rows_of_a_run_cut_before_its_first_checkpoint(tmp_path, caplog) -> None:
    old = LearningCurve(tmp_path / "curve.csv", window=100)
    old.start()
    old.add_episode(50, 2.0)
    old.advance(200)
    new = LearningCurve(tmp_path / "curve.csv", window=100)
    with caplog.at_level("WARNING"):
        new.restart()
    assert "dropping 2 rows" in caplog.text
    assert (tmp_path / "curve.csv").read_text() == "agent_steps,env_steps,episodes,mean_return\n"


def test_curve_state_round_trip_rewrites_csv(tmp_path) -> None:
    a = LearningCurve(tmp_path / "curve.csv", window=10)
    for step in range(1, 36, 5):
        a.add_episode(step, float(step))
    state = a.state_dict()
    a.add_episode(45, 1.0)  # written after the "checkpoint": must disappear on resume
    b = LearningCurve(tmp_path / "curve.csv", window=10)
    b.load_state_dict(state)
    assert len(list(csv.DictReader((tmp_path / "curve.csv").open()))) == 3
    b.finish(40)
    assert b.points[-1].episodes == 1 and b.points[-1].mean_return == 31.0


class _Agent(torch.nn.Linear):
    def __init__(self, name: str) -> None:
        super().__init__(3, 2)
        self.name = name


def test_checkpoint_round_trip_and_errors(tmp_path) -> None:
    agent = _Agent("nav_a3c")
    opt = SharedRMSprop(agent.parameters(), lr=1e-3)
    agent(torch.ones(3)).sum().backward()
    opt.step()
    path = save_checkpoint(tmp_path / "ck" / "last.pt", agent=agent, optimizer=opt,
                           counters={"agent_steps": 123}, curve=LearningCurve(window=5).state_dict())
    assert not list(path.parent.glob("*.tmp"))
    expected_next = torch.rand(3)
    payload = load_checkpoint(path, agent=agent)
    assert payload["counters"]["agent_steps"] == 123
    assert torch.equal(payload["model"]["weight"], agent.weight)
    set_rng_state(payload["rng"])
    assert torch.equal(torch.rand(3), expected_next)
    with pytest.raises(CheckpointError, match="written for agent 'nav_a3c'"):
        load_checkpoint(path, agent=_Agent("ff_a3c"))
    bad = tmp_path / "bad.pt"
    bad.write_bytes(path.read_bytes()[:100])
    with pytest.raises(CheckpointError, match="corrupt"):
        load_checkpoint(bad)
    with pytest.raises(FileNotFoundError):
        load_checkpoint(tmp_path / "missing.pt")


def test_start_writes_the_header_once(tmp_path) -> None:
    curve = LearningCurve(tmp_path / "curve.csv", window=100)
    curve.start()
    assert (tmp_path / "curve.csv").read_text() == "agent_steps,env_steps,episodes,mean_return\n"
    curve.add_episode(50, 2.0)
    curve.advance(100)
    curve.start()  # a second start (a resume) keeps the rows
    assert [r["mean_return"] for r in csv.DictReader((tmp_path / "curve.csv").open())] == ["2"]
    assert "note" not in write_summary(tmp_path / "s.json", curve, agent_steps=100, wall_s=1.0)


def test_a_checkpoint_from_before_a_new_agent_option_still_loads(tmp_path) -> None:
    from navrl.models.agents import agent_config

    agent = _Agent("nav_a3c")
    agent.config = agent_config("nav_a3c")
    opt = SharedRMSprop(agent.parameters(), lr=1e-3)
    path = save_checkpoint(tmp_path / "last.pt", agent=agent, optimizer=opt, counters={"agent_steps": 1},
                           curve=LearningCurve(window=5).state_dict())
    payload = torch.load(path, weights_only=True)
    del payload["agent_config"]["reward_scale"]  # as written before the field existed
    torch.save(payload, path)
    assert load_checkpoint(path, agent=agent)["counters"]["agent_steps"] == 1
    payload["agent_config"]["lstm1_size"] = 128  # a real difference still fails
    torch.save(payload, path)
    with pytest.raises(CheckpointError, match="written for agent 'nav_a3c'"):
        load_checkpoint(path, agent=agent)
