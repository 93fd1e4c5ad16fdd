"""``ShortestPathController``: a scripted agent that plans over the grid from the true pose.

It proves every goal reachable, gives the best score a maze allows (the evaluation
normalises agents' scores by it) and drives tours for ``navrl-view``. It reads the
env's ground truth (``env.pose``, ``env.goal_square``, ``env.fruit_state()``,
``env.layout``) and steers with the agent's own 8 actions (paper section 4).

Planning: Dijkstra over the layout's floor squares from the target (8-connected,
diagonals only where both side squares are floor, lemon squares cost extra so paths
go around them when the detour is cheap), cached until the target or the lemons
change. Steering: the waypoint is the farthest square along the path that the agent
sees along a straight segment keeping ``clearance`` from every wall (so it cuts
corners without hugging them); the heading error to it, from where the agent's
coasting would take it (ioquake3's friction, ``navrl.envs.motion``), picks
turn-in-place, forward+look or forward.
"""

from __future__ import annotations

import heapq
import math
from typing import TYPE_CHECKING

import numpy as np
import torch
from tensordict import TensorDictBase
from tensordict.nn import TensorDictModuleBase

from navrl import keys
from navrl.envs.actions import ACTION_NAMES
from navrl.envs.geometry import distance_to_boxes
from navrl.envs.maze_env import FRUIT_REWARD, PICKUP_REACH
from navrl.envs.mjcf import AGENT_RADIUS, wall_rects
from navrl.envs.motion import CLOCK_HZ

if TYPE_CHECKING:
    from navrl.envs.maze_env import MazeEnv

LOOK_LEFT, LOOK_RIGHT = ACTION_NAMES.index("look_left"), ACTION_NAMES.index("look_right")
FORWARD = ACTION_NAMES.index("forward")
FORWARD_LEFT, FORWARD_RIGHT = ACTION_NAMES.index("forward_look_left"), ACTION_NAMES.index("forward_look_right")

