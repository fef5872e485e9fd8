"""The benchmark scenes, written once against PyOpenGL's API so that the *same* code
drives softgl (``softgl.GL``/``softgl.GLU``) and Mesa (``OpenGL.GL``/``OpenGL.GLU``).

A scene is described by a :class:`Case` (plain data, JSON-able, so it can be sent to a
Mesa worker subprocess) and realised per engine by :func:`prepare`, which builds the
mesh and issues the one-time GL state; :func:`render_frame` then draws one frame.

Frames: mesh positions and normals are object coordinates of the freeglut teapot
(y up, spout towards +x); the camera is the lecture tutorial's (step 7): eye at
(0, 0, -10) looking at the origin, 45 degree perspective, near 1, far 100.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from types import ModuleType
from typing import Any, Callable

import numpy as np

from softgl.geometry.glut_shapes import teapot_mesh

#: The tutorial's teapot size (glutSolidTeapot(2.0)).
TEAPOT_SIZE = 2.0
#: Light 0 is rotated about y by this many degrees (the tutorial's animation, frozen).
LIGHT0_ANGLE = 30.0

SubdivisionsFor = {6_400: 11, 57_600: 31}
"""Teapot samples per patch edge for a triangle count (64 (n-1)^2 triangles)."""


@dataclass(frozen=True)
class Case:
    """One benchmark configuration.

    ``subdivisions``: teapot samples per patch edge n (64 (n-1)^2 triangles, 8 (n-1) of
    them degenerate). ``mode``: "arrays" (glVertexPointer/glNormalPointer +
    glDrawElements, as glutSolidTeapot) or "immediate" (glBegin/glNormal3f/glVertex3f
    per vertex). ``shading``: "gouraud" (fixed function, GL_SMOOTH) or "phong"
    (GL_PHONG_SOFTGL on softgl, the GLSL 1.20 shader of :mod:`phong_shader` on Mesa).
    ``readback``: end the frame with glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE).
    ``mesh``: "teapot" (the tutorial's, n = ``subdivisions``) or "sphere" (:func:`sphere`
    with ``subdivisions`` stacks and twice as many slices: 4 n^2 triangles), or one of the
    small-draw scenes drawn by the engine's own GLUT (:data:`GLUT_SCENES`): "glut_spheres"
    (``subdivisions`` lit glutSolidSphere(0.4, 16, 16), each under its own glPushMatrix /
    glTranslatef), "glut_cubes" (``subdivisions`` glutSolidCube(0.6)) or "glut_8_lights" (one
    glutSolidSphere(3, n, n), n = ``subdivisions``, lit by 8 lights).
    """

    subdivisions: int = 11
    width: int = 640
    height: int = 480
    mode: str = "arrays"
    shading: str = "gouraud"
    readback: bool = False
    mesh: str = "teapot"

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @staticmethod
    def from_json(d: dict[str, Any]) -> "Case":
        return Case(**d)

    @property
    def triangles(self) -> int:
        """Triangles drawn per frame, degenerate ones included."""
        if self.mesh in GLUT_SCENES:
            return GLUT_SCENES[self.mesh].triangles(self.subdivisions)
        if self.mesh == "sphere":
            return 4 * self.subdivisions ** 2
        return 64 * (self.subdivisions - 1) ** 2

    def label(self) -> str:
        if self.mesh in GLUT_SCENES:
            return f"{GLUT_SCENES[self.mesh].label(self.subdivisions)}, {self.width}x{self.height}"
        what = (f"teapot {self.triangles:,} tris" if self.mesh == "teapot"
                else f"sphere {self.triangles:,} tris")
        return f"{what}, {self.width}x{self.height}, {self.mode}, {self.shading}" + (
            ", +glReadPixels" if self.readback else "")


@dataclass
class Mesh:
    """An indexed triangle mesh: positions (N, 3) float32 and normals (N, 3) float32 in
    object coordinates, indices (3T,) uint16 or uint32 (GL_TRIANGLES, CCW front faces)."""

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray

    @property
    def nbytes(self) -> int:
        return int(self.positions.nbytes + self.normals.nbytes + self.indices.nbytes)


def teapot_indices(n: int) -> np.ndarray:
    """(64 (n-1)^2 * 3,) uint32 indices of the freeglut solid teapot with n samples per
    patch edge, *without* freeglut's GLushort wrap-around (so n > 45 works).

    Patch p's sample (r, c) is vertex p n^2 + r n + c; grid square (r, c) gives the
    triangles (A, B, B+1), (A, B+1, A+1) with A = r n + c, B = A + n (fg_teapot.c's order).
    """
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (r * n + c).ravel()
    b = a + n
    quad = np.stack([a, b, b + 1, a, b + 1, a + 1], axis=1).ravel()     # (6 (n-1)^2,)
    patches = np.arange(32)[:, None] * (n * n)
    return (patches + quad[None, :]).ravel().astype(np.uint32)


def teapot(n: int) -> Mesh:
    """The tutorial teapot (size 2) with n samples per patch edge; uint16 indices while
    they fit (32 n^2 <= 65536 vertices, n <= 45), uint32 beyond."""
    call = teapot_mesh(TEAPOT_SIZE, n)[0]
    idx = teapot_indices(n)
    if len(call.positions) <= 65536:   # teapot_mesh refuses n with more vertices than that
        idx = idx.astype(np.uint16)
    return Mesh(np.ascontiguousarray(call.positions, np.float32),
                np.ascontiguousarray(call.normals, np.float32), idx)


SPHERE_RADIUS = 4.0
"""The big sphere's radius: seen from the tutorial camera it fills most of the window's height."""


def sphere(stacks: int, radius: float = SPHERE_RADIUS) -> Mesh:
    """A latitude/longitude sphere about the origin: ``stacks`` bands of 2 ``stacks``
    slices, every band square split into two CCW (outward-facing) triangles, so
    4 stacks^2 triangles (those touching the poles are degenerate). Unit normals are the
    positions over the radius; uint32 indices."""
    slices = 2 * stacks
    theta = np.linspace(0.0, np.pi, stacks + 1)                # from +z (north) to -z
    phi = np.linspace(0.0, 2.0 * np.pi, slices + 1)
    st, ct = np.sin(theta)[:, None], np.cos(theta)[:, None]
    nrm = np.stack(np.broadcast_arrays(st * np.cos(phi), st * np.sin(phi), ct), axis=-1).reshape(-1, 3)
    r, c = np.meshgrid(np.arange(stacks), np.arange(slices), indexing="ij")
    a = (r * (slices + 1) + c).ravel()                         # (row r, column c)
    b = a + slices + 1                                         # one band further south
    idx = np.stack([a, b, b + 1, a, b + 1, a + 1], axis=1).ravel().astype(np.uint32)
    return Mesh((nrm * radius).astype(np.float32), nrm.astype(np.float32), idx)


def build_mesh(case: Case) -> Mesh:
    """The mesh a case draws (none for the GLUT scenes: GLUT builds theirs)."""
    if case.mesh in GLUT_SCENES:
        return Mesh(np.zeros((0, 3), np.float32), np.zeros((0, 3), np.float32), np.zeros(0, np.uint32))
    if case.mesh == "sphere":
        return sphere(case.subdivisions)
    return teapot(case.subdivisions)


def immediate_stream(mesh: Mesh) -> list[tuple[float, float, float, float, float, float]]:
    """Per corner (nx, ny, nz, x, y, z) as Python floats, in draw order: precomputed so the
    timed loop spends its time in glNormal3f/glVertex3f, not in numpy indexing."""
    corners = mesh.indices.astype(np.int64)
    data = np.concatenate([mesh.normals[corners], mesh.positions[corners]], axis=1)
    return [tuple(row) for row in data.astype(np.float64).tolist()]


def setup_tutorial(gl: ModuleType, glu: ModuleType, width: int, height: int) -> None:
    """The tutorial's (step 7) one-time state: two lights, blue material, depth test,
    smooth shading, 45 degree perspective."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.2, 0.1, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 0.5, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glEnable(gl.GL_LIGHT1)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.0, 0.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.0, 0.0, 1.0, 1.0))
    _smooth_lit_perspective(gl, glu, width, height)


def _smooth_lit_perspective(gl: ModuleType, glu: ModuleType, width: int, height: int) -> None:
    # Smooth shading, lighting on, the tutorial's 45 degree perspective over the whole window.
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45.0, width / max(height, 1), 1.0, 100.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_LIGHTING)


