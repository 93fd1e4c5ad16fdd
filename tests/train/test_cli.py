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
