"""Top-down maps of a layout: walls by region, markers, and a trajectory on top.

Maps are drawn in world coordinates, in cells (``navrl.envs.geometry``): ``x`` grows
with the column and ``y`` upwards over ``layout.extent``, so a map drawn with +y up
reads like the layout file. Walls are drawn as the MuJoCo world's wall boxes
(``navrl.envs.mjcf.wall_rects``): in cell notation they are 0.02 cells thin, so every
drawing gives them a minimum thickness (``MIN_WALL_PX``, ``MIN_WALL_PT``). Figures are
drawn on matplotlib's Agg canvas directly (no pyplot, no display). Wall colours are
the wall themes of the MuJoCo world (``navrl.envs.mjcf``), so the map's regions match
what the agent sees.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from navrl.envs.layout import Layout
from navrl.envs.maze_env import FRUIT_REWARD
# The world's own colours, so the map matches the first-person views.
from navrl.envs.mjcf import CUE_COLOURS, WALL_THEMES, FRUIT_STYLE, GOAL_RGBA, wall_boxes, wall_rects

FLOOR_RGB = np.array([0.93, 0.92, 0.89])
GOAL_RGB = tuple(float(v) for v in GOAL_RGBA.split()[:3])
SPAWN_RGB = (0.15, 0.45, 0.95)
MAP_DPI = 100
# Inches per cell of the map, chosen so that the longer side of the maze spans
# about 8 inches; the legend takes a fixed column on the right.
MAP_LONG_SIDE_IN = 8.0
LEGEND_WIDTH_IN = 2.4
# A thin wall (0.02 cells) is under a pixel at most scales: rasters draw every wall at
# least this many pixels thick, matplotlib outlines every wall with an edge this wide.
MIN_WALL_PX = 2
MIN_WALL_PT = 1.0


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
    """``(n_rows, n_cols, 3)`` float colour of every character: walls by region, cue walls by cue, floor light."""
    n_rows, n_cols = layout.shape
    img = np.tile(FLOOR_RGB, (n_rows, n_cols, 1))
    walls = layout.walls
    for r, c in zip(*np.nonzero(walls)):
        img[r, c] = wall_rgb(int(layout.regions[r, c]))
    for r, c, colour in layout.cues:
        img[r, c] = cue_rgb(colour)
    return img


def wall_colours(layout: Layout) -> np.ndarray:
    """``(B, 3)`` colour of every wall box, in ``wall_rects`` order (a box is one region, a cue wall its own box)."""
    colours = square_colours(layout)
    return np.array([colours[r, c] for r, c, *_ in wall_boxes(layout)], dtype=float).reshape(-1, 3)


def floor_rect(layout: Layout, row: int, col: int, min_side: float = 0.3) -> tuple[float, float, float, float]:
    """World ``(x0, x1, y0, y1)`` of character ``(row, col)``'s floor.

    A side of no length (an opening between two cells in cell notation) is widened
    to ``min_side`` cells about its line, so the rectangle can be drawn.
    """
    geo = layout.geometry
    top = geo.rows.length
    x0, x1 = float(geo.cols.lo[col]), float(geo.cols.hi[col])
    y0, y1 = top - float(geo.rows.hi[row]), top - float(geo.rows.lo[row])
    if x1 - x0 < min_side:
        x0, x1 = (x0 + x1 - min_side) / 2, (x0 + x1 + min_side) / 2
    if y1 - y0 < min_side:
        y0, y1 = (y0 + y1 - min_side) / 2, (y0 + y1 + min_side) / 2
    return x0, x1, y0, y1


def grid_lines(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """World ``x`` and ``y`` of the lines between floor intervals: cell edges, or square edges in squares notation."""
    geo = layout.geometry
    top = geo.rows.length
    return np.unique(np.r_[geo.cols.lo, geo.cols.hi]), np.unique(top - np.r_[geo.rows.lo, geo.rows.hi])


def map_figsize(layout: Layout) -> tuple[float, float]:
    """Figure size in inches of ``save_map`` for ``layout`` (the PNG is this times ``MAP_DPI``)."""
    width, height = layout.extent
    per_cell = MAP_LONG_SIDE_IN / max(width, height)
    # Room for the title above and the colour bar below the maze.
    return round(width * per_cell + LEGEND_WIDTH_IN, 2), round(max(height * per_cell, 4.0) + 1.4, 2)


def draw_squares(ax, layout: Layout) -> None:
    """The layout's floor, walls (by region) and cue walls at their world rectangles, with a faint grid, filling ``ax``.

    The walls sit at zorder 3.5: above a belief image (3), below the markers and trajectories.
    """
    width, height = layout.extent
    ax.set_facecolor(FLOOR_RGB)
    # Faint lines at the cell (or square) edges make single cells countable. No major
    # ticks: matplotlib drops the minor ticks (and their grid lines) that fall on them.
    xs, ys = grid_lines(layout)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_xticks(xs, minor=True)
    ax.set_yticks(ys, minor=True)
    ax.grid(which="minor", color=(0, 0, 0, 0.12), linewidth=0.5)
    ax.tick_params(which="both", length=0, labelbottom=False, labelleft=False)
    colours = wall_colours(layout)
    boxes = [[(x0, y0), (x1, y0), (x1, y1), (x0, y1)] for x0, x1, y0, y1 in wall_rects(layout)]
    # The edge, in the wall's own colour, keeps a 0.02-cell wall visible at any figure size.
    ax.add_collection(PolyCollection(boxes, facecolors=colours, edgecolors=colours, linewidths=MIN_WALL_PT,
                                     zorder=3.5))
    ax.set_xlim(0, width)
    ax.set_ylim(0, height)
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
    draw_squares(ax, layout)
    # Marker area in points^2, shrinking with the characters' spacing on the 8-inch map
    # (markers sit on characters: cells and the openings between them).
    size = max(30.0, 2200.0 / max(layout.shape))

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
    width, height = layout.extent
    ax.set_title(title or f"{layout.name}: {height:g} x {width:g} cells", fontsize=11)  # rows x columns
    if lines is not None:
        cax = fig.add_axes((0.15, 0.5 / height_in, 0.66 - legend_frac, 0.15 / height_in))
        fig.colorbar(lines, cax=cax, orientation="horizontal", label="agent step")
    path = Path(path)
    fig.savefig(path, dpi=MAP_DPI)
    return path


def raster_shape(layout: Layout, px: int) -> tuple[int, int]:
    """``(rows, cols)`` of a raster of the world extent at ``px`` pixels per cell."""
    width, height = layout.extent
    return int(round(height * px)), int(round(width * px))


def pixel_centres(layout: Layout, px: int) -> tuple[np.ndarray, np.ndarray]:
    """World ``x`` of every column's centre and ``y`` of every row's centre of a ``raster_shape`` raster."""
    rows, cols = raster_shape(layout, px)
    return (np.arange(cols) + 0.5) / px, layout.extent[1] - (np.arange(rows) + 0.5) / px


def map_pixel(layout: Layout, px: int, x, y) -> tuple:
    """Pixel ``(column, row)`` of world point ``(x, y)`` (floats or arrays) on a ``map_raster`` at ``px`` per cell."""
    return x * px, (layout.extent[1] - y) * px


def char_px(layout: Layout, px: int) -> float:
    """Pixels between neighbouring characters on a map at ``px`` pixels per cell: the scale of markers on characters.

    Half a cell's pixels in cell notation (a cell and the opening beside it are half a
    cell apart), a square's in squares notation.
    """
    width, height = layout.extent
    n_rows, n_cols = layout.shape
    return px * min(width / n_cols, height / n_rows)


def _pixel_span(lo: float, hi: float, n: int) -> tuple[int, int]:
    """Pixels ``[a, b)`` covering ``lo..hi`` (pixel units) inside ``0..n``; a thin span widened to ``MIN_WALL_PX``."""
    lo, hi = max(lo, 0.0), min(hi, float(n))
    if hi - lo < MIN_WALL_PX:
        mid = (lo + hi) / 2
        lo, hi = mid - MIN_WALL_PX / 2, mid + MIN_WALL_PX / 2
    a = min(max(int(round(lo)), 0), max(n - MIN_WALL_PX, 0))
    return a, max(min(int(round(hi)), n), a + MIN_WALL_PX)


def paint_walls(img: np.ndarray, layout: Layout, px: int, colour=None) -> np.ndarray:
    """Paint every wall box on ``img``, a ``raster_shape`` raster at ``px`` per cell; returns it.

    Each box in its own colour (``wall_colours``), or all in ``colour`` (e.g. 1 on a
    ``(rows, cols, 1)`` array of zeros for a wall mask).
    """
    n_rows, n_cols = img.shape[:2]
    rects = wall_rects(layout)
    colours = wall_colours(layout) if colour is None else [colour] * len(rects)
    for (x0, x1, y0, y1), rgb in zip(rects, colours):
        (u0, v0), (u1, v1) = map_pixel(layout, px, x0, y1), map_pixel(layout, px, x1, y0)
        (c0, c1), (r0, r1) = _pixel_span(u0, u1, n_cols), _pixel_span(v0, v1, n_rows)
        img[r0:r1, c0:c1] = rgb
    return img


def map_raster(layout: Layout, px: int) -> np.ndarray:
    """``(*raster_shape(layout, px), 3)`` uint8 top-down map of the world, ``px`` pixels per cell, row 0 at the top.

    Floor, walls by region and cue walls; a pixel ``(i, j)`` holds world
    ``x = (j + 0.5) / px``, ``y = height - (i + 0.5) / px``.
    """
    rows, cols = raster_shape(layout, px)
    img = np.tile(FLOOR_RGB, (rows, cols, 1))
    if px >= 6:  # faint grid lines, as on the PNG map
        us, vs = map_pixel(layout, px, *grid_lines(layout))
        img[np.clip(np.round(vs).astype(int), 0, rows - 1)] *= 0.88
        img[:, np.clip(np.round(us).astype(int), 0, cols - 1)] *= 0.88
    paint_walls(img, layout, px)
    return (img * 255).round().astype(np.uint8)
