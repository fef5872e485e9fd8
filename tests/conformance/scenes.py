"""Conformance scenes: each a plain ``draw(GL, GLU)`` using only the PyOpenGL API.

The same function is rendered through ``OpenGL.GL``/``OpenGL.GLU`` (Mesa) and
``softgl.GL``/``softgl.GLU``; every scene clears its own buffers and sets all the
state it relies on. Geometry is generated here (no GLUT) and kept off exact
pixel-centre ties unless a scene says otherwise. Coordinates: object space as
given, eye space after gluLookAt; all cameras look down -z_eye.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from types import ModuleType

import numpy as np

Vec = Sequence[float]
ColorFn = Callable[[np.ndarray, np.ndarray], Sequence[float]]
"""Per-vertex colour from (position (3,), normal (3,)) in object space."""


@dataclass(frozen=True)
class Scene:
    """A registered scene: window size in pixels and what it covers."""

    name: str
    draw: Callable[[ModuleType, ModuleType], None]
    width: int
    height: int
    covers: str


SCENES: list[Scene] = []


def scene(width: int = 96, height: int = 72) -> Callable:
    """Register ``fn`` as a scene of the given window size; its docstring says what it covers."""

    def register(fn: Callable[[ModuleType, ModuleType], None]) -> Callable:
        SCENES.append(Scene(fn.__name__, fn, width, height, (fn.__doc__ or "").strip()))
        return fn

    return register


# ---------------------------------------------------------------- geometry ----


def sphere_strips(radius: float, slices: int, stacks: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Latitude/longitude sphere about the origin, z = polar axis.

    Returns one triangle strip per stack: (positions (2*(slices+1), 3), unit
    normals (2*(slices+1), 3)), wound counter-clockwise seen from outside.
    """
    strips = []
    for i in range(stacks):
        t0 = math.pi * i / stacks
        t1 = math.pi * (i + 1) / stacks
        phi = np.linspace(0.0, 2.0 * math.pi, slices + 1)
        ring = []
        for t in (t0, t1):
            ring.append(np.stack([np.sin(t) * np.cos(phi), np.sin(t) * np.sin(phi), np.full_like(phi, np.cos(t))], 1))
        n = np.empty((2 * (slices + 1), 3))
        n[0::2] = ring[0]
        n[1::2] = ring[1]
        strips.append((n * radius, n.copy()))
    return strips


def draw_sphere(GL: ModuleType, radius: float = 1.0, slices: int = 24, stacks: int = 16,
                color: ColorFn | None = None) -> None:
    """Emit a sphere as GL_TRIANGLE_STRIPs with glNormal3f (+ glColor3f if ``color``)."""
    for pos, nrm in sphere_strips(radius, slices, stacks):
        GL.glBegin(GL.GL_TRIANGLE_STRIP)
        for p, n in zip(pos, nrm):
            if color is not None:
                GL.glColor3f(*[float(c) for c in color(p, n)])
            GL.glNormal3f(*n.tolist())
            GL.glVertex3f(*p.tolist())
        GL.glEnd()


def draw_grid(GL: ModuleType, x0: float, x1: float, y0: float, y1: float, n: int, z: float = 0.0,
              normal: Vec = (0.0, 0.0, 1.0), color: ColorFn | None = None) -> None:
    """A tessellated rectangle in the plane z (n x n cells, GL_TRIANGLE_STRIP rows, CCW
    seen from +z), every vertex with the same ``normal``."""
    xs = np.linspace(x0, x1, n + 1)
    ys = np.linspace(y0, y1, n + 1)
    nv = np.asarray(normal, dtype=float)
    for j in range(n):
        GL.glBegin(GL.GL_TRIANGLE_STRIP)
        for x in xs:
            for y in (ys[j + 1], ys[j]):
                p = np.array([x, y, z])
                if color is not None:
                    GL.glColor3f(*[float(c) for c in color(p, nv)])
                GL.glNormal3f(*nv.tolist())
                GL.glVertex3f(float(x), float(y), float(z))
        GL.glEnd()


def draw_open_cylinder(GL: ModuleType, radius: float, y0: float, y1: float, slices: int,
                       color: ColorFn | None = None) -> None:
    """An open cylinder about the y axis as one GL_QUAD_STRIP, outward normals, front
    faces (CCW) outside: the inside shows back faces."""
    GL.glBegin(GL.GL_QUAD_STRIP)
    for k in range(slices + 1):
        a = 2.0 * math.pi * k / slices
        n = np.array([math.sin(a), 0.0, math.cos(a)])
        for y in (y1, y0):
            p = np.array([radius * n[0], y, radius * n[2]])
            if color is not None:
                GL.glColor3f(*[float(c) for c in color(p, n)])
            GL.glNormal3f(*n.tolist())
            GL.glVertex3f(*p.tolist())
    GL.glEnd()