def _frame_prologue(gl: ModuleType, glu: ModuleType) -> None:
    # The tutorial's display(): clear, camera, light 0 rotated about y, light 1 fixed.
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glLoadIdentity()
    glu.gluLookAt(0.0, 0.0, -10.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    gl.glPushMatrix()
    gl.glRotatef(LIGHT0_ANGLE, 0.0, 1.0, 0.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-5.0, 5.0, -5.0, 1.0))
    gl.glPopMatrix()
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (5.0, 0.0, -5.0, 1.0))
    gl.glColor3f(1.0, 0.0, 0.0)


def draw_arrays(gl: ModuleType, mesh: Mesh) -> None:
    """glutSolidTeapot's way: client arrays and one glDrawElements(GL_TRIANGLES)."""
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, mesh.positions)
    gl.glNormalPointer(gl.GL_FLOAT, 0, mesh.normals)
    index_type = gl.GL_UNSIGNED_SHORT if mesh.indices.dtype == np.uint16 else gl.GL_UNSIGNED_INT
    gl.glDrawElements(gl.GL_TRIANGLES, len(mesh.indices), index_type, mesh.indices)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)


def draw_immediate(gl: ModuleType, stream: list) -> None:
    """One glBegin(GL_TRIANGLES) with glNormal3f + glVertex3f per corner (the lecture's
    style of drawing), the Python loop identical for both engines."""
    normal3f, vertex3f = gl.glNormal3f, gl.glVertex3f
    gl.glBegin(gl.GL_TRIANGLES)
    for nx, ny, nz, x, y, z in stream:
        normal3f(nx, ny, nz)
        vertex3f(x, y, z)
    gl.glEnd()


