"""``navrl-eval`` in-process: Hydra composes conf/eval.yaml, evaluates, prints; bad input exits with the fix."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import pytest

from navrl.cli.eval import main, summary_line


@pytest.fixture
def cwd(tmp_path, monkeypatch) -> Path:
    """An empty working directory: navrl-eval must leave it empty (no Hydra outputs)."""
    folder = tmp_path / "cwd"
    folder.mkdir()
    monkeypatch.chdir(folder)
    return folder


def _run(monkeypatch, *args: str) -> None:
    monkeypatch.setattr(sys, "argv", ["navrl-eval", *args])
    main()


def test_navrl_eval_writes_eval_json_and_prints_the_headline(tmp_path, trained_run, cwd, monkeypatch,
                                                              capsys) -> None:
    run = Path(shutil.copytree(trained_run, tmp_path / "run"))
    _run(monkeypatch, f"run_dir={run}", "episodes=2", "policy=greedy", "video=false", "figures=false",
         "references=false", "maze_options.episode_steps=80")
    result = json.loads((run / "eval.json").read_text())
    assert result["episodes"] == 2 and result["policy"] == "greedy"
    # 80 env steps at an action repeat of 4; a goal's respawn ends its action early, so an episode may take more.
    assert 20 <= result["agent_steps_per_episode"] < 25
    assert result["maze_options"]["episode_steps"] == 80
    out = capsys.readouterr().out
    assert "navrl-eval: score" in out and "goals " in out and str(run / "eval.json") in out
    assert list(cwd.iterdir()) == []


@pytest.mark.parametrize("args, message", [
    (["episodes=0"], "episodes must be a positive integer"),
    (["policy=argmax"], "policy must be 'sample'"),
    (["checkpoint=/nonexistent/last.pt"], "no checkpoint at /nonexistent/last.pt"),
])
def test_bad_input_exits_with_one_line_naming_the_fix(tmp_path, trained_run, cwd, monkeypatch, args,
                                                      message) -> None:
    with pytest.raises(SystemExit) as exit_:
        _run(monkeypatch, f"run_dir={trained_run}", *args)
    assert str(exit_.value.code).startswith("navrl-eval: ") and message in str(exit_.value.code)
    assert list(cwd.iterdir()) == [] and not (trained_run / "eval.json").exists()


def test_run_dir_is_required(cwd, monkeypatch) -> None:
    with pytest.raises(SystemExit, match="run_dir is required: navrl-eval run_dir=RUN_DIR"):
        _run(monkeypatch, "episodes=3")


@pytest.mark.slow
def test_navrl_train_then_navrl_eval(tmp_path, cwd, monkeypatch) -> None:
    """The whole pipeline through both console scripts (spawns a collector process: 8 s on idle cores)."""
    from navrl.cli.train import main as train_main

    run = tmp_path / "trained"
    monkeypatch.setattr(sys, "argv", [
        "navrl-train", "maze=tiny", "maze.options.width=32", "maze.options.height=32",
        "maze.options.episode_steps=120", "agent=nav_a3c_d1d2l", "trainer=batched", "trainer.chunk_len=20",
        "trainer.num_workers=1", "trainer.envs_per_worker=2", "trainer.total_steps=80", "curve_window=40",
        "progress=false", "logger=none", f"hydra.run.dir={run}"])
    train_main()
    _run(monkeypatch, f"run_dir={run}", "episodes=3", "reference_episodes=1")
    result = json.loads((run / "eval.json").read_text())
    assert result["trained_agent_steps"] == 80 and result["episodes"] == 3
    assert {Path(f).name for f in result["files"]} == {
        "trajectories.png", "value.png", "position_decoding.png", "depth.png", "loop_closure.png", "episode.mp4"}


def test_help_lists_the_eval_options(cwd, monkeypatch, capsys) -> None:
    with pytest.raises(SystemExit) as exit_:
        _run(monkeypatch, "--help")
    out = capsys.readouterr().out
    assert exit_.value.code == 0 and "navrl-eval run_dir=RUN_DIR" in out and "episodes: 100" in out
    assert "trainer:" not in out  # navrl-train's groups are not navrl-eval's options


def test_conf_eval_yaml_holds_exactly_the_evalconfig_defaults() -> None:
    import dataclasses
    from importlib import resources

    from omegaconf import OmegaConf

    from navrl.evaluate.config import EvalConfig

    conf = OmegaConf.to_container(OmegaConf.load(resources.files("navrl.conf") / "eval.yaml"))
    values = {k: v for k, v in conf.items() if k not in ("defaults", "hydra")}
    fields = {f.name: f for f in dataclasses.fields(EvalConfig)}
    assert set(values) == set(fields)
    for name, value in values.items():
        if name == "run_dir":
            assert value == "???"
        elif name == "maze_options":
            assert all(v is None for v in value.values())  # declared so that plain overrides work
        else:
            assert value == fields[name].default, name


@pytest.mark.parametrize("later", [None, 0.25])
def test_the_summary_line_names_the_arm_choice_only_where_there_is_one(later) -> None:
    result = {"score": 80.0, "goals": 100, "episodes": 100, "latency_first_s": 7.0, "latency_later_s": 6.8,
              "arm_choice_first": 0.3 if later else None, "arm_choice_later": later,
              "position_accuracy": 0.8, "position_chance": 0.05, "loop_closure_f1": None, "depth_accuracy": 0.79}
    line = summary_line(result)
    assert ("goal's arm first 30% : 25%" in line) == (later is not None)
    assert "latency 1:>1 7 s : 6.8 s" in line
    assert line.startswith("score 80 (n/a of scripted n/a, random n/a)")  # no references measured