def torus_arrays(R: float, r: float, nu: int, nv: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Torus about the z axis for glDrawElements: positions (N, 3) float32, unit
    normals (N, 3) float32, colours (N, 3) float32, GL_TRIANGLES indices (M,) uint32
    (CCW seen from outside)."""
    u = np.linspace(0, 2 * np.pi, nu, endpoint=False)
    v = np.linspace(0, 2 * np.pi, nv, endpoint=False)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    nrm = np.stack([np.cos(vv) * np.cos(uu), np.cos(vv) * np.sin(uu), np.sin(vv)], -1)
    pos = np.stack([(R + r * np.cos(vv)) * np.cos(uu), (R + r * np.cos(vv)) * np.sin(uu), r * np.sin(vv)], -1)
    col = np.stack([0.5 + 0.5 * np.cos(uu), 0.5 + 0.5 * np.sin(uu), 0.5 + 0.5 * np.sin(vv)], -1)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * nv + j
    b = ((i + 1) % nu) * nv + j
    c = ((i + 1) % nu) * nv + (j + 1) % nv
    d = i * nv + (j + 1) % nv
    idx = np.stack([a, b, c, a, c, d], -1).reshape(-1)
    f32 = np.float32
    return (pos.reshape(-1, 3).astype(f32), nrm.reshape(-1, 3).astype(f32),
            col.reshape(-1, 3).astype(f32), idx.astype(np.uint32))


# ----------------------------------------------------------------- helpers ----


def camera(GL: ModuleType, GLU: ModuleType, w: int, h: int, eye: Vec = (0.0, 0.0, 5.0),
           center: Vec = (0.013, 0.021, 0.0), fovy: float = 35.0, near: float = 1.0,
           far: float = 20.0, clear: Vec = (0.1, 0.1, 0.15)) -> None:
    """Perspective projection + gluLookAt, clear colour and depth, depth test on (LESS)."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(fovy, w / h, near, far)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(*eye, *center, 0.0, 1.0, 0.0)
    GL.glClearColor(*clear, 1.0)
    GL.glClearDepth(1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)


def ortho(GL: ModuleType, clear: Vec = (0.0, 0.0, 0.0)) -> None:
    """Identity modelview/projection (clip = object coordinates), cleared buffers."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(*clear, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def rect(GL: ModuleType, x0: float, y0: float, x1: float, y1: float, z: float = 0.0) -> None:
    """An axis-aligned GL_QUADS rectangle at depth z, CCW (glRectf without glRect)."""
    GL.glBegin(GL.GL_QUADS)
    GL.glVertex3f(x0, y0, z)
    GL.glVertex3f(x1, y0, z)
    GL.glVertex3f(x1, y1, z)
    GL.glVertex3f(x0, y1, z)
    GL.glEnd()


def light(GL: ModuleType, index: int, position: Vec, diffuse: Vec = (1, 1, 1, 1),
          specular: Vec = (0, 0, 0, 1), ambient: Vec = (0, 0, 0, 1)) -> None:
    """Enable light ``index`` with the given colours; the position goes through the
    current modelview (GL 2.1 section 2.14.1)."""
    lt = GL.GL_LIGHT0 + index
    GL.glEnable(lt)
    GL.glLightfv(lt, GL.GL_AMBIENT, list(ambient))
    GL.glLightfv(lt, GL.GL_DIFFUSE, list(diffuse))
    GL.glLightfv(lt, GL.GL_SPECULAR, list(specular))
    GL.glLightfv(lt, GL.GL_POSITION, list(position))


def material(GL: ModuleType, face: int | None = None, ambient: Vec = (0, 0, 0, 1), diffuse: Vec = (0, 0, 0, 1),
             specular: Vec = (0, 0, 0, 1), emission: Vec = (0, 0, 0, 1), shininess: float = 0.0) -> None:
    """Set every material property of ``face`` (default GL_FRONT_AND_BACK)."""
    f = GL.GL_FRONT_AND_BACK if face is None else face
    GL.glMaterialfv(f, GL.GL_AMBIENT, list(ambient))
    GL.glMaterialfv(f, GL.GL_DIFFUSE, list(diffuse))
    GL.glMaterialfv(f, GL.GL_SPECULAR, list(specular))
    GL.glMaterialfv(f, GL.GL_EMISSION, list(emission))
    GL.glMaterialf(f, GL.GL_SHININESS, shininess)


def lit(GL: ModuleType, global_ambient: Vec = (0.0, 0.0, 0.0, 1.0)) -> None:
    """Lighting on, smooth shading, the given global ambient."""
    GL.glEnable(GL.GL_LIGHTING)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, list(global_ambient))


def normal_rgb(p: np.ndarray, n: np.ndarray) -> tuple[float, float, float]:
    """A per-vertex colour that varies smoothly over a surface (for colour material)."""
    return (0.5 + 0.5 * n[0], 0.5 + 0.5 * n[1], 0.6 - 0.4 * n[2])


# ------------------------------------------------------- lighting: terms ----


@scene()
def emission_only(GL, GLU):
    """Material emission alone: lighting on, no light enabled, zero global ambient."""
    camera(GL, GLU, 96, 72)
    lit(GL)
    material(GL, emission=(0.8, 0.3, 0.1, 1.0), diffuse=(1, 1, 1, 1))
    draw_sphere(GL, 1.1)


@scene()
def global_ambient(GL, GLU):
    """Global ambient (LIGHT_MODEL_AMBIENT) times material ambient, plus emission."""
    camera(GL, GLU, 96, 72)
    lit(GL, (0.4, 0.6, 0.8, 1.0))
    material(GL, ambient=(0.9, 0.7, 0.3, 1.0), emission=(0.05, 0.0, 0.1, 1.0))
    draw_sphere(GL, 1.1)


@scene()
def light_ambient_diffuse_specular(GL, GLU):
    """Per-light ambient, diffuse and specular terms on three spheres, one term each."""
    camera(GL, GLU, 96, 72, eye=(0, 0, 7))
    lit(GL)
    light(GL, 0, (0.4, 0.7, 1.0, 0.0), diffuse=(0.9, 0.8, 0.6, 1), specular=(1, 1, 1, 1), ambient=(0.5, 0.4, 0.3, 1))
    for x, mat in ((-2.1, dict(ambient=(1, 1, 1, 1))),
                   (0.0, dict(diffuse=(0.3, 0.9, 0.5, 1))),
                   (2.1, dict(specular=(1, 1, 1, 1), shininess=12.0))):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.05, 0.0)
        material(GL, **mat)
        draw_sphere(GL, 0.95, 20, 14)
        GL.glPopMatrix()


@scene(128, 96)
def directional_vs_positional(GL, GLU):
    """A directional (w=0) and a positional (w=1) light on a tessellated plane."""
    camera(GL, GLU, 128, 96, eye=(0, -3.0, 4.0))
    lit(GL, (0.05, 0.05, 0.05, 1))
    light(GL, 0, (0.0, 0.3, 1.0, 0.0), diffuse=(0.5, 0.0, 0.0, 1))
    light(GL, 1, (0.6, 0.4, 0.7, 1.0), diffuse=(0.0, 0.9, 0.7, 1))
    material(GL, ambient=(1, 1, 1, 1), diffuse=(1, 1, 1, 1))
    draw_grid(GL, -2.0, 2.0, -1.6, 1.6, 24)


@scene(128, 96)
def light_static_vs_moving(GL, GLU):
    """Light positions go through the modelview current at glLight time: light 0 set
    under identity before gluLookAt (moves with the eye), light 1 set after the
    lookAt and a rotation (fixed in the world)."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 128 / 96, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0.1, 0.1, 0.1, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    lit(GL)
    light(GL, 0, (-1.0, 1.0, 1.0, 0.0), diffuse=(0.9, 0.3, 0.2, 1))  # eye space: headlight-like
    GLU.gluLookAt(3.0, 2.0, 4.0, 0.01, 0.02, 0.0, 0.0, 1.0, 0.0)
    GL.glPushMatrix()
    GL.glRotatef(70.0, 0.0, 1.0, 0.0)
    light(GL, 1, (0.0, 0.5, 2.5, 1.0), diffuse=(0.2, 0.5, 1.0, 1))  # world space, rotated
    GL.glPopMatrix()
    material(GL, diffuse=(1, 1, 1, 1))
    draw_sphere(GL, 1.2, 28, 18)


@scene(128, 96)
def spot_direction_transformed(GL, GLU):
    """Spot direction transformed by the upper 3x3 of the modelview at glLight time
    (set under a rotation), positional spot over a fine grid."""
    camera(GL, GLU, 128, 96, eye=(0, -2.5, 4.5))
    lit(GL, (0.05, 0.05, 0.05, 1))
    GL.glPushMatrix()
    GL.glRotatef(25.0, 0.0, 1.0, 0.0)
    GL.glRotatef(-20.0, 1.0, 0.0, 0.0)
    light(GL, 0, (0.0, 0.0, 2.0, 1.0), diffuse=(1.0, 0.9, 0.6, 1))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_DIRECTION, [0.0, 0.0, -1.0])
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 28.0)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 4.0)
    GL.glPopMatrix()
    material(GL, ambient=(1, 1, 1, 1), diffuse=(1, 1, 1, 1))
    draw_grid(GL, -2.2, 2.2, -1.7, 1.7, 40)


@scene(128, 96)
def attenuation(GL, GLU):
    """Constant, linear and quadratic attenuation (changed between three spheres) of a
    positional light with ambient, diffuse and specular."""
    camera(GL, GLU, 128, 96, eye=(0, 0, 7))
    lit(GL)
    light(GL, 0, (0.3, 1.5, 2.5, 1.0), diffuse=(0.6, 0.6, 0.6, 1), specular=(1, 1, 1, 1), ambient=(0.3, 0.3, 0.3, 1))
    material(GL, ambient=(0.5, 0.5, 1.0, 1), diffuse=(0.9, 0.6, 0.3, 1), specular=(0.6, 0.6, 0.6, 1), shininess=20.0)
    for x, (kc, kl, kq) in ((-2.1, (0.5, 0.0, 0.0)), (0.0, (0.2, 0.35, 0.0)), (2.1, (0.3, 0.0, 0.12))):
        GL.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, kc)
        GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, kl)
        GL.glLightf(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, kq)
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.03, 0.0)
        draw_sphere(GL, 0.95, 20, 14)
        GL.glPopMatrix()


@scene(128, 96)
def spot_exponent_cutoff(GL, GLU):
    """Spot cutoff 30 with exponent 10 (left) and cutoff 90 with exponent 128 (right)
    pointing down at a fine grid."""
    camera(GL, GLU, 128, 96, eye=(0, -1.0, 5.0))
    lit(GL, (0.03, 0.03, 0.03, 1))
    light(GL, 0, (-1.1, 0.1, 1.6, 1.0), diffuse=(1.0, 0.8, 0.3, 1))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_DIRECTION, [0.0, 0.1, -1.0])
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 30.0)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 10.0)
    light(GL, 1, (1.1, -0.1, 1.2, 1.0), diffuse=(0.3, 0.7, 1.0, 1))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_SPOT_DIRECTION, [0.1, 0.0, -1.0])
    GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_CUTOFF, 90.0)
    GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_EXPONENT, 128.0)
    material(GL, diffuse=(1, 1, 1, 1))
    draw_grid(GL, -2.4, 2.4, -1.8, 1.8, 48)


