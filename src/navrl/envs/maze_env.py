"""``MazeEnv``: a MuJoCo maze as a TorchRL environment (SPEC section 2).

One agent step applies an action for ``action_repeat`` env steps of the 60 Hz clock,
then renders the first-person view, casts the 4 x 16 depth rays and computes every
label. Goal: +10 and a respawn at a random spawn square with a random heading. Fruit:
collected once, vanishing when eaten. Episodes end only by truncation. Lengths are
cells (DeepMind Lab's 100 units), motion is ioquake3's (``navrl.envs.motion``).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import torch
from tensordict import TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from navrl import keys
from navrl.envs.actions import ACTIONS, NUM_ACTIONS
from navrl.envs.camera import FirstPersonCamera
from navrl.envs.labels import DEPTH_EDGES, LoopClosureLabeler, depth_classes, depth_ray_directions
from navrl.envs.layout import Layout
from navrl.envs.mjcf import EYE_HEIGHT, FRUIT_STYLE, WALL_GROUP, WALL_HEIGHT, WALL_PREFIX, build_mjcf
from navrl.envs.motion import Motion
from navrl.envs.observation import StepArrays

FRUIT_REWARD = {"apple": 1.0, "strawberry": 2.0, "lemon": -1.0, "melon": 10.0}
GOAL_REWARD = 10.0
# ioquake3's BG_PlayerTouchesItem (bg_misc.c): an item is picked up when the player's
# origin minus the item's lies within x in [-50, 44] and |y| <= 36 units, on the
# world's axes whatever the heading. In cells:
PICKUP_X = (-0.50, 0.44)
PICKUP_Y = 0.36
PICKUP_REACH = 0.5  # the farthest a pickup reaches along an axis (planning margins, spawns)
_HIDDEN_Z = -10.0


def touches(x: float, y: float, item_x: float, item_y: float) -> bool:
    """Whether an agent at ``(x, y)`` picks up an item at ``(item_x, item_y)`` (ioquake3's test)."""
    dx = x - item_x
    return PICKUP_X[0] <= dx <= PICKUP_X[1] and abs(y - item_y) <= PICKUP_Y


@dataclasses.dataclass(frozen=True)
class MazeConfig:
    """Everything that defines a maze task besides its layout.

    Args:
        width, height: pixels of the first-person view.
        action_repeat: env steps (60 Hz) per agent step.
        episode_steps: env steps per episode (truncation); default from the layout, or
            one minute.
        random_goal: redraw goal and fruit at every reset (Random Goal mazes, I-maze).
        depth_shape: rows x columns of the depth target.
        depth_far: far range in cells; depth is divided by it and clipped to 1.
        depth_band: fraction of the image height, centred, that the depth rows span.
        fovy: vertical field of view in degrees.
        substeps: physics steps per env step.
        eta1, eta2: loop-closure thresholds in cells (the paper's eta1 "close", eta2
            "far" between p_t and an earlier p_t': 1 and 2 cells).
        truth: include the ``truth`` sub-dict (position, cell, events: for metrics and
            analysis; training leaves it out, since neither the loss nor the curve reads it).
        depth_image: also render ``depth_image``, the planar depth of every pixel from
            the camera's depth buffer, normalised as the depth targets are (divided by
            ``depth_far``, clipped to 1): the RGBD agent's fourth input channel. Off by
            default, so that other agents pay nothing for it.
        motion: ioquake3's movement constants and the look rate.
    """

    width: int = 84
    height: int = 84
    action_repeat: int = 4
    episode_steps: int | None = None
    random_goal: bool = False
    depth_shape: tuple[int, int] = (4, 16)
    depth_far: float = 8.0
    depth_band: float = 0.2
    fovy: float = 90.0
    substeps: int = 2
    eta1: float = 1.0
    eta2: float = 2.0
    truth: bool = True
    depth_image: bool = False
    motion: Motion = Motion()

    def __post_init__(self) -> None:
        for name in ("width", "height", "action_repeat", "substeps"):
            value = getattr(self, name)
            if not isinstance(value, int) or value <= 0:
                raise ValueError(f"{name} must be a positive integer, got {value!r}")
        for name in ("truth", "depth_image"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"{name} must be true or false, got {getattr(self, name)!r}")
        if self.episode_steps is not None and (not isinstance(self.episode_steps, int) or self.episode_steps <= 0):
            raise ValueError(f"episode_steps must be a positive integer of env steps, got {self.episode_steps!r}")
        if len(self.depth_shape) != 2 or min(self.depth_shape) <= 0:
            raise ValueError(f"depth_shape must be two positive integers (rows, cols), got {self.depth_shape!r}")
        if not 0 < self.depth_band <= 1:
            raise ValueError(f"depth_band is a fraction of the image height in (0, 1], got {self.depth_band!r}")
        if not self.depth_far > 0 or not 0 < self.fovy < 180:
            raise ValueError(f"need depth_far > 0 and 0 < fovy < 180, got {self.depth_far!r}, {self.fovy!r}")


@dataclasses.dataclass
class _Clock:
    env_steps: int = 0  # env steps (60 Hz) since the last reset


class _DepthRays:
    """The depth grid's rays, from ``(rows, cols, 3)`` directions (forward 1, left, up) in the eye's frame.

    ``left`` holds each column's horizontal offset, ``floor`` each row's planar
    distance to the floor (inf if it does not descend), ``over_top`` the planar
    distance beyond which it passes over the walls (inf if it does not rise).
    """

    def __init__(self, directions: np.ndarray) -> None:
        self.left = directions[0, :, 1].copy()
        slope = directions[:, 0, 2][:, None]  # rise per unit of forward distance, per row
        with np.errstate(divide="ignore"):
            self.floor = np.where(slope < 0, EYE_HEIGHT / -slope, np.inf)
            self.over_top = np.where(slope > 0, (WALL_HEIGHT - EYE_HEIGHT) / slope, np.inf)
        self.dirs = np.zeros((len(self.left), 3))
        self.dist = np.zeros(len(self.left))
        self.geom = np.zeros(len(self.left), dtype=np.int32)


class MazeEnv(EnvBase):
    """First-person navigation in a MuJoCo maze (Mirowski et al., 2017, section 4).

    Args:
        layout: the maze (see ``navrl.envs.layout``).
        config: task and sensor settings.
        seed: seed of the env's generator (spawns, headings, goal and fruit draws).
    """

    batch_locked = True

    def __init__(self, layout: Layout, config: MazeConfig = MazeConfig(), *, seed: int | None = None) -> None:
        super().__init__(device="cpu", batch_size=torch.Size([]))
        self.layout = layout
        self.config = config
        self.episode_steps = config.episode_steps or layout.episode_steps or 3600
        self.model = mujoco.MjModel.from_xml_string(
            build_mjcf(layout, width=config.width, height=config.height, fovy=config.fovy, substeps=config.substeps)
        )
        self.data = mujoco.MjData(self.model)
        self._camera: FirstPersonCamera | None = None  # made on first use, in the process that renders
        self._agent_body = self.model.body("agent").id
        self._walls = [g for g in range(self.model.ngeom) if self.model.geom(g).name.startswith(WALL_PREFIX)]
        self._goal_geom = self.model.geom("goal").id
        self._fruit_geoms = [self.model.geom(f"fruit_{i}").id for i in range(len(layout.fruit))]
        self._fruit_kinds = [kind for _, _, kind in layout.fruit]
        self._fruit_z = np.array([FRUIT_STYLE[k][3] for k in self._fruit_kinds])
        self._depth_rays = _DepthRays(depth_ray_directions(config.depth_shape, fovy_deg=config.fovy,
                                                          aspect=config.width / config.height,
                                                          band=config.depth_band).reshape(*config.depth_shape, 3))
        self._loops = LoopClosureLabeler(config.eta1, config.eta2)
        self._spawn_xy = np.array([layout.to_world(r, c) for r, c in layout.spawns])
        self._floor = layout.floor
        self._goal_square: tuple[int, int] | None = None
        self._goal_xy: tuple[float, float] | None = None
        # Python floats and a set: the reward test runs every env step, where numpy's call overhead dominates.
        self._fruit_xy: list[tuple[float, float]] = [(0.0, 0.0)] * len(self._fruit_geoms)
        self._alive: set[int] = set()  # indices of the fruit not yet eaten
        self._clock = _Clock()  # mutable in place: setting an attribute of an EnvBase goes through nn.Module
        self._make_spec()
        # Ray lengths exceed 1 off-axis; MuJoCo's cutoff is a world distance.
        self._ray_cutoff = config.depth_far * float(np.hypot(1.0, self._depth_rays.left).max()) + 1.0
        self._wall_group = np.zeros(mujoco.mjNGROUP, dtype=np.uint8)
        self._wall_group[WALL_GROUP] = 1
        self.set_seed(seed)

    # ----------------------------------------------------------------- specs
    def _make_spec(self) -> None:
        cfg = self.config
        n_cells = self.layout.shape[0] * self.layout.shape[1]
        g_rows, g_cols = self.layout.position_grid
        flag = Categorical(2, shape=(1,), dtype=torch.bool)
        spec = Composite(
            {
                keys.PIXELS: Bounded(0, 255, (cfg.height, cfg.width, 3), dtype=torch.uint8),
                keys.VELOCITY: Unbounded((6,), dtype=torch.float32),
                keys.PREV_ACTION: Bounded(0.0, 1.0, (NUM_ACTIONS,), dtype=torch.float32),
                keys.PREV_REWARD: Unbounded((1,), dtype=torch.float32),
                keys.TARGETS: Composite(
                    {
                        keys.DEPTH[1]: Bounded(0.0, 1.0, cfg.depth_shape, dtype=torch.float32),
                        keys.DEPTH_CLASS[1]: Categorical(len(DEPTH_EDGES) - 1, shape=cfg.depth_shape),
                        keys.LOOP_CLOSURE[1]: Categorical(2, shape=(1,)),
                    }
                ),
                keys.TRUTH: Composite(
                    {
                        keys.POSITION[1]: Unbounded((2,), dtype=torch.float32),
                        keys.HEADING[1]: Bounded(-math.pi, math.pi, (1,), dtype=torch.float32),
                        keys.CELL[1]: Categorical(n_cells, shape=()),
                        keys.POSITION_CLASS[1]: Categorical(g_rows * g_cols, shape=()),
                        keys.GOAL_CELL[1]: Bounded(-1, n_cells - 1, (), dtype=torch.int64),
                        keys.GOAL_REACHED[1]: flag,
                        keys.RESPAWNED[1]: flag.clone(),
                        keys.FRUIT_EATEN[1]: flag.clone(),
                    }
                ),
            }
        )
        if not cfg.truth:
            del spec[keys.TRUTH]
        if cfg.depth_image:
            spec[keys.DEPTH_IMAGE] = Bounded(0.0, 1.0, (cfg.height, cfg.width, 1), dtype=torch.float32)
        self.observation_spec = spec
        self.action_spec = Categorical(NUM_ACTIONS, shape=())
        self.reward_spec = Unbounded((1,), dtype=torch.float32)
        self.done_spec = Composite(
            {key: Categorical(2, shape=(1,), dtype=torch.bool) for key in (keys.DONE, keys.TERMINATED, keys.TRUNCATED)}
        )

    def _set_seed(self, seed: int | None) -> None:
        self._rng = np.random.default_rng(seed)

    # ----------------------------------------------------------------- dynamics
    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        out = self._arrays(1)
        self._reset_world(out, 0)
        return out.tensordict(single=True, step=False, truth=self.config.truth)

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        out = self._arrays(1)
        self._step_world(int(tensordict.get(keys.ACTION)), out, 0)
        return out.tensordict(single=True, step=True, truth=self.config.truth)

    def _arrays(self, n: int) -> StepArrays:
        cfg = self.config
        return StepArrays.empty(n, cfg.height, cfg.width, cfg.depth_shape, depth_image=cfg.depth_image)

    def _reset_world(self, out: StepArrays, i: int) -> None:
        """A new episode; its first observation goes to row ``i`` of ``out``."""
        mujoco.mj_resetData(self.model, self.data)
        self._clock.env_steps = 0
        self._draw_goal_and_fruit()
        self._spawn()
        mujoco.mj_forward(self.model, self.data)
        self._sense(out, i, prev_action=None, reward=0.0, goal=False, respawned=True, fruit=False,
                    reset_loops=True, truncated=False)

    def _step_world(self, action: int, out: StepArrays, i: int) -> None:
        """One agent step with ``action``; observation, reward and flags go to row ``i`` of ``out``."""
        model, data = self.model, self.data
        forward, strafe, turn = ACTIONS[action].tolist()
        norm = math.hypot(forward, strafe)
        if norm:
            forward, strafe = forward / norm, strafe / norm  # the commanded direction, agent frame
        motion = self.config.motion
        yaw_rate = turn * motion.turn_rate  # look: a fixed rate, no inertia
        qpos, qvel = data.qpos, data.qvel
        reward, goal, respawned, fruit = 0.0, False, False, False
        env_steps = self._clock.env_steps
        for _ in range(self.config.action_repeat):
            # ioquake3's frame: the command sets the velocity (look: no inertia), then
            # MuJoCo moves the agent for the frame and its contacts stop it at the walls.
            wish_x = wish_y = 0.0
            if norm:
                yaw = float(qpos[2])
                cos, sin = math.cos(yaw), math.sin(yaw)
                wish_x, wish_y = forward * cos - strafe * sin, forward * sin + strafe * cos
            vx, vy = motion.walk(float(qvel[0]), float(qvel[1]), wish_x, wish_y)
            qvel[0], qvel[1], qvel[2] = vx, vy, yaw_rate
            mujoco.mj_step(model, data, self.config.substeps)
            env_steps += 1
            r, g, s, f = self._collect()
            reward += r
            goal, respawned, fruit = goal or g, respawned or s, fruit or f
            # A respawn ends the action: the next observation is the fresh start.
            if respawned or env_steps >= self.episode_steps:
                break
        self._clock.env_steps = env_steps
        # mj_step leaves poses from before its last integration: bring the geoms and the
        # camera to the state observed (and eaten fruit out of sight) before rendering.
        mujoco.mj_kinematics(model, data)
        mujoco.mj_camlight(model, data)
        self._sense(out, i, prev_action=action, reward=reward, goal=goal, respawned=respawned, fruit=fruit,
                    reset_loops=respawned, truncated=env_steps >= self.episode_steps)

    def _collect(self) -> tuple[float, bool, bool, bool]:
        """Rewards of the current env step; respawns and refills as the task says."""
        x, y = self.data.qpos[:2].tolist()  # Python floats: a few scalar tests beat numpy's call overhead
        reward, goal, respawn, fruit = 0.0, False, False, False
        if self._goal_xy is not None and touches(x, y, *self._goal_xy):
            reward += GOAL_REWARD
            goal = respawn = True
        if self._alive:
            for i in [i for i in self._alive if touches(x, y, *self._fruit_xy[i])]:
                reward += FRUIT_REWARD[self._fruit_kinds[i]]
                self._set_fruit(i, alive=False)
                fruit = True
                respawn = respawn or self._fruit_kinds[i] == "melon"
            if self.layout.respawn_when_cleared and fruit and not self._positive_fruit_left():
                respawn = True
        if respawn:
            if self.layout.refill_on_respawn or self.layout.respawn_when_cleared:
                for i in range(len(self._fruit_geoms)):
                    self._set_fruit(i, alive=True)
            self._spawn()
        return reward, goal, respawn, fruit

    def _positive_fruit_left(self) -> bool:
        return any(FRUIT_REWARD[self._fruit_kinds[i]] > 0 for i in self._alive)

    def _draw_goal_and_fruit(self) -> None:
        layout = self.layout
        if self.config.random_goal and layout.goal_candidates:
            cands = layout.goal_candidates
            goal = cands[self._rng.integers(len(cands))]
        else:
            goal = layout.goals[0] if layout.goals else None
        self._goal_square = goal
        if goal is None:
            self._goal_xy = None
            self.model.geom_pos[self._goal_geom, 2] = _HIDDEN_Z
        else:
            self._goal_xy = tuple(float(v) for v in layout.to_world(*goal))
            self.model.geom_pos[self._goal_geom] = (*self._goal_xy, 0.45)
        if self.config.random_goal and layout.redraw_fruit and self._fruit_geoms:
            free = [sq for sq in self._floor if sq != goal]
            picks = self._rng.choice(len(free), size=min(len(free), len(self._fruit_geoms)), replace=False)
            squares = [free[i] for i in picks]
        else:
            squares = [(r, c) for r, c, _ in layout.fruit]
        for i, sq in enumerate(squares):
            self._fruit_xy[i] = tuple(float(v) for v in layout.to_world(*sq))
            self._set_fruit(i, alive=True)

    def _set_fruit(self, i: int, *, alive: bool) -> None:
        if alive:
            self._alive.add(i)
        else:
            self._alive.discard(i)
        z = self._fruit_z[i] if alive else _HIDDEN_Z
        self.model.geom_pos[self._fruit_geoms[i]] = (*self._fruit_xy[i], z)

    def _spawn(self) -> None:
        """Random spawn square (never the goal's) and random heading, at rest."""
        choices = self._spawn_xy
        if self._goal_xy is not None:
            away = np.abs(choices - self._goal_xy).max(axis=1) > PICKUP_REACH
            if away.any():
                choices = choices[away]
        x, y = choices[self._rng.integers(len(choices))]
        self.data.qpos[:] = (x, y, self._rng.uniform(-math.pi, math.pi))
        self.data.qvel[:] = 0.0

    # ----------------------------------------------------------------- sensing
    def _sense(self, out: StepArrays, i: int, *, prev_action: int | None, reward: float, goal: bool,
               respawned: bool, fruit: bool, reset_loops: bool, truncated: bool) -> None:
        """Writes the observation, targets, truth and step flags of the current state to row ``i``."""
        layout = self.layout
        x, y, yaw = self.data.qpos.tolist()  # Python floats: cheaper than numpy scalars below
        cos, sin = math.cos(yaw), math.sin(yaw)
        vx, vy, wz = self.data.qvel.tolist()
        position = np.array([x, y])
        loop = self._loops.reset(position) if reset_loops else self._loops.update(position)
        self._render(out.pixels[i], None if out.depth_image is None else out.depth_image[i])
        # The camera's culling rays measured each depth column's first wall too (the same pose).
        wall = self._camera.probe_distances
        depth = self.depth_at(x, y, yaw) if wall is None else self._depth_from_walls(wall)
        out.depth[i] = depth
        out.depth_class[i] = depth_classes(depth)
        out.floats[i] = (cos * vx + sin * vy, -sin * vx + cos * vy, 0.0, 0.0, 0.0, wz,  # velocity, agent frame
                         reward, x, y, math.remainder(yaw, 2 * math.pi), reward)
        goal_cell = -1 if self._goal_square is None else layout.cell_index(*self._goal_square)
        out.ints[i] = (loop, layout.cell_index(*layout.to_square(x, y)), layout.position_class(x, y), goal_cell)
        # goal, respawned, fruit, then done, terminated, truncated (episodes only truncate).
        out.flags[i] = (goal, respawned, fruit, truncated, False, truncated)
        one_hot = out.one_hot[i]
        one_hot[:] = 0.0
        if prev_action is not None:
            one_hot[prev_action] = 1.0

    def depth_at(self, x: float, y: float, yaw: float) -> np.ndarray:
        """Normalised planar depth grid seen from pose ``(x, y, yaw)``; sky counts as far.

        The walls span ``[0, WALL_HEIGHT]`` above a floor at height 0 and the eye is
        between, so each depth column needs one horizontal ray: a row's ray meets the
        first wall that horizontal ray meets, at the same planar distance, unless it
        has passed over the wall's top or hit the floor first.
        """
        rays = self._depth_rays
        cos, sin = math.cos(yaw), math.sin(yaw)
        rays.dirs[:, 0] = cos - rays.left * sin  # forward (cos, sin) plus left (-sin, cos) times the offset
        rays.dirs[:, 1] = sin + rays.left * cos
        mujoco.mj_multiRay(self.model, self.data, np.array([x, y, EYE_HEIGHT]), rays.dirs.ravel(), self._wall_group,
                           1, self._agent_body, rays.geom, rays.dist, None, len(rays.left), self._ray_cutoff)
        return self._depth_from_walls(np.where(rays.dist < 0, np.inf, rays.dist))  # forward 1: planar

    def _depth_from_walls(self, wall: np.ndarray) -> np.ndarray:
        """The normalised depth grid from each column's planar distance to its first wall (inf: none)."""
        rays = self._depth_rays
        depth = np.minimum(np.where(wall <= rays.over_top, wall, np.inf), rays.floor)
        return np.minimum(depth * (1.0 / self.config.depth_far), 1.0)

    def _render(self, out: np.ndarray | None = None, depth_out: np.ndarray | None = None) -> np.ndarray:
        if self._camera is None:
            self._camera = FirstPersonCamera(self.model, self.config.width, self.config.height,
                                             occluders=self._walls, probes=-self._depth_rays.left,
                                             depth_far=self.config.depth_far)
        return self._camera.render(self.data, out, depth_out)

    @property
    def goal_square(self) -> tuple[int, int] | None:
        """``(row, col)`` of this episode's goal, or None for a goal-less task."""
        return self._goal_square

    @property
    def env_steps(self) -> int:
        """Env steps (60 Hz clock) since the last reset; a respawn cuts an action repeat short."""
        return self._clock.env_steps

    @property
    def pose(self) -> tuple[float, float, float]:
        """Agent ``(x, y, yaw)`` in world coordinates (cells, radians)."""
        x, y, yaw = self.data.qpos
        return float(x), float(y), float(yaw)

    def fruit_state(self) -> list[tuple[float, float, str, bool]]:
        """Every fruit of the episode: ``(x, y, kind, alive)``."""
        return [(x, y, kind, i in self._alive) for i, ((x, y), kind) in enumerate(zip(self._fruit_xy, self._fruit_kinds))]

    def render_view(self) -> np.ndarray:
        """The current first-person RGB view, ``(height, width, 3)`` uint8."""
        return self._render()

    def close(self, *, raise_if_closed: bool = True) -> None:
        if self._camera is not None:
            self._camera.close()
            self._camera = None
        super().close(raise_if_closed=raise_if_closed)
