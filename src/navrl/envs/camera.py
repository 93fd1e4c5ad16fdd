"""Off-screen first-person camera: one GL context, one scene, one read-back per frame.

MuJoCo picks its GL backend from ``MUJOCO_GL`` when ``mujoco`` is first imported. A
program that imported ``mujoco`` before ``navrl`` with the variable unset would get
GLFW, which fails without a display; this camera therefore makes its own context:
EGL unless ``MUJOCO_GL`` names another backend, whatever the import order was.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import mujoco
import numpy as np

from navrl.envs.culling import CULLED_GROUP, ViewCuller


def _gl_context_class() -> type:
    backend = os.environ.get("MUJOCO_GL", "").strip().lower()
    # Mesa's llvmpipe rasterises on helper threads by default; for 84 x 84 frames the
    # hand-off costs more than it saves (measured: 760 vs 620 agent steps/s), and
    # parallel envs already use every core. Read when the driver loads; users may override.
    os.environ.setdefault("LP_NUM_THREADS", "0")
    try:
        if backend in ("", "egl"):
            from mujoco.egl import GLContext
        elif backend == "osmesa":
            from mujoco.osmesa import GLContext
        else:
            from mujoco.glfw import GLContext
    except ImportError as err:
        raise RuntimeError(
            f"cannot create a {backend or 'egl'} OpenGL context ({err}); on a headless Linux machine "
            "use MUJOCO_GL=egl (Mesa's libEGL) or MUJOCO_GL=osmesa (apt-get install libosmesa6), "
            "and leave PYOPENGL_PLATFORM unset"
        ) from err
    return GLContext


class FirstPersonCamera:
    """Renders a model's named camera to ``(height, width, 3)`` uint8 RGB arrays.

    Geoms that cannot reach a pixel (outside the horizontal view, behind the
    ``occluders``, or of the camera's own body) are left out of the scene: on software
    EGL every geom costs a draw call whether or not it is seen (``navrl.envs.culling``).
    The camera must be level (it turns about the vertical only), as the agent's is;
    the frame is the same pixel for pixel (``tests/envs/test_camera.py``).

    Args:
        model: the compiled model.
        width, height: image size.
        camera: name of the model's camera.
        cull: leave unseen geoms out of the scene.
        occluders: ids of wall boxes that hide what is behind them (see ``ViewCuller``).
        probes: horizontal directions whose distance to the first occluder each render
            measures as well (``probe_distances``; see ``ViewCuller``).
        depth_far: the depth image's range: ``render``'s ``depth_out`` gets planar
            depth divided by it, clipped to 1.
    """

    def __init__(self, model: mujoco.MjModel, width: int, height: int, camera: str = "eye", *,
                 cull: bool = True, occluders: Sequence[int] = (), probes: Sequence[float] = (),
                 depth_far: float = 8.0) -> None:
        self._model = model
        self._context = _gl_context_class()(width, height)
        self._context.make_current()
        self._mjr = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._mjr)
        self._scene = mujoco.MjvScene(model, maxgeom=model.ngeom + 16)
        self._option = mujoco.MjvOption()
        self._perturb = mujoco.MjvPerturb()
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._camera.fixedcamid = model.camera(camera).id
        self._rect = mujoco.MjrRect(0, 0, width, height)
        self._shape = (height, width, 3)
        self._readback = np.empty(self._shape, dtype=np.uint8)
        self._depth_readback: np.ndarray | None = None  # allocated at the first depth render
        # The depth buffer holds d in [0, 1], non-linear in distance; planar depth is
        # near / (1 - d (1 - near / far)) with OpenGL's clip planes in world units.
        extent = model.stat.extent
        self._znear, self._zfar = model.vis.map.znear * extent, model.vis.map.zfar * extent
        self._depth_far = float(depth_far)
        self._culler = (ViewCuller(model, self._camera.fixedcamid, width, height, occluders, probes)
                        if cull else None)
        self._option.geomgroup[CULLED_GROUP] = 0

    def render(self, data: mujoco.MjData, out: np.ndarray | None = None,
               depth_out: np.ndarray | None = None) -> np.ndarray:
        """The camera's view of ``data``'s state, top row first, written into ``out`` when given.

        With ``depth_out`` (float32 ``(height, width)`` or ``(height, width, 1)``) the
        same render's depth buffer is read back as well, as planar depth over
        ``depth_far`` clipped to 1.
        """
        self._context.make_current()
        try:
            if self._culler is not None:
                self._culler.hide(data)  # only while the scene is built: depth rays select by group too
            mujoco.mjv_updateScene(self._model, data, self._option, self._perturb, self._camera,
                                   mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        finally:
            if self._culler is not None:
                self._culler.restore()
        mujoco.mjr_render(self._rect, self._scene, self._mjr)
        if depth_out is None:
            mujoco.mjr_readPixels(self._readback, None, self._rect, self._mjr)
        else:
            if self._depth_readback is None:
                self._depth_readback = np.empty(self._shape[:2], dtype=np.float32)
            mujoco.mjr_readPixels(self._readback, self._depth_readback, self._rect, self._mjr)
            d = self._depth_readback[::-1]
            near, far = self._znear, self._zfar
            planar = near / (1.0 - d * (1.0 - near / far))
            np.minimum(planar * (1.0 / self._depth_far), 1.0, out=depth_out.reshape(self._shape[:2]))
        if out is None:
            out = np.empty(self._shape, dtype=np.uint8)
        np.copyto(out, self._readback[::-1])  # OpenGL rows run bottom-up
        return out

    @property
    def probe_distances(self) -> np.ndarray | None:
        """Planar distances along the probes to the first occluder at the last render (None: not measured)."""
        return None if self._culler is None else self._culler.probe_distances

    def culled(self, data: mujoco.MjData) -> np.ndarray:
        """Mask over geoms left out of the frame of ``data`` (all False without culling)."""
        if self._culler is None:
            return np.zeros(self._model.ngeom, dtype=bool)
        return self._culler.culled(data)

    def close(self) -> None:
        if self._mjr is not None:
            with self._context.as_current():
                self._mjr.free()
            self._mjr = None
            self._context.free()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown: GL may already be gone
            pass
