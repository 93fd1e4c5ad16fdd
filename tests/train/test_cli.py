"""``navrl-train`` in-process: Hydra composes the packaged config, trains, and a rerun resumes."""

from __future__ import annotations

import json
import sys

import pytest

from navrl.cli.train import main

TINY = ["maze=tiny", "maze.options.width=32", "maze.options.height=32", "maze.options.episode_steps=120",
        "agent=ff_a3c", "trainer=batched", "trainer.chunk_len=20", "trainer.num_workers=1",
        "trainer.envs_per_worker=2", "curve_window=100", "progress=false", "logger=none"]


def test_navrl_train_runs_and_resumes(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:
    run = tmp_path / "run"
    monkeypatch.setattr(sys, "argv", ["navrl-train", *TINY, "trainer.total_steps=120", f"hydra.run.dir={run}"])
    main()
    first = json.loads((run / "summary.json").read_text())
    assert first["agent_steps"] == 120 and first["trainer"] == "batched" and first["agent"] == "ff_a3c"
    assert (run / ".hydra" / "config.yaml").exists() and (run / "checkpoints" / "last.pt").exists()
    monkeypatch.setattr(sys, "argv", ["navrl-train", *TINY, "trainer.total_steps=200", f"hydra.run.dir={run}"])
    main()
    second = json.loads((run / "summary.json").read_text())
    assert second["agent_steps"] == 200 and second["updates"] == first["updates"] + 2


def test_a_run_too_short_for_an_episode_says_so(tmp_path, monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture) -> None:
    # 40 agent steps over 2 envs: 20 each, and an episode lasts 30.
    run = tmp_path / "run"
    monkeypatch.setattr(sys, "argv", ["navrl-train", *TINY, "trainer.total_steps=40", f"hydra.run.dir={run}"])
    main()
    assert (run / "curve.csv").read_text() == "agent_steps,env_steps,episodes,mean_return\n"
    summary = json.loads((run / "summary.json").read_text())
    assert summary["auc"] is None and summary["final_score"] is None
    assert "no episode finished in 40 agent steps" in summary["note"] and "windows are 100 agent steps" in summary["note"]
    out = capsys.readouterr().out
    assert f"run directory: {run}" in out and summary["note"] in out
    assert (run / "curve.png").stat().st_size > 0


def test_end_of_run_names_the_references_and_the_next_commands(tmp_path, monkeypatch: pytest.MonkeyPatch,
                                                               capsys: pytest.CaptureFixture) -> None:
    run = tmp_path / "run"
    monkeypatch.setattr(sys, "argv", ["navrl-train", *TINY, "trainer.total_steps=200", f"hydra.run.dir={run}"])
    main()
    summary = json.loads((run / "summary.json").read_text())
    assert "note" not in summary and summary["final_score"] is not None
    # tiny's registered references (navrl.envs.registry), whatever the options of the run
    assert (summary["random_score"], summary["scripted_score"]) == (10.0, 140.0)
    out = capsys.readouterr().out
    assert f"final score {summary['final_score']:.1f} per episode" in out
    assert "uniform random 10.0, scripted controller 140.0" in out
    assert f"navrl-eval run_dir={run}" in out and f"navrl-report {run}" in out
    from matplotlib.image import imread
    assert imread(run / "curve.png").shape[2] in (3, 4)
