"""The evaluation's figures (paper, section 5, Figures 5-8), drawn on matplotlib's Agg canvas.

- ``trajectories.png``: held-out episodes over the top-down maze, one colour per
  segment between respawns (the first, exploring, in grey), goal reaches and
  respawns marked (Figure 6 maps).
- ``value.png``: V(s_t) over one episode with goal (red) and fruit (green) events
  (Figure 6 traces).
- ``position_decoding.png``: the position decoder's probability over the maze at
  four steps of a held-out episode (Figure 7).
- ``depth.png``: depth truth vs prediction every 40 steps (Figure 5 left).
- ``loop_closure.png``: TP / FP / FN of the loop-closure detector along a trajectory
  (Figure 5 right).
- ``tsne.png``: t-SNE of the top LSTM's cell activations coloured by goal location,
  for mazes with several goal locations (Figure 8; ``navrl.evaluate.tsne``).

Every figure has a fixed size (:func:`figure_size`) at :data:`DPI`.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import matplotlib.patches
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from navrl.envs.layout import Layout
from navrl.evaluate.episodes import ENV_HZ, Episode
from navrl.evaluate.goal_squares import goal_square
from navrl.evaluate.loop_closure import FN, FP, TP, outcomes
from navrl.train.atomic import atomic_write
from navrl.evaluate.position_decoding import PositionDecoder, label_raster
from navrl.view.maps import GOAL_RGB, draw_squares, floor_rect
from navrl.view.tour import depth_colormap

DPI = 100
WIDTH_IN = 10.0
MAX_TRAJECTORIES = 4
DECODER_STEPS = 4
DEPTH_EVERY = 40  # steps between depth samples, as in the paper's figure
DEPTH_SAMPLES = 8
FIRST_SEGMENT_RGB = (0.55, 0.55, 0.55)
BELIEF_PX = 8  # raster pixels per cell of the belief maps
BELIEF_CMAP = "RdPu"  # white to purple: probability 0 to 1, one scale for every panel


def figure_size(kind: str, layout: Layout, n_panels: int = 1, n_rows: int = 1) -> tuple[float, float]:
    """Size in inches of figure ``kind``; the PNG is this times :data:`DPI`."""
    width, height = layout.extent
    aspect = height / width
    if kind in ("trajectories", "position_decoding"):
        return WIDTH_IN, round(WIDTH_IN / max(n_panels, 1) * aspect + 0.9, 2)
    if kind == "value":
        return WIDTH_IN, 3.2
    if kind == "depth":
        return WIDTH_IN, round(0.5 * n_rows + 1.0, 2)
    if kind == "loop_closure":
        return 7.0, round(5.0 * aspect + 1.0, 2)
    if kind == "tsne":
        return 7.0, 6.0
    raise ValueError(f"unknown figure {kind!r}")


def _figure(kind: str, layout: Layout, **kw) -> Figure:
    fig = Figure(figsize=figure_size(kind, layout, **kw), dpi=DPI)
    FigureCanvasAgg(fig)
    return fig


def save_png(fig: Figure, path: str | Path) -> Path:
    """Writes ``fig`` as a PNG at :data:`DPI`, atomically (a reader never sees half an image)."""
    return atomic_write(path, lambda f: fig.savefig(f, format="png", dpi=DPI))


def draw_background(ax, layout: Layout) -> None:
    """The maze's walls, floor and cue panels (``navrl-view``'s map without its markers), under the data."""
    draw_squares(ax, layout)


def segment_colours(n: int) -> list:
    """Grey for the first segment (exploration before the first goal), tab10 colours after."""
    cmap = matplotlib.colormaps["tab10"]
    return [FIRST_SEGMENT_RGB] + [cmap(i % 10) for i in range(n - 1)]


def draw_segments(ax, episode: Episode, *, linewidth: float = 1.8) -> None:
    """The episode's path, one colour per segment, with respawns (o) and goal reaches (*) marked."""
    seg = episode.segments
    colours = segment_colours(int(seg.max()) + 1)
    for s in range(int(seg.max()) + 1):
        pts = episode.positions[seg == s]
        ax.plot(pts[:, 0], pts[:, 1], color=colours[s], linewidth=linewidth, zorder=5, alpha=0.9)
        ax.scatter(*pts[0], marker="o", s=28, color=colours[s], edgecolors="k", linewidths=0.6, zorder=7)
    for t in episode.goal_steps:
        ax.scatter(*episode.positions[t], marker="*", s=140, color=GOAL_RGB, edgecolors="k", linewidths=0.6,
                   zorder=8)