@scene()
def spot_cutoff_180(GL, GLU):
    """Cutoff 180 means no spot: direction and exponent are set but must not matter."""
    camera(GL, GLU, 96, 72, eye=(0, -1.0, 5.0))
    lit(GL)
    light(GL, 0, (0.2, 0.3, 1.5, 1.0), diffuse=(0.9, 0.9, 0.5, 1))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_DIRECTION, [1.0, 0.0, 0.0])
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 50.0)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 180.0)
    material(GL, diffuse=(1, 1, 1, 1))
    draw_grid(GL, -2.0, 2.0, -1.5, 1.5, 16)


@scene(128, 96)
def local_vs_infinite_viewer(GL, GLU):
    """Specular highlights on two wide planes: left with the infinite viewer (0,0,1),
    right after glLightModeli(LIGHT_MODEL_LOCAL_VIEWER, TRUE)."""
    camera(GL, GLU, 128, 96, eye=(0, -0.6, 3.0), fovy=60.0)
    lit(GL)
    light(GL, 0, (0.0, 0.2, 1.0, 0.0), diffuse=(0.2, 0.2, 0.2, 1), specular=(0.7, 0.7, 0.7, 1))
    material(GL, diffuse=(0.5, 0.5, 0.8, 1), specular=(0.8, 0.8, 0.8, 1), shininess=30.0)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_FALSE)
    draw_grid(GL, -2.4, -0.05, -1.5, 1.5, 20)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE)
    draw_grid(GL, 0.05, 2.4, -1.5, 1.5, 20)


@scene(96, 72)
def shininess_0_and_128(GL, GLU):
    """Shininess 0 (specular everywhere n.L != 0, (n.h)^0 = 1) and 128 (tight highlight)."""
    camera(GL, GLU, 96, 72, eye=(0, 0, 6))
    lit(GL)
    light(GL, 0, (0.3, 0.6, 1.0, 0.0), diffuse=(0.3, 0.3, 0.3, 1), specular=(0.6, 0.6, 0.6, 1))
    for x, s in ((-1.15, 0.0), (1.15, 128.0)):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        material(GL, diffuse=(0.6, 0.3, 0.3, 1), specular=(1, 1, 1, 1), shininess=s)
        draw_sphere(GL, 1.0, 32, 20)
        GL.glPopMatrix()


# ------------------------------------------------------ two-sided, faces ----


@scene(128, 96)
def two_sided_cylinder(GL, GLU):
    """Two-sided lighting on an open cylinder: the inside (back faces) uses the back
    material and the negated normal; the outside the front material."""
    camera(GL, GLU, 128, 96, eye=(0.0, 2.6, 3.6))
    lit(GL, (0.1, 0.1, 0.1, 1))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    light(GL, 0, (0.5, 1.0, 1.2, 0.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    material(GL, GL.GL_FRONT, ambient=(0.3, 0.3, 1.0, 1), diffuse=(0.3, 0.4, 1.0, 1), specular=(1, 1, 1, 1), shininess=25.0)
    material(GL, GL.GL_BACK, ambient=(1.0, 0.3, 0.3, 1), diffuse=(1.0, 0.6, 0.1, 1))
    GL.glRotatef(12.0, 0.0, 0.0, 1.0)
    draw_open_cylinder(GL, 1.0, -0.9, 0.9, 36)


@scene(128, 96)
def one_sided_cylinder(GL, GLU):
    """Same cylinder with one-sided lighting: back faces use the front material and
    the unflipped normal (GL 2.1 section 2.14.1), so the inside is mostly dark."""
    camera(GL, GLU, 128, 96, eye=(0.0, 2.6, 3.6))
    lit(GL, (0.1, 0.1, 0.1, 1))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_FALSE)
    light(GL, 0, (0.5, 1.0, 1.2, 0.0), diffuse=(1, 1, 1, 1))
    light(GL, 1, (-0.3, -1.0, -1.0, 0.0), diffuse=(0.0, 0.8, 0.2, 1))
    material(GL, GL.GL_FRONT, ambient=(0.3, 0.3, 1.0, 1), diffuse=(0.3, 0.4, 1.0, 1))
    material(GL, GL.GL_BACK, ambient=(1.0, 0.3, 0.3, 1), diffuse=(1.0, 0.6, 0.1, 1))
    GL.glRotatef(12.0, 0.0, 0.0, 1.0)
    draw_open_cylinder(GL, 1.0, -0.9, 0.9, 36)


@scene(128, 96)
def two_sided_folded_strip_cw(GL, GLU):
    """A Z-folded GL_QUAD_STRIP seen from both sides, two-sided lighting with a
    different back material and glFrontFace(GL_CW) (which flips which side is front)."""
    camera(GL, GLU, 128, 96, eye=(0.3, 4.6, 3.2))
    lit(GL, (0.15, 0.15, 0.15, 1))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    GL.glFrontFace(GL.GL_CW)
    light(GL, 0, (0.3, 0.4, 1.0, 0.0), diffuse=(0.6, 0.6, 0.6, 1), specular=(0.5, 0.5, 0.5, 1))
    light(GL, 1, (0.2, 1.5, 0.3, 1.0), diffuse=(0.8, 0.8, 0.8, 1))
    material(GL, GL.GL_FRONT, ambient=(0.2, 1.0, 0.2, 1), diffuse=(0.2, 0.9, 0.3, 1), specular=(1, 1, 1, 1), shininess=10.0)
    material(GL, GL.GL_BACK, ambient=(1.0, 0.2, 1.0, 1), diffuse=(0.9, 0.2, 0.8, 1))
    # Z-fold in the xz plane: the middle panel runs back in -x, so it shows its other side.
    xz = np.array([[-1.5, 1.0], [1.2, 0.3], [-1.2, -0.4], [1.5, -1.1]])
    d = np.diff(xz, axis=0)
    # Geometric normal of each panel's CW (= front here) side: strip order is
    # (bottom, top) per column, so the CCW side normal is (dz, 0, -dx) rotated; negate for CW.
    panel_n = np.stack([d[:, 1], np.zeros(len(d)), -d[:, 0]], 1)
    panel_n /= np.linalg.norm(panel_n, axis=1, keepdims=True)
    # A fold line has no single normal: each column takes the normal of the panel it starts.
    vert_n = np.vstack([panel_n, panel_n[-1:]])
    GL.glBegin(GL.GL_QUAD_STRIP)
    for (x, z), n in zip(xz, vert_n):
        GL.glNormal3f(*n.tolist())
        GL.glVertex3f(float(x), -0.7, float(z))
        GL.glVertex3f(float(x), 0.7, float(z))
    GL.glEnd()


@scene(128, 96)
def cull_faces(GL, GLU):
    """Back-face culling: columns with glCullFace BACK, FRONT, FRONT_AND_BACK (nothing
    drawn) and BACK with glFrontFace(GL_CW); each column has a CCW and a CW triangle."""
    ortho(GL, (0.05, 0.05, 0.1))
    GL.glEnable(GL.GL_CULL_FACE)
    cols = [(GL.GL_BACK, GL.GL_CCW), (GL.GL_FRONT, GL.GL_CCW), (GL.GL_FRONT_AND_BACK, GL.GL_CCW), (GL.GL_BACK, GL.GL_CW)]
    for c, (cull, front) in enumerate(cols):
        GL.glCullFace(cull)
        GL.glFrontFace(front)
        x0 = -0.97 + c * 0.49
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glColor3f(1.0, 0.5, 0.1)  # CCW in window space
        GL.glVertex2f(x0, 0.07)
        GL.glVertex2f(x0 + 0.43, 0.11)
        GL.glVertex2f(x0 + 0.2, 0.93)
        GL.glColor3f(0.1, 0.6, 1.0)  # CW in window space
        GL.glVertex2f(x0, -0.09)
        GL.glVertex2f(x0 + 0.44, -0.13)
        GL.glVertex2f(x0 + 0.22, -0.91)
        GL.glEnd()


# -------------------------------------------------------- colour material ----


def _color_material_scene(GL, GLU, face: int, mode: int, two_side: bool = False) -> None:
    """Sphere + open cylinder with per-vertex glColor tracked into ``mode`` of ``face``."""
    camera(GL, GLU, 128, 96, eye=(0.0, 1.5, 6.0))
    lit(GL, (0.2, 0.2, 0.2, 1))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE if two_side else GL.GL_FALSE)
    light(GL, 0, (0.4, 0.8, 1.0, 0.0), diffuse=(0.8, 0.8, 0.8, 1), specular=(1, 1, 1, 1), ambient=(0.3, 0.3, 0.3, 1))
    material(GL, ambient=(0.2, 0.2, 0.2, 1), diffuse=(0.5, 0.5, 0.5, 1), specular=(0.3, 0.3, 0.3, 1), shininess=16.0)
    # glColorMaterial before enabling, as the spec recommends; the current colour is
    # applied at glEnable time too (GL 2.1 section 2.14.3).
    GL.glColor3f(0.9, 0.2, 0.6)
    GL.glColorMaterial(face, mode)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glPushMatrix()
    GL.glTranslatef(-1.3, 0.0, 0.0)
    draw_sphere(GL, 1.0, 22, 14, color=normal_rgb)
    GL.glPopMatrix()
    GL.glPushMatrix()
    GL.glTranslatef(1.35, 0.0, 0.0)
    GL.glRotatef(20.0, 1.0, 0.0, 0.0)
    draw_open_cylinder(GL, 0.8, -0.8, 0.8, 24, color=lambda p, n: (0.5 + 0.5 * n[2], 0.3 + 0.3 * p[1], 0.8))
    GL.glPopMatrix()
    GL.glDisable(GL.GL_COLOR_MATERIAL)


