"""Where a layout's characters lie in the world: DeepMind Lab's scale, in cells.

The world unit is one maze cell, DeepMind Lab's 100 units (``nav_maze_static_01.map``
puts every brush and entity on a grid of 100-unit cells; a wall between two cells is
a 1-unit brush on each side of the cell edge, 2 units in all, and the mazes' text
layouts, ``nav_maze_random_goal_01.lua``'s ``entityLayer``, have two characters a
cell). Two notations map characters to the world:

- **cells** (DeepMind Lab's entity layers; the default for a layout of odd size):
  characters on odd rows and columns are cells, 1 x 1; a character between two cells
  is a wall of ``WALL_THICKNESS`` or an opening of no length, and a character where
  four cells meet is a corner post of that thickness, or nothing. A layout of
  ``(2R + 1) x (2C + 1)`` characters is ``R x C`` cells, ``C`` wide and ``R`` high.
- **squares** (``@square_size S``): every character is an ``S x S`` square, a wall
  character a solid block (``tiny``'s cross of squares, the appendix arenas).

World coordinates: ``x`` grows with the column, ``y`` upwards, so that a top-down view
with +y up reads like the file; the layout's lower-left corner is ``(0, 0)``.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Sequence

import numpy as np

WALL_THICKNESS = 0.02  # cells: DeepMind Lab's two 1-unit brushes on a cell edge, of 100-unit cells


@dataclasses.dataclass(frozen=True)
class Axis:
    """One axis of the character grid: character ``i`` spans ``[lo[i], hi[i]]`` of floor.

    In cell notation even characters (walls, openings, corners) span no length; a wall
    there is ``WALL_THICKNESS`` thick about its line (``wall_lo``, ``wall_hi``).
    """

    lo: np.ndarray
    hi: np.ndarray
    wall_lo: np.ndarray
    wall_hi: np.ndarray
    square: float | None  # the square size in squares notation, None in cell notation

    @classmethod
    def cells(cls, n: int) -> Axis:
        i = np.arange(n)
        lo = (i // 2).astype(float)  # the line a wall character sits on, or a cell's first line
        hi = lo + (i % 2)
        half = WALL_THICKNESS / 2
        even = i % 2 == 0
        return cls(lo, hi, np.where(even, lo - half, lo), np.where(even, hi + half, hi), None)

    @classmethod
    def squares(cls, n: int, size: float) -> Axis:
        lo = np.arange(n) * float(size)
        return cls(lo, lo + size, lo, lo + size, float(size))

    @functools.cached_property
    def length(self) -> float:
        return float(self.hi[-1])

    def centre(self, i: float) -> float:
        i = int(i)
        return float(self.lo[i] + self.hi[i]) / 2

    def index(self, u: float) -> int:
        """The character whose floor interval holds ``u`` (the nearest one outside the grid)."""
        n = len(self.lo)
        if self.square is not None:
            return min(max(int(u // self.square), 0), n - 1)
        line = round(u)
        if abs(u - line) <= WALL_THICKNESS / 2:
            return min(max(2 * int(line), 0), n - 1)
        return min(max(2 * math.floor(u) + 1, 1), n - 2)


@dataclasses.dataclass(frozen=True)
class Geometry:
    """The world extent of a layout's characters: floor intervals and wall boxes, in cells.

    Args:
        cols, rows: the two axes (``rows`` measured downwards from the top line).
    """

    cols: Axis
    rows: Axis

    @classmethod
    def of(cls, shape: tuple[int, int], square_size: float | None) -> Geometry:
        n_rows, n_cols = shape
        if square_size is None:
            return cls(Axis.cells(n_cols), Axis.cells(n_rows))
        return cls(Axis.squares(n_cols, square_size), Axis.squares(n_rows, square_size))

    @property
    def notation(self) -> str:
        return "cells" if self.cols.square is None else "squares"

    @property
    def extent(self) -> tuple[float, float]:
        """``(width, height)`` of the layout in cells."""
        return self.cols.length, self.rows.length

    def centre(self, row: float, col: float) -> tuple[float, float]:
        """World ``(x, y)`` of the centre of character ``(row, col)``."""
        return self.cols.centre(col), self.rows.length - self.rows.centre(row)

    def square_at(self, x: float, y: float) -> tuple[int, int]:
        """The ``(row, col)`` whose floor holds world point ``(x, y)``."""
        return self.rows.index(self.rows.length - y), self.cols.index(x)

    def box(self, row: int, col: int, n_rows: int = 1, n_cols: int = 1) -> tuple[float, float, float, float]:
        """World ``(x0, x1, y0, y1)`` of the wall block over characters ``row..row+n_rows-1``, ``col..``."""
        top = self.rows.length
        return (float(self.cols.wall_lo[col]), float(self.cols.wall_hi[col + n_cols - 1]),
                top - float(self.rows.wall_hi[row + n_rows - 1]), top - float(self.rows.wall_lo[row]))


def merge_walls(walls: np.ndarray, regions: np.ndarray,
                separate: Sequence[tuple[int, int]] = ()) -> list[tuple[int, int, int, int, int]]:
    """Cover the wall characters with few rectangles, one region each.

    Greedy: maximal horizontal runs per row, then runs stacked downwards while the
    rows below hold the same run. Characters in ``separate`` (cue walls: a panel sits
    on them) get a rectangle of their own.

    Returns:
        ``(row, col, n_rows, n_cols, region)`` rectangles of characters.
    """
    rows, cols = walls.shape
    plain = walls.copy()
    for r, c in separate:
        plain[r, c] = False
    used = np.zeros_like(plain)
    boxes = []
    for r in range(rows):
        c = 0
        while c < cols:
            if not plain[r, c] or used[r, c]:
                c += 1
                continue
            region = regions[r, c]
            end = c
            while end + 1 < cols and plain[r, end + 1] and not used[r, end + 1] and regions[r, end + 1] == region:
                end += 1
            height = 1
            while r + height < rows and all(
                plain[r + height, k] and not used[r + height, k] and regions[r + height, k] == region
                for k in range(c, end + 1)
            ):
                height += 1
            used[r : r + height, c : end + 1] = True
            boxes.append((r, c, height, end - c + 1, int(region)))
            c = end + 1
    for r, c in separate:
        boxes.append((r, c, 1, 1, int(regions[r, c])))
    return boxes


def distance_to_boxes(points: np.ndarray, boxes: np.ndarray, cap: float = 1.0) -> np.ndarray:
    """Distance from each world point ``(N, 2)`` to the nearest box ``(B, 4)`` of ``(x0, x1, y0, y1)``, capped."""
    if not len(boxes):
        return np.full(len(points), cap)
    x, y = points[:, :1], points[:, 1:2]
    dx = np.maximum(np.maximum(boxes[:, 0] - x, x - boxes[:, 1]), 0.0)
    dy = np.maximum(np.maximum(boxes[:, 2] - y, y - boxes[:, 3]), 0.0)
    return np.minimum(np.hypot(dx, dy).min(axis=1), cap)
