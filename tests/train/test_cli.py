"""``navrl-train`` in-process: Hydra composes the packaged config, trains, and a rerun resumes."""

from __future__ import annotations

import contextlib
import io
import json
import sys
from pathlib import Path
from typing import NamedTuple

import pytest

from navrl.cli.train import main

TINY = ["maze=tiny", "maze.options.width=32", "maze.options.height=32", "maze.options.episode_steps=120",
        "agent=ff_a3c", "trainer=batched", "trainer.chunk_len=20", "trainer.num_workers=1",
        "trainer.envs_per_worker=2", "curve_window=100", "progress=false", "logger=none"]


class Commands(NamedTuple):
    """A run directory after two ``navrl-train`` commands, and what the first left there before the second."""

    run: Path
    first_summary: dict
    first_curve: str
    first_png_bytes: int
    first_out: str
    second_out: str


def _navrl_train(run: Path, total_steps: int) -> str:
    """``navrl-train`` in this process; what it printed."""
    out = io.StringIO()
    with pytest.MonkeyPatch.context() as monkeypatch, contextlib.redirect_stdout(out):
        monkeypatch.setattr(sys, "argv", ["navrl-train", *TINY, f"trainer.total_steps={total_steps}",
                                          f"hydra.run.dir={run}"])
        main()
    return out.getvalue()


@pytest.fixture(scope="module")
def commands(tmp_path_factory: pytest.TempPathFactory) -> Commands:
    """``navrl-train`` for 40 agent steps (too few for an episode), then the same command for 200 (a resume).

    One run for the three tests below: each command spawns a collector process.
    """
    run = tmp_path_factory.mktemp("cli") / "run"
    first_out = _navrl_train(run, 40)
    first = Commands(run, json.loads((run / "summary.json").read_text()), (run / "curve.csv").read_text(),
                     (run / "curve.png").stat().st_size, first_out, "")
    return first._replace(second_out=_navrl_train(run, 200))


def test_navrl_train_runs_and_resumes(commands: Commands) -> None:
    run, first = commands.run, commands.first_summary
    assert first["agent_steps"] == 40 and first["trainer"] == "batched" and first["agent"] == "ff_a3c"
    assert (run / ".hydra" / "config.yaml").exists() and (run / "checkpoints" / "last.pt").exists()
    # trainer=batched collects asynchronously: this is also the async collector's resume
    assert json.loads((run / "train_config.json").read_text())["collector"] == "async"
    second = json.loads((run / "summary.json").read_text())
    assert second["agent_steps"] == 200 and second["updates"] == first["updates"] + 4  # 40 agent steps an update


def test_a_run_too_short_for_an_episode_says_so(commands: Commands) -> None:
    # The first command: 40 agent steps over 2 envs, 20 each, and an episode lasts 30.
    summary = commands.first_summary
    assert commands.first_curve == "agent_steps,env_steps,episodes,mean_return\n"
    assert summary["auc"] is None and summary["final_score"] is None
    assert "no episode finished in 40 agent steps" in summary["note"] and "windows are 100 agent steps" in summary["note"]
    assert f"run directory: {commands.run}" in commands.first_out and summary["note"] in commands.first_out
    assert commands.first_png_bytes > 0


def test_end_of_run_names_the_references_and_the_next_commands(commands: Commands) -> None:
    # The second command, which resumed the first and trained to 200 agent steps.
    run, out = commands.run, commands.second_out
    summary = json.loads((run / "summary.json").read_text())
    assert summary["agent_steps"] == 200
    assert "note" not in summary and summary["final_score"] is not None
    # tiny's registered references (navrl.envs.registry), whatever the options of the run
    assert (summary["random_score"], summary["scripted_score"]) == (10.0, 140.0)
    assert f"final score {summary['final_score']:.1f} per episode" in out
    assert "uniform random 10.0, scripted controller 140.0" in out
    assert f"navrl-eval run_dir={run}" in out and f"navrl-report {run}" in out
    from matplotlib.image import imread
    assert imread(run / "curve.png").shape[2] in (3, 4)