@scene(128, 96)
def color_material_ambient(GL, GLU):
    """glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT) with per-vertex colours."""
    _color_material_scene(GL, GLU, GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT)


@scene(128, 96)
def color_material_diffuse_front(GL, GLU):
    """glColorMaterial(GL_FRONT, GL_DIFFUSE) with two-sided lighting: the back keeps
    its own diffuse."""
    _color_material_scene(GL, GLU, GL.GL_FRONT, GL.GL_DIFFUSE, two_side=True)


@scene(128, 96)
def color_material_specular(GL, GLU):
    """glColorMaterial(GL_FRONT_AND_BACK, GL_SPECULAR)."""
    _color_material_scene(GL, GLU, GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR)


@scene(128, 96)
def color_material_emission_back(GL, GLU):
    """glColorMaterial(GL_BACK, GL_EMISSION) with two-sided lighting: only the
    cylinder's inside glows with the vertex colours."""
    _color_material_scene(GL, GLU, GL.GL_BACK, GL.GL_EMISSION, two_side=True)


@scene(128, 96)
def color_material_ambient_and_diffuse(GL, GLU):
    """glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) (the default mode)."""
    _color_material_scene(GL, GLU, GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE, two_side=True)


@scene()
def material_in_begin_end(GL, GLU):
    """glMaterialfv between glBegin/glEnd changes the diffuse colour per vertex pair of
    a lit quad strip (the spec allows glMaterial inside Begin/End)."""
    camera(GL, GLU, 96, 72)
    lit(GL, (0.1, 0.1, 0.1, 1))
    light(GL, 0, (0.2, 0.3, 1.0, 0.0))
    material(GL, ambient=(0.3, 0.3, 0.3, 1), diffuse=(0.5, 0.5, 0.5, 1))
    GL.glBegin(GL.GL_QUAD_STRIP)
    for k in range(7):
        x = -1.6 + k * 0.53
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, [k / 6.0, 1.0 - k / 6.0, 0.5, 1.0])
        GL.glNormal3f(0.3 * math.sin(k), 0.0, 1.0)
        GL.glVertex3f(x, -1.0, 0.1 * k)
        GL.glVertex3f(x, 1.0, 0.1 * k)
    GL.glEnd()