_NEIGHBOURS = ((-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
               (-1, -1, math.sqrt(2)), (-1, 1, math.sqrt(2)), (1, -1, math.sqrt(2)), (1, 1, math.sqrt(2)))
_OFFSETS = np.array([(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)])


class ShortestPathController(TensorDictModuleBase):
    """Scripted shortest-path agent on a ``MazeEnv``; also a TorchRL policy.

    Target: the goal when the task has one, else the alive positive fruit of most
    reward per square of path (the nearest one when all are worth the same), else a
    tour of far floor squares.

    Args:
        env: the maze env it drives (read for ground truth only).
        clearance: distance in cells a look-ahead segment keeps from walls; above
            the agent radius so momentum does not scrape corners.
        lemon_cost: extra path length, in squares (characters), charged for crossing a lemon.
        lookahead: path squares considered for the waypoint.
        turn_threshold: heading error (radians) above which it turns in place.
        straight_threshold: heading error below which it only moves forward.
        action_key: where ``__call__`` writes the action.
    """

    # turn_threshold and clearance: the fastest of a small grid on static_small and the
    # I-maze (4 episodes each: 0.25-0.6 rad, 0.18-0.25 cells).
    def __init__(self, env: MazeEnv, *, clearance: float = AGENT_RADIUS + 0.05, lemon_cost: float = 4.0,
                 lookahead: int = 12, turn_threshold: float = 0.4, straight_threshold: float = 0.1,
                 action_key: str = keys.ACTION) -> None:
        super().__init__()
        # Kept out of nn.Module's registry (the env is an nn.Module too): the env is
        # what the policy acts on, not a part of it to move, save or count.
        self.__dict__["env"] = env
        self.in_keys = [keys.VELOCITY]
        self.out_keys = [action_key]
        self.clearance = clearance
        self.lemon_cost = lemon_cost
        self.lookahead = lookahead
        self.turn_threshold = turn_threshold
        self.straight_threshold = straight_threshold
        self.action_key = action_key
        layout = env.layout
        self._walls = layout.walls
        self._wall_rects = wall_rects(layout)
        motion = env.config.motion
        # Coasting: above the stop speed, friction decays the speed exponentially with
        # time constant 1 / friction engine seconds; looking has no inertia.
        self._tau_speed = 1.0 / max(motion.friction, 1e-9) / (motion.frame_s * CLOCK_HZ)
        self._field_key: tuple | None = None
        self._field: np.ndarray | None = None
        self._target: tuple[int, int] | None = None
        self._fruit_key: tuple | None = None
        self._tour: tuple[int, int] | None = None

    # ----------------------------------------------------------------- policy
    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        """Write the action for ``tensordict``'s observation into ``tensordict[action_key]``."""
        tensordict.set(self.action_key, torch.tensor(self.act(tensordict), dtype=torch.int64))
        return tensordict

    def act(self, tensordict: TensorDictBase | None = None) -> int:
        """Index of the action to take from the env's current state."""
        x, y, yaw = self.env.pose
        vel = None if tensordict is None else tensordict.get(keys.VELOCITY, None)
        if vel is None:
            v_fwd = v_left = 0.0
        else:
            v_fwd, v_left = float(vel[0]), float(vel[1])
        cos, sin = math.cos(yaw), math.sin(yaw)
        # Where coasting alone would take the agent: plan and aim from there.
        px = x + (cos * v_fwd - sin * v_left) * self._tau_speed
        py = y + (sin * v_fwd + cos * v_left) * self._tau_speed
        yaw_next = yaw
        target = self._choose_target(x, y)
        wx, wy = self.waypoint(px, py, target)
        if math.hypot(wx - px, wy - py) < 1e-6:
            wx, wy = self.waypoint(x, y, target)
            px, py = x, y
        err = math.remainder(math.atan2(wy - py, wx - px) - yaw_next, 2 * math.pi)
        if abs(err) > self.turn_threshold:
            return LOOK_LEFT if err > 0 else LOOK_RIGHT
        if abs(err) > self.straight_threshold:
            return FORWARD_LEFT if err > 0 else FORWARD_RIGHT
        return FORWARD

    # ----------------------------------------------------------------- targets
    def _choose_target(self, x: float, y: float) -> tuple[int, int]:
        env, layout = self.env, self.env.layout
        if env.goal_square is not None:
            return env.goal_square
        here = self._floor_square(x, y)
        fruit = env.fruit_state()
        key = tuple(fruit)  # positions too: random-goal resets move the fruit
        if key != self._fruit_key:
            # Re-pick only when fruit changes (one eaten, a refill): a fixed target
            # between events keeps the agent from dithering between two near fruits.
            self._fruit_key = key
            positive = [(layout.to_square(fx, fy), FRUIT_REWARD[kind]) for fx, fy, kind, alive in fruit
                        if alive and FRUIT_REWARD[kind] > 0]
            self._target = None
            if positive:
                dist = self._distance_field(here)
                self._target = max(positive, key=lambda p: p[1] / (dist[p[0]] + 1.0))[0]
        if self._target is not None:
            return self._target
        # Nothing worth collecting: tour, each time to the floor square farthest away.
        if self._tour is None or self._tour == here:
            dist = self._distance_field(here)
            self._tour = max(layout.floor, key=lambda sq: dist[sq] if np.isfinite(dist[sq]) else -1.0)
        return self._tour

    # ----------------------------------------------------------------- planning
    def _lemons(self) -> frozenset[tuple[int, int]]:
        layout = self.env.layout
        return frozenset(layout.to_square(fx, fy) for fx, fy, kind, alive in self.env.fruit_state()
                         if alive and FRUIT_REWARD[kind] < 0)

    def _distance_field(self, source: tuple[int, int]) -> np.ndarray:
        """Path length from ``source`` to every square (inf for walls and unreachable)."""
        lemons = self._lemons()
        key = (source, lemons)
        if key == self._field_key:
            return self._field
        walls = self._walls
        dist = np.full(walls.shape, np.inf)
        dist[source] = 0.0
        heap = [(0.0, source)]
        while heap:
            d, (r, c) = heapq.heappop(heap)
            if d > dist[r, c]:
                continue
            for dr, dc, step in _NEIGHBOURS:
                nr, nc = r + dr, c + dc
                if walls[nr, nc] or (dr and dc and (walls[r + dr, c] or walls[r, c + dc])):
                    continue
                nd = d + step + (self.lemon_cost if (nr, nc) in lemons else 0.0)
                if nd < dist[nr, nc]:
                    dist[nr, nc] = nd
                    heapq.heappush(heap, (nd, (nr, nc)))
        self._field_key, self._field = key, dist
        return dist

    def path(self, start: tuple[int, int], target: tuple[int, int]) -> list[tuple[int, int]]:
        """Squares from ``start`` to ``target`` by steepest descent of the target's field."""
        dist = self._distance_field(target)
        if not np.isfinite(dist[start]):
            raise RuntimeError(f"square {target} is unreachable from {start} in maze {self.env.layout.name!r}")
        squares = [start]
        while squares[-1] != target:
            r, c = squares[-1]
            best = min(((r + dr, c + dc) for dr, dc, _ in _NEIGHBOURS
                        if not (dr and dc and (self._walls[r + dr, c] or self._walls[r, c + dc]))),
                       key=lambda sq: dist[sq])
            squares.append(best)
        return squares

    def _floor_square(self, x: float, y: float) -> tuple[int, int]:
        """The square under ``(x, y)``; the nearest floor neighbour if that is a wall."""
        sq = self.env.layout.to_square(x, y)
        if not self._walls[sq]:
            return sq
        n_rows, n_cols = self._walls.shape
        centres = [(r, c) for r, c in (sq + _OFFSETS).tolist()
                   if 0 <= r < n_rows and 0 <= c < n_cols and not self._walls[r, c]]
        return min(centres, key=lambda rc: math.hypot(*(np.subtract(self.env.layout.to_world(*rc), (x, y)))))

    def waypoint(self, x: float, y: float, target: tuple[int, int]) -> tuple[float, float]:
        """World point to steer at: the farthest path square reachable in a straight line."""
        layout = self.env.layout
        here = self._floor_square(x, y)
        squares = self.path(here, target)[1 : self.lookahead + 1]
        if not squares:
            return layout.to_world(*target)
        # Closer to a wall than ``clearance``, no segment passes and the agent aims at the
        # next square's centre, which steers it back off the wall.
        need = self.clearance
        avoid = [(fx, fy) for fx, fy, kind, alive in self.env.fruit_state() if alive and FRUIT_REWARD[kind] < 0]
        for sq in reversed(squares):
            wx, wy = layout.to_world(*sq)
            if self._segment_clear((x, y), (wx, wy), need, avoid):
                return wx, wy
        return layout.to_world(*squares[0])

    def _segment_clear(self, a: tuple[float, float], b: tuple[float, float], need: float,
                       lemons: list[tuple[float, float]]) -> bool:
        n = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.05) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        pts = (1 - t) * np.asarray(a) + t * np.asarray(b)
        if (self.clearance_at(pts) < need).any():
            return False
        for lx, ly in lemons:
            if np.abs(pts - (lx, ly)).max(axis=1).min() < PICKUP_REACH + 0.05:
                return False
        return True

    def clearance_at(self, points: np.ndarray) -> np.ndarray:
        """Distance in cells from each world point ``(N, 2)`` to the nearest wall box, capped at 1."""
        return distance_to_boxes(np.asarray(points, dtype=float), self._wall_rects)


def run_episode(env: MazeEnv, controller: ShortestPathController | None = None,
                max_steps: int | None = None) -> dict:
    """One episode of ``controller`` (a fresh ``ShortestPathController`` by default) from a reset.

    Args:
        env: the maze env.
        controller: any callable policy writing ``action``; the scripted one by default.
        max_steps: stop after this many agent steps even if not truncated.

    Returns:
        ``score`` (summed reward), ``goals`` (goal reaches), ``goal_steps`` (agent-step
        index, from 0, of each goal reach), ``fruit`` (fruit eaten), ``steps``.
    """
    controller = controller if controller is not None else ShortestPathController(env)
    td = env.reset()
    score, goal_steps, fruit, step = 0.0, [], 0, 0
    while max_steps is None or step < max_steps:
        td = env.step(controller(td)).get("next")
        score += float(td.get(keys.REWARD))
        if bool(td.get(keys.GOAL_REACHED)):
            goal_steps.append(step)
        fruit += int(td.get(keys.FRUIT_EATEN))
        step += 1
        if bool(td.get(keys.DONE)):
            break
    return {"score": score, "goals": len(goal_steps), "goal_steps": goal_steps, "fruit": fruit, "steps": step}