def _mark_goal(ax, layout: Layout, episode: Episode) -> None:
    """Outline the goal's floor: its cell, or a small box on an opening between cells."""
    square = goal_square(layout, episode)
    if square is not None:
        x0, x1, y0, y1 = floor_rect(layout, *square)
        ax.add_patch(matplotlib.patches.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False,
                                                  edgecolor="red", linewidth=2.0, zorder=6))


def save_trajectories(path: Path, layout: Layout, episodes: list[Episode], *, title: str) -> Path:
    """Up to :data:`MAX_TRAJECTORIES` episodes side by side (see the module docstring)."""
    shown = episodes[:MAX_TRAJECTORIES]
    fig = _figure("trajectories", layout, n_panels=len(shown))
    for j, episode in enumerate(shown):
        ax = fig.add_subplot(1, len(shown), j + 1)
        draw_background(ax, layout)
        _mark_goal(ax, layout, episode)
        draw_segments(ax, episode)
        ax.set_title(f"seed {episode.seed}: score {episode.score:g}, {len(episode.goal_steps)} goals", fontsize=8)
    handles = [Line2D([], [], color=FIRST_SEGMENT_RGB, lw=2, label="before the first goal"),
               Line2D([], [], color=segment_colours(2)[1], lw=2, label="after a respawn (one colour each)"),
               Line2D([], [], ls="none", marker="o", mfc="w", mec="k", label="spawn / respawn"),
               Line2D([], [], ls="none", marker="*", ms=11, mfc=GOAL_RGB, mec="k", label="goal reached"),
               Line2D([], [], ls="none", marker="s", ms=11, mfc="none", mec="red", label="goal location")]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=7, frameon=False)
    fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.86, bottom=0.12, wspace=0.05)
    return save_png(fig, path)


def save_value(path: Path, layout: Layout, episode: Episode, *, title: str) -> Path:
    """V(s_t) over ``episode``, goal reaches as red lines, fruit as green ones (Figure 6)."""
    fig = _figure("value", layout)
    ax = fig.add_subplot(1, 1, 1)
    t = np.arange(len(episode))
    ax.plot(t, episode.value, color="k", linewidth=1.0, label="V(s_t)")
    for k, step in enumerate(episode.goal_steps):
        ax.axvline(step, color="red", linewidth=1.2, label="goal (+10)" if k == 0 else None)
    for k, step in enumerate(np.flatnonzero(episode.fruit)):
        ax.axvline(step, color="green", linewidth=0.8, linestyle="--", label="fruit" if k == 0 else None)
    ax.set_xlim(0, max(len(episode) - 1, 1))
    ax.set_xlabel("agent step")
    ax.set_ylabel("value")
    secs = ax.secondary_xaxis("top", functions=(lambda s: np.interp(s, t, episode.env_clock / ENV_HZ),
                                                lambda x: np.interp(x, episode.env_clock / ENV_HZ, t)))
    secs.set_xlabel("seconds (60 Hz env clock)", fontsize=8)
    fig.legend(loc="upper right", ncol=3, fontsize=8, frameon=False)
    fig.suptitle(title, fontsize=10, x=0.07, ha="left")
    fig.subplots_adjust(left=0.07, right=0.98, top=0.72, bottom=0.16)
    return save_png(fig, path)


