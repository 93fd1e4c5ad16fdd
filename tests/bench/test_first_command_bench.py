"""The first command's check: which runs it makes, when a run counts as learned, and its committed table."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from tests.conftest import benchmark_script

bench = benchmark_script("first_command")


def _summary(run_dir: Path, final: float | None, **extra) -> None:
    run_dir.mkdir(parents=True)
    (run_dir / "curve.csv").write_text("agent_steps,env_steps,episodes,mean_return\n")
    (run_dir / "summary.json").write_text(json.dumps({"auc": None if final is None else final / 2,
                                                      "final_score": final, "wall_s": 100.0, **extra}))


def test_the_seeds_check_is_ten_async_seeds_seed_0_three_times_and_five_sync_seeds() -> None:
    names = [name for name, _ in bench.runs("seeds")]
    assert names[:10] == [f"async-seed{s}" for s in range(10)]
    assert names[10:12] == ["async-seed0-r2", "async-seed0-r3"]
    assert dict(bench.runs("seeds"))["sync-seed4"] == ["seed=4", "trainer.collector=sync"]
    assert len(names) == 17 and len(set(names)) == 17
    assert [n for n, _ in bench.runs("slow-learner")] == [f"slow-learner-seed{s}" for s in range(5)]
    with pytest.raises(SystemExit, match="unknown check 'fast'"):
        bench.runs("fast")


def test_a_run_learned_when_its_final_is_at_least_four_times_random(tmp_path: Path) -> None:
    _summary(tmp_path / "async-seed0", 39.0, policy_lag_mean=0.5, policy_lag_max=2, chunks_replaced=3,
             chunks_learned=100)
    _summary(tmp_path / "async-seed1", 40.0)
    _summary(tmp_path / "async-seed0-r2", None)  # no finished episode
    _summary(tmp_path / "sync-seed0", 80.0)
    result = bench.table(tmp_path)
    assert result["groups"]["async"] == {"runs": 3, "learned": 1, "final_min": 0.0, "final_max": 40.0}
    assert result["groups"]["sync"]["learned"] == 1
    md = (tmp_path / "first_command.md").read_text()
    assert "| async | 1 of 3 | 0.0-40.0 |" in md and "| async-seed0 | 19.5 | 39.0 | 100 | 0.50 / 2 | 3 / 100 |" in md


def test_the_early_diagnostics_are_the_first_50k_agent_steps(tmp_path: Path) -> None:
    (tmp_path / "curve.csv").write_text("agent_steps,env_steps,episodes,mean_return\n"
                                        "25000,100000,10,20.0\n50000,200000,30,40.0\n62500,250000,10,90.0\n")
    scalars = tmp_path / "logs" / "train" / "scalars"
    scalars.mkdir(parents=True)
    (scalars / "grad_norm.csv").write_text("1600,10.0\n3200,50.0\n4800,60.0\n60000,100.0\n")
    e = bench.early(tmp_path)
    assert e["return"] == (10 * 20.0 + 30 * 40.0) / 40  # episodes weigh each window
    assert (e["grad_norm"], e["clipped"]) == (50.0, 2 / 3)  # the update after 50k is left out
    assert e["entropy"] is None and e["explained_variance"] is None  # not logged


def test_finished_runs_are_kept_not_trained_again(tmp_path: Path, monkeypatch) -> None:
    trained = []
    monkeypatch.setattr(bench, "train", lambda out, check, name, overrides: trained.append(name))
    for name, _ in bench.runs("seeds")[1:]:
        _summary(tmp_path / name, 50.0)
    bench.main(["--out", str(tmp_path)])
    assert trained == ["async-seed0"]


def test_the_committed_tables_are_what_the_command_builds(tmp_path: Path) -> None:
    for name in ("tiny-first-command", "tiny-first-command-init", "tiny-first-command-torch-init"):
        directory = bench.OUT.with_name(name)
        committed = directory / "first_command.md"
        if not committed.exists():
            continue
        copy = tmp_path / directory.name
        for summary in directory.glob("*/summary.json"):
            run = summary.parent
            shutil.copytree(run, copy / run.name, ignore=shutil.ignore_patterns("checkpoints", "eval*", "*.png"))
        bench.table(copy)
        built = (copy / "first_command.md").read_text().splitlines()[1:]  # the first line names the directory
        assert built == committed.read_text().splitlines()[1:], f"rebuild {committed}: python benchmarks/first_command.py --table"
