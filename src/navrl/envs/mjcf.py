"""MJCF world of a layout: merged wall boxes, floor, sky, fruit, goal and the agent body.

Built with ``dm_control.mjcf`` (the element tree, its attribute checks and its XML
writer); the root model's names stay plain (``agent``, ``eye``, ``goal``,
``fruit_3``). Lengths are cells (``navrl.envs.geometry``): walls 1 high and
``WALL_THICKNESS`` thin in cell notation, the eye half a cell above the floor.

Rendering is tuned for speed on software EGL (SPEC section 9): no MSAA, no shadows,
no lights besides the headlight, wall squares merged into few boxes per region, and
the sky a flat emissive ceiling rather than a skybox (the skybox cost about 10 % of
the agent step: 704 -> 778 agent steps/s on static_small).
"""

from __future__ import annotations

import importlib
import os
import sys

import numpy as np

from navrl.envs.geometry import merge_walls
from navrl.envs.layout import Layout

# DeepMind Lab's sizes in cells of 100 units: walls 100 high (nav_maze_static_01.map),
# the eye ioquake3's DEFAULT_VIEWHEIGHT 26 above a player origin 24 above the floor
# (bg_public.h, MINS_Z), the player box 30 wide (bg_pmove.c's playerMins/Maxs).
WALL_HEIGHT = 1.0
EYE_HEIGHT = 0.5
AGENT_RADIUS = 0.15
AGENT_MASS = 1.0
SKY_HEIGHT = 2.0  # the ceiling that draws the sky: above the walls and the melons on them
SKY_RGBA = "0.45 0.58 0.78 1"
PANEL_PROUD = 0.01  # how far a cue panel's centre stands off its wall's face

# Group 0: the walls, what the depth rays and the camera's culling rays test. Group 1:
# props (fruit, goal, cues, sky). Group 2: the floor. Group 3: the agent's own
# collision geom, never rendered.
WALL_GROUP, PROP_GROUP, FLOOR_GROUP, AGENT_GROUP = 0, 1, 2, 3
WALL_PREFIX = "wall_"  # name prefix of the wall boxes (the camera's occluders)

# Per-region wall themes: (colour 1, colour 2) of a checker texture. Chosen to be
# distinct in hue and brightness so views of different regions differ.
WALL_THEMES = (
    ((0.55, 0.45, 0.35), (0.45, 0.36, 0.28)),  # sandstone
    ((0.25, 0.35, 0.60), (0.20, 0.28, 0.50)),  # blue
    ((0.55, 0.20, 0.20), (0.45, 0.15, 0.15)),  # brick red
    ((0.25, 0.50, 0.30), (0.20, 0.40, 0.24)),  # green
    ((0.60, 0.55, 0.25), (0.50, 0.45, 0.20)),  # ochre
    ((0.45, 0.30, 0.55), (0.36, 0.24, 0.45)),  # purple
    ((0.30, 0.55, 0.55), (0.24, 0.45, 0.45)),  # teal
    ((0.65, 0.65, 0.65), (0.50, 0.50, 0.50)),  # grey
    ((0.60, 0.40, 0.20), (0.48, 0.30, 0.15)),  # orange brown
    ((0.20, 0.20, 0.25), (0.30, 0.30, 0.35)),  # slate
)
CUE_COLOURS = (
    (1.0, 0.1, 0.1), (0.1, 0.9, 0.1), (0.1, 0.3, 1.0), (1.0, 1.0, 0.1), (1.0, 0.2, 1.0),
    (0.1, 1.0, 1.0), (1.0, 0.6, 0.1), (1.0, 1.0, 1.0), (0.1, 0.1, 0.1),
)
FRUIT_STYLE = {  # kind: (geom type, size, rgba, height above floor)
    "apple": ("sphere", "0.13", "0.2 0.9 0.2 1", 0.35),
    "strawberry": ("ellipsoid", "0.11 0.11 0.15", "1 0.15 0.3 1", 0.35),
    "lemon": ("ellipsoid", "0.15 0.11 0.11", "1 0.95 0.1 1", 0.35),
    "melon": ("sphere", "0.22", "0.55 0.85 0.25 1", 0.4),
}
GOAL_RGBA = "1 0.8 0.1 1"


def wall_boxes(layout: Layout) -> list[tuple[int, int, int, int, int]]:
    """The layout's wall characters merged into ``(row, col, n_rows, n_cols, region)`` rectangles.

    Cue walls get their own rectangle (their panel sits on them).
    """
    return merge_walls(layout.walls, layout.regions, [(r, c) for r, c, _ in layout.cues])


def wall_rects(layout: Layout) -> np.ndarray:
    """World ``(x0, x1, y0, y1)`` of every wall box, in ``wall_boxes`` order (``(B, 4)``)."""
    geo = layout.geometry
    return np.array([geo.box(r, c, h, w) for r, c, h, w, _ in wall_boxes(layout)], dtype=float).reshape(-1, 4)


