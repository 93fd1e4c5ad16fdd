"""View culling leaves the first-person frame unchanged, pixel for pixel, and does cull."""

from __future__ import annotations

import numpy as np
import pytest
import torch

import navrl
from navrl import keys
from navrl.envs.camera import CULLED_GROUP, FirstPersonCamera


@pytest.mark.parametrize("maze", ["static_large", "seek_avoid", "stairway_to_melon"])
def test_culled_frames_equal_plain_frames(maze: str) -> None:
    env = navrl.make_env(maze, seed=1, width=48, height=36)  # a wider-than-tall view: the horizontal FOV
    td = env.reset()
    env._render()
    plain = FirstPersonCamera(env.model, 48, 36, cull=False)
    try:
        actions = torch.randint(0, 8, (150,), generator=torch.Generator().manual_seed(2))
        culled_any = False
        groups = env.model.geom_group.copy()
        for a in actions:
            td.set(keys.ACTION, a)
            _, td = env.step_and_maybe_reset(td)
            culled_any |= bool(env._camera._out_of_view(env.data).sum() > 1)
            assert np.array_equal(env._camera.render(env.data), plain.render(env.data))
        assert culled_any
        assert np.array_equal(env.model.geom_group, groups)  # groups restored: depth rays rely on them
        assert CULLED_GROUP not in groups
    finally:
        plain.close()
        env.close()


def test_geoms_behind_the_camera_are_culled_and_ahead_kept() -> None:
    env = navrl.make_env("static_large", seed=0, width=32, height=32)
    env.reset()
    env._render()
    x, y, yaw = env.pose
    out = env._camera._out_of_view(env.data)
    offset = env.data.geom_xpos[:, :2] - np.array([x, y])
    ahead = offset @ np.array([np.cos(yaw), np.sin(yaw)])
    dist = np.hypot(*offset.T)
    radius = env.model.geom_rbound
    clearly_behind = (ahead < -radius) & (dist > radius)
    on_axis = (np.abs(offset @ np.array([-np.sin(yaw), np.cos(yaw)])) < 0.1) & (ahead > 0)
    assert clearly_behind.any() and out[clearly_behind].all()
    assert not out[on_axis & ~env._camera._own].any()
    assert out[env._camera._own].all()  # the agent's own sphere
    env.close()
