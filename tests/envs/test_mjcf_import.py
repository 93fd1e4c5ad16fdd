"""Building a maze leaves dm_control's renderer unmade, and dm_control still renders afterwards.

A fresh interpreter each: what matters is the order in which the imports happen.
"""

from __future__ import annotations

import os
import subprocess
import sys

SCRIPT = """
import sys
import navrl
env = navrl.make_env("tiny", width=16, height=16)
env.reset()  # navrl's camera renders through its own EGL context
from dm_control import _render
print("backend after build:", _render.BACKEND)
from dm_control.mujoco import Physics
xml = '<mujoco><worldbody><light pos="0 0 3"/><geom type="sphere" size="0.5" rgba="1 0 0 1"/></worldbody></mujoco>'
image = Physics.from_xml_string(xml).render(16, 16)
print("backend after render:", _render.BACKEND, "red:", int(image[8, 8, 0]))
"""


def test_building_a_maze_makes_no_dm_control_renderer_and_dm_control_still_renders() -> None:
    env = {**os.environ, "MUJOCO_GL": "egl"}
    out = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert "backend after build: off" in lines  # no second EGL display beside the camera's
    after = [line for line in lines if line.startswith("backend after render:")]
    assert after and after[0].split()[3] == "egl" and int(after[0].split()[-1]) > 100
