"""``navrl-bench env`` times real steps and reports every part of one."""

from __future__ import annotations

from navrl.bench.env import breakdown, steps_per_second


def test_breakdown_times_every_part_of_a_step() -> None:
    parts = breakdown("tiny", 30, width=32, height=32)
    timed = ("total", "env_step_body", "render", "culling", "physics", "rewards")
    assert set(timed) <= set(parts) and all(parts[k] > 0 for k in timed)
    assert abs(parts["torchrl_step_overhead"] - (parts["total"] - parts["env_step_body"])) < 1e-3


def test_steps_per_second_is_a_rate_of_real_steps() -> None:
    assert 0 < steps_per_second("tiny", 30, width=32, height=32, warmup=5) < 1e5
