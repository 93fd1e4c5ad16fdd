"""Tours of a maze: a recorded walk, a strip of its frames, and a video beside the map.

A tour is driven by a random policy (sticky uniform actions, so it covers ground
instead of jittering in place) or by the scripted shortest-path controller. Video
frames are composed in numpy and PIL, not matplotlib, so that encoding a few hundred
frames takes seconds.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from pathlib import Path
from typing import Any, Literal

import imageio.v2 as imageio
import numpy as np
import torch
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure
from PIL import Image, ImageDraw

from navrl import keys
from navrl.envs.actions import ACTION_NAMES, NUM_ACTIONS
from navrl.envs.labels import DEPTH_EDGES
from navrl.envs.maze_env import MazeEnv
from navrl.view.maps import GOAL_RGB, SPAWN_RGB, char_px, fruit_rgb, map_pixel, map_raster

log = logging.getLogger(__name__)

TourPolicy = Literal["random", "scripted"]
N_DEPTH_CLASSES = len(DEPTH_EDGES) - 1
VIEW_TARGET_PX = 256  # first-person view height in the video, reached by an integer upscale
HEADER_PX = 20
STRIP_DPI = 100
STRIP_PANEL_IN = 1.6


def draw_agent(draw: Any, x: float, y: float, yaw: float, *, px: float, hfov: float,
               fill: tuple[int, int, int]) -> float:
    """The agent on a PIL map: a disc at pixel ``(x, y)`` with its field of view's edges; returns the disc's radius.

    ``px`` is the markers' scale, the map's pixels between characters (``maps.char_px``).
    """
    reach = px * 1.2
    for side in (-1, 1):
        a = yaw + side * hfov / 2
        draw.line([(x, y), (x + reach * math.cos(a), y - reach * math.sin(a))], fill=(255, 255, 255), width=1)
    r = px * 0.3
    draw.ellipse([x - r, y - r, x + r, y + r], fill=fill, outline=(255, 255, 255))
    return r


@dataclasses.dataclass
class Tour:
    """Everything recorded along a tour, one entry per observation (the reset's included).

    ``breaks[t]`` is True where step ``t`` starts a new segment (the first step, a
    respawn after the goal, an episode reset). ``goals[t]`` is the goal square or
    None, ``fruit[t]`` the ``(x, y, kind, alive)`` of every fruit.
    """

    frames: np.ndarray  # (T, H, W, 3) uint8
    positions: np.ndarray  # (T, 2) world x, y
    headings: np.ndarray  # (T,) radians
    depth_classes: np.ndarray  # (T, rows, cols) int
    rewards: np.ndarray  # (T,) reward received on arriving at step t
    actions: np.ndarray  # (T,) action taken to arrive at step t, -1 at resets
    breaks: np.ndarray  # (T,) bool
    goals: list
    fruit: list
    depth_images: np.ndarray | None = None  # (T, H, W) float in [0, 1], when the env renders them

    def __len__(self) -> int:
        return len(self.frames)


class RandomTourPolicy:
    """Random actions, each held for 1-8 agent steps, half of them forward moves.

    Uniform i.i.d. actions mostly spin in place; holding actions and favouring the
    three forward moves makes a random tour travel along corridors.
    """

    def __init__(self, seed: int | None) -> None:
        self._rng = np.random.default_rng(seed)
        forward = [ACTION_NAMES.index(n) for n in ("forward", "forward_look_left", "forward_look_right")]
        self._p = np.full(NUM_ACTIONS, 0.5 / (NUM_ACTIONS - len(forward)))
        self._p[forward] = 0.5 / len(forward)
        self._action, self._left = 0, 0

    def act(self, td) -> int:
        if self._left == 0:
            self._action = int(self._rng.choice(NUM_ACTIONS, p=self._p))
            self._left = int(self._rng.integers(1, 9))
        self._left -= 1
        return self._action


def make_tour_policy(kind: TourPolicy, env: MazeEnv, seed: int | None):
    """An object with ``act(td) -> int`` for ``kind``."""
    if kind == "random":
        return RandomTourPolicy(seed)
    if kind == "scripted":
        try:
            from navrl.envs.controller import ShortestPathController
        except ImportError as err:
            raise RuntimeError(
                "--tour scripted needs navrl.envs.controller.ShortestPathController, which this install "
                f"lacks ({err}); use --tour random"
            ) from err
        return ShortestPathController(env)
    raise ValueError(f"unknown tour {kind!r}; use 'random' or 'scripted'")


def run_tour(env: MazeEnv, steps: int, policy: TourPolicy = "random", *, seed: int | None = 0) -> Tour:
    """Walk ``steps`` agent steps from a reset; episodes that end are reset and the walk goes on."""
    env.set_seed(seed)
    actor = make_tour_policy(policy, env, seed)
    td = env.reset()
    rec: dict[str, list] = {k: [] for k in ("frames", "positions", "headings", "depth_classes", "rewards",
                                            "actions", "breaks", "goals", "fruit", "depth_images")}

    def record(obs, action: int, reward: float, new_segment: bool) -> None:
        rec["frames"].append(obs.get(keys.PIXELS).numpy())
        rec["positions"].append(obs.get(keys.POSITION).numpy())
        rec["headings"].append(float(obs.get(keys.HEADING)))
        rec["depth_classes"].append(obs.get(keys.DEPTH_CLASS).numpy())
        if keys.DEPTH_IMAGE in obs.keys():
            rec["depth_images"].append(obs.get(keys.DEPTH_IMAGE)[..., 0].numpy())
        rec["rewards"].append(reward)
        rec["actions"].append(action)
        rec["breaks"].append(new_segment)
        rec["goals"].append(env.goal_square)
        rec["fruit"].append(env.fruit_state())

    record(td, -1, 0.0, True)
    for _ in range(steps):
        action = int(actor.act(td))
        td.set(keys.ACTION, torch.tensor(action))
        out = env.step(td).get("next")
        reward = float(out.get(keys.REWARD))
        if bool(out.get(keys.DONE)):
            # The truncated step's own observation is dropped: the reset's follows at once.
            td = env.reset()
            record(td, action, reward, True)
        else:
            td = out
            record(td, action, reward, bool(out.get(keys.RESPAWNED)))
    arrays = {k: np.asarray(v) for k, v in rec.items() if k not in ("goals", "fruit", "depth_images")}
    depth_images = np.asarray(rec["depth_images"]) if rec["depth_images"] else None
    return Tour(**arrays, goals=rec["goals"], fruit=rec["fruit"], depth_images=depth_images)


def depth_colormap() -> tuple[ListedColormap, BoundaryNorm]:
    """Discrete colour map of the depth classes, near (dark) to far (bright)."""
    import matplotlib

    cmap = ListedColormap(matplotlib.colormaps["viridis"](np.linspace(0, 1, N_DEPTH_CLASSES)))
    return cmap, BoundaryNorm(np.arange(N_DEPTH_CLASSES + 1) - 0.5, N_DEPTH_CLASSES)


def strip_indices(n_steps: int, n_frames: int) -> np.ndarray:
    """``n_frames`` (or fewer) step indices spread evenly over a tour of ``n_steps`` observations."""
    return np.unique(np.linspace(0, n_steps - 1, min(n_frames, n_steps)).round().astype(int))


def strip_figsize(n_frames: int, aspect: float, *, panel_in: float = STRIP_PANEL_IN) -> tuple[float, float]:
    """Figure size in inches of ``save_strip`` (the PNG is this times ``STRIP_DPI``); ``aspect`` = H / W of a panel."""
    # 0.85: the panels' drawn width after margins and spacing, so rows sit without gaps.
    return round(n_frames * panel_in + 1.0, 2), round(0.85 * panel_in * (aspect + 0.25 + 0.1) + 0.8, 2)


def depth_image_rgb(depth: np.ndarray) -> np.ndarray:
    """A ``(H, W)`` depth image in [0, 1] as uint8 RGB, in the depth classes' colours (near dark, far bright)."""
    import matplotlib

    return (matplotlib.colormaps["viridis"](depth)[..., :3] * 255).astype(np.uint8)


def save_strip(path: str | Path, tour: Tour, n_frames: int = 8, *, title: str | None = None) -> Path:
    """Write ``n_frames`` first-person frames along ``tour``, each above its depth classes.

    When the tour holds depth images (an env made with ``depth_image=True``, as
    ``navrl-view`` makes it), each frame has its depth image beside it.
    """
    idx = strip_indices(len(tour), n_frames)
    h, w = tour.frames.shape[1:3]
    d_rows, d_cols = tour.depth_classes.shape[1:]
    paired = tour.depth_images is not None
    if paired:
        w *= 2
    fig = Figure(figsize=strip_figsize(len(idx), h / w, panel_in=STRIP_PANEL_IN * (2 if paired else 1)),
                 dpi=STRIP_DPI)
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, len(idx) + 1, height_ratios=(h / w, d_rows / d_cols),
                            width_ratios=(*[1.0] * len(idx), 0.08), left=0.02, right=0.93, top=0.80,
                            bottom=0.03, wspace=0.08, hspace=0.1)
    cmap, norm = depth_colormap()
    image = None
    for j, t in enumerate(idx):
        ax = fig.add_subplot(grid[0, j])
        view = tour.frames[t]
        if paired:
            view = np.concatenate([view, depth_image_rgb(tour.depth_images[t])], axis=1)
        ax.imshow(view, interpolation="nearest")
        action = ACTION_NAMES[tour.actions[t]] if tour.actions[t] >= 0 else "reset"
        ax.set_title(f"t={t}\n{action}", fontsize=7)
        ax.set_axis_off()
        dax = fig.add_subplot(grid[1, j])
        image = dax.imshow(tour.depth_classes[t], cmap=cmap, norm=norm, interpolation="nearest",
                           aspect="auto")
        dax.set_axis_off()
    cax = fig.add_subplot(grid[:, -1])
    bar = fig.colorbar(image, cax=cax, ticks=range(N_DEPTH_CLASSES))
    bar.set_label("depth class (0 near, 7 far)", fontsize=7)
    bar.ax.tick_params(labelsize=6)
    default = ("first-person views with their depth images (top) and their 4 x 16 depth classes (below)" if paired
               else "first-person views (top) and their 4 x 16 depth classes (below)")
    fig.suptitle(title or default, fontsize=9)
    path = Path(path)
    fig.savefig(path, dpi=STRIP_DPI)
    return path


