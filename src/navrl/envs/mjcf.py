"""MJCF world of a layout: merged wall boxes, floor, sky, fruit, goal and the agent body.

The XML is generated directly rather than through ``dm_control.mjcf``: a maze is a
few dozen elements, generation takes about a millisecond (procedural mazes rebuild
often), and the element names the env looks up stay plain (``agent``, ``eye``,
``goal``, ``fruit_3``) instead of dm_control's ``model/``-scoped names.

Rendering is tuned for speed on software EGL (SPEC section 9): no MSAA, no shadows,
no lights besides the headlight, wall squares merged into few boxes per region, and
the sky a flat emissive ceiling rather than a skybox (the skybox cost about 10 % of
the agent step: 704 -> 778 agent steps/s on static_small).
"""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET

import numpy as np

from navrl.envs.layout import Layout

WALL_HEIGHT = 1.0
EYE_HEIGHT = 0.5
SKY_HEIGHT = 2.0  # the ceiling that draws the sky: above the walls and the melons on them
SKY_RGBA = "0.45 0.58 0.78 1"
AGENT_RADIUS = 0.25
AGENT_MASS = 1.0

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


@dataclasses.dataclass(frozen=True)
class Dynamics:
    """Agent motion parameters: first-order velocity response, hence momentum.

    With viscous damping ``b`` and force ``F`` the speed tends to ``F / b`` with time
    constant ``m / b``; actions therefore accelerate the agent as in DeepMind Lab.
    """

    max_speed: float = 2.5  # squares per second
    speed_time_constant: float = 0.12  # seconds
    max_turn_rate: float = 2.6  # radians per second (about 150 degrees per second)
    turn_time_constant: float = 0.06  # seconds

    @property
    def linear_damping(self) -> float:
        return AGENT_MASS / self.speed_time_constant

    @property
    def yaw_inertia(self) -> float:
        return 0.4 * AGENT_MASS * AGENT_RADIUS**2

    @property
    def yaw_damping(self) -> float:
        return self.yaw_inertia / self.turn_time_constant


def wall_boxes(layout: Layout) -> list[tuple[int, int, int, int, int]]:
    """Cover the plain wall squares with few boxes, one region each.

    Greedy: maximal horizontal runs per row, then runs stacked downwards while the
    rows below hold the same run. Cue squares get their own box (their panel sits on
    them). Returns ``(row, col, n_rows, n_cols, region)`` rectangles.
    """
    rows, cols = layout.shape
    plain = layout.walls.copy()
    for r, c, _ in layout.cues:
        plain[r, c] = False
    used = np.zeros_like(plain)
    boxes = []
    for r in range(rows):
        c = 0
        while c < cols:
            if not plain[r, c] or used[r, c]:
                c += 1
                continue
            region = layout.regions[r, c]
            end = c
            while end + 1 < cols and plain[r, end + 1] and not used[r, end + 1] and layout.regions[r, end + 1] == region:
                end += 1
            height = 1
            while r + height < rows and all(
                plain[r + height, k] and not used[r + height, k] and layout.regions[r + height, k] == region
                for k in range(c, end + 1)
            ):
                height += 1
            used[r : r + height, c : end + 1] = True
            boxes.append((r, c, height, end - c + 1, int(region)))
            c = end + 1
    for r, c, _ in layout.cues:
        boxes.append((r, c, 1, 1, int(layout.regions[r, c])))
    return boxes