@scene(128, 96)
def separate_specular(GL, GLU):
    """GL_SEPARATE_SPECULAR_COLOR: primary and secondary colours clamped and
    interpolated separately, summed per fragment (left); SINGLE_COLOR (right)."""
    camera(GL, GLU, 128, 96, eye=(0, 0, 6))
    lit(GL, (0.1, 0.1, 0.1, 1))
    light(GL, 0, (0.5, 0.5, 1.0, 0.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    material(GL, ambient=(0.3, 0.1, 0.1, 1), diffuse=(0.9, 0.5, 0.3, 1), specular=(0.9, 0.9, 0.4, 1), shininess=6.0)
    for x, mode in ((-1.2, GL.GL_SEPARATE_SPECULAR_COLOR), (1.2, GL.GL_SINGLE_COLOR)):
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, mode)
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        draw_sphere(GL, 1.05, 12, 8)
        GL.glPopMatrix()


# ------------------------------------------------------------- normals ----


@scene(128, 96)
def normalize_scaled(GL, GLU):
    """Non-uniformly scaled spheres: left without normal processing (wrong lighting),
    right with GL_NORMALIZE."""
    camera(GL, GLU, 128, 96, eye=(0, 0, 7))
    lit(GL)
    light(GL, 0, (0.4, 0.6, 1.0, 0.0), diffuse=(0.9, 0.9, 0.9, 1), specular=(0.6, 0.6, 0.6, 1))
    material(GL, diffuse=(0.9, 0.7, 0.4, 1), specular=(1, 1, 1, 1), shininess=15.0)
    for x, norm in ((-1.5, False), (1.5, True)):
        if norm:
            GL.glEnable(GL.GL_NORMALIZE)
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        GL.glScalef(1.2, 0.7, 1.6)
        draw_sphere(GL, 1.0, 22, 14)
        GL.glPopMatrix()
    GL.glDisable(GL.GL_NORMALIZE)


@scene(128, 96)
def rescale_normal(GL, GLU):
    """Uniformly scaled (0.45 and 1.8) spheres with GL_RESCALE_NORMAL; a third without
    (over-bright diffuse from the lengthened normal)."""
    camera(GL, GLU, 128, 96, eye=(0, 0, 8))
    lit(GL)
    light(GL, 0, (0.3, 0.5, 1.0, 0.0), diffuse=(0.8, 0.8, 0.8, 1))
    material(GL, diffuse=(0.6, 0.8, 0.5, 1))
    GL.glEnable(GL.GL_RESCALE_NORMAL)
    for x, s in ((-2.2, 2.0), (0.4, 0.55)):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        GL.glScalef(s, s, s)
        draw_sphere(GL, 0.6, 20, 12)
        GL.glPopMatrix()
    GL.glDisable(GL.GL_RESCALE_NORMAL)
    GL.glPushMatrix()
    GL.glTranslatef(2.3, 0.0, 0.0)
    GL.glScalef(0.55, 0.55, 0.55)
    draw_sphere(GL, 1.5, 20, 12)
    GL.glPopMatrix()


@scene()
def nonunit_normals(GL, GLU):
    """Normals of length 0.4 (dim) and 2.5 (over-bright, clamped) without GL_NORMALIZE:
    the lighting equation uses them as given."""
    camera(GL, GLU, 96, 72, eye=(0, 0, 6))
    lit(GL)
    light(GL, 0, (0.3, 0.4, 1.0, 0.0), diffuse=(0.7, 0.7, 0.7, 1), specular=(0.5, 0.5, 0.5, 1))
    material(GL, diffuse=(0.8, 0.6, 1.0, 1), specular=(1, 1, 1, 1), shininess=8.0)
    for x, scale in ((-1.15, 0.4), (1.15, 2.5)):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        for pos, nrm in sphere_strips(1.0, 20, 12):
            GL.glBegin(GL.GL_TRIANGLE_STRIP)
            for p, n in zip(pos, nrm):
                GL.glNormal3f(*(n * scale).tolist())
                GL.glVertex3f(*p.tolist())
            GL.glEnd()
        GL.glPopMatrix()


@scene()
def integer_normals(GL, GLU):
    """glNormal3b / glNormal3s / glNormal3i: signed integers mapped to [-1, 1]
    (GL 2.1 Table 2.9) on three fans of a lit quad."""
    ortho(GL)
    lit(GL)
    light(GL, 0, (0.2, 0.3, 1.0, 0.0), diffuse=(1, 1, 1, 1))
    material(GL, diffuse=(1, 1, 1, 1))
    for k, (fn, scale) in enumerate(((GL.glNormal3b, 127), (GL.glNormal3s, 32767), (GL.glNormal3i, 2147483647))):
        x0 = -0.95 + 0.65 * k
        GL.glBegin(GL.GL_TRIANGLE_FAN)
        for (x, y), (nx, ny, nz) in (((0.3, 0.0), (0.0, 0.0, 1.0)), ((0.0, -0.9), (-0.5, -0.5, 0.7)),
                                     ((0.6, -0.9), (0.6, -0.3, 0.7)), ((0.6, 0.9), (0.4, 0.6, 0.7)),
                                     ((0.0, 0.9), (-0.7, 0.3, 0.6)), ((0.0, -0.9), (-0.5, -0.5, 0.7))):
            fn(int(nx * scale), int(ny * scale), int(nz * scale))
            GL.glVertex2f(x0 + x, y)
        GL.glEnd()


@scene()
def clamped_colors(GL, GLU):
    """Over-bright light (diffuse 3, specular 2) and emission > 1: colours are clamped
    to [0, 1] per vertex before interpolation."""
    camera(GL, GLU, 96, 72)
    lit(GL, (0.5, 0.5, 0.5, 1))
    light(GL, 0, (0.6, 0.5, 1.0, 0.0), diffuse=(3.0, 2.0, 0.8, 1), specular=(2, 2, 2, 1))
    material(GL, ambient=(0.3, 0.2, 0.9, 1), diffuse=(0.7, 0.4, 0.3, 1), specular=(0.5, 0.5, 0.5, 1),
             emission=(0.0, 0.0, 0.3, 1), shininess=5.0)
    draw_sphere(GL, 1.1, 22, 14)


@scene(128, 96)
def eight_lights(GL, GLU):
    """All 8 lights at once: mixed directional, positional, spot, coloured."""
    camera(GL, GLU, 128, 96, eye=(0, 0, 6))
    lit(GL, (0.02, 0.02, 0.02, 1))
    colors = [(0.5, 0, 0, 1), (0, 0.5, 0, 1), (0, 0, 0.5, 1), (0.4, 0.4, 0, 1),
              (0.4, 0, 0.4, 1), (0, 0.4, 0.4, 1), (0.3, 0.3, 0.3, 1), (0.6, 0.3, 0.1, 1)]
    for i, col in enumerate(colors):
        a = 2 * math.pi * i / 8 + 0.1
        w = float(i % 2)
        light(GL, i, (2.0 * math.cos(a), 2.0 * math.sin(a), 1.5, w), diffuse=col, specular=(0.2, 0.2, 0.2, 1))
        if i == 7:
            GL.glLightfv(GL.GL_LIGHT7, GL.GL_SPOT_DIRECTION, [-0.5, -0.3, -1.0])
            GL.glLightf(GL.GL_LIGHT7, GL.GL_SPOT_CUTOFF, 40.0)
    material(GL, diffuse=(1, 1, 1, 1), specular=(0.8, 0.8, 0.8, 1), shininess=20.0)
    draw_sphere(GL, 1.3, 28, 18)


# ----------------------------------------------------- unlit and shading ----


@scene()
def unlit_color_variants(GL, GLU):
    """Lighting off: glColor3ub, 4ub, 3f, 4f, 3d, 3fv, 4fv, 3b, 3us; alpha ignored
    without blending."""
    ortho(GL, (0.2, 0.2, 0.2))
    GL.glShadeModel(GL.GL_SMOOTH)
    calls = [
        lambda: GL.glColor3ub(255, 128, 0), lambda: GL.glColor4ub(10, 200, 90, 40),
        lambda: GL.glColor3f(0.25, 0.5, 0.75), lambda: GL.glColor4f(0.9, 0.1, 0.6, 0.3),
        lambda: GL.glColor3d(0.33, 0.66, 0.99), lambda: GL.glColor3fv([0.7, 0.7, 0.1]),
        lambda: GL.glColor4fv([0.1, 0.3, 0.9, 1.0]), lambda: GL.glColor3b(100, 20, 127),
        lambda: GL.glColor3us(65535, 30000, 5000),
    ]
    GL.glBegin(GL.GL_TRIANGLES)
    for k, set_color in enumerate(calls):
        x0 = -0.97 + (k % 3) * 0.66
        y0 = 0.4 - (k // 3) * 0.66
        set_color()
        GL.glVertex2f(x0, y0)
        GL.glVertex2f(x0 + 0.6, y0 + 0.03)
        GL.glVertex2f(x0 + 0.27, y0 + 0.55)
    GL.glEnd()


def _flat(GL, mode: int, verts: list[tuple[float, float]]) -> None:
    """Flat-shaded primitive, every vertex a different colour so the provoking vertex
    (GL 2.1 Table 2.12) shows."""
    ortho(GL)
    GL.glShadeModel(GL.GL_FLAT)
    palette = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0.5, 0), (0.5, 0, 1), (0, 0.5, 0.3)]
    GL.glBegin(mode)
    for k, (x, y) in enumerate(verts):
        GL.glColor3f(*palette[k % len(palette)])
        GL.glVertex2f(x, y)
    GL.glEnd()


@scene()
def flat_triangles(GL, GLU):
    """GL_FLAT GL_TRIANGLES: the third vertex of each triangle provokes."""
    _flat(GL, GL.GL_TRIANGLES, [(-0.9, -0.8), (-0.1, -0.7), (-0.5, 0.8), (0.05, 0.7), (0.2, -0.9), (0.93, 0.1)])


@scene()
def flat_triangle_strip(GL, GLU):
    """GL_FLAT GL_TRIANGLE_STRIP: vertex i+2 provokes triangle i."""
    _flat(GL, GL.GL_TRIANGLE_STRIP, [(-0.9, -0.7), (-0.8, 0.7), (-0.4, -0.75), (-0.1, 0.8), (0.3, -0.7), (0.5, 0.75), (0.92, -0.6)])


@scene()
def flat_triangle_fan(GL, GLU):
    """GL_FLAT GL_TRIANGLE_FAN: vertex i+2 provokes triangle i (not the centre)."""
    verts = [(0.03, -0.05)] + [(0.9 * math.cos(a), 0.9 * math.sin(a)) for a in np.linspace(0.2, 5.5, 7)]
    _flat(GL, GL.GL_TRIANGLE_FAN, verts)


@scene()
def flat_quads(GL, GLU):
    """GL_FLAT GL_QUADS: the fourth vertex of each quad provokes."""
    _flat(GL, GL.GL_QUADS, [(-0.9, -0.8), (-0.1, -0.7), (-0.2, 0.6), (-0.85, 0.8),
                            (0.1, -0.6), (0.9, -0.85), (0.8, 0.85), (0.15, 0.5)])


@scene()
def flat_quad_strip(GL, GLU):
    """GL_FLAT GL_QUAD_STRIP: vertex 2i+4 (1-based) provokes quad i."""
    _flat(GL, GL.GL_QUAD_STRIP, [(-0.9, -0.7), (-0.85, 0.8), (-0.3, -0.8), (-0.35, 0.7),
                                 (0.3, -0.75), (0.25, 0.85), (0.9, -0.7), (0.85, 0.75)])


@scene()
def flat_polygon(GL, GLU):
    """GL_FLAT GL_POLYGON: the first vertex provokes the whole polygon."""
    verts = [(0.85 * math.cos(a) + 0.02, 0.85 * math.sin(a) - 0.03) for a in np.linspace(0.3, 0.3 + 2 * math.pi, 7)[:-1]]
    _flat(GL, GL.GL_POLYGON, verts)


@scene(128, 96)
def smooth_quads_polygon(GL, GLU):
    """Smooth shading of a non-planar-coloured quad (left) and a hexagon (right): the
    result depends on how the quad/polygon is split into triangles."""
    ortho(GL)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_QUADS)
    for (x, y), c in (((-0.95, -0.8), (1, 0, 0)), ((-0.1, -0.9), (0, 0, 0)), ((-0.05, 0.85), (0, 0, 1)), ((-0.9, 0.8), (0, 0, 0))):
        GL.glColor3f(*c)
        GL.glVertex2f(x, y)
    GL.glEnd()
    GL.glBegin(GL.GL_POLYGON)
    palette = [(1, 1, 0), (0, 0, 0), (0, 1, 1), (0, 0, 0), (1, 0, 1), (0, 0, 0)]
    for k, a in enumerate(np.linspace(0.1, 0.1 + 2 * math.pi, 7)[:-1]):
        GL.glColor3f(*palette[k])
        GL.glVertex2f(0.5 + 0.42 * math.cos(a), 0.55 * math.sin(a))
    GL.glEnd()


