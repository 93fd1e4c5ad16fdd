"""How the learning benchmark names its runs: the paper's ``*`` for reward clipping, one directory each."""

from __future__ import annotations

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