class _VideoFrames:
    """Composes video frames: the upscaled first-person view beside the map with the agent."""

    def __init__(self, env: MazeEnv, tour: Tour) -> None:
        self.layout = env.layout
        self.tour = tour
        h, w = tour.frames.shape[1:3]
        self.scale = max(1, math.ceil(VIEW_TARGET_PX / h))
        self.view_h, self.view_w = h * self.scale, w * self.scale
        # Pixels per cell: the map is as high as the view. Markers scale with the characters.
        self.px = max(4, int(self.view_h // self.layout.extent[1]))
        self.mark = char_px(self.layout, self.px)
        self.background = map_raster(self.layout, self.px)
        self._draw_spawns()
        map_h, map_w = self.background.shape[:2]
        # libx264 wants sizes divisible by 16 (imageio's macro block); pad, never resize.
        height = HEADER_PX + max(self.view_h, map_h)
        width = self.view_w + 8 + map_w
        self.size = (-(-height // 16) * 16, -(-width // 16) * 16)
        self.hfov = 2 * math.atan(math.tan(math.radians(env.config.fovy) / 2) * w / h)

    def _to_px(self, x: float, y: float) -> tuple[float, float]:
        return map_pixel(self.layout, self.px, x, y)

    def _draw_spawns(self) -> None:
        img = Image.fromarray(self.background)
        draw = ImageDraw.Draw(img)
        r = self.mark * 0.25
        for row, col in self.layout.spawns:
            x, y = self._to_px(*self.layout.to_world(row, col))
            draw.polygon([(x, y - r), (x - r, y + r), (x + r, y + r)], fill=_rgb255(SPAWN_RGB))
        self.background = np.asarray(img)

    def frame(self, t: int) -> np.ndarray:
        tour, mark = self.tour, self.mark
        canvas = Image.new("RGB", (self.size[1], self.size[0]), (20, 20, 24))
        view = Image.fromarray(tour.frames[t]).resize((self.view_w, self.view_h), Image.NEAREST)
        canvas.paste(view, (0, HEADER_PX))
        m = Image.fromarray(self.background)
        draw = ImageDraw.Draw(m)
        goal = tour.goals[t]
        if goal is not None:
            gx, gy = self._to_px(*self.layout.to_world(*goal))
            r = mark * 0.35
            draw.ellipse([gx - r, gy - r, gx + r, gy + r], fill=_rgb255(GOAL_RGB), outline=(0, 0, 0))
        for x, y, kind, alive in tour.fruit[t]:
            if alive:
                fx, fy = self._to_px(x, y)
                r = mark * 0.2
                draw.ellipse([fx - r, fy - r, fx + r, fy + r], fill=_rgb255(fruit_rgb(kind)), outline=(0, 0, 0))
        # Trail since the last segment start, fading from old to new.
        start = int(np.flatnonzero(tour.breaks[: t + 1])[-1])
        trail = [self._to_px(*p) for p in tour.positions[start : t + 1]]
        if len(trail) > 1:
            draw.line(trail, fill=(230, 60, 60), width=max(1, int(mark // 6)))
        x, y = self._to_px(*tour.positions[t])
        yaw = tour.headings[t]
        r = draw_agent(draw, x, y, yaw, px=mark, hfov=self.hfov, fill=(220, 30, 30))
        draw.line([(x, y), (x + r * 1.6 * math.cos(yaw), y - r * 1.6 * math.sin(yaw))], fill=(255, 255, 255),
                  width=max(1, int(mark // 8)))
        canvas.paste(m, (self.view_w + 8, HEADER_PX))
        ImageDraw.Draw(canvas).text(
            (4, 4), f"{self.layout.name}  step {t}/{len(tour) - 1}  return {tour.rewards[: t + 1].sum():g}",
            fill=(235, 235, 235))
        return np.asarray(canvas)


def _rgb255(rgb) -> tuple[int, int, int]:
    return tuple(int(round(255 * float(v))) for v in rgb[:3])


def video_frame_size(env: MazeEnv, tour: Tour) -> tuple[int, int]:
    """``(height, width)`` of the frames ``save_video`` writes for ``tour``."""
    return _VideoFrames(env, tour).size


def save_video(path: str | Path, env: MazeEnv, tour: Tour, *, fps: int = 15) -> Path:
    """Write ``tour`` as an mp4 (libx264) or gif, chosen by ``path``'s suffix; one frame per observation."""
    path = Path(path)
    frames = _VideoFrames(env, tour)
    if path.suffix == ".gif":
        writer = imageio.get_writer(path, mode="I", duration=1000 / fps, loop=0)
    elif path.suffix == ".mp4":
        writer = imageio.get_writer(path, fps=fps, codec="libx264", quality=7, macro_block_size=16,
                                    ffmpeg_log_level="error", output_params=["-preset", "veryfast"])
    else:
        raise ValueError(f"{path}: video format must be .mp4 or .gif")
    with writer:
        for t in range(len(tour)):
            writer.append_data(frames.frame(t))
    return path
