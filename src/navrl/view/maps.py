"""Top-down maps of a layout: walls by region, markers, and a trajectory on top.

World coordinates are squares with ``x = col + 0.5`` and ``y = n_rows - row - 0.5``
(``navrl.envs.layout``), so a map drawn with +y up reads like the layout file. Figures are
drawn on matplotlib's Agg canvas directly (no pyplot, no display). Wall
colours are the wall themes of the MuJoCo world (``navrl.envs.mjcf``), so the map's
regions match what the agent sees.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from navrl.envs.layout import Layout
from navrl.envs.maze_env import FRUIT_REWARD
# The world's own colours, so the map matches the first-person views.
from navrl.envs.mjcf import CUE_COLOURS, WALL_THEMES, FRUIT_STYLE, GOAL_RGBA

FLOOR_RGB = np.array([0.93, 0.92, 0.89])
GOAL_RGB = tuple(float(v) for v in GOAL_RGBA.split()[:3])
SPAWN_RGB = (0.15, 0.45, 0.95)
MAP_DPI = 100
# Inches per square of the map, chosen so that the longer side of the maze spans
# about 8 inches; the legend takes a fixed column on the right.
MAP_LONG_SIDE_IN = 8.0
LEGEND_WIDTH_IN = 2.4


def fruit_rgb(kind: str) -> tuple[float, float, float]:
    """Colour of a fruit kind in the MuJoCo world."""
    r, g, b, _ = (float(v) for v in FRUIT_STYLE[kind][2].split())
    return r, g, b


def cue_rgb(colour: int) -> tuple[float, float, float]:
    """Colour of cue panel ``colour`` (1-9)."""
    return CUE_COLOURS[(colour - 1) % len(CUE_COLOURS)]


def wall_rgb(region: int) -> np.ndarray:
    """Mean colour of a region's wall checker texture."""
    rgb1, rgb2 = WALL_THEMES[region % len(WALL_THEMES)]
    return (np.array(rgb1) + np.array(rgb2)) / 2


def square_colours(layout: Layout) -> np.ndarray:
    """``(n_rows, n_cols, 3)`` float image: walls by region, cue squares by cue colour, floor light."""
    n_rows, n_cols = layout.shape
    img = np.tile(FLOOR_RGB, (n_rows, n_cols, 1))
    walls = layout.walls
    for r, c in zip(*np.nonzero(walls)):
        img[r, c] = wall_rgb(int(layout.regions[r, c]))
    for r, c, colour in layout.cues:
        img[r, c] = cue_rgb(colour)
    return img


def map_figsize(layout: Layout) -> tuple[float, float]:
    """Figure size in inches of ``save_map`` for ``layout`` (the PNG is this times ``MAP_DPI``)."""
    n_rows, n_cols = layout.shape
    per_square = MAP_LONG_SIDE_IN / max(n_rows, n_cols)
    # Room for the title above and the colour bar below the maze.
    return round(n_cols * per_square + LEGEND_WIDTH_IN, 2), round(max(n_rows * per_square, 4.0) + 1.4, 2)



def draw_squares(ax, layout: Layout) -> None:
    """The layout's squares (walls by region, floor, cue panels) with a faint grid, filling ``ax``."""
    n_rows, n_cols = layout.shape
    ax.imshow(square_colours(layout), extent=(0, n_cols, 0, n_rows), origin="upper", interpolation="nearest")
    # Thin grid lines make single squares countable.
    ax.set_xticks(np.arange(n_cols + 1), minor=True)
    ax.set_yticks(np.arange(n_rows + 1), minor=True)
    ax.grid(which="minor", color=(0, 0, 0, 0.12), linewidth=0.5)
    ax.tick_params(which="both", length=0, labelbottom=False, labelleft=False)
    ax.set_xlim(0, n_cols)
    ax.set_ylim(0, n_rows)
    ax.set_aspect("equal")