def decoder_steps(n: int, k: int = DECODER_STEPS) -> np.ndarray:
    """``k`` steps of an ``n``-step episode for the belief maps: its start, then spread out."""
    return np.unique(np.round(np.array([0.0, 0.04, 0.35, 0.75][:k]) * (n - 1)).astype(int))


def save_position_maps(path: Path, layout: Layout, episode: Episode, decoder: PositionDecoder, *, labels: str,
                       title: str) -> Path:
    """The decoder's P(location | h_t) painted on the maze at :func:`decoder_steps` (Figure 7)."""
    steps = decoder_steps(len(episode))
    probs = decoder.predict_proba(episode.hidden[steps])
    raster = label_raster(layout, BELIEF_PX, labels)
    true = episode.position_classes if labels == "grid" else episode.cells
    fig = _figure("position_decoding", layout, n_panels=len(steps))
    width, height = layout.extent
    image = None
    for j, (t, p) in enumerate(zip(steps, probs)):
        ax = fig.add_subplot(1, len(steps), j + 1)
        draw_background(ax, layout)
        belief = np.ma.masked_less(p[raster], 1e-3)  # walls and unlikely places stay visible
        image = ax.imshow(belief, extent=(0, width, 0, height), origin="upper", cmap=BELIEF_CMAP,
                          vmin=0.0, vmax=1.0, alpha=0.8, zorder=3, interpolation="nearest")
        start = int(np.flatnonzero(episode.respawned[: t + 1])[-1])
        trail = episode.positions[start : t + 1]
        ax.plot(trail[:, 0], trail[:, 1], color="deepskyblue", linewidth=1.5, zorder=5)
        ax.scatter(*episode.positions[t], marker="o", s=40, color="deepskyblue", edgecolors="k", zorder=7)
        ax.set_title(f"t={t}: P(true)={p[true[t]]:.2f}, max {p.max():.2f}", fontsize=8)
    if image is not None:
        cax = fig.add_axes((0.3, 0.06, 0.4, 0.025))
        fig.colorbar(image, cax=cax, orientation="horizontal").set_label(
            "decoder probability of the location", fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.86, bottom=0.14, wspace=0.05)
    return save_png(fig, path)


def save_depth(path: Path, layout: Layout, episode: Episode, *, title: str) -> Path:
    """Depth truth (top row) and each head's prediction (rows below), every :data:`DEPTH_EVERY` steps."""
    from navrl.evaluate.depth import predicted_classes

    steps = np.arange(0, len(episode), DEPTH_EVERY)[:DEPTH_SAMPLES]
    heads = sorted(episode.depth_pred)
    rows = [("truth", episode.depth_class)] + [(h, predicted_classes(episode.depth_pred[h])) for h in heads]
    fig = _figure("depth", layout, n_panels=DEPTH_SAMPLES, n_rows=len(rows))
    cmap, norm = depth_colormap()
    grid = fig.add_gridspec(len(rows), DEPTH_SAMPLES, left=0.08, right=0.9, top=1 - 0.55 / fig.get_figheight(),
                            bottom=0.04, wspace=0.08, hspace=0.15)
    image = None
    for i, (name, classes) in enumerate(rows):
        for j, t in enumerate(steps):
            ax = fig.add_subplot(grid[i, j])
            image = ax.imshow(classes[t], cmap=cmap, norm=norm, interpolation="nearest", aspect="auto")
            ax.set_xticks([])
            ax.set_yticks([])
            if i == 0:
                ax.set_title(f"t={t}", fontsize=7)
            if j == 0:
                ax.set_ylabel(name.replace("depth_", "").upper() if name != "truth" else "truth", fontsize=8)
    cax = fig.add_axes((0.92, 0.1, 0.015, 0.7))
    fig.colorbar(image, cax=cax, ticks=range(8)).set_label("band (0 near, 7 far)", fontsize=7)
    fig.suptitle(title, fontsize=10, y=1 - 0.05 / fig.get_figheight(), va="top")
    return save_png(fig, path)