def build_mjcf(layout: Layout, *, width: int, height: int, fovy: float = 90.0, substeps: int = 2,
               dynamics: Dynamics = Dynamics()) -> str:
    """MJCF XML of ``layout`` with a first-person camera of ``width`` x ``height`` pixels.

    Args:
        layout: the maze.
        width, height: off-screen buffer size (the camera's image size).
        fovy: vertical field of view in degrees (90 as in DeepMind Lab).
        substeps: physics steps per 60 Hz env step.
        dynamics: agent speed and momentum.
    """
    n_rows, n_cols = layout.shape
    root = ET.Element("mujoco", model=f"navrl_{layout.name}")
    ET.SubElement(root, "compiler", angle="radian")
    ET.SubElement(root, "option", timestep=f"{1.0 / (60 * substeps):.10f}", integrator="implicitfast",
                  gravity="0 0 0")
    ET.SubElement(root, "statistic", extent="1", center=f"{n_cols / 2} {n_rows / 2} 0.5")
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "global", offwidth=str(width), offheight=str(height))
    # numquads=1 and a box floor (a plane is drawn as a grid of many quads) halve the
    # frame time on software EGL. Spheres and cylinders (fruit, goal) of 16 x 8 facets
    # instead of 28 x 16: render 0.43 -> 0.37 ms on static_small, no visible change at 84 px.
    ET.SubElement(visual, "quality", shadowsize="0", offsamples="0", numquads="1", numslices="16", numstacks="8")
    ET.SubElement(visual, "headlight", ambient="0.55 0.55 0.55", diffuse="0.45 0.45 0.45", specular="0 0 0")
    # zfar: a view ray grazing the top of a far wall meets the sky ceiling at up to
    # (SKY_HEIGHT - EYE) / (WALL_HEIGHT - EYE) = 3 times that wall's distance.
    ET.SubElement(visual, "map", znear="0.02", zfar="150")

    asset = ET.SubElement(root, "asset")
    # Emission 0.45 plus the headlight's ambient 0.55 shows the sky at exactly SKY_RGBA
    # (the headlight's diffuse term is zero on a surface facing down at a level camera).
    ET.SubElement(asset, "material", name="sky", rgba=SKY_RGBA, emission="0.45", specular="0")
    ET.SubElement(asset, "texture", name="floor", type="cube", builtin="checker",
                  rgb1="0.50 0.46 0.41", rgb2="0.34 0.31 0.28", width="64", height="64",
                  mark="random", random="0.08", markrgb="0.2 0.18 0.16")
    ET.SubElement(asset, "material", name="floor", texture="floor", texuniform="true", texrepeat="1 1")
    # Props glow a little (emission) so they stand out from afar under the headlight.
    ET.SubElement(asset, "material", name="goal", rgba=GOAL_RGBA, emission="0.6", specular="0")
    for kind, (_, _, rgba, _) in FRUIT_STYLE.items():
        ET.SubElement(asset, "material", name=kind, rgba=rgba, emission="0.4", specular="0")
    regions = sorted({int(b[4]) for b in wall_boxes(layout)})
    for region in regions:
        rgb1, rgb2 = WALL_THEMES[region % len(WALL_THEMES)]
        # Speckled flat colour: texture for optic flow without a checker seam at eye level.
        ET.SubElement(asset, "texture", name=f"wall{region}", type="cube", builtin="flat",
                      rgb1=" ".join(map(str, rgb1)), rgb2=" ".join(map(str, rgb1)), width="32", height="32",
                      mark="random", random="0.15", markrgb=" ".join(map(str, rgb2)))
        ET.SubElement(asset, "material", name=f"wall{region}", texture=f"wall{region}",
                      texuniform="true", texrepeat="1 1")

    world = ET.SubElement(root, "worldbody")
    for i, (r, c, h, w, region) in enumerate(wall_boxes(layout)):
        x = c + w / 2
        y = n_rows - r - h / 2
        ET.SubElement(world, "geom", name=f"{WALL_PREFIX}{i}", type="box", material=f"wall{region}",
                      size=f"{w / 2} {h / 2} {WALL_HEIGHT / 2}", pos=f"{x} {y} {WALL_HEIGHT / 2}",
                      contype="0", conaffinity="1", group=str(WALL_GROUP))
    _add_cue_panels(world, layout)
    for i, (r, c) in enumerate(layout.decor_melons):
        x, y = layout.to_world(r, c)
        kind = FRUIT_STYLE["melon"]
        ET.SubElement(world, "geom", name=f"decor_{i}", type=kind[0], size=kind[1], material="melon",
                      pos=f"{x} {y} {WALL_HEIGHT + 0.35}", contype="0", conaffinity="0", group=str(PROP_GROUP))
    # Goal and fruit are placed (and hidden) by the env at reset; positions here are defaults.
    gx, gy = layout.to_world(*(layout.goal_candidates or layout.spawns)[0])
    ET.SubElement(world, "geom", name="goal", type="cylinder", size="0.18 0.3", material="goal",
                  pos=f"{gx} {gy} 0.45", contype="0", conaffinity="0", group=str(PROP_GROUP))
    for i, (r, c, kind) in enumerate(layout.fruit):
        x, y = layout.to_world(r, c)
        shape, size, _, z = FRUIT_STYLE[kind]
        ET.SubElement(world, "geom", name=f"fruit_{i}", type=shape, size=size, material=kind,
                      pos=f"{x} {y} {z}", contype="0", conaffinity="0", group=str(PROP_GROUP))
    # Floor and sky last: drawn after the walls, most of their fragments fail the depth
    # test early (render 0.41 -> 0.34 ms on static_small, the same frames).
    ET.SubElement(world, "geom", name="floor", type="box", material="floor",
                  size=f"{n_cols / 2} {n_rows / 2} 0.01", pos=f"{n_cols / 2} {n_rows / 2} -0.01",
                  contype="0", conaffinity="0", group=str(FLOOR_GROUP))
    # Not in WALL_GROUP: a depth ray over the walls reads "far".
    ET.SubElement(world, "geom", name="sky", type="box", material="sky", size="200 200 0.01",
                  pos=f"{n_cols / 2} {n_rows / 2} {SKY_HEIGHT}", contype="0", conaffinity="0",
                  group=str(PROP_GROUP))
    _add_agent(world, dynamics, fovy)

    actuator = ET.SubElement(root, "actuator")
    force = dynamics.max_speed * dynamics.linear_damping
    torque = dynamics.max_turn_rate * dynamics.yaw_damping
    # Site transmission: the force acts along the agent's own axes (forward, left).
    ET.SubElement(actuator, "motor", name="forward", site="agent_site", gear=f"{force} 0 0 0 0 0",
                  ctrlrange="-1 1", ctrllimited="true")
    ET.SubElement(actuator, "motor", name="strafe", site="agent_site", gear=f"0 {force} 0 0 0 0",
                  ctrlrange="-1 1", ctrllimited="true")
    ET.SubElement(actuator, "motor", name="turn", joint="agent_yaw", gear=str(torque),
                  ctrlrange="-1 1", ctrllimited="true")
    return ET.tostring(root, encoding="unicode")