def _mjcf():
    """``dm_control.mjcf``, imported without dm_control's renderer.

    dm_control picks and initialises an OpenGL backend when first imported (for EGL, a
    headless display; without MUJOCO_GL, GLFW, which warns without a display). navrl
    renders through its own EGL context (``navrl.envs.camera``), and with dm_control's
    display initialised before it every frame took twice as long on software EGL
    (render and read-back 0.33 -> 0.65 ms on static_small). So dm_control is imported
    with its renderer off, and picks its backend the first time something renders
    through it. A process that imported dm_control first keeps it as it was.
    """
    if "dm_control._render" in sys.modules:
        from dm_control import mjcf

        return mjcf
    backend = os.environ.get("MUJOCO_GL")
    os.environ["MUJOCO_GL"] = "disable"
    try:
        from dm_control import _render, mjcf
    finally:
        if backend is None:
            del os.environ["MUJOCO_GL"]
        else:
            os.environ["MUJOCO_GL"] = backend

    def renderer(*args, **kwargs):
        importlib.reload(_render)  # chooses (and initialises) the backend MUJOCO_GL names now
        return _render.Renderer(*args, **kwargs)

    _render.Renderer = renderer
    return mjcf


def build_mjcf(layout: Layout, *, width: int, height: int, fovy: float = 90.0, substeps: int = 2) -> str:
    """MJCF XML of ``layout`` with a first-person camera of ``width`` x ``height`` pixels.

    The agent moves on slide-x, slide-y and hinge-z joints without actuators or
    damping: the env sets its velocity every 60 Hz step as ioquake3 does
    (``navrl.envs.motion``) and MuJoCo's contacts keep it out of the walls.

    Args:
        layout: the maze.
        width, height: off-screen buffer size (the camera's image size).
        fovy: vertical field of view in degrees (90: DeepMind Lab's 90 degrees
            horizontal on a square image).
        substeps: physics steps per 60 Hz env step.
    """
    width_w, height_w = layout.extent
    root = _mjcf().RootElement(model=f"navrl_{layout.name}")
    root.compiler.angle = "radian"
    root.option.timestep = 1.0 / (60 * substeps)
    root.option.integrator = "implicitfast"
    root.option.gravity = (0, 0, 0)
    root.statistic.extent = 1
    root.statistic.center = (width_w / 2, height_w / 2, 0.5)
    getattr(root.visual, "global").offwidth = width
    getattr(root.visual, "global").offheight = height
    # numquads=1 and a box floor (a plane is drawn as a grid of many quads) halve the
    # frame time on software EGL. Spheres and cylinders (fruit, goal) of 16 x 8 facets
    # instead of 28 x 16: render 0.43 -> 0.37 ms on static_small, no visible change at 84 px.
    root.visual.quality.set_attributes(shadowsize=0, offsamples=0, numquads=1, numslices=16, numstacks=8)
    root.visual.headlight.set_attributes(ambient=(0.55,) * 3, diffuse=(0.45,) * 3, specular=(0, 0, 0))
    # zfar: a view ray grazing the top of a far wall meets the sky ceiling at up to
    # (SKY_HEIGHT - EYE) / (WALL_HEIGHT - EYE) = 3 times that wall's distance.
    root.visual.map.set_attributes(znear=0.02, zfar=150)

    asset = root.asset
    # Emission 0.45 plus the headlight's ambient 0.55 shows the sky at exactly SKY_RGBA
    # (the headlight's diffuse term is zero on a surface facing down at a level camera).
    asset.add("material", name="sky", rgba=SKY_RGBA, emission=0.45, specular=0)
    asset.add("texture", name="floor", type="cube", builtin="checker", rgb1=(0.50, 0.46, 0.41),
              rgb2=(0.34, 0.31, 0.28), width=64, height=64, mark="random", random=0.08, markrgb=(0.2, 0.18, 0.16))
    asset.add("material", name="floor", texture="floor", texuniform=True, texrepeat=(1, 1))
    # Props glow a little (emission) so they stand out from afar under the headlight.
    asset.add("material", name="goal", rgba=GOAL_RGBA, emission=0.6, specular=0)
    for kind, (_, _, rgba, _) in FRUIT_STYLE.items():
        asset.add("material", name=kind, rgba=rgba, emission=0.4, specular=0)
    boxes = wall_boxes(layout)
    for region in sorted({b[4] for b in boxes}):
        rgb1, rgb2 = WALL_THEMES[region % len(WALL_THEMES)]
        # Speckled flat colour: texture for optic flow without a checker seam at eye level.
        asset.add("texture", name=f"wall{region}", type="cube", builtin="flat", rgb1=rgb1, rgb2=rgb1,
                  width=32, height=32, mark="random", random=0.15, markrgb=rgb2)
        asset.add("material", name=f"wall{region}", texture=f"wall{region}", texuniform=True, texrepeat=(1, 1))

    world = root.worldbody
    for i, ((x0, x1, y0, y1), (*_, region)) in enumerate(zip(wall_rects(layout), boxes)):
        world.add("geom", name=f"{WALL_PREFIX}{i}", type="box", material=f"wall{region}",
                  size=((x1 - x0) / 2, (y1 - y0) / 2, WALL_HEIGHT / 2),
                  pos=((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT / 2),
                  contype=0, conaffinity=1, group=WALL_GROUP)
    _add_cue_panels(world, layout)
    for i, (r, c) in enumerate(layout.decor_melons):
        x, y = layout.to_world(r, c)
        shape, size, _, _ = FRUIT_STYLE["melon"]
        world.add("geom", name=f"decor_{i}", type=shape, size=_floats(size), material="melon",
                  pos=(x, y, WALL_HEIGHT + 0.35), contype=0, conaffinity=0, group=PROP_GROUP)
    # Goal and fruit are placed (and hidden) by the env at reset; positions here are defaults.
    gx, gy = layout.to_world(*(layout.goal_candidates or layout.spawns)[0])
    world.add("geom", name="goal", type="cylinder", size=(0.18, 0.3), material="goal", pos=(gx, gy, 0.45),
              contype=0, conaffinity=0, group=PROP_GROUP)
    for i, (r, c, kind) in enumerate(layout.fruit):
        x, y = layout.to_world(r, c)
        shape, size, _, z = FRUIT_STYLE[kind]
        world.add("geom", name=f"fruit_{i}", type=shape, size=_floats(size), material=kind, pos=(x, y, z),
                  contype=0, conaffinity=0, group=PROP_GROUP)
    # Floor and sky last: drawn after the walls, most of their fragments fail the depth
    # test early (render 0.41 -> 0.34 ms on static_small, the same frames).
    world.add("geom", name="floor", type="box", material="floor", size=(width_w / 2, height_w / 2, 0.01),
              pos=(width_w / 2, height_w / 2, -0.01), contype=0, conaffinity=0, group=FLOOR_GROUP)
    # Not in WALL_GROUP: a depth ray over the walls reads "far".
    world.add("geom", name="sky", type="box", material="sky", size=(200, 200, 0.01),
              pos=(width_w / 2, height_w / 2, SKY_HEIGHT), contype=0, conaffinity=0, group=PROP_GROUP)
    _add_agent(world, fovy)
    return root.to_xml_string()


def _floats(text: str) -> tuple[float, ...]:
    return tuple(float(v) for v in text.split())


def _add_cue_panels(world, layout: Layout) -> None:
    """A coloured panel on every face of a cue wall that borders floor."""
    walls = layout.walls
    n_rows, n_cols = layout.shape
    geo = layout.geometry
    for r, c, colour in layout.cues:
        rgba = (*CUE_COLOURS[(colour - 1) % len(CUE_COLOURS)], 1.0)
        x0, x1, y0, y1 = geo.box(r, c)
        for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
            nr, nc = r + dr, c + dc
            if not (0 <= nr < n_rows and 0 <= nc < n_cols) or walls[nr, nc]:
                continue
            if dr:  # a north or south face, along x
                y = (y1 if dr < 0 else y0) - dr * PANEL_PROUD
                pos, size = ((x0 + x1) / 2, y, EYE_HEIGHT), (0.35 * (x1 - x0), 0.01, 0.3)
            else:
                x = (x1 if dc > 0 else x0) + dc * PANEL_PROUD
                pos, size = (x, (y0 + y1) / 2, EYE_HEIGHT), (0.01, 0.35 * (y1 - y0), 0.3)
            world.add("geom", type="box", size=size, rgba=rgba, pos=pos, contype=0, conaffinity=0, group=PROP_GROUP)


def _add_agent(world, fovy: float) -> None:
    # The env sets the start pose through qpos (the joints' zero is the world origin).
    body = world.add("body", name="agent", pos=(0, 0, EYE_HEIGHT))
    body.add("joint", name="agent_x", type="slide", axis=(1, 0, 0))
    body.add("joint", name="agent_y", type="slide", axis=(0, 1, 0))
    body.add("joint", name="agent_yaw", type="hinge", axis=(0, 0, 1))
    # priority: a contact takes condim and friction from its higher-priority geom (else
    # the max over the pair, i.e. the walls' default friction 1, condim 3), so the agent
    # slides along walls instead of gripping them and being twisted round to face them.
    body.add("geom", name="agent", type="sphere", size=(AGENT_RADIUS,), mass=AGENT_MASS, contype=1, conaffinity=0,
             group=AGENT_GROUP, rgba=(0.9, 0.9, 0.9, 1), friction=(0, 0, 0), condim=1, priority=1)
    # MuJoCo cameras look along their -z with +y up: x_cam = -left (right), y_cam = up.
    body.add("camera", name="eye", pos=(0, 0, 0), xyaxes=(0, -1, 0, 0, 0, 1), fovy=fovy)
