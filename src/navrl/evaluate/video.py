"""An evaluation video: the first-person view beside the map with the agent, its trail and
the position decoder's belief, above the value trace (the paper's appendix videos).

Frames are composed in numpy and PIL (as ``navrl.view.tour`` does), one per agent
step, and written with imageio's ffmpeg (libx264).
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import imageio.v2 as imageio
import matplotlib
import numpy as np
from PIL import Image, ImageDraw

from navrl.envs.maze_env import MazeEnv
from navrl.evaluate.episodes import Episode
from navrl.evaluate.figures import BELIEF_CMAP
from navrl.evaluate.position_decoding import PositionDecoder, label_raster
from navrl.view.maps import GOAL_RGB, char_px, fruit_rgb, map_pixel, map_raster, paint_walls
from navrl.view.tour import draw_agent

VIEW_TARGET_PX = 256
HEADER_PX = 20
TRACE_PX = 96
GAP_PX = 8
BACKGROUND = (20, 20, 24)


def _rgb255(rgb) -> tuple[int, int, int]:
    return tuple(int(round(255 * float(v))) for v in rgb[:3])


class EvalVideoFrames:
    """Composes the frames of ``episode`` (which must hold ``frames``).

    Args:
        env: the maze env it was recorded on (layout and camera settings).
        episode: the recorded episode.
        decoder: position decoder; its belief is painted on the map when given.
        labels: the decoder's classes, ``"grid"`` or ``"squares"``.
        title: text at the top left.
    """

    def __init__(self, env: MazeEnv, episode: Episode, *, decoder: PositionDecoder | None = None,
                 labels: str = "grid", title: str = "") -> None:
        if episode.frames is None:
            raise ValueError("the episode holds no frames; record it with frames=True")
        self.layout, self.episode, self.title = env.layout, episode, title
        h, w = episode.frames.shape[1:3]
        self.scale = max(1, math.ceil(VIEW_TARGET_PX / h))
        self.view_h, self.view_w = h * self.scale, w * self.scale
        # Pixels per cell: the map is as high as the view. Markers scale with the characters.
        self.px = max(4, int(self.view_h // self.layout.extent[1]))
        self.mark = char_px(self.layout, self.px)
        self.background = map_raster(self.layout, self.px).astype(np.float32)
        self.belief = None
        if decoder is not None:
            self.belief = decoder.predict_proba(episode.hidden)  # (T, n_classes)
            self.raster = label_raster(self.layout, self.px, labels)
            # The belief is painted on the floor only: a thin wall under it would vanish.
            self.floor = 1.0 - paint_walls(np.zeros((*self.raster.shape, 1)), self.layout, self.px, colour=1.0)
        self.heat = matplotlib.colormaps[BELIEF_CMAP]
        map_h, map_w = self.background.shape[:2]
        self.body_h = max(self.view_h, map_h)
        height = HEADER_PX + self.body_h + GAP_PX + TRACE_PX
        width = self.view_w + GAP_PX + map_w
        # libx264 wants sizes divisible by 16 (imageio's macro block); pad, never resize.
        self.size = (-(-height // 16) * 16, -(-width // 16) * 16)
        self.hfov = 2 * math.atan(math.tan(math.radians(env.config.fovy) / 2) * w / h)
        self._trace = self._value_trace()

    def _to_px(self, x: float, y: float) -> tuple[float, float]:
        return map_pixel(self.layout, self.px, x, y)

    def _map(self, t: int) -> Image.Image:
        img = self.background
        if self.belief is not None:
            # Opacity relative to the most likely location, colour by its probability
            # (figures.BELIEF_CMAP from 0.3 up, so that even a diffuse belief shows).
            p = self.belief[t]
            alpha = (p / max(p.max(), 1e-9))[self.raster][..., None] * 0.85 * self.floor
            heat = self.heat(0.3 + 0.7 * p[self.raster])[..., :3] * 255
            img = img * (1 - alpha) + heat * alpha
        m = Image.fromarray(img.round().astype(np.uint8))
        draw = ImageDraw.Draw(m)
        ep, mark = self.episode, self.mark
        if ep.goal_cell >= 0:
            r, c = self.layout.square_of(ep.goal_cell)
            gx, gy = self._to_px(*self.layout.to_world(r, c))
            rad = mark * 0.35
            draw.ellipse([gx - rad, gy - rad, gx + rad, gy + rad], fill=_rgb255(GOAL_RGB), outline=(0, 0, 0))
        for x, y, kind, alive in (ep.fruit_states[t] if ep.fruit_states else []):
            if alive:
                fx, fy = self._to_px(x, y)
                rad = mark * 0.2
                draw.ellipse([fx - rad, fy - rad, fx + rad, fy + rad], fill=_rgb255(fruit_rgb(kind)),
                             outline=(0, 0, 0))
        start = int(np.flatnonzero(ep.respawned[: t + 1])[-1])  # trail since the last (re)spawn
        trail = [self._to_px(*p) for p in ep.positions[start : t + 1]]
        if len(trail) > 1:
            draw.line(trail, fill=(40, 170, 255), width=max(1, int(mark // 6)))
        x, y = self._to_px(*ep.positions[t])
        draw_agent(draw, x, y, float(ep.headings[t]), px=mark, hfov=self.hfov, fill=(40, 170, 255))
        return m

    def _value_trace(self) -> tuple[np.ndarray, float, float] | None:
        v = self.episode.value
        if v is None:
            return None
        lo, hi = float(v.min()), float(v.max())
        return v, lo, hi if hi > lo else lo + 1.0

    def _draw_trace(self, canvas: Image.Image, t: int) -> None:
        if self._trace is None:
            return
        v, lo, hi = self._trace
        top = HEADER_PX + self.body_h + GAP_PX
        width = self.size[1] - 16
        draw = ImageDraw.Draw(canvas)
        n = len(v)

        def pt(i: int) -> tuple[float, float]:
            return 8 + width * i / max(n - 1, 1), top + TRACE_PX - 6 - (TRACE_PX - 20) * (v[i] - lo) / (hi - lo)

        for i in np.flatnonzero(self.episode.goal):
            x = pt(int(i))[0]
            draw.line([(x, top + 12), (x, top + TRACE_PX - 4)], fill=(220, 50, 50) if i <= t else (90, 40, 40))
        for i in np.flatnonzero(self.episode.fruit):
            x = pt(int(i))[0]
            draw.line([(x, top + 12), (x, top + TRACE_PX - 4)], fill=(60, 200, 60) if i <= t else (40, 80, 40))
        draw.line([pt(i) for i in range(n)], fill=(90, 90, 90), width=1)
        if t > 0:
            draw.line([pt(i) for i in range(t + 1)], fill=(240, 240, 240), width=2)
        draw.text((8, top), f"value V(s_t) = {v[t]:.2f}   (red: goal, green: fruit)", fill=(200, 200, 200))

    def frame(self, t: int) -> np.ndarray:
        ep = self.episode
        canvas = Image.new("RGB", (self.size[1], self.size[0]), BACKGROUND)
        view = Image.fromarray(ep.frames[t]).resize((self.view_w, self.view_h), Image.NEAREST)
        canvas.paste(view, (0, HEADER_PX))
        canvas.paste(self._map(t), (self.view_w + GAP_PX, HEADER_PX))
        text = f"{self.title}  step {t}/{len(ep) - 1}  {ep.env_clock[t] / 60:.1f}s  return {ep.rewards[: t + 1].sum():g}"
        if self.belief is not None:
            text += f"  belief P(position | h_t): max {self.belief[t].max():.2f}"
        ImageDraw.Draw(canvas).text((4, 4), text, fill=(235, 235, 235))
        self._draw_trace(canvas, t)
        return np.asarray(canvas)


def save_eval_video(path: str | Path, env: MazeEnv, episode: Episode, *, decoder: PositionDecoder | None = None,
                    labels: str = "grid", title: str = "", fps: int = 15) -> Path:
    """Write the episode as an mp4 (libx264), one frame per agent step, at ``fps`` (real time: 60 / repeat)."""
    path = Path(path)
    frames = EvalVideoFrames(env, episode, decoder=decoder, labels=labels, title=title)
    # Written beside the target under a temporary name (ffmpeg picks the container from
    # the ".mp4" ending), then moved over it: a reader never sees half a video.
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp{path.suffix}")
    try:
        writer = imageio.get_writer(tmp, fps=fps, codec="libx264", quality=6, macro_block_size=16,
                                    ffmpeg_log_level="error", output_params=["-preset", "veryfast"])
        with writer:
            for t in range(len(episode)):
                writer.append_data(frames.frame(t))
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path
