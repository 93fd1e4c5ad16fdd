"""``navrl-bench train``: the benchmarked config is the shipped one, and a tiny benchmark reports sane rates."""

from __future__ import annotations

import json
import math

import pytest

from navrl.bench.train import env_processes, run, train_config


def test_train_config_is_the_composed_default() -> None:
    batched = train_config("batched", width=32, height=40, steps=1234)
    assert (batched.trainer, batched.maze.name, batched.agent.name) == ("batched", "tiny", "nav_a3c_d2")
    assert batched.maze.kwargs() == {"width": 32, "height": 40}
    assert (batched.total_steps, batched.logger, batched.progress) == (1234, "", False)
    # conf/trainer/batched.yaml, not TrainConfig's dataclass defaults.
    assert (batched.chunk_len, batched.lr, batched.optimizer, batched.envs_per_worker) == (10, 3e-4, "adam", 8)
    assert env_processes(batched) == 2
    a3c = train_config("a3c", maze="static_small")
    assert (a3c.maze.name, a3c.maze.kwargs()["width"], a3c.chunk_len, a3c.num_workers) == ("static_small", 84, 50, None)
    assert a3c.loss["beta_d1"] == 3.33  # config.yaml's loss block


def test_rates_come_from_the_difference_of_two_budgets(monkeypatch) -> None:
    import navrl.bench.train as bench

    runs = iter([(480, 10.0), (960, 14.0)])  # (agent steps, wall_s) of the B and 2B runs
    monkeypatch.setattr(bench, "_train", lambda cfg: next(runs))
    monkeypatch.setattr(bench, "steps_per_second", lambda maze, steps, **kw: 500.0)
    monkeypatch.setattr(bench, "parallel_steps_per_second", lambda maze, steps, n, **kw: 400.0 * n)
    parts = {"env_ms": 2.0, "acting_ms": 0.5, "learning_ms": 0.5, "sum_ms": 3.0, "bound_agent_steps_per_s": 600.0}
    monkeypatch.setattr(bench, "part_costs", lambda cfg, env_agent_steps_per_s: parts)
    result = bench.run(("batched",), steps=480, repeats=1, width=32, height=32)
    json.dumps(result)  # serialisable as it is
    assert (result["maze"], result["width"], result["steps"], result["repeats"]) == ("tiny", 32, 480, 1)
    assert result["env"]["agent_steps_per_s"] == 500.0
    assert result["env"]["processes"] == {"2": {"agent_steps_per_s": 800.0, "runs": [800.0]}}
    b = result["trainers"]["batched"]
    assert b["agent_steps_per_s"] == 120.0  # (960 - 480) / (14 - 10)
    assert b["start_up_s"] == [6.0]  # 10 - 480 / 120
    assert b["with_start_up_agent_steps_per_s"] == [round(960 / 14.0, 1)]
    assert (b["env_processes"], b["env_agent_steps_per_s"], b["ratio"]) == (2, 800.0, 0.15)
    assert b["core_ms_per_agent_step"] == parts and b["of_bound"] == 0.2  # 120 / 600


def test_part_costs_time_real_parts() -> None:
    from navrl.bench.costs import part_costs

    cfg = train_config("batched", width=32, height=32, steps=1000)
    costs = part_costs(cfg, env_agent_steps_per_s=800.0, repeats=3)
    assert costs["env_ms"] == 1.25
    assert costs["acting_batch"] == cfg.envs_per_worker and costs["learning_rows"] == 2 * cfg.envs_per_worker
    assert costs["acting_ms"] > 0 and costs["learning_ms"] > 0
    assert costs["sum_ms"] == pytest.approx(costs["env_ms"] + costs["acting_ms"] + costs["learning_ms"], abs=2e-3)
    assert costs["bound_agent_steps_per_s"] == pytest.approx(1000 * costs["cores"] / costs["sum_ms"], rel=1e-3)


def test_a_budget_too_small_to_see_steady_state_is_an_error(monkeypatch) -> None:
    import navrl.bench.train as bench

    runs = iter([(480, 10.0), (960, 9.5)])
    monkeypatch.setattr(bench, "_train", lambda cfg: next(runs))
    with pytest.raises(RuntimeError, match="raise the budget"):
        bench.training_steps_per_second(train_config("batched", steps=480))


@pytest.mark.slow
def test_tiny_benchmark_runs_end_to_end() -> None:
    result = run(("batched",), steps=2000, repeats=1, width=32, height=32)
    json.dumps(result)
    bench = result["trainers"]["batched"]
    rates = [result["env"]["agent_steps_per_s"], result["env"]["processes"]["2"]["agent_steps_per_s"],
             bench["agent_steps_per_s"], bench["env_agent_steps_per_s"], *bench["with_start_up_agent_steps_per_s"]]
    assert all(math.isfinite(r) and r > 0 for r in rates)
