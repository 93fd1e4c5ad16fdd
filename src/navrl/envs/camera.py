"""Off-screen first-person camera: one GL context, one scene, one read-back per frame.

MuJoCo picks its GL backend from ``MUJOCO_GL`` when ``mujoco`` is first imported. A
program that imported ``mujoco`` before ``navrl`` with the variable unset would get
GLFW, which fails without a display; this camera therefore makes its own context:
EGL unless ``MUJOCO_GL`` names another backend, whatever the import order was.
"""

from __future__ import annotations

import math
import os

import mujoco
import numpy as np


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


#: The geom group that culled geoms sit in while the scene is built (hidden by the camera's options).
CULLED_GROUP = 5
#: Extra half-angle (radians) a geom's bounding circle may lie outside the view and still be drawn.
_CULL_MARGIN = 0.02


class FirstPersonCamera:
    """Renders a model's named camera to ``(height, width, 3)`` uint8 RGB arrays.

    Geoms whose bounding circle lies outside the camera's horizontal field of view,
    and the geoms of the camera's own body, are left out of the scene: on software
    EGL every geom costs a draw call whether or not it is in view (static_large:
    114 geoms, most of them behind the agent). The camera must be level (it turns
    about the vertical only), as the agent's is; the frame is the same pixel for
    pixel (``tests/envs/test_camera.py``).
    """

    def __init__(self, model: mujoco.MjModel, width: int, height: int, camera: str = "eye", *,
                 cull: bool = True) -> None:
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
        self._cull = cull
        self._groups = model.geom_group.copy()
        self._own = model.geom_bodyid == model.cam_bodyid[self._camera.fixedcamid]
        fovy = math.radians(float(model.cam_fovy[self._camera.fixedcamid]))
        half_fov = math.atan(math.tan(fovy / 2) * width / height) + _CULL_MARGIN
        self._sin_cos = (math.sin(half_fov), math.cos(half_fov))
        self._option.geomgroup[CULLED_GROUP] = 0

    def render(self, data: mujoco.MjData) -> np.ndarray:
        """The camera's view of ``data``'s state, top row first."""
        self._context.make_current()
        if self._cull:
            # Only while the scene is built: depth rays select geoms by group too.
            self._model.geom_group[self._out_of_view(data)] = CULLED_GROUP
        try:
            mujoco.mjv_updateScene(self._model, data, self._option, self._perturb, self._camera,
                                   mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        finally:
            if self._cull:
                self._model.geom_group[:] = self._groups
        mujoco.mjr_render(self._rect, self._scene, self._mjr)
        pixels = np.empty(self._shape, dtype=np.uint8)
        mujoco.mjr_readPixels(pixels, None, self._rect, self._mjr)
        return np.ascontiguousarray(pixels[::-1])  # OpenGL rows run bottom-up

    def _out_of_view(self, data: mujoco.MjData) -> np.ndarray:
        """Geoms that cannot appear in the frame: outside the horizontal view, or the camera's own body's.

        The view is the wedge of half-angle ``a`` about the camera's forward ``f``
        (left ``l``); it is the intersection of the half-planes ``n . p <= 0`` for the
        edge normals ``n = -sin(a) f +- cos(a) l``. A geom's bounding circle (radius
        ``r``) may reach into it only if ``n . p <= r`` for both.
        """
        cam = self._camera.fixedcamid
        fx, fy = -data.cam_xmat[cam].reshape(3, 3)[:2, 2]  # a camera looks along its -z
        norm = max(math.hypot(fx, fy), 1e-9)
        fx, fy = fx / norm, fy / norm
        s, c = self._sin_cos
        normals = np.array([[-s * fx - c * fy, -s * fx + c * fy],
                            [-s * fy + c * fx, -s * fy - c * fx]])  # columns: the two edge normals
        reach = (data.geom_xpos[:, :2] - data.cam_xpos[cam, :2]) @ normals
        return (reach > self._model.geom_rbound[:, None]).any(axis=1) | self._own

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
