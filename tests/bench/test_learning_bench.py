"""How the learning benchmark names its runs: the paper's ``*`` for reward clipping, one directory each."""

from __future__ import annotations

import json
from pathlib import Path
from types import ModuleType


def test_a_clipped_run_is_the_papers_star_agent_in_a_directory_of_its_own(learning_benchmark: ModuleType) -> None:
    bench = learning_benchmark
    plain = bench.train_config("nav_a3c", 1, ["maze=hidden_goal", "trainer=batched"])
    clipped = bench.train_config("nav_a3c", 1, ["maze=hidden_goal", "trainer=batched",
                                                "agent.options.reward_clip=true"])
    assert bench.run_name(plain) == ("nav_a3c", "nav_a3c-seed1")
    assert bench.run_name(clipped) == ("nav_a3c*", "nav_a3c-clip-seed1")
    assert bench.run_name(bench.train_config("ff_a3c", 0, ["agent.options.reward_clip=true"])) == (
        "ff_a3c*", "ff_a3c-clip-seed0")


def test_overrides_may_come_before_between_and_after_the_options(learning_benchmark: ModuleType) -> None:
    args = learning_benchmark.parse_args(["--maze", "hidden_goal", "trainer=batched", "--seeds", "0",
                                          "trainer.collector=sync", "--out", "x", "agent.options.reward_scale=0.1"])
    assert args.overrides == ["trainer=batched", "trainer.collector=sync", "agent.options.reward_scale=0.1"]
    assert (args.maze, args.seeds, str(args.out)) == ("hidden_goal", "0", "x")
    assert learning_benchmark.parse_args([]).overrides == ["trainer=batched"]


def test_a_finished_run_without_its_checkpoint_is_kept_not_trained_again(learning_benchmark: ModuleType,
                                                                         tmp_path: Path) -> None:
    bench = learning_benchmark
    cfg = bench.train_config("ff_a3c", 0, ["maze=tiny", "trainer=batched", "trainer.total_steps=1000"])
    run = tmp_path / "ff_a3c-seed0"
    run.mkdir()
    (run / "summary.json").write_text(json.dumps({"auc": 3.0, "agent_steps": 1000}))
    assert bench.finished_without_checkpoint(cfg, run) == {"auc": 3.0, "agent_steps": 1000}
    (run / "summary.json").write_text(json.dumps({"auc": 3.0, "agent_steps": 600}))  # cut: train refuses it
    assert bench.finished_without_checkpoint(cfg, run) is None
    (run / "checkpoints").mkdir()
    (run / "checkpoints" / "last.pt").write_bytes(b"")  # resumable: train resumes it
    (run / "summary.json").write_text(json.dumps({"auc": 3.0, "agent_steps": 1000}))
    assert bench.finished_without_checkpoint(cfg, run) is None
