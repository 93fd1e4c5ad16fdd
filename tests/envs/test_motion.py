"""ioquake3's movement and DeepMind Lab's look rate, against hand-computed values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from navrl.envs.motion import CLOCK_HZ, FRAME_S, Motion

CLOCK = FRAME_S * CLOCK_HZ  # engine seconds per second of the env's clock: 0.96


def test_speed_from_rest_follows_pm_friction_and_pm_accelerate():
    motion = Motion()
    # By hand (units of 100 per engine second): frame 1 gains 10 * 0.016 * 320 = 51.2;
    # frame 2 loses max(51.2, 100) * 6 * 0.016 = 9.6 to friction, then gains 51.2: 92.8.
    expected = [51.2, 92.8, 134.4, 172.7, 207.3, 238.6, 266.9, 292.5, 315.6, 320.0]
    vx, speeds = 0.0, []
    for _ in expected:
        vx, vy = motion.walk(vx, 0.0, 1.0, 0.0)
        assert vy == 0.0
        speeds.append(vx / CLOCK * 100)
    np.testing.assert_allclose(speeds, expected, atol=0.06)
    assert motion.walk(vx, 0.0, 1.0, 0.0)[0] == pytest.approx(vx)  # top speed holds
    assert motion.top_speed == pytest.approx(3.072)  # 0.0512 cells a frame, 60 frames a second


def test_friction_alone_stops_the_agent_in_about_22_frames():
    motion = Motion()
    vx, frames, slid = 3.2 * CLOCK, 0, 0.0
    while vx > 0:
        vx, _ = motion.walk(vx, 0.0, 0.0, 0.0)
        slid += vx / CLOCK_HZ
        frames += 1
    assert 20 <= frames <= 23 and slid == pytest.approx(0.41, abs=0.03)


def test_acceleration_is_relative_to_the_commanded_direction():
    motion = Motion()
    # Moving at top speed along x and commanded along y: friction, then up to 0.512 along y.
    vx, vy = motion.walk(3.2 * CLOCK, 0.0, 0.0, 1.0)
    assert vx / CLOCK == pytest.approx(3.2 * (1 - 6 * 0.016))
    assert vy / CLOCK == pytest.approx(0.512)


def test_look_value_20_turns_about_127_degrees_per_second():
    assert math.degrees(Motion().turn_rate) == pytest.approx(0.1056 * 20 * 60)  # 126.7
    assert math.degrees(Motion(look_pixels=57).turn_rate) == pytest.approx(361, abs=1)  # actions.md: ~57 is 360


def test_bad_motion_values_are_refused():
    with pytest.raises(ValueError, match="motion.speed"):
        Motion(speed=-1.0)
