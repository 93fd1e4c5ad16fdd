"""Real sweeps of tiny runs through ``navrl-train -m sweep=random64``: basic, joblib, submitit_local (SPEC 5).

Each trial is a real A3C run (one worker, tiny maze at 32 px, 100 agent steps of
30-step episodes): the sweep writes one run directory per trial with its sampled
values, ``trials.csv``, and Optuna's ``optimization_results.yaml``.
"""

from __future__ import annotations

import csv
import functools
import json
import sys
from pathlib import Path

import pytest
import yaml

import navrl.cli.train
from navrl.cli.report import main as report_main
from navrl.cli.train import main
from navrl.sweep import run_trial

TINY = ["maze=tiny", "maze.options.width=32", "maze.options.height=32", "maze.options.episode_steps=120",
        "agent=nav_a3c_d2", "trainer.num_workers=1", "trainer.total_steps=100", "curve_window=50",
        "progress=false", "logger=none"]


def _sweep(monkeypatch, sweep_dir: Path, *extra: str) -> None:
    monkeypatch.setattr(sys, "argv", ["navrl-train", "-m", "sweep=random64", *TINY, f"hydra.sweep.dir={sweep_dir}",
                                      *extra])
    main()


def _trials(sweep_dir: Path) -> list[Path]:
    return sorted((p for p in sweep_dir.iterdir() if p.name.isdigit()), key=lambda p: int(p.name))


def _check_sweep(sweep_dir: Path, n: int) -> list[dict]:
    """n trial dirs with finished runs of distinct sampled values; trials.csv and Optuna's result agree."""
    trials = _trials(sweep_dir)
    assert [p.name for p in trials] == [str(i) for i in range(n)]
    configs = [json.loads((p / "train_config.json").read_text()) for p in trials]
    summaries = [json.loads((p / "summary.json").read_text()) for p in trials]
    assert all(s["agent_steps"] >= 100 and s["auc"] is not None for s in summaries)
    lrs = [c["lr"] for c in configs]
    entropies = [c["loss"]["entropy_coeff"] for c in configs]
    assert len(set(lrs)) == n and all(1e-4 <= lr <= 5e-4 for lr in lrs)
    assert len(set(entropies)) == n and all(1e-4 <= e <= 1e-3 for e in entropies)
    assert all(c["chunk_len"] in (50, 75) and c["loss"]["beta_d2"] in (1, 3.33, 10) for c in configs)
    assert all(c["trainer"] == "a3c" and c["maze"]["options"]["width"] == 32 for c in configs)
    with (sweep_dir / "trials.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert sorted(float(r["lr"]) for r in rows) == sorted(lrs) and {r["status"] for r in rows} == {"finished"}
    best = yaml.safe_load((sweep_dir / "optimization_results.yaml").read_text())
    assert best["best_value"] == max(s["auc"] for s in summaries)
    return summaries


def test_basic_sweep_continues_without_retraining(tmp_path, monkeypatch, capsys) -> None:
    sweep_dir = tmp_path / "sweep"
    _sweep(monkeypatch, sweep_dir, "hydra.sweeper.n_trials=1")  # a sweep stopped after one trial
    first = {p.name: (p / "summary.json").stat().st_mtime_ns for p in _trials(sweep_dir)}
    assert list(first) == ["0"]
    _sweep(monkeypatch, sweep_dir, "hydra.sweeper.n_trials=2")  # continued: the same samples, one more trial
    _check_sweep(sweep_dir, 2)
    again = {p.name: (p / "summary.json").stat().st_mtime_ns for p in _trials(sweep_dir)}
    assert {k: again[k] for k in first} == first  # trial 0 was not trained again

    report_main([str(sweep_dir), "--out", str(tmp_path / "report"), "--formats", "png"])
    assert "| **tiny** | Nav A3C+D2 | 2 |" in capsys.readouterr().out
    assert (tmp_path / "report" / "curves_tiny.png").stat().st_size > 5_000


def test_joblib_sweep_runs_trials_in_parallel_processes(tmp_path, monkeypatch) -> None:
    sweep_dir = tmp_path / "sweep"
    _sweep(monkeypatch, sweep_dir, "launcher=joblib", "hydra.launcher.n_jobs=2", "hydra.sweeper.n_trials=2")
    _check_sweep(sweep_dir, 2)
    trials = _trials(sweep_dir)
    choices = [yaml.safe_load((p / ".hydra" / "hydra.yaml").read_text())["hydra"]["runtime"]["choices"]
               for p in trials]
    assert {c["hydra/launcher"] for c in choices} == {"joblib"}
    # Trials 0 and 1 ran at once: each started before the other finished.
    started = [(p / "train_config.json").stat().st_mtime for p in trials[:2]]
    finished = [(p / "summary.json").stat().st_mtime for p in trials[:2]]
    assert started[0] < finished[1] and started[1] < finished[0]


def test_crashed_trial_is_recorded_and_the_others_go_on(tmp_path, monkeypatch) -> None:
    def train(cfg, run_dir):
        run_dir = Path(run_dir)
        if run_dir.name == "1":
            raise FloatingPointError("loss diverged")
        curve = run_dir / "curve.csv"
        curve.write_text(f"agent_steps,env_steps,episodes,mean_return\n{cfg.total_steps},0,1,{cfg.lr * 1e4}\n")
        summary = {"auc": cfg.lr * 1e4, "final_score": 0.0, "agent_steps": cfg.total_steps, "agent": "nav_a3c_d2",
                   "maze": "tiny"}
        (run_dir / "summary.json").write_text(json.dumps(summary))
        (run_dir / "train_config.json").write_text(json.dumps(cfg.to_dict(), default=str))
        return summary

    monkeypatch.setattr(navrl.cli.train, "run_trial", functools.partial(run_trial, train_fn=train))
    sweep_dir = tmp_path / "sweep"
    _sweep(monkeypatch, sweep_dir, "hydra.sweeper.n_trials=3")
    trials = _trials(sweep_dir)
    assert [(p / "summary.json").exists() for p in trials] == [True, False, True]
    failure = json.loads((trials[1] / "failed.json").read_text())
    assert failure["error"] == "FloatingPointError: loss diverged" and "sweep=random64" in failure["overrides"]
    with (sweep_dir / "trials.csv").open() as f:
        rows = {Path(r["path"]).name: r for r in csv.DictReader(f)}
    assert rows["1"]["status"] == "failed" and rows["1"]["error"] == "FloatingPointError: loss diverged"
    assert rows["0"]["status"] == rows["2"]["status"] == "finished"


@pytest.mark.slow
def test_submitit_local_sweep(tmp_path, monkeypatch) -> None:
    sweep_dir = tmp_path / "sweep"
    _sweep(monkeypatch, sweep_dir, "launcher=submitit_local", "hydra.sweeper.n_trials=3")
    _check_sweep(sweep_dir, 3)
    assert (sweep_dir / ".submitit").is_dir()