def draw_map(ax, layout: Layout, *, positions: np.ndarray | None = None, breaks: np.ndarray | None = None,
             legend: bool = True) -> LineCollection | None:
    """Draw ``layout`` on ``ax``, and the trajectory ``positions`` ``(T, 2)`` coloured by time.

    Args:
        ax: a matplotlib axes.
        layout: the maze.
        positions: world ``(x, y)`` of every step of a tour.
        breaks: ``(T,)`` bool, True where a step starts a new segment (a respawn or an
            episode reset): no line joins it to the step before.
        legend: add the marker legend outside the axes, on the right.

    Returns:
        the trajectory's LineCollection (for a colour bar), or None.
    """
    n_rows, n_cols = layout.shape
    draw_squares(ax, layout)
    size = max(30.0, 2200.0 / max(n_rows, n_cols))  # marker area in points^2, shrinking with the maze

    handles: list = []

    def scatter(squares, label, marker, face, edge, area, width=0.6):
        if not squares:
            return
        xy = np.array([layout.to_world(r, c) for r, c in squares])
        ax.scatter(xy[:, 0], xy[:, 1], marker=marker, c=[face] if face != "none" else "none", edgecolors=[edge],
                   s=area, linewidths=width, zorder=6)  # above the trajectory
        handles.append(Line2D([], [], linestyle="none", label=label, markersize=9, marker=marker,
                              markerfacecolor=face, markeredgecolor=edge, markeredgewidth=max(width, 1.0)))

    scatter(layout.spawns, "spawn", "^", SPAWN_RGB, "k", size)
    candidates = [sq for sq in layout.goal_candidates if sq not in layout.goals]
    scatter(candidates, "goal candidate", "o", "none", GOAL_RGB, size * 1.1, 1.8)
    scatter(layout.goals, "goal (+10)", "*", GOAL_RGB, "k", size * 2.2)
    for kind in ("apple", "strawberry", "lemon", "melon"):
        squares = [(r, c) for r, c, k in layout.fruit if k == kind]
        scatter(squares, f"{kind} ({FRUIT_REWARD[kind]:+g})", "o", fruit_rgb(kind), "k", size * 0.8)
    scatter(layout.decor_melons, "melon on wall (decor)", "o", fruit_rgb("melon"), "w", size * 0.8, 0.8)
    if layout.cues:
        xy = np.array([layout.to_world(r, c) for r, c, _ in layout.cues])
        ax.scatter(xy[:, 0], xy[:, 1], marker="s", c=[cue_rgb(k) for _, _, k in layout.cues], edgecolors="w",
                   s=size * 0.9, linewidths=1.2, zorder=4)
        handles.append(Line2D([], [], linestyle="none", marker="s", markersize=9, markerfacecolor=cue_rgb(1),
                              markeredgecolor="w", label="cue panel (wall)"))

    lines = None
    if positions is not None and len(positions) > 1:
        positions = np.asarray(positions, dtype=float)
        segs = np.stack([positions[:-1], positions[1:]], axis=1)
        t = np.arange(1, len(positions), dtype=float)
        keep = np.ones(len(segs), dtype=bool) if breaks is None else ~np.asarray(breaks[1:], dtype=bool)
        lines = LineCollection(segs[keep], array=t[keep], cmap="plasma", linewidths=2.0, zorder=5, alpha=0.85)
        lines.set_clim(0, len(positions) - 1)
        ax.add_collection(lines)
        ax.scatter(*positions[0], marker="o", s=size * 0.6, c="w", edgecolors="k", zorder=7)
        ax.scatter(*positions[-1], marker="X", s=size * 0.9, c="w", edgecolors="k", zorder=7)
        handles += [
            Line2D([], [], color=matplotlib.colormaps["plasma"](0.6), linewidth=2, label="tour (colour = step)"),
            Line2D([], [], linestyle="none", marker="o", markerfacecolor="w", markeredgecolor="k", label="tour start"),
            Line2D([], [], linestyle="none", marker="X", markerfacecolor="w", markeredgecolor="k", label="tour end"),
        ]
    regions = sorted({int(layout.regions[r, c]) for r, c in zip(*np.nonzero(layout.walls))})
    for region in regions:
        handles.append(Line2D([], [], linestyle="none", marker="s", markersize=9, markerfacecolor=wall_rgb(region),
                              markeredgecolor="none", label=f"wall, region {_region_name(region)}"))
    if legend:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False,
                  borderaxespad=0.0)
    return lines


def _region_name(region: int) -> str:
    # Variations grids name regions '.', 'A'-'Z'; the default 3 x 3 tiling numbers them.
    return "default" if region == 0 else chr(ord("A") + region - 1) if region <= 26 else str(region)


def save_map(path: str | Path, layout: Layout, *, positions: np.ndarray | None = None,
             breaks: np.ndarray | None = None, title: str | None = None) -> Path:
    """Write the map of ``layout`` (and a trajectory) as a PNG of ``map_figsize(layout)`` x ``MAP_DPI``."""
    width_in, height_in = map_figsize(layout)
    fig = Figure(figsize=(width_in, height_in), dpi=MAP_DPI)
    FigureCanvasAgg(fig)
    legend_frac = LEGEND_WIDTH_IN / width_in
    # Fixed margins in inches: 1.0 below (colour bar and its label), 0.4 above (title).
    ax = fig.add_axes((0.02, 1.0 / height_in, 0.96 - legend_frac, 1.0 - 1.4 / height_in))
    lines = draw_map(ax, layout, positions=positions, breaks=breaks)
    ax.set_title(title or f"{layout.name}: {layout.shape[0]} x {layout.shape[1]} squares", fontsize=11)
    if lines is not None:
        cax = fig.add_axes((0.15, 0.5 / height_in, 0.66 - legend_frac, 0.15 / height_in))
        fig.colorbar(lines, cax=cax, orientation="horizontal", label="agent step")
    path = Path(path)
    fig.savefig(path, dpi=MAP_DPI)
    return path


def map_raster(layout: Layout, px: int) -> np.ndarray:
    """``(n_rows * px, n_cols * px, 3)`` uint8 map of the walls and cue squares, ``px`` pixels per square."""
    img = np.repeat(np.repeat(square_colours(layout), px, axis=0), px, axis=1)
    if px >= 6:  # faint grid lines, as on the PNG map
        img[::px] *= 0.88
        img[:, ::px] *= 0.88
    return (img * 255).round().astype(np.uint8)
