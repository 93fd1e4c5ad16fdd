"""The agent's motion as DeepMind Lab's: ioquake3's ground movement and look actions.

DeepMind Lab runs ioquake3's player movement unchanged (``engine/code/game/bg_pmove.c``,
``PM_WalkMove``): every frame, friction, then acceleration towards the commanded
direction. In cells (100 units) and engine seconds:

- friction (``PM_Friction``): ``drop = max(v, stop_speed) * friction * dt``, the speed
  scaled to ``max(v - drop, 0)``; below 0.01 cells/s the agent stops;
- acceleration (``PM_Accelerate``): ``add = speed - v . wish`` and, if positive, the
  velocity gains ``min(add, accelerate * dt * speed)`` along ``wish``.

``g_speed`` 320 (``g_main.c``), ``pm_accelerate`` 10, ``pm_friction`` 6 and
``pm_stopspeed`` 100 (``bg_pmove.c``). DeepMind Lab's frames at 60 per second are 16 ms
of engine time (``dmlab_connect.c``: ``round(0.96 * 1000 / fps)``), so the top speed
is 3.2 cells per engine second, 0.0512 cells per frame: 3.072 cells per second of the
env's 60 Hz clock; it is reached in 10 frames from rest.

Looking has no inertia in ioquake3: a look value of ``N`` pixels per frame turns
``0.1056 N`` degrees each 16 ms frame (``dmlab_connect.c``: 0.11 degrees per pixel at 60
fps per 1000 ms). The paper gives no value; its public re-implementations and
DeepMind Lab's own ``python/random_agent.py`` use 20, 2.112 degrees a frame, 126.7
degrees per second.
"""

from __future__ import annotations

import dataclasses
import math

FRAME_S = 0.016  # engine seconds per 60 Hz frame (DeepMind Lab's round(0.96 * 1000 / 60) ms)
CLOCK_HZ = 60  # env steps per second of the env's clock


@dataclasses.dataclass(frozen=True)
class Motion:
    """ioquake3's ground movement constants, in cells and engine seconds, and the look rate.

    Args:
        speed: ``g_speed``, cells per engine second (320 units).
        accelerate: ``pm_accelerate``, per second.
        friction: ``pm_friction``, per second.
        stop_speed: ``pm_stopspeed``, cells per second (100 units): friction's floor.
        look_pixels: the look actions' value, pixels per frame.
        frame_s: engine seconds per env step of the 60 Hz clock.
    """

    speed: float = 3.2
    accelerate: float = 10.0
    friction: float = 6.0
    stop_speed: float = 1.0
    look_pixels: float = 20.0
    frame_s: float = FRAME_S

    def __post_init__(self) -> None:
        for name in ("speed", "accelerate", "friction", "stop_speed", "look_pixels", "frame_s"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or isinstance(value, bool) or value < 0:
                raise ValueError(f"motion.{name} must be a number >= 0, got {value!r}")

    @property
    def turn_rate(self) -> float:
        """Radians per second of the env's clock that a look action turns (0.0066 degrees per pixel-ms)."""
        return math.radians(0.0066 * 1000 * self.frame_s * self.look_pixels) * CLOCK_HZ

    @property
    def top_speed(self) -> float:
        """Top speed in cells per second of the env's clock (3.072 at the defaults)."""
        return self.speed * self.frame_s * CLOCK_HZ

    def walk(self, vx: float, vy: float, wish_x: float, wish_y: float) -> tuple[float, float]:
        """The planar velocity after one frame of friction and acceleration towards ``wish``.

        Args:
            vx, vy: world velocity, cells per second of the env's clock (MuJoCo's ``qvel``).
            wish_x, wish_y: commanded direction in the world, unit length or zero.

        Returns:
            the new velocity, in the same units.
        """
        clock = self.frame_s * CLOCK_HZ  # engine seconds per clock second
        vx, vy = vx / clock, vy / clock
        v = math.hypot(vx, vy)
        if v < 0.01:
            vx = vy = 0.0
        else:
            drop = max(v, self.stop_speed) * self.friction * self.frame_s
            scale = max(v - drop, 0.0) / v
            vx, vy = vx * scale, vy * scale
        if wish_x or wish_y:
            add = self.speed - (vx * wish_x + vy * wish_y)
            if add > 0:
                gain = min(add, self.accelerate * self.frame_s * self.speed)
                vx, vy = vx + gain * wish_x, vy + gain * wish_y
        return vx * clock, vy * clock
