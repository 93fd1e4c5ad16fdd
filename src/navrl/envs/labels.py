"""Auxiliary targets: the depth grid and its classes, and loop-closure labels.

Depth (paper section 3.1 and appendix B): planar depth of the central band of the
view, subsampled to 4 x 16, normalised by a far range to [0, 1] and quantised into 8
bands. Loop closure (section 3.2): ``l_t = 1`` when ``p_t`` is within ``eta1`` of an
earlier ``p_t'`` of the trajectory since the last spawn, and some ``p_t''`` between
them was farther than ``eta2`` from ``p_t``. Distances are cells (DeepMind Lab's 100
units): eta1 = 1 cell, eta2 = 2 cells by default.
"""

from __future__ import annotations

import numpy as np

# Class edges on normalised depth (depth / far, far = 8 cells). The paper's edges
# {0, .05, .175, .3, .425, .55, .675, .8, 1} are uniform on its transformed Z-buffer
# ((z / 255) ** 10), which is not ours; ours are the octiles of normalised depth over
# uniformly random poses in the cells of static_small and static_large
# (benchmarks/depth_classes.py; histogram in docs/envs.md), so the 8 classes are about
# equally frequent. In cells the edges are 0.30, 0.45, 0.58, 0.75, 1.06, 1.40 and
# 1.94; the last band holds everything farther, up to the far range and the sky.
DEPTH_EDGES = (0.0, 0.038, 0.056, 0.073, 0.094, 0.132, 0.175, 0.243, 1.0)


def depth_ray_directions(shape: tuple[int, int], *, fovy_deg: float, aspect: float, band: float) -> np.ndarray:
    """Ray directions in the camera's frame (forward, left, up), forward component 1.

    Rows sample the centre ``band`` (a fraction of the image height) top to bottom,
    columns the full width left to right, each at a pixel-cell centre. With a forward
    component of 1, MuJoCo's ray distance is the planar (Z-buffer) depth.

    Returns:
        array ``(rows * cols, 3)``.
    """
    rows, cols = shape
    ty = np.tan(np.deg2rad(fovy_deg) / 2)
    tx = ty * aspect
    v = band * (1 - (2 * np.arange(rows) + 1) / rows)  # +band .. -band, top row first
    u = (2 * np.arange(cols) + 1) / cols - 1  # -1 .. +1, left column first
    uu, vv = np.meshgrid(u, v)
    return np.stack([np.ones_like(uu), -uu * tx, vv * ty], axis=-1).reshape(-1, 3)


def depth_classes(depth: np.ndarray, edges: tuple[float, ...] = DEPTH_EDGES) -> np.ndarray:
    """Class index in ``[0, len(edges) - 1)`` of each normalised depth value."""
    inner = np.asarray(edges[1:-1])
    return np.searchsorted(inner, depth, side="right").astype(np.int64)


class LoopClosureLabeler:
    """Online loop-closure labels over the positions since the last spawn.

    ``l_t = 1`` iff there is ``t' < t`` with ``|p_t - p_t'| <= eta1`` and ``t''`` in
    ``(t', t)`` with ``|p_t - p_t''| > eta2``. Equivalently: after the earliest step
    within ``eta1``, some step lies farther than ``eta2``. Positions are kept as
    complex numbers, so one query is a handful of array operations.
    """

    def __init__(self, eta1: float = 1.0, eta2: float = 2.0, capacity: int = 4096) -> None:
        if not 0 < eta1 < eta2:
            raise ValueError(f"loop closure needs 0 < eta1 < eta2, got eta1={eta1}, eta2={eta2}")
        self.eta1, self.eta2 = eta1, eta2
        self._positions = np.zeros(capacity, dtype=complex)
        self._n = 0

    def reset(self, position: np.ndarray) -> int:
        """Start a new trajectory at ``position``; its first label is 0."""
        self._n = 0
        return self.update(position)

    def update(self, position: np.ndarray) -> int:
        """Append ``position`` and return its label."""
        here = complex(position[0], position[1])
        n, label = self._n, 0
        if n > 1:
            dist = np.abs(self._positions[:n] - here)
            near = dist <= self.eta1
            first = int(near.argmax())
            if near[first] and (dist[first + 1 :] > self.eta2).any():
                label = 1
        if n == len(self._positions):
            self._positions = np.concatenate([self._positions, np.zeros_like(self._positions)])
        self._positions[n] = here
        self._n = n + 1
        return label