@scene(128, 96)
def quads_split_when_clipped(GL, GLU):
    """Mesa (llvmpipe) splits GL_QUADS as (v0,v1,v2),(v0,v2,v3) when no vertex of the
    draw leaves the clip volume, but as (v0,v1,v3),(v1,v2,v3) when one does -- for
    every quad of that draw, i.e. of a run of glBegin(GL_QUADS)..glEnd pairs with no
    flushing state change between. Left: a batch with one quad poking out of the
    window; right (after a state change): the same quad shape, unclipped batch."""
    ortho(GL)
    GL.glShadeModel(GL.GL_SMOOTH)
    for dx, poke in ((-0.5, True), (0.5, False)):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()  # flushes Mesa's vertex batch
        GL.glTranslatef(dx, 0.0, 0.0)
        GL.glBegin(GL.GL_QUADS)
        for (x, y), c in (((-0.43, -0.71), (1, 0, 0)), ((0.41, -0.69), (0, 0, 0)), ((0.43, 0.33), (0, 0, 1)),
                          ((-0.39, 0.31), (0, 0, 0))):
            GL.glColor3f(*c)
            GL.glVertex2f(x, y)
        GL.glEnd()
        GL.glBegin(GL.GL_QUADS)  # same batch: Mesa merges consecutive GL_QUADS begin/end pairs
        GL.glColor3f(0.9, 0.9, 0.2)
        x1 = 1.5 if poke else 0.2  # right edge at window-x NDC 1.2 (outside) or 0.9
        for x, y in ((-0.2, 0.52), (0.2 + x1, 0.55), (0.2 + x1, 0.9), (-0.2, 0.91)):
            GL.glVertex2f(x, y)
        GL.glEnd()


@scene(640, 480)
def perspective_correct(GL, GLU):
    """A large receding quad strip with per-vertex colours: colour interpolation must
    be perspective-correct (GL 2.1 section 3.5.1)."""
    camera(GL, GLU, 640, 480, eye=(0.0, 1.2, 2.0), center=(0.0, 0.0, -6.0), fovy=60.0, near=0.5, far=40.0)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_TRIANGLE_STRIP)
    GL.glColor3f(1, 0, 0)
    GL.glVertex3f(-2.5, 0.0, 1.0)
    GL.glColor3f(0, 1, 0)
    GL.glVertex3f(2.5, 0.0, 1.0)
    GL.glColor3f(0, 0, 1)
    GL.glVertex3f(-2.5, 0.0, -30.0)
    GL.glColor3f(1, 1, 1)
    GL.glVertex3f(2.5, 0.0, -30.0)
    GL.glEnd()
    # The stripes stay inside the view volume (Mesa splits a clipped GL_QUADS batch
    # differently, see quads_split_when_clipped); the depth-func change ends the batch.
    GL.glDepthFunc(GL.GL_LEQUAL)
    GL.glBegin(GL.GL_QUADS)  # a stripe pattern makes interpolation errors visible
    for k in range(11):
        z0 = -0.8 - k * 2.6
        GL.glColor3f(1.0 if k % 2 else 0.0, 0.2, 0.0)
        GL.glVertex3f(-0.3, 0.01, z0)
        GL.glColor3f(0.0, 1.0 if k % 2 else 0.2, 1.0)
        GL.glVertex3f(0.3, 0.01, z0)
        GL.glVertex3f(0.3, 0.01, z0 - 1.3)
        GL.glColor3f(1.0, 1.0, 0.0)
        GL.glVertex3f(-0.3, 0.01, z0 - 1.3)
    GL.glEnd()


# ---------------------------------------------------------------- clipping ----


@scene(640, 480)
def clip_near_and_sides(GL, GLU):
    """A lit sphere crossing the near plane and the left/top planes, plus a lit torus
    crossing the right plane: clipped polygons get interpolated lit colours."""
    camera(GL, GLU, 640, 480, eye=(0.0, 0.0, 3.0), near=1.6, far=10.0, fovy=45.0)
    lit(GL, (0.1, 0.1, 0.1, 1))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)  # the cut-open inside shows
    light(GL, 0, (0.5, 0.8, 1.0, 0.0), diffuse=(0.9, 0.8, 0.7, 1), specular=(1, 1, 1, 1))
    light(GL, 1, (-2.0, -1.0, 2.0, 1.0), diffuse=(0.2, 0.3, 0.8, 1))
    material(GL, ambient=(0.5, 0.5, 0.5, 1), diffuse=(0.8, 0.5, 0.3, 1), specular=(0.7, 0.7, 0.7, 1), shininess=30.0)
    material(GL, GL.GL_BACK, ambient=(0.2, 0.6, 0.2, 1), diffuse=(0.3, 0.9, 0.4, 1))
    GL.glPushMatrix()
    GL.glTranslatef(-0.55, 0.3, 0.75)
    draw_sphere(GL, 0.9, 32, 20)
    GL.glPopMatrix()
    pos, nrm, col, idx = torus_arrays(0.6, 0.22, 32, 16)
    GL.glPushMatrix()
    GL.glTranslatef(1.05, -0.35, -0.6)
    GL.glRotatef(60.0, 1.0, 0.3, 0.0)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glPopMatrix()


@scene(128, 96)
def vertices_behind_eye(GL, GLU):
    """Triangles with vertices behind the eye (w_clip < 0) that still cover the view:
    only clipping against the near plane gives the right picture."""
    camera(GL, GLU, 128, 96, eye=(0.0, 0.0, 0.0), center=(0.0, 0.0, -1.0), near=0.5, far=20.0, fovy=50.0)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0, 0)
    GL.glVertex3f(-1.5, -0.8, 3.0)   # behind the eye
    GL.glColor3f(0, 1, 0)
    GL.glVertex3f(1.7, -0.6, -4.0)
    GL.glColor3f(0, 0, 1)
    GL.glVertex3f(-0.3, 1.4, -5.0)
    GL.glColor3f(1, 1, 0)
    GL.glVertex3f(2.0, 1.9, 2.0)     # behind the eye
    GL.glColor3f(0, 1, 1)
    GL.glVertex3f(1.2, 2.1, -6.0)
    GL.glColor3f(1, 0, 1)
    GL.glVertex3f(-2.5, -1.7, 1.5)   # behind the eye
    GL.glEnd()


# ------------------------------------------------------------------- depth ----