def _add_cue_panels(world: ET.Element, layout: Layout) -> None:
    """A coloured panel on every face of a cue square that borders floor."""
    walls = layout.walls
    n_rows = layout.shape[0]
    for r, c, colour in layout.cues:
        rgba = " ".join(map(str, CUE_COLOURS[(colour - 1) % len(CUE_COLOURS)])) + " 1"
        x, y = layout.to_world(r, c)
        for dr, dc, dx, dy in ((-1, 0, 0, 1), (1, 0, 0, -1), (0, -1, -1, 0), (0, 1, 1, 0)):
            nr, nc = r + dr, c + dc
            if 0 <= nr < n_rows and 0 <= nc < layout.shape[1] and not walls[nr, nc]:
                size = "0.01 0.35 0.3" if dx else "0.35 0.01 0.3"
                ET.SubElement(world, "geom", type="box", size=size, rgba=rgba,
                              pos=f"{x + dx * 0.51} {y + dy * 0.51} {EYE_HEIGHT}",
                              contype="0", conaffinity="0", group=str(PROP_GROUP))


def _add_agent(world: ET.Element, dynamics: Dynamics, fovy: float) -> None:
    # The env sets the start pose through qpos (the joints' zero is the world origin).
    body = ET.SubElement(world, "body", name="agent", pos=f"0 0 {EYE_HEIGHT}")
    damping = f"{dynamics.linear_damping}"
    ET.SubElement(body, "joint", name="agent_x", type="slide", axis="1 0 0", damping=damping)
    ET.SubElement(body, "joint", name="agent_y", type="slide", axis="0 1 0", damping=damping)
    ET.SubElement(body, "joint", name="agent_yaw", type="hinge", axis="0 0 1",
                  damping=f"{dynamics.yaw_damping}")
    # priority: a contact takes condim and friction from its higher-priority geom (else
    # the max over the pair, i.e. the walls' default friction 1, condim 3), so the agent
    # slides along walls instead of gripping them and being twisted round to face them.
    ET.SubElement(body, "geom", name="agent", type="sphere", size=str(AGENT_RADIUS), mass=str(AGENT_MASS),
                  contype="1", conaffinity="0", group=str(AGENT_GROUP), rgba="0.9 0.9 0.9 1",
                  friction="0 0 0", condim="1", priority="1")
    ET.SubElement(body, "site", name="agent_site", pos="0 0 0")
    # MuJoCo cameras look along their -z with +y up: x_cam = -left (right), y_cam = up.
    ET.SubElement(body, "camera", name="eye", pos="0 0 0", xyaxes="0 -1 0 0 0 1", fovy=str(fovy))
