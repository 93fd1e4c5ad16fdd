"""Culling leaves the first-person frame unchanged, pixel for pixel, and does cull."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
import torch

import navrl
from navrl import keys
from navrl.envs import MazeConfig, MazeEnv, parse_layout
from navrl.envs.camera import FirstPersonCamera
from navrl.envs.culling import CULLED_GROUP, ViewCuller


def _set_pose(env: MazeEnv, x: float, y: float, yaw: float) -> None:
    env.data.qpos[:] = (x, y, yaw)
    mujoco.mj_forward(env.model, env.data)


@pytest.mark.parametrize("maze", ["static_large", "i_maze", "seek_avoid", "stairway_to_melon", "procedural"])
def test_culled_frames_equal_plain_frames(maze: str) -> None:
    kwargs = {"size": (7, 7)} if maze == "procedural" else {}
    env = navrl.make_env(maze, seed=1, width=48, height=36, **kwargs)  # wider than tall: the horizontal FOV
    td = env.reset()
    env._render()
    plain = FirstPersonCamera(env.model, 48, 36, cull=False)
    in_view = ViewCuller(env.model, env._camera._camera.fixedcamid, 48, 36)  # view culling only
    groups = env.model.geom_group.copy()
    try:
        actions = torch.randint(0, 8, (200,), generator=torch.Generator().manual_seed(2))
        drawn, ahead = 0, 0
        for a in actions:
            td.set(keys.ACTION, a)
            _, td = env.step_and_maybe_reset(td)
            assert np.array_equal(env._camera.render(env.data), plain.render(env.data))
            drawn += int((~env._camera.culled(env.data)).sum())
            ahead += int((~in_view.culled(env.data)).sum())
        assert drawn <= ahead
        if maze in ("static_small", "static_large", "hidden_goal"):
            assert drawn < 0.6 * ahead  # in mazes, occlusion culls well beyond the view wedge
        elif maze in ("i_maze", "procedural"):  # small (5 x 7, 7 x 7 cells): less to hide
            assert drawn < 0.9 * ahead
        assert np.array_equal(env.model.geom_group, groups)  # groups restored: depth rays rely on them
        assert CULLED_GROUP not in groups
    finally:
        plain.close()
        env.close()


def _corridor_env() -> MazeEnv:
    # A corridor closed by a wall at column 6; an apple on either side of that wall.
    text = "#########\n#P..GA#A#\n#########"
    return MazeEnv(parse_layout(text), MazeConfig(width=32, height=32), seed=0)


def test_a_wall_hides_what_is_behind_it_and_not_what_is_before_it() -> None:
    env = _corridor_env()
    env.reset()
    env._render()
    x, y = env.layout.to_world(1, 1)
    _set_pose(env, x, y, 0.0)  # looking east, down the corridor
    culled = env._camera.culled(env.data)
    name = {g: env.model.geom(g).name for g in range(env.model.ngeom)}
    fruit = sorted((env.data.geom_xpos[g, 0], g) for g in range(env.model.ngeom) if name[g].startswith("fruit_"))
    (_, before), (_, behind) = fruit
    assert not culled[before] and culled[behind]
    assert not culled[env.model.geom("floor").id] and not culled[env.model.geom("sky").id]
    assert culled[env.model.geom("agent").id]  # the camera's own body
    walls = [g for g in range(env.model.ngeom) if name[g].startswith("wall_")]
    drawn_walls = [g for g in walls if not culled[g]]
    assert drawn_walls and len(drawn_walls) < len(walls)
    # Turned round, the east wall and the apple before it are out of view.
    _set_pose(env, x, y, math.pi)
    assert env._camera.culled(env.data)[before]
    env.close()


def test_rays_at_wall_corners_leave_the_frame_unchanged() -> None:
    """Column rays on and a hair beside wall corners: the nudged rays and the tie check at work.

    Aiming a column at a random corner often lines up further corners on the same ray,
    where three walls meet and tie in depth.
    """
    env = navrl.make_env("static_small", seed=0, width=40, height=30)
    env.reset()
    env._render()
    plain = FirstPersonCamera(env.model, 40, 30, cull=False)
    walls = [g for g in range(env.model.ngeom) if env.model.geom(g).name.startswith("wall_")]
    tan_x = math.tan(math.radians(45)) * 40 / 30
    rng = np.random.default_rng(0)
    differing, tested = [], 0
    try:
        for r, c in [env.layout.floor[i] for i in rng.choice(len(env.layout.floor), 30, replace=False)]:
            x, y = env.layout.to_world(r, c)
            for g in rng.choice(walls, 6, replace=False):
                pos, size = env.model.geom_pos[g], env.model.geom_size[g]
                cx, cy = pos[0] + size[0] * rng.choice([-1, 1]), pos[1] + size[1] * rng.choice([-1, 1])
                column = int(rng.integers(40))
                for offset in (-3e-3, -1e-3, -3e-4, 0.0, 3e-4, 1e-3, 3e-3):  # pixels from the column's centre
                    u = (2 * (column + offset) + 1) / 40 - 1
                    _set_pose(env, x, y, math.atan2(cy - y, cx - x) + math.atan(u * tan_x))
                    if not np.array_equal(env._camera.render(env.data), plain.render(env.data)):
                        differing.append((x, y, int(g), column, offset))
                    tested += 1
    finally:
        plain.close()
        env.close()
    assert tested == 1260 and not differing


def test_occluders_must_be_level_boxes_of_one_height() -> None:
    env = _corridor_env()
    model = env.model
    cam = model.camera("eye").id
    with pytest.raises(ValueError, match="unrotated boxes"):
        ViewCuller(model, cam, 32, 32, occluders=[model.geom("goal").id])
    wall = model.geom("wall_0").id
    with pytest.raises(ValueError, match="same heights"):
        ViewCuller(model, cam, 32, 32, occluders=[wall, model.geom("floor").id])
    env.close()