@scene(128, 96)
def depth_funcs(GL, GLU):
    """Each glDepthFunc in its own column: a reference slab drawn with LESS, then a
    slanted quad crossing it (z -0.6..0.6) and an exact re-draw of the slab (tests
    EQUAL/LEQUAL/GEQUAL ties) drawn with the column's function."""
    ortho(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    funcs = [GL.GL_NEVER, GL.GL_LESS, GL.GL_EQUAL, GL.GL_LEQUAL, GL.GL_GREATER, GL.GL_NOTEQUAL, GL.GL_GEQUAL, GL.GL_ALWAYS]
    for c, func in enumerate(funcs):
        x0 = -1.0 + c * 0.25 + 0.013
        x1 = x0 + 0.22
        GL.glDepthFunc(GL.GL_LESS)
        GL.glColor3f(0.3, 0.3, 0.8)
        rect(GL, x0, -0.93, x1, 0.5)  # z = 0
        GL.glDepthFunc(func)
        GL.glBegin(GL.GL_QUADS)
        GL.glColor3f(1.0, 0.6, 0.1)
        GL.glVertex3f(x0, -0.6, -0.6)
        GL.glVertex3f(x1, -0.6, -0.6)
        GL.glVertex3f(x1, 0.9, 0.6)
        GL.glVertex3f(x0, 0.9, 0.6)
        GL.glEnd()
        GL.glColor3f(0.2, 0.9, 0.3)
        rect(GL, x0, -0.93, x1, -0.7)  # same depth as the slab: EQUAL passes
    GL.glDepthFunc(GL.GL_LESS)


@scene()
def depth_mask(GL, GLU):
    """glDepthMask(GL_FALSE): a near quad is drawn but does not occlude a farther quad
    drawn after it; with the mask back on, it does."""
    ortho(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    for x0, mask in ((-0.95, GL.GL_FALSE), (0.05, GL.GL_TRUE)):
        GL.glDepthMask(mask)
        GL.glColor3f(0.9, 0.2, 0.2)
        GL.glBegin(GL.GL_QUADS)
        for x, y in ((x0, -0.5), (x0 + 0.6, -0.5), (x0 + 0.6, 0.6), (x0, 0.6)):
            GL.glVertex3f(x, y, -0.5)
        GL.glEnd()
        GL.glDepthMask(GL.GL_TRUE)
        GL.glColor3f(0.2, 0.4, 1.0)
        GL.glBegin(GL.GL_QUADS)
        for x, y in ((x0 + 0.3, -0.85), (x0 + 0.88, -0.85), (x0 + 0.88, 0.25), (x0 + 0.3, 0.25)):
            GL.glVertex3f(x, y, 0.3)
        GL.glEnd()


@scene()
def depth_range_and_clear_depth(GL, GLU):
    """glClearDepth(0.6) hides the far part of a slanted quad; glDepthRange(0, 0.3)
    pulls a second, nominally farther, quad in front of the first."""
    ortho(GL)
    GL.glClearDepth(0.6)
    GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_QUADS)  # z_ndc -0.9..0.9 -> window 0.05..0.95 across x
    GL.glColor3f(1, 0.5, 0)
    GL.glVertex3f(-0.93, -0.9, -0.9)
    GL.glColor3f(1, 1, 0)
    GL.glVertex3f(0.91, -0.9, 0.9)
    GL.glColor3f(0, 1, 0.5)
    GL.glVertex3f(0.91, 0.3, 0.9)
    GL.glColor3f(1, 0, 0.5)
    GL.glVertex3f(-0.93, 0.3, -0.9)
    GL.glEnd()
    GL.glDepthRange(0.0, 0.3)
    GL.glColor3f(0.3, 0.6, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex3f(-0.4, -0.2, 0.8)
    GL.glVertex3f(0.6, -0.1, 0.7)
    GL.glVertex3f(0.1, 0.9, 0.9)
    GL.glEnd()
    GL.glDepthRange(0.0, 1.0)


# ---------------------------------------------------- viewport and arrays ----


@scene(128, 96)
def viewport_offset(GL, GLU):
    """glViewport smaller than and offset inside the window, twice: a lit sphere in
    the lower-right viewport, a flat triangle in the upper-left one."""
    GL.glClearColor(0.15, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glViewport(61, 7, 57, 43)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 57 / 43, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.02, 0.01, -4.0)
    lit(GL)
    light(GL, 0, (0.4, 0.6, 1.0, 0.0), diffuse=(0.9, 0.9, 0.6, 1))
    material(GL, diffuse=(1, 1, 1, 1))
    draw_sphere(GL, 1.3, 20, 12)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glViewport(5, 52, 40, 37)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0, 0)
    GL.glVertex2f(-1.3, -0.93)   # crosses the viewport edge: clipped to the viewport
    GL.glColor3f(0, 1, 0)
    GL.glVertex2f(0.95, -0.7)
    GL.glColor3f(0, 0, 1)
    GL.glVertex2f(0.1, 0.97)
    GL.glEnd()


@scene(128, 96)
def draw_arrays_color_material(GL, GLU):
    """glDrawArrays(GL_TRIANGLES) with vertex, normal and colour arrays, the colours
    feeding GL_AMBIENT_AND_DIFFUSE via colour material."""
    camera(GL, GLU, 128, 96, eye=(0.0, 1.0, 5.0))
    lit(GL, (0.2, 0.2, 0.2, 1))
    light(GL, 0, (0.3, 0.7, 1.0, 0.0), diffuse=(0.9, 0.9, 0.9, 1), specular=(0.5, 0.5, 0.5, 1))
    material(GL, specular=(0.6, 0.6, 0.6, 1), shininess=20.0)
    GL.glColorMaterial(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    pos, nrm, col, idx = torus_arrays(1.0, 0.4, 28, 14)
    tri_pos = np.ascontiguousarray(pos[idx])
    tri_nrm = np.ascontiguousarray(nrm[idx])
    tri_col = np.ascontiguousarray(col[idx])
    GL.glRotatef(55.0, 1.0, 0.0, 0.0)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, tri_pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, tri_nrm)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, tri_col)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(tri_pos))
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)
    GL.glDisable(GL.GL_COLOR_MATERIAL)


@scene(128, 96)
def draw_elements_unlit(GL, GLU):
    """glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT) of an indexed torus with a colour
    array, lighting off, plus glDrawArrays(GL_TRIANGLE_FAN) with GL_UNSIGNED_BYTE
    colours (4 components)."""
    camera(GL, GLU, 128, 96, eye=(0.0, -1.0, 5.0))
    pos, nrm, col, idx = torus_arrays(1.0, 0.35, 24, 12)
    GL.glPushMatrix()
    GL.glTranslatef(-0.7, 0.0, 0.0)
    GL.glRotatef(-50.0, 1.0, 0.2, 0.0)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, col)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    GL.glPopMatrix()
    fan = np.array([[1.6, 0.0, 0.0]] + [[1.6 + 0.7 * math.cos(a), 0.7 * math.sin(a), 0.0]
                                        for a in np.linspace(0.0, 2 * math.pi, 9)], dtype=np.float32)
    fan_col = np.array([[255, 255, 255, 255]] + [[(37 * k) % 256, (91 * k) % 256, (53 * k + 80) % 256, 255]
                                                 for k in range(9)], dtype=np.uint8)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, fan)
    GL.glColorPointer(4, GL.GL_UNSIGNED_BYTE, 0, fan_col)
    GL.glDrawArrays(GL.GL_TRIANGLE_FAN, 0, len(fan))
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)


# ------------------------------------------------------------ the tutorial ----


@scene(640, 480)
def tutorial_two_lights(GL, GLU):
    """The lecture's tutorial in spirit: a lit tessellated sphere with two lights, a
    fixed white one set after the camera and a red one rotating with the object
    (set after glRotatef), specular highlights, shininess 50."""
    angle = 37.0
    camera(GL, GLU, 640, 480, eye=(0.0, 0.0, 5.0), fovy=40.0)
    lit(GL, (0.15, 0.15, 0.15, 1))
    light(GL, 0, (2.0, 2.0, 3.0, 1.0), diffuse=(0.8, 0.8, 0.8, 1), specular=(1, 1, 1, 1), ambient=(0.1, 0.1, 0.1, 1))
    GL.glPushMatrix()
    GL.glRotatef(angle, 0.0, 1.0, 0.0)
    GL.glRotatef(0.5 * angle, 1.0, 0.0, 0.0)
    light(GL, 1, (-2.5, 0.5, 1.5, 1.0), diffuse=(0.9, 0.1, 0.1, 1), specular=(0.8, 0.3, 0.3, 1))
    material(GL, ambient=(0.3, 0.4, 0.6, 1), diffuse=(0.4, 0.6, 0.9, 1), specular=(1, 1, 1, 1), shininess=50.0)
    GL.glRotatef(-90.0, 1.0, 0.0, 0.0)
    draw_sphere(GL, 1.4, 40, 26)
    GL.glPopMatrix()


# ------------------------------------------------------- lines, points, polygon mode ----


@scene(128, 96)
def lines_strips_loops(GL, GLU):
    """GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP with smooth and flat colours, in perspective,
    some segments crossing the near and side planes."""
    camera(GL, GLU, 128, 96)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_LINES)
    for i in range(9):
        GL.glColor3f(i / 8.0, 0.3, 1.0 - i / 8.0)
        GL.glVertex3f(-2.2 + 0.31 * i, -1.3, 0.2 * i - 0.5)
        GL.glColor3f(1.0, 1.0 - i / 8.0, 0.2)
        GL.glVertex3f(-1.9 + 0.37 * i, 1.25, -0.3 * i + 4.9)     # the last ones cross the near plane
    GL.glEnd()
    GL.glShadeModel(GL.GL_FLAT)
    GL.glBegin(GL.GL_LINE_STRIP)
    for i in range(12):
        GL.glColor3f(0.2 + 0.06 * i, 0.9 - 0.05 * i, 0.4)
        GL.glVertex2f(-2.6 + 0.47 * i, 0.3 * ((-1) ** i) + 0.013 * i)
    GL.glEnd()
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_LINE_LOOP)
    for i in range(7):
        a = 2 * np.pi * i / 7 + 0.1
        GL.glColor3f(0.5 + 0.5 * np.cos(a), 0.5 + 0.5 * np.sin(a), 0.8)
        GL.glVertex3f(0.9 + 0.7 * np.cos(a), -0.2 + 0.7 * np.sin(a), 0.3)
    GL.glEnd()


