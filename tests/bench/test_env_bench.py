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


def test_the_depth_image_cost_compares_the_two_rates() -> None:
    from navrl.bench.env import _depth_image_cost

    assert steps_per_second("tiny", 20, width=32, height=32, warmup=5, depth_image=True) > 0
    cost = _depth_image_cost([1000.0, 900.0, 1100.0], [800.0, 1000.0])
    assert cost == {"agent_steps_per_s": 900.0, "runs": [800.0, 1000.0], "ratio_to_plain": 0.9,
                    "extra_ms_per_agent_step": round(1e3 / 900 - 1.0, 4)}