def save_loop_closure(path: Path, layout: Layout, episode: Episode, *, title: str) -> Path:
    """The trajectory in grey with the detector's TP (blue dots), FP (red x) and FN (green x) (Figure 5)."""
    codes = outcomes(episode.loop_closure, episode.loop_prob)
    fig = _figure("loop_closure", layout)
    ax = fig.add_axes((0.02, 0.12, 0.96, 0.78))
    draw_background(ax, layout)
    seg = episode.segments
    for s in np.unique(seg):
        pts = episode.positions[seg == s]
        ax.plot(pts[:, 0], pts[:, 1], color="0.45", linewidth=1.0, zorder=5)
    ax.scatter(*episode.positions[0], marker="s", s=60, color="0.5", edgecolors="k", zorder=7)
    styles = {TP: ("o", "blue", "true positive"), FP: ("x", "red", "false positive"),
              FN: ("x", "green", "false negative")}
    for code, (marker, colour, label) in styles.items():
        pts = episode.positions[codes == code]
        ax.scatter(pts[:, 0], pts[:, 1], marker=marker, s=22, color=colour, linewidths=1.2, zorder=8,
                   label=f"{label} ({len(pts)})")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.01), ncol=3, fontsize=8, frameon=False)
    ax.set_title(title, fontsize=10)
    return save_png(fig, path)


def save_figures(out_dir: Path, layout: Layout, episodes: list[Episode], *, showcase: int, test: list[int],
                 decoder: PositionDecoder | None, labels: str, agent_name: str, maze: str, tsne_points: int,
                 seed: int, random_goal: bool = True) -> tuple[list[Path], dict[str, str]]:
    """Every figure the episodes allow; returns the files written and, by figure, why any was skipped.

    ``random_goal`` says whether the env draws the goal at each reset (t-SNE needs several goals).
    """
    out_dir = Path(out_dir)
    held_out = [episodes[i] for i in test] or episodes
    shown = episodes[showcase]
    name = f"{agent_name} on {maze}"
    files, skipped = [], {}
    files.append(save_trajectories(out_dir / "trajectories.png", layout, held_out,
                                   title=f"{name}: trajectories of test episodes"))
    files.append(save_value(out_dir / "value.png", layout, shown,
                            title=f"{name}: value over episode seed {shown.seed} (score {shown.score:g})"))
    if decoder is None:
        skipped["position_decoding.png"] = "no position decoder (too few episodes or locations)"
    else:
        files.append(save_position_maps(out_dir / "position_decoding.png", layout, shown, decoder, labels=labels,
                                        title=f"{name}: position decoder on held-out episode seed {shown.seed}"))
    if shown.depth_pred:
        files.append(save_depth(out_dir / "depth.png", layout, shown,
                                title=f"{name}: depth bands, truth vs prediction, every {DEPTH_EVERY} steps"))
    else:
        skipped["depth.png"] = f"agent {agent_name} has no depth head (D1 or D2)"
    if shown.loop_prob is None:
        skipped["loop_closure.png"] = f"agent {agent_name} has no loop-closure head (L)"
    else:
        best = max(held_out, key=lambda e: int(e.loop_closure.sum()))
        files.append(save_loop_closure(out_dir / "loop_closure.png", layout, best,
                                       title=f"{name}: loop closures, episode seed {best.seed}"))
    from navrl.evaluate.tsne import save_tsne, tsne_skip_reason

    reason = tsne_skip_reason(layout, episodes, random_goal=random_goal)
    if reason is None:
        files.append(save_tsne(out_dir / "tsne.png", layout, episodes, points=tsne_points, seed=seed,
                               title=f"{name}: t-SNE of top-LSTM cells by goal location"))
    else:
        skipped["tsne.png"] = reason
    return files, skipped