@dataclass
class Prepared:
    """A case made ready on one engine: ``frame()`` renders one complete frame."""

    case: Case
    mesh: Mesh
    frame: Callable[[], None]
    notes: list[str] = field(default_factory=list)


def prepare(case: Case, gl: ModuleType, glu: ModuleType,
            enable_phong: Callable[[], None] | None = None, glut: ModuleType | None = None) -> Prepared:
    """Build the mesh, issue the one-time state on the *current* context, and return the
    frame function. ``enable_phong`` switches per-pixel lighting on for this engine
    (it may raise: the caller reports the case as not available); ``glut``, the engine's
    GLUT module, draws the small-draw scenes."""
    if case.mesh in GLUT_SCENES:
        if glut is None:
            raise NotImplementedError("no GLUT on this engine")
        return GLUT_SCENES[case.mesh].prepare(case, gl, glu, glut)
    mesh = build_mesh(case)
    setup_tutorial(gl, glu, case.width, case.height)
    if case.shading == "phong":
        if enable_phong is None:
            raise NotImplementedError("no per-pixel lighting on this engine")
        # The lights' positions are in place first: Mesa's shader is specialised on them (w != 0).
        _frame_prologue(gl, glu)
        enable_phong()
    stream = immediate_stream(mesh) if case.mode == "immediate" else None
    w, h, readback = case.width, case.height, case.readback

    def frame() -> None:
        _frame_prologue(gl, glu)
        if stream is not None:
            draw_immediate(gl, stream)
        else:
            draw_arrays(gl, mesh)
        # Frame complete: glFinish (a no-op on softgl, whose draws are synchronous).
        gl.glFinish()
        if readback:
            gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)

    return Prepared(case, mesh, frame)


# --------------------------------------------------------------------------- small draws

def setup_spot(gl: ModuleType, glu: ModuleType, width: int, height: int) -> None:
    """The small-draw scenes' one-time state: the tutorial's camera and projection, depth
    test, smooth shading, a white spot light at the eye with specular, and a shiny material."""
    gl.glClearColor(0.1, 0.1, 0.1, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _smooth_lit_perspective(gl, glu, width, height)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 1.0, 0.9, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 35.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 8.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.2, 0.1, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)