@scene(96, 72)
def points_grid(GL, GLU):
    """GL_POINTS with per-vertex colours, some outside the view volume (discarded), and lit
    points (the front material)."""
    camera(GL, GLU, 96, 72)
    GL.glBegin(GL.GL_POINTS)
    for i in range(40):
        for j in range(30):
            GL.glColor3f(i / 39.0, j / 29.0, 0.5)
            GL.glVertex3f(-2.3 + 0.115 * i + 0.0041 * j, -1.7 + 0.113 * j, 0.02 * i)
    GL.glEnd()
    lit(GL, (0.2, 0.2, 0.2, 1))
    light(GL, 0, (0.0, 0.0, 1.0, 0.0))
    material(GL, diffuse=(0.9, 0.2, 0.1, 1))
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glBegin(GL.GL_POINTS)
    for i in range(10):
        GL.glVertex3f(-1.5 + 0.33 * i, 1.4, 0.0)
    GL.glEnd()


@scene(128, 96)
def wide_lines(GL, GLU):
    """glLineWidth 2, 3, 5 and 7.5: fans of GL_LINES at every slope with smooth colours, a wide
    GL_LINE_STRIP and GL_LINE_LOOP in perspective crossing each other with the depth test on,
    one segment crossing the near plane and one the side of the view volume."""
    camera(GL, GLU, 128, 96)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    for k, (width, cx, cy) in enumerate(((2.0, -1.6, 0.75), (3.0, 0.0, 0.8), (5.0, 1.65, 0.7),
                                         (7.5, -1.45, -0.9))):
        GL.glLineWidth(width)
        GL.glBegin(GL.GL_LINES)
        for i in range(7):
            a = 2 * np.pi * i / 7 + 0.15 * k + 0.05
            GL.glColor3f(1.0, 0.2 + 0.1 * i, 0.1)
            GL.glVertex3f(cx + 0.12 * np.cos(a), cy + 0.12 * np.sin(a), 0.1 * k)
            GL.glColor3f(0.1, 0.4, 1.0 - 0.1 * i)
            GL.glVertex3f(cx + 0.62 * np.cos(a), cy + 0.55 * np.sin(a), 0.1 * k - 0.3)
        GL.glEnd()
    GL.glLineWidth(5.0)
    GL.glBegin(GL.GL_LINE_STRIP)
    for i in range(6):
        GL.glColor3f(0.2 + 0.15 * i, 1.0, 0.3)
        GL.glVertex3f(-0.2 + 0.5 * i, -1.3 + 0.37 * ((-1) ** i), 0.4 - 0.5 * i)
    GL.glVertex3f(2.5, -0.2, 4.6)                           # through the near plane
    GL.glEnd()
    GL.glLineWidth(3.0)
    GL.glBegin(GL.GL_LINE_LOOP)
    for i in range(5):
        a = 2 * np.pi * i / 5 + 0.3
        GL.glColor3f(0.9, 0.5 + 0.1 * i, 0.9)
        GL.glVertex3f(0.6 + 0.8 * np.cos(a), -0.75 + 0.5 * np.sin(a), 0.3 * np.sin(2 * a))
    GL.glEnd()
    GL.glLineWidth(7.5)
    GL.glBegin(GL.GL_LINES)
    GL.glColor3f(1.0, 1.0, 0.2)
    GL.glVertex3f(-3.4, 0.05, 0.0)                          # off the left side
    GL.glColor3f(0.2, 1.0, 1.0)
    GL.glVertex3f(-1.0, -0.35, -0.5)
    GL.glEnd()
    GL.glLineWidth(3.0)                                      # glPolygonMode edges are wide too
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glColor3f(1.0, 0.45, 0.0)
    GL.glRectf(1.2, -1.55, 2.3, -0.95)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)


@scene(128, 96)
def wide_points(GL, GLU):
    """glPointSize 2, 4 and 5.5: rows of smooth-coloured points in perspective at depths that
    interleave with a quad behind them, some outside the view volume, lit points."""
    camera(GL, GLU, 128, 96)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glColor3f(0.25, 0.25, 0.3)
    GL.glBegin(GL.GL_QUADS)
    for x, y, z in ((-2.0, -1.2, 0.2), (2.0, -1.2, -0.2), (2.0, 1.2, -0.2), (-2.0, 1.2, 0.2)):
        GL.glVertex3f(x, y, z)
    GL.glEnd()
    for k, size in enumerate((2.0, 4.0, 5.5)):
        GL.glPointSize(size)
        GL.glBegin(GL.GL_POINTS)
        for i in range(16):
            GL.glColor3f(i / 15.0, 0.3 + 0.3 * k, 1.0 - i / 15.0)
            GL.glVertex3f(-2.7 + 0.36 * i + 0.013 * k, 1.0 - 0.75 * k + 0.021 * i, 0.25 * np.sin(i))
        GL.glEnd()
    lit(GL, (0.2, 0.2, 0.2, 1))
    light(GL, 0, (0.0, 0.0, 1.0, 0.0))
    material(GL, diffuse=(0.9, 0.6, 0.1, 1))
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glPointSize(4.0)
    GL.glBegin(GL.GL_POINTS)
    for i in range(8):
        GL.glVertex3f(-1.4 + 0.4 * i, -1.45, 0.3)
    GL.glEnd()
    GL.glDisable(GL.GL_LIGHTING)
    GL.glPointSize(5.5)                                      # glPolygonMode vertices too
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_POINT)
    GL.glColor3f(0.2, 1.0, 0.5)
    GL.glRectf(1.6, -1.55, 2.4, -0.9)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)


@scene(128, 96)
def polygon_mode_lines_points(GL, GLU):
    """glPolygonMode: a lit sphere as GL_LINE front / GL_POINT back through its open top, a
    quad with one edge flag cleared, a filled polygon beside outlined ones."""
    camera(GL, GLU, 128, 96, eye=(0.0, 2.5, 5.0))
    lit(GL, (0.2, 0.2, 0.2, 1))
    light(GL, 0, (0.5, 1.0, 1.0, 0.0), specular=(1, 1, 1, 1))
    material(GL, diffuse=(0.3, 0.8, 0.3, 1), specular=(0.6, 0.6, 0.6, 1), shininess=20.0)
    GL.glPolygonMode(GL.GL_FRONT, GL.GL_LINE)
    GL.glPolygonMode(GL.GL_BACK, GL.GL_POINT)
    GL.glPushMatrix()
    GL.glTranslatef(-1.2, 0.0, 0.0)
    draw_open_cylinder(GL, 0.8, -0.7, 0.7, 14)
    GL.glPopMatrix()
    GL.glDisable(GL.GL_LIGHTING)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glBegin(GL.GL_QUADS)
    GL.glColor3f(1.0, 0.8, 0.2)
    for k, (x, y) in enumerate(((0.4, -1.0), (1.7, -0.95), (1.75, 0.1), (0.45, 0.05))):
        GL.glEdgeFlag(GL.GL_FALSE if k == 2 else GL.GL_TRUE)
        GL.glVertex2f(x, y)
    GL.glEnd()
    GL.glEdgeFlag(GL.GL_TRUE)
    GL.glBegin(GL.GL_POLYGON)
    for k in range(6):
        a = 2 * np.pi * k / 6 + 0.05
        GL.glColor3f(0.3, 0.5 + 0.08 * k, 1.0)
        GL.glVertex2f(1.1 + 0.45 * np.cos(a), 0.8 + 0.45 * np.sin(a))
    GL.glEnd()
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    GL.glColor3f(0.9, 0.3, 0.3)
    GL.glRectf(-0.3, -1.3, 0.2, -0.9)
