"""Which geoms a level first-person camera cannot see: out of view, or behind a wall.

On software EGL every geom in the scene costs a draw call and its fragments, seen or
not (static_large: 114 geoms, about 46 of them inside the horizontal view on average
and about 6 actually visible). ``ViewCuller`` finds the geoms that cannot reach a
single pixel, so the camera leaves them out of the scene and the frame stays the same.

Occlusion works column by column. The camera is level, so every pixel of image column
``j`` looks along one horizontal direction ``d_j``, in one vertical plane. The
occluders (the maze's wall boxes) all span the same heights ``[z0, z1]``, which hold
the eye; in that plane the first occluder the horizontal ray along ``d_j`` meets, at
distance ``r_j``, hides everything farther within ``[z0, z1]``, and no other occluder
can show in that column. Hence: an occluder is drawn only if some column ray hits it,
and a geom within the heights only if it comes nearer than ``r_j`` in some column it
spans. One ``mj_multiRay`` over the image columns gives every ``r_j``.

Margins keep the rasteriser's rounding from mattering. Distances carry a margin of
``_DISTANCE_MARGIN``. Where two walls meet at a corner on a column's ray, a third wall
touching that corner ties with them in depth and may win the pixel, so at every
column where the first wall changes (and at the image's edge columns) the walls within
the margin of the hit point are kept. What is left: a column ray passing a wall edge
closer than the rasteriser resolves (1/256 pixel on llvmpipe) sees one side where the
rasteriser may see the other, which the neighbouring column also sees unless it is a
sliver under a pixel wide; no frame differed in 16,000 random-walk frames over four
mazes nor in 1,260 frames aimed at wall corners (``tests/envs/test_camera.py``).
Geoms outside ``[z0, z1]`` (floor, sky, anything on top of the walls) are only culled
when their bounding circle lies outside the horizontal view. While rays are cast, geoms
already known to be out of view sit in ``CULLED_GROUP``, so the rays do not test them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np

#: The geom group that culled geoms sit in while the scene is built and the culling rays cast.
CULLED_GROUP = 5
#: Extra half-angle (radians) a geom's bounding circle may lie outside the view and still be drawn.
_ANGLE_MARGIN = 0.02
#: Extra distance (world units) a geom may lie behind the first wall of a column and still be drawn.
_DISTANCE_MARGIN = 0.05
#: Pixels an occluder no column ray hit may lie from a column's centre and still be drawn (the
#: rasteriser resolves 1/256 pixel on llvmpipe).
SLIVER_MARGIN = 1 / 32
_FAR = 1e6


class ViewCuller:
    """The geoms a level camera cannot see in its next frame.

    ``hide(data)`` moves them to ``CULLED_GROUP`` (which the camera does not draw)
    and ``restore()`` puts every geom back in its group; ``culled(data)`` does both
    and returns the mask. The same ray cast measures ``probes``: horizontal directions
    from the eye whose planar distance to the first occluder ``hide`` leaves in
    ``probe_distances`` (inf where there is none; None when the eye is outside the
    occluders' heights), for callers that need it too (the maze's depth targets).

    Args:
        model: the compiled model; its geom groups must not change while the culler is used.
        camera: id of the camera; it must stay level (turn about the vertical only).
        width, height: image size in pixels (the horizontal view depends on both).
        occluders: ids of static, axis-aligned, opaque box geoms of the world body
            that all span the same heights (a maze's walls). Empty: view culling only.
        probes: rightward offsets of the probe directions, per unit of forward
            distance; they must lie inside the horizontal view.

    Raises:
        ValueError: when an occluder is not such a box, or a probe is out of view.
    """

    def __init__(self, model: mujoco.MjModel, camera: int, width: int, height: int,
                 occluders: Sequence[int] = (), probes: Sequence[float] = ()) -> None:
        self._model = model
        self._camera = camera
        self._camera_body = int(model.cam_bodyid[camera])
        self._groups = model.geom_group.copy()
        self._own = model.geom_bodyid == self._camera_body
        fovy = math.radians(float(model.cam_fovy[camera]))
        self._tan_x = math.tan(fovy / 2) * width / height
        half_fov = math.atan(self._tan_x) + _ANGLE_MARGIN
        self._sin_cos = (math.sin(half_fov), math.cos(half_fov))
        u = (2 * np.arange(width) + 1) / width - 1  # pixel-column centres, -1 (left) .. +1 (right)
        self._width = width
        self._ux = u * self._tan_x  # each column's rightward direction component, forward being 1
        self._theta = np.arctan(self._ux)  # each column's rightward angle
        probes = np.asarray(probes, dtype=float).reshape(-1)
        if probes.size and np.abs(probes).max() > self._tan_x:
            raise ValueError(f"probes must lie inside the horizontal view (|offset| <= {self._tan_x:.3f})")
        self._cast_ux = np.concatenate([self._ux, probes])  # the first cast: every column, then the probes
        self._cast_norm = np.sqrt(1 + self._cast_ux**2)
        self.probe_distances: np.ndarray | None = None
        self._dirs = np.zeros((len(self._cast_ux), 3))
        self._ray_dist = np.zeros(len(self._dirs))
        self._ray_geom = np.zeros(len(self._dirs), dtype=np.int32)
        self._occluders = np.asarray(sorted({int(g) for g in occluders}), dtype=np.int64)
        self._is_occluder = np.zeros(model.ngeom + 1, dtype=bool)  # entry -1: a ray that hit nothing
        self._is_occluder[self._occluders] = True
        self._ray_group = np.zeros(mujoco.mjNGROUP, dtype=np.uint8)
        self._band = (math.inf, -math.inf)
        if self._occluders.size:
            self._band = self._check_occluders(model, self._occluders)
            self._ray_group[np.unique(self._groups[self._occluders])] = 1
        # Rays test every geom of their groups; unless those hold occluders only, hits need filtering.
        self._others = ~self._is_occluder[:-1]  # the geoms that hide nothing
        in_ray_groups = self._ray_group[self._groups].astype(bool) & ~self._own
        self._filter_hits = bool((in_ray_groups & self._others).any())
        self._box_centre = model.geom_pos[self._occluders, :2]
        self._box_reach = model.geom_size[self._occluders, :2] + _DISTANCE_MARGIN
        half = model.geom_size[self._occluders, :2]
        # (x0, y0, x1, y1) per occluder, as Python floats for the sliver check.
        self._rects = [tuple(r) for r in np.concatenate([self._box_centre - half, self._box_centre + half], 1).tolist()]
        # Column j's centre lies at ux_j = ((2 j + 1) / width - 1) tan_x: fractional column = ux * scale + shift.
        self._column_scale, self._column_shift = width / (2 * self._tan_x), (width - 1) / 2

    @staticmethod
    def _check_occluders(model: mujoco.MjModel, occluders: np.ndarray) -> tuple[float, float]:
        bad = [int(g) for g in occluders
               if model.geom_type[g] != mujoco.mjtGeom.mjGEOM_BOX or model.geom_bodyid[g] != 0
               or not np.allclose(model.geom_quat[g], (1, 0, 0, 0)) or model.geom_group[g] == CULLED_GROUP]
        if bad:
            names = [model.geom(g).name or f"geom {g}" for g in bad]
            raise ValueError(f"occluders must be unrotated boxes of the world body outside group {CULLED_GROUP}; "
                             f"not so: {names}")
        bottom = model.geom_pos[occluders, 2] - model.geom_size[occluders, 2]
        top = model.geom_pos[occluders, 2] + model.geom_size[occluders, 2]
        if np.ptp(bottom) > 1e-9 or np.ptp(top) > 1e-9:
            raise ValueError("occluders must all span the same heights (equal bottoms and tops)")
        return float(bottom[0]), float(top[0])

    def culled(self, data: mujoco.MjData) -> np.ndarray:
        """Boolean mask over geoms: True where the geom cannot appear in the frame of ``data``."""
        try:
            return self.hide(data)
        finally:
            self.restore()

    def restore(self) -> None:
        """Every geom back in its own group."""
        self._model.geom_group[:] = self._groups

    def hide(self, data: mujoco.MjData) -> np.ndarray:
        """Move the geoms ``data``'s frame cannot show to ``CULLED_GROUP``; returns their mask."""
        xmat = data.cam_xmat[self._camera]
        fx, fy = -float(xmat[2]), -float(xmat[5])  # a camera looks along its -z
        norm = max(math.hypot(fx, fy), 1e-9)
        fx, fy = fx / norm, fy / norm
        eye = data.cam_xpos[self._camera]
        culled = self._out_of_view(data, fx, fy)
        culled |= self._own
        groups = self._model.geom_group
        groups[culled] = CULLED_GROUP  # out of view, so out of every ray's way too
        self.probe_distances = None
        if not self._occluders.size or not self._band[0] <= eye[2] <= self._band[1]:
            return culled
        reach, seen = self._column_reach(data, eye, fx, fy)
        hidden = self._is_occluder.copy()
        hidden[seen] = False  # a ray that hit nothing marks entry -1, which is no geom
        hidden = hidden[:-1]
        self._keep_slivers(hidden, culled, reach, eye, fx, fy)
        # Other geoms within the occluders' heights: drawn only if nearer than the reach of a column they span.
        z, rbound = data.geom_xpos[:, 2], self._model.geom_rbound
        within = self._others & ~culled & (z - rbound >= self._band[0]) & (z + rbound <= self._band[1])
        idx = np.flatnonzero(within)
        if idx.size:
            dx, dy = data.geom_xpos[idx, 0] - eye[0], data.geom_xpos[idx, 1] - eye[1]
            dist, radius = np.hypot(dx, dy), rbound[idx]
            bearing = np.arctan2(dx * fy - dy * fx, dx * fx + dy * fy)  # rightward angle of the centre
            half = np.arcsin(np.minimum(radius / np.maximum(dist, 1e-9), 1.0)) + 1e-3
            spans = np.abs(self._theta - bearing[:, None]) <= half[:, None]
            seen = (spans & (reach >= (dist - radius)[:, None])).any(axis=1) | (dist <= radius)
            hidden[idx[~seen]] = True
        groups[hidden] = CULLED_GROUP
        culled |= hidden
        return culled

    def _keep_slivers(self, hidden: np.ndarray, culled: np.ndarray, reach: np.ndarray, eye: np.ndarray,
                      fx: float, fy: float) -> None:
        """Un-hide occluders no column ray hit that may still cover a pixel centre.

        Frames are not multisampled, so a wall reaches a pixel only if it covers the
        pixel's centre, which lies on its column's ray. A wall no column ray hit either
        lies between two columns' centres (a thin wall seen end-on: DeepMind Lab's walls
        are 0.02 cells thick) and covers no pixel, or some column crossing it met a
        nearer wall first. It stays drawn if a column centre lies within
        ``SLIVER_MARGIN`` pixels of its angular span (the rasteriser's rounding) and
        that column's first wall is not nearer than the wall's nearest point (ties);
        every column counts for a wall reaching behind the eye.
        """
        occluders = self._occluders
        candidates = np.flatnonzero(hidden[occluders] & ~culled[occluders]).tolist()
        if not candidates:
            return
        # Python floats: a handful of candidates a frame (6.5 on static_small), where numpy's
        # per-call overhead would cost three times as much (115 -> 36 us).
        ex, ey = float(eye[0]), float(eye[1])
        scale, lo_shift, hi_shift = self._column_scale, self._column_shift - SLIVER_MARGIN, \
            self._column_shift + SLIVER_MARGIN
        last_column = self._width - 1
        columns, keep = None, []
        for i in candidates:
            x0, y0, x1, y1 = self._rects[i]
            x0, x1, y0, y1 = x0 - ex, x1 - ex, y0 - ey, y1 - ey  # the box relative to the eye
            lo, hi, behind = math.inf, -math.inf, False
            for x, y in ((x0, y0), (x0, y1), (x1, y0), (x1, y1)):
                forward = x * fx + y * fy
                if forward <= 1e-6:
                    behind = True
                    break
                ux = (x * fy - y * fx) / forward  # rightward offset per unit forward
                lo, hi = min(lo, ux), max(hi, ux)
            if behind:
                first, last = 0, last_column
            else:
                first = max(math.ceil(lo * scale + lo_shift), 0)
                last = min(math.floor(hi * scale + hi_shift), last_column)
                if first > last:
                    continue
            if columns is None:
                columns = reach.tolist()
            if max(columns[first:last + 1]) >= math.hypot(max(x0, -x1, 0.0), max(y0, -y1, 0.0)):
                keep.append(i)
        if keep:
            hidden[occluders[keep]] = False

    def _column_reach(self, data: mujoco.MjData, eye: np.ndarray, fx: float,
                      fy: float) -> tuple[np.ndarray, np.ndarray]:
        """Distance to the first occluder along each column (inf: none) plus the margin, and the occluders seen.

        Also sets ``probe_distances``.
        """
        width, ux = self._width, self._ux
        dist, geom = self._cast(data, eye, fx, fy, self._cast_ux)
        self.probe_distances = np.where(geom[width:] >= 0, dist[width:], np.inf)
        geom = geom[:width]
        along = dist[:width]  # in units of each column's direction, whose forward component is 1
        reach = np.where(geom >= 0, along * self._cast_norm[:width] + _DISTANCE_MARGIN, np.inf)
        # Where the first wall changes between two columns a wall edge lies between them,
        # and where two walls meet a third may touch both and tie with them in depth (a
        # column ray through the corner of two walls meets the third wall there too). Keep
        # every wall within the margin of those columns' hit points, the image's edge
        # columns included (their other neighbour is not cast).
        edge = np.flatnonzero(geom[1:] != geom[:-1])
        cols = np.concatenate([edge, edge + 1, (0, width - 1)])
        hit = cols[geom[cols] >= 0]
        px = eye[0] + along[hit] * (fx + ux[hit] * fy)
        py = eye[1] + along[hit] * (fy - ux[hit] * fx)
        touching = ((np.abs(px[:, None] - self._box_centre[:, 0]) <= self._box_reach[:, 0])
                    & (np.abs(py[:, None] - self._box_centre[:, 1]) <= self._box_reach[:, 1])).any(axis=0)
        return reach, np.concatenate([geom, self._occluders[touching]])

    def _cast(self, data: mujoco.MjData, eye: np.ndarray, fx: float, fy: float,
              ux: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Horizontal rays from the eye (forward plus ``ux`` rightward): distances in units of the
        direction, and the occluder hit (-1: none); views of buffers the next cast overwrites."""
        n = len(ux)
        dirs, dist, geom = self._dirs[:n], self._ray_dist[:n], self._ray_geom[:n]
        dirs[:, 0] = fx + ux * fy  # rightward is (fy, -fx)
        dirs[:, 1] = fy - ux * fx
        mujoco.mj_multiRay(self._model, data, eye, dirs.ravel(), self._ray_group, 1, self._camera_body,
                           geom, dist, None, n, _FAR)
        if self._filter_hits:
            geom[~self._is_occluder[geom]] = -1
        return dist, geom

    def _out_of_view(self, data: mujoco.MjData, fx: float, fy: float) -> np.ndarray:
        """Geoms whose bounding circle lies outside the horizontal view.

        The view is the wedge of half-angle ``a`` about the camera's forward ``f``
        (left ``l``); it is the intersection of the half-planes ``n . p <= 0`` for the
        edge normals ``n = -sin(a) f +- cos(a) l``. A geom's bounding circle (radius
        ``r``) may reach into it only if ``n . p <= r`` for both.
        """
        s, c = self._sin_cos
        normals = np.array([[-s * fx - c * fy, -s * fx + c * fy],
                            [-s * fy + c * fx, -s * fy - c * fx]])  # columns: the two edge normals
        reach = (data.geom_xpos[:, :2] - data.cam_xpos[self._camera, :2]) @ normals
        return (reach > self._model.geom_rbound[:, None]).any(axis=1)