def _spot_prologue(gl: ModuleType, glu: ModuleType) -> None:
    # Clear, camera at (0, 0, 12) looking at the origin, the spot light at the eye pointing in.
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glLoadIdentity()
    glu.gluLookAt(0.0, 0.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 12.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, 0.0, -1.0))


def grid_offsets(count: int, spacing: float) -> list[tuple[float, float, float]]:
    """``count`` positions on a square grid about the origin (rows of ceil(sqrt(count))),
    every other one pushed back in z so the objects also overlap in depth."""
    side = max(1, int(np.ceil(np.sqrt(count))))
    half = (side - 1) / 2.0
    return [((i % side - half) * spacing, (i // side - half) * spacing, -0.5 * (i % 2))
            for i in range(count)]


@dataclass(frozen=True)
class GlutScene:
    """A small-draw scene: many GLUT solids, each a handful of glDrawElements."""

    label: Callable[[int], str]
    triangles: Callable[[int], int]
    prepare: Callable[[Case, ModuleType, ModuleType, ModuleType], Prepared]


def _finish(gl: ModuleType, case: Case) -> None:
    gl.glFinish()
    if case.readback:
        gl.glReadPixels(0, 0, case.width, case.height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


def _prepare_grid(draw: Callable[[ModuleType], None], spacing: float):
    def prepare_grid(case: Case, gl: ModuleType, glu: ModuleType, glut: ModuleType) -> Prepared:
        setup_spot(gl, glu, case.width, case.height)
        offsets = grid_offsets(case.subdivisions, spacing)

        def frame() -> None:
            _spot_prologue(gl, glu)
            for x, y, z in offsets:
                gl.glPushMatrix()
                gl.glTranslatef(x, y, z)
                draw(glut)
                gl.glPopMatrix()
            _finish(gl, case)

        return Prepared(case, build_mesh(case), frame)
    return prepare_grid


#: The 8 lights' (position, diffuse) of "glut_8_lights": a ring of coloured point lights.
EIGHT_LIGHTS = [((6.0 * np.cos(k * np.pi / 4), 6.0 * np.sin(k * np.pi / 4), 4.0, 1.0),
                 (0.3 + 0.1 * (k % 3), 0.25 + 0.1 * (k % 2), 0.2 + 0.08 * (k % 4), 1.0)) for k in range(8)]


def _prepare_8_lights(case: Case, gl: ModuleType, glu: ModuleType, glut: ModuleType) -> Prepared:
    setup_spot(gl, glu, case.width, case.height)
    for k in range(1, 8):
        gl.glEnable(gl.GL_LIGHT0 + k)
    n = case.subdivisions

    def frame() -> None:
        _spot_prologue(gl, glu)
        for k, (position, diffuse) in enumerate(EIGHT_LIGHTS[1:], start=1):
            gl.glLightfv(gl.GL_LIGHT0 + k, gl.GL_DIFFUSE, tuple(float(v) for v in diffuse))
            gl.glLightfv(gl.GL_LIGHT0 + k, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
            gl.glLightfv(gl.GL_LIGHT0 + k, gl.GL_POSITION, tuple(float(v) for v in position))
        glut.glutSolidSphere(3.0, n, n)
        _finish(gl, case)

    return Prepared(case, build_mesh(case), frame)


GLUT_SCENES: dict[str, GlutScene] = {
    # freeglut's sphere: 2 slices (stacks - 1) triangles (a fan at each pole, strips between)
    "glut_spheres": GlutScene(lambda k: f"{k} lit glutSolidSphere(0.4, 16, 16), spot + specular",
                              lambda k: k * 2 * 16 * 15,
                              _prepare_grid(lambda glut: glut.glutSolidSphere(0.4, 16, 16), 1.0)),
    "glut_cubes": GlutScene(lambda k: f"{k} lit glutSolidCube(0.6), spot + specular",
                            lambda k: k * 12,
                            _prepare_grid(lambda glut: glut.glutSolidCube(0.6), 0.5)),
    "glut_8_lights": GlutScene(lambda n: f"8 lights on glutSolidSphere(3, {n}, {n})",
                               lambda n: 2 * n * (n - 1),
                               _prepare_8_lights),
}
