"""GLU quadrics as Mesa's libGLU (SGI GLU ``src/libutil/quad.c``) draws them.

Each quadric is built by a pure function (``sphere_primitives``, ``cylinder_primitives``,
``partial_disk_primitives``) returning the list of :class:`Primitive` records libGLU emits --
the glBegin mode, and per vertex the glNormal3f call made before its glVertex3f (if any) and
its glTexCoord2f (with gluQuadricTexture on) -- and drawn by :func:`emit` in immediate mode
through any module with PyOpenGL's API (``softgl.GL`` for the public ``glu*`` functions,
``OpenGL.GL`` in the conformance tests). softgl has no texturing, so on ``softgl.GL`` the
glTexCoord2f calls are left out (its glTexCoord2f raises NullFunctionError); the texture flag
still changes the geometry as in libGLU (a textured filled sphere has no pole fans).

Frames: object coordinates, right-handed, as libGLU emits them: the sphere centred on the
origin with its poles on the z axis (stack 0 at +z), the cylinder along +z from z = 0
(base) to z = height, disks in the z = 0 plane. Angles run from the +y axis towards +x:
libGLU puts ``sin(angle)`` in x and ``cos(angle)`` in y.

Precision: libGLU keeps its caches and temporaries in ``GLfloat`` while its arguments and
``PI`` are double, so each step is mirrored with the C promotion rules (float op float ->
float; float op double -> double, rounded when stored to a float); sin/cos are glibc's
double functions (``math.sin``), as libGLU calls ``sin``/``cos`` on the float angle.
The vertices, normals and texture coordinates agree with real libGLU bit for bit
(tests/glu/test_quadrics_vs_libglu.py).

Where libGLU reads caches it did not fill (it only computes the smooth-normal cache
"cache2" for GLU_SMOOTH, or GLU_FLAT with GLU_LINE, yet GLU_FLAT with GLU_POINT or
GLU_SILHOUETTE reads it; gluSphere's smooth south-pole normal reads the slice cache at
index ``stacks``), the result in C is whatever is on the stack. Here those caches hold
the values libGLU would have computed (index > slices: 0.0), which gives smooth normals.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import ModuleType
from typing import Callable, Optional

import numpy as np

from ..compat.convert import c_arguments

__all__ = [
    "GLUquadric",
    "GLUQuadric",
    "GLUquadricObj",
    "Primitive",
    "sphere_primitives",
    "cylinder_primitives",
    "partial_disk_primitives",
    "emit",
    "gluNewQuadric",
    "gluDeleteQuadric",
    "gluQuadricNormals",
    "gluQuadricDrawStyle",
    "gluQuadricOrientation",
    "gluQuadricTexture",
    "gluQuadricCallback",
    "gluSphere",
    "gluCylinder",
    "gluDisk",
    "gluPartialDisk",
    "GLU_SMOOTH",
    "GLU_FLAT",
    "GLU_NONE",
    "GLU_POINT",
    "GLU_LINE",
    "GLU_FILL",
    "GLU_SILHOUETTE",
    "GLU_OUTSIDE",
    "GLU_INSIDE",
    "GLU_ERROR",
]

# <GL/glu.h> / OpenGL.GLU values.
GLU_SMOOTH = 100000
GLU_FLAT = 100001
GLU_NONE = 100002
GLU_POINT = 100010
GLU_LINE = 100011
GLU_FILL = 100012
GLU_SILHOUETTE = 100013
GLU_OUTSIDE = 100020
GLU_INSIDE = 100021
GLU_ERROR = 100103
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901

# GL primitive modes (gl.h).
GL_POINTS = 0x0000
GL_LINE_STRIP = 0x0003
GL_TRIANGLE_FAN = 0x0006
GL_QUAD_STRIP = 0x0008

# quad.c: the caches are CACHE_SIZE floats, so slices (and the sphere's stacks) are clamped.
CACHE_SIZE = 240
_PI = 3.14159265358979323846  # quad.c's double PI

_f32 = np.float32
_NO_NORMAL = np.float32(np.nan)
"""Marks a vertex with no glNormal3f call before it (the current normal carries over)."""


# --------------------------------------------------------------------------- the object


class GLUquadric:
    """A quadric's draw state, libGLU's ``struct GLUquadric`` (gluNewQuadric's defaults)."""

    def __init__(self) -> None:
        self.normals: int = GLU_SMOOTH
        self.textureCoords: bool = False
        self.orientation: int = GLU_OUTSIDE
        self.drawStyle: int = GLU_FILL
        self.errorCallback: Optional[Callable[[int], object]] = None

    def __repr__(self) -> str:
        return (f"<GLUQuadric normals={self.normals} drawStyle={self.drawStyle} "
                f"orientation={self.orientation} texture={bool(self.textureCoords)}>")


class GLUQuadric(GLUquadric):
    """What gluNewQuadric returns (PyOpenGL's ``OpenGL.GLU.quadrics.GLUQuadric``)."""

    def addCallback(self, which: int, function: Optional[Callable[[int], object]]) -> None:
        """PyOpenGL's helper: register ``function`` for ``which`` (only GLU_ERROR exists)."""
        gluQuadricCallback(self, which, function)


GLUquadricObj = GLUquadric


def _error(quad: GLUquadric, code: int) -> None:
    # libGLU reports quadric errors only through the GLU_ERROR callback (no GL error flag).
    if quad.errorCallback is not None:
        quad.errorCallback(code)


# --------------------------------------------------------------------------- primitives


@dataclass
class Primitive:
    """One glBegin/glEnd block as libGLU issues it.

    mode: the GL primitive (GL_QUAD_STRIP, GL_TRIANGLE_FAN, GL_LINE_STRIP, GL_POINTS).
    vertices: (n, 3) float32 object-space positions, in glVertex3f order.
    normals: (n, 3) float32, row k the glNormal3f issued just before vertex k, NaN rows where
    libGLU issues none (the current normal carries over).
    pre_normal: (3,) float32 glNormal3f issued before glBegin, or None.
    texcoords: (n, 2) float32 glTexCoord2f (s, t) issued before each vertex, or None when the
    quadric has no texture coordinates (gluQuadricTexture off).
    """

    mode: int
    vertices: np.ndarray
    normals: np.ndarray
    pre_normal: Optional[np.ndarray] = field(default=None)
    texcoords: Optional[np.ndarray] = field(default=None)


def _prim(mode: int, vertices: np.ndarray, normals: Optional[np.ndarray] = None,
          pre_normal: Optional[np.ndarray] = None, tex: Optional[np.ndarray] = None) -> Primitive:
    vertices = np.ascontiguousarray(vertices, dtype=np.float32).reshape(-1, 3)
    if normals is None:
        normals = np.full(vertices.shape, _NO_NORMAL, np.float32)
    normals = np.ascontiguousarray(np.broadcast_to(normals, vertices.shape), dtype=np.float32)
    pre = None if pre_normal is None else np.asarray(pre_normal, np.float32).reshape(3)
    if tex is not None:
        tex = np.ascontiguousarray(np.broadcast_to(tex, (len(vertices), 2)), dtype=np.float32)
    return Primitive(mode, vertices, normals, pre, tex)


def _frac(k, n: int) -> np.ndarray:
    """libGLU's ``(float) k / n``: float32 division. Returns float32 shaped like k."""
    return np.asarray(k, np.float32) / np.float32(n)


def _rev_frac(k, n: int) -> np.ndarray:
    """libGLU's ``1 - (float) k / n`` in float32 (texture s from slice k, or t from stack k)."""
    return np.float32(1.0) - _frac(k, n)


def _st(s, t) -> np.ndarray:
    """(n, 2) float32 texture coordinates from per-row (or scalar) s and t."""
    s, t = np.broadcast_arrays(np.asarray(s, np.float32), np.asarray(t, np.float32))
    return np.stack([s, t], axis=-1).reshape(-1, 2)


def _disk_tex(radius, outer: float) -> np.ndarray:
    """libGLU's disk texture scale ``texLow = radiusLow / outerRadius / 2`` (float / double in
    double, stored to float). Returns float32 shaped like radius."""
    return (np.asarray(radius, np.float32).astype(np.float64) / outer / 2).astype(np.float32)


def _disk_st(scale, sin: np.ndarray, cos: np.ndarray) -> np.ndarray:
    """libGLU's ``(tex * sin + 0.5, tex * cos + 0.5)``: float products, the 0.5 added in
    double and rounded by glTexCoord2f. Returns (n, 2) float32."""
    scale = np.float32(scale)
    return _st((scale * sin).astype(np.float64) + 0.5, (scale * cos).astype(np.float64) + 0.5)


def _interleave(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rows a0, b0, a1, b1, ... of two equally shaped (n, k) arrays -> (2n, k)."""
    return np.stack([a, b], axis=1).reshape(-1, a.shape[-1])


def _rows(x: np.ndarray, y: np.ndarray, z) -> np.ndarray:
    """(n, 3) float32 from per-row x, y and z (z may be a scalar)."""
    x = np.asarray(x, np.float32)
    return np.stack([x, np.asarray(y, np.float32), np.broadcast_to(np.float32(z), x.shape)], axis=-1)


def emit(gl: ModuleType, primitives: list[Primitive]) -> None:
    """Issue the primitives through ``gl`` (PyOpenGL's API) in immediate mode, exactly the
    glNormal3f / glBegin / glVertex3f / glEnd sequence libGLU makes."""
    normal3f, vertex3f, texcoord2f = gl.glNormal3f, gl.glVertex3f, gl.glTexCoord2f
    # softgl has no texturing (its glTexCoord2f raises NullFunctionError): skip them there
    with_tex = not getattr(texcoord2f, "softgl_unimplemented", False)
    for p in primitives:
        if p.pre_normal is not None:
            normal3f(*p.pre_normal.tolist())
        gl.glBegin(p.mode)
        has_normal = ~np.isnan(p.normals[:, 0])
        if p.texcoords is not None and with_tex:
            for n, t, v, has in zip(p.normals.tolist(), p.texcoords.tolist(), p.vertices.tolist(),
                                    has_normal.tolist()):
                if has:
                    normal3f(*n)
                texcoord2f(*t)
                vertex3f(*v)
        else:
            for n, v, has in zip(p.normals.tolist(), p.vertices.tolist(), has_normal.tolist()):
                if has:
                    normal3f(*n)
                vertex3f(*v)
        gl.glEnd()


def _sin_cos(angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """glibc's double sin/cos of float32 angles (libGLU's SIN/COS on a GLfloat), as float64."""
    a = np.asarray(angles, np.float32).astype(np.float64).tolist()
    return np.array([math.sin(t) for t in a]), np.array([math.cos(t) for t in a])


def _ring(n: np.ndarray) -> np.ndarray:
    """Append entry 0 at index len (libGLU's ``cache[slices] = cache[0]``)."""
    return np.concatenate([n, n[:1]])


def _loop_radii(outer: float, delta: np.float32, j: np.ndarray, count: int) -> np.ndarray:
    """libGLU's ``r = outer - delta * ((float) j / count)``: float fraction and product, double
    subtraction, stored to float. Returns float32 (len(j),)."""
    frac = np.asarray(j, np.float32) / np.float32(count)
    return (outer - (delta * frac).astype(np.float64)).astype(np.float32)


# --------------------------------------------------------------------------- cylinder


def cylinder_primitives(quad: GLUquadric, base: float, top: float, height: float,
                        slices: int, stacks: int) -> Optional[list[Primitive]]:
    """libGLU gluCylinder's primitives, or None for invalid arguments (GLU_INVALID_VALUE).

    The cylinder runs along +z from z = 0 (radius ``base``) to z = height (radius ``top``).
    """
    base, top, height = float(base), float(top), float(height)
    slices = min(int(slices), CACHE_SIZE - 1)
    stacks = int(stacks)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return None
    delta = _f32(base - top)
    length = _f32(math.sqrt(float(delta * delta) + height * height))
    if length == 0.0:
        return None
    z_normal = _f32(delta / length)
    xy_ratio = _f32(height / float(length))
    sign = 1.0 if quad.orientation == GLU_OUTSIDE else -1.0

    i = np.arange(slices, dtype=np.float64)
    sin_d, cos_d = _sin_cos(2 * _PI * i / slices)
    sin1, cos1 = _ring(sin_d.astype(np.float32)), _ring(cos_d.astype(np.float32))
    ratio = sign * float(xy_ratio)
    sin2, cos2 = _ring((ratio * sin_d).astype(np.float32)), _ring((ratio * cos_d).astype(np.float32))
    sin3_d, cos3_d = _sin_cos(2 * _PI * (i - 0.5) / slices)  # face normals: half a slice back
    sin3, cos3 = _ring((ratio * sin3_d).astype(np.float32)), _ring((ratio * cos3_d).astype(np.float32))

    j = np.arange(stacks + 1)
    z = (j * height / stacks).astype(np.float32)
    radius = _loop_radii(base, delta, j, stacks)
    normals = quad.normals
    # (stacks + 1, slices + 1, 3): ring j, slice i
    ring_xyz = np.stack([radius[:, None] * sin1[None, :], radius[:, None] * cos1[None, :],
                         np.broadcast_to(z[:, None], (stacks + 1, slices + 1))], axis=-1)

    # texture (s, t) per ring j and slice i: (1 - i / slices, j / stacks), all float
    tex = None
    if quad.textureCoords:
        tex = np.stack(np.broadcast_arrays(_rev_frac(np.arange(slices + 1), slices)[None, :],
                                           _frac(j, stacks)[:, None]), axis=-1)

    def ring_tex(jj: int) -> Optional[np.ndarray]:
        return None if tex is None else tex[jj]

    def ring_normals() -> Optional[np.ndarray]:
        """(slices + 1, 3) per-slice normals of a ring, None for GLU_NONE."""
        if normals == GLU_FLAT:
            return _rows(sin3, cos3, z_normal)
        if normals == GLU_SMOOTH:
            return _rows(sin2, cos2, z_normal)
        return None

    style = quad.drawStyle
    prims: list[Primitive] = []
    if style == GLU_FILL:
        n = ring_normals()
        for jj in range(stacks):
            order = (jj, jj + 1) if quad.orientation == GLU_OUTSIDE else (jj + 1, jj)
            first, second = ring_xyz[order[0]], ring_xyz[order[1]]
            strip_normals = strip_tex = None
            if n is not None:
                strip_normals = _interleave(n, np.full_like(n, _NO_NORMAL))
            if tex is not None:
                strip_tex = _interleave(tex[order[0]], tex[order[1]])
            prims.append(_prim(GL_QUAD_STRIP, _interleave(first, second), strip_normals, tex=strip_tex))
    elif style == GLU_POINT:
        # slice by slice, bottom to top; one normal per slice (cache2 even for GLU_FLAT)
        verts = ring_xyz[:, :slices].transpose(1, 0, 2).reshape(-1, 3)
        n = None
        if normals in (GLU_FLAT, GLU_SMOOTH):
            n = np.full((slices, stacks + 1, 3), _NO_NORMAL, np.float32)
            n[:, 0] = _rows(sin2[:slices], cos2[:slices], z_normal)
            n = n.reshape(-1, 3)
        point_tex = None if tex is None else tex[:, :slices].transpose(1, 0, 2).reshape(-1, 2)
        prims.append(_prim(GL_POINTS, verts, n, tex=point_tex))
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        n = ring_normals()
        # GLU_LINE draws the inner rings, then falls through to GLU_SILHOUETTE's end rings.
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        rings += [0, stacks]
        for jj in rings:
            prims.append(_prim(GL_LINE_STRIP, ring_xyz[jj], n, tex=ring_tex(jj)))
        for ii in range(slices):
            pre = None
            if normals in (GLU_FLAT, GLU_SMOOTH):
                pre = np.array([sin2[ii], cos2[ii], 0.0], np.float32)
            prims.append(_prim(GL_LINE_STRIP, ring_xyz[:, ii], None, pre,
                               None if tex is None else tex[:, ii]))
    return prims


# --------------------------------------------------------------------------- disks


def partial_disk_primitives(quad: GLUquadric, inner: float, outer: float, slices: int,
                            loops: int, start: float, sweep: float) -> Optional[list[Primitive]]:
    """libGLU gluPartialDisk's primitives (gluDisk is start 0, sweep 360), or None for invalid
    arguments (GLU_INVALID_VALUE). The disk lies in z = 0; angles in degrees from +y towards +x.
    """
    inner, outer, start, sweep = float(inner), float(outer), float(start), float(sweep)
    slices = min(int(slices), CACHE_SIZE - 1)
    loops = int(loops)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        return None
    # quad.c's clamping, including its quirk: a sweep below -360 becomes +360.
    if sweep < -360.0:
        sweep = 360.0
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta = _f32(outer - inner)

    offset = float(_f32(start / 180.0 * _PI))
    i = np.arange(slices + 1, dtype=np.float64)
    sin_d, cos_d = _sin_cos(offset + ((_PI * sweep) / 180.0) * i / slices)
    sin1, cos1 = sin_d.astype(np.float32), cos_d.astype(np.float32)
    if full:
        sin1[slices], cos1[slices] = sin1[0], cos1[0]

    pre = None
    if quad.normals in (GLU_FLAT, GLU_SMOOTH):
        pre = np.array([0.0, 0.0, 1.0 if quad.orientation == GLU_OUTSIDE else -1.0], np.float32)

    def ring(r) -> np.ndarray:
        return _rows(_f32(r) * sin1, _f32(r) * cos1, 0.0)

    radius = _loop_radii(outer, delta, np.arange(loops + 1), loops)
    textured = bool(quad.textureCoords)

    def ring_tex(r) -> Optional[np.ndarray]:
        """(slices + 1, 2) texture coordinates of the loop of radius r, or None."""
        return _disk_st(_disk_tex(r, outer), sin1, cos1) if textured else None

    def spoke(ii: int) -> Primitive:
        """The radial line of slice ii, outer loop to inner."""
        tex = _disk_st(_disk_tex(radius, outer)[:, None], sin1[ii], cos1[ii]) if textured else None
        return _prim(GL_LINE_STRIP, _rows(radius * sin1[ii], radius * cos1[ii], 0.0), tex=tex)

    outside = quad.orientation == GLU_OUTSIDE
    prims: list[Primitive] = []
    style = quad.drawStyle
    if style == GLU_FILL:
        if inner == 0.0:
            # the innermost loop is a fan around the centre
            r = _loop_radii(outer, delta, np.array([loops - 1]), loops)[0]
            rim, tex = ring(r), ring_tex(r)
            if outside:
                rim = rim[::-1]
                tex = None if tex is None else tex[::-1]
            fan_tex = None if tex is None else np.vstack([np.float32([[0.5, 0.5]]), tex])
            prims.append(_prim(GL_TRIANGLE_FAN, np.vstack([np.zeros((1, 3), np.float32), rim]),
                               tex=fan_tex))
            finish = loops - 1
        else:
            finish = loops
        for jj in range(finish):
            r1, r2 = (radius[jj], radius[jj + 1]) if outside else (radius[jj + 1], radius[jj])
            tex = None
            if textured:
                tex = _interleave(ring_tex(r1), ring_tex(r2))
            prims.append(_prim(GL_QUAD_STRIP, _interleave(ring(r1), ring(r2)), tex=tex))
    elif style == GLU_POINT:
        spokes = np.stack([ring(r)[:slices2] for r in radius], axis=1)  # (slices2, loops+1, 3)
        tex = None
        if textured:
            tex = np.stack([ring_tex(r)[:slices2] for r in radius], axis=1).reshape(-1, 2)
        prims.append(_prim(GL_POINTS, spokes.reshape(-1, 3), tex=tex))
    elif style == GLU_LINE:
        if inner == outer:
            # a circle of radius `inner`: double product, rounded by glVertex3f; texture
            # (sin / 2 + 0.5, cos / 2 + 0.5)
            tex = _disk_st(0.5, sin1, cos1) if textured else None
            prims.append(_prim(GL_LINE_STRIP, _rows(inner * sin1.astype(np.float64),
                                                    inner * cos1.astype(np.float64), 0.0), tex=tex))
        else:
            for r in radius:
                prims.append(_prim(GL_LINE_STRIP, ring(r), tex=ring_tex(r)))
            for ii in range(slices2):
                prims.append(spoke(ii))
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for ii in (0, slices):
                prims.append(spoke(ii))
        for r in (radius[0], radius[loops]):
            prims.append(_prim(GL_LINE_STRIP, ring(r), tex=ring_tex(r)))
            if inner == outer:
                break
    if pre is not None:
        prims[0].pre_normal = pre  # libGLU sets the one disk normal before the first glBegin
    return prims


# --------------------------------------------------------------------------- sphere


def sphere_primitives(quad: GLUquadric, radius: float, slices: int,
                      stacks: int) -> Optional[list[Primitive]]:
    """libGLU gluSphere's primitives, or None for invalid arguments (GLU_INVALID_VALUE).

    Centred on the origin; stack j is at polar angle pi * j / stacks from +z.
    """
    radius = float(radius)
    slices = min(int(slices), CACHE_SIZE - 1)
    stacks = min(int(stacks), CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        return None
    outside = quad.orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0

    i = np.arange(slices, dtype=np.float64)
    sa, ca = _sin_cos(2 * _PI * i / slices)
    sin1a, cos1a = _ring(sa.astype(np.float32)), _ring(ca.astype(np.float32))
    # cache2a is read at index `stacks` (south-pole normal): unfilled entries as 0.0
    sin2a = np.zeros(CACHE_SIZE, np.float32)
    cos2a = np.zeros(CACHE_SIZE, np.float32)
    sin2a[: slices + 1], cos2a[: slices + 1] = sin1a, cos1a
    s3a, c3a = _sin_cos(2 * _PI * (i - 0.5) / slices)
    sin3a, cos3a = _ring(s3a.astype(np.float32)), _ring(c3a.astype(np.float32))

    j = np.arange(stacks + 1, dtype=np.float64)
    sb, cb = _sin_cos(_PI * j / stacks)
    sin2b, cos2b = (sign * sb).astype(np.float32), (sign * cb).astype(np.float32)
    sin1b, cos1b = (radius * sb).astype(np.float32), (radius * cb).astype(np.float32)
    sin1b[0] = sin1b[stacks] = 0.0  # "make sure it comes to a point"
    s3b, c3b = _sin_cos(_PI * (j - 0.5) / stacks)
    sin3b, cos3b = (sign * s3b).astype(np.float32), (sign * c3b).astype(np.float32)

    normals = quad.normals
    smooth, flat = normals == GLU_SMOOTH, normals == GLU_FLAT
    n_slices = slices + 1

    def ring(jj: int) -> np.ndarray:
        """(slices + 1, 3) vertices of stack ring jj."""
        return _rows(sin1b[jj] * sin1a, sin1b[jj] * cos1a, cos1b[jj])

    def none(n: int) -> np.ndarray:
        return np.full((n, 3), _NO_NORMAL, np.float32)

    # texture (s, t) of slice i on stack ring j: (1 - i / slices, 1 - j / stacks), all float
    textured = bool(quad.textureCoords)
    tex_s = _rev_frac(np.arange(slices + 1), slices)
    tex_t = _rev_frac(np.arange(stacks + 1), stacks)

    def ring_tex(jj: int) -> Optional[np.ndarray]:
        return _st(tex_s, tex_t[jj]) if textured else None

    prims: list[Primitive] = []
    style = quad.drawStyle
    if style == GLU_FILL:
        if not quad.textureCoords:
            # Poles as triangle fans (libGLU only does this without texture coordinates).
            first, finish = 1, stacks - 1
            for pole in ("north", "south"):
                if pole == "north":
                    jj, apex = 1, np.float32(radius)
                    s3, c3 = (sin3b[1], cos3b[1]) if flat else (sin2b[1], cos2b[1])
                    pre = np.array([sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0]], np.float32)
                    reverse = outside
                else:
                    jj, apex = stacks - 1, np.float32(-radius)
                    if flat:
                        s3, c3 = sin3b[stacks], cos3b[stacks]
                    else:
                        s3, c3 = sin2b[stacks - 1], cos2b[stacks - 1]
                    pre = np.array([sin2a[stacks] * sin2b[stacks], cos2a[stacks] * sin2b[stacks],
                                    cos2b[stacks]], np.float32)
                    reverse = not outside
                rim = ring(jj)
                if smooth:
                    rim_n = _rows(sin2a[:n_slices] * s3, cos2a[:n_slices] * s3, c3)
                elif flat:
                    if reverse:  # i from slices down to 0, face normal of slice i + 1, none at i = slices
                        rim_n = _rows(np.roll(sin3a, -1) * s3, np.roll(cos3a, -1) * s3, c3)
                        rim_n[slices] = _NO_NORMAL
                    else:
                        rim_n = _rows(sin3a * s3, cos3a * s3, c3)
                else:
                    rim_n = none(n_slices)
                if reverse:
                    rim, rim_n = rim[::-1], rim_n[::-1]
                verts = np.vstack([np.array([[0.0, 0.0, apex]], np.float32), rim])
                prims.append(_prim(GL_TRIANGLE_FAN, verts, np.vstack([none(1), rim_n]),
                                   pre if smooth else None))
        else:
            first, finish = 0, stacks
        for jj in range(first, finish):
            low, high = ring(jj), ring(jj + 1)
            if smooth:
                b_first, b_second = (jj + 1, jj) if outside else (jj, jj + 1)
                n1, n2 = (_rows(sin2a[:n_slices] * sin2b[b], cos2a[:n_slices] * sin2b[b], cos2b[b])
                          for b in (b_first, b_second))
            elif flat:
                n1 = none(n_slices)
                n2 = _rows(sin3a * sin3b[jj + 1], cos3a * sin3b[jj + 1], cos3b[jj + 1])
            else:
                n1 = n2 = none(n_slices)
            v1, v2 = (high, low) if outside else (low, high)
            tex = None
            if textured:
                j1, j2 = (jj + 1, jj) if outside else (jj, jj + 1)
                tex = _interleave(ring_tex(j1), ring_tex(j2))
            prims.append(_prim(GL_QUAD_STRIP, _interleave(v1, v2), _interleave(n1, n2), tex=tex))
    elif style == GLU_POINT:
        verts = np.stack([ring(jj)[:slices] for jj in range(stacks + 1)])  # (stacks+1, slices, 3)
        n = None
        if smooth or flat:  # cache2 even for GLU_FLAT
            n = np.stack([_rows(sin2a[:slices] * sin2b[jj], cos2a[:slices] * sin2b[jj],
                                cos2b[jj]) for jj in range(stacks + 1)]).reshape(-1, 3)
        tex = None
        if textured:
            tex = np.concatenate([ring_tex(jj)[:slices] for jj in range(stacks + 1)])
        prims.append(_prim(GL_POINTS, verts.reshape(-1, 3), n, tex=tex))
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        # libGLU draws GLU_SILHOUETTE spheres exactly like GLU_LINE
        for jj in range(1, stacks):
            n = None
            if flat:
                n = _rows(sin3a * sin2b[jj], cos3a * sin2b[jj], cos2b[jj])
            elif smooth:
                n = _rows(sin2a[:n_slices] * sin2b[jj], cos2a[:n_slices] * sin2b[jj], cos2b[jj])
            prims.append(_prim(GL_LINE_STRIP, ring(jj), n, tex=ring_tex(jj)))
        for ii in range(slices):
            n = None
            if flat:
                n = _rows(sin2a[ii] * sin3b, cos2a[ii] * sin3b, cos3b)
            elif smooth:
                n = _rows(sin2a[ii] * sin2b, cos2a[ii] * sin2b, cos2b)
            verts = _rows(sin1a[ii] * sin1b, cos1a[ii] * sin1b, cos1b)
            tex = _st(tex_s[ii], tex_t) if textured else None
            prims.append(_prim(GL_LINE_STRIP, verts, n, tex=tex))
    return prims


# --------------------------------------------------------------------------- GLU API


def _gl() -> ModuleType:
    from softgl import GL

    return GL


def _quadric(quad, name: str, codes: str = "", args: tuple = ()):
    """The quadric and arguments of a glu* quadric call, checked as PyOpenGL's ctypes checks
    them (ArgumentError for a wrong type). A quadric that is not one (None: libGLU through
    PyOpenGL dereferences NULL and crashes) is a TypeError, one line."""
    if not isinstance(quad, GLUquadric):
        raise TypeError(f"{name}: quad must be a quadric from gluNewQuadric(), got {type(quad).__name__}")
    return c_arguments("p" + codes, (quad, *args))[1:]


def _draw(quad: GLUquadric, prims: Optional[list[Primitive]], gl: Optional[ModuleType]) -> None:
    if prims is None:
        _error(quad, GLU_INVALID_VALUE)
        return
    emit(gl or _gl(), prims)


def gluNewQuadric() -> GLUQuadric:
    """A new quadric: GLU_SMOOTH normals, GLU_FILL, GLU_OUTSIDE, no texture coordinates."""
    return GLUQuadric()


def gluDeleteQuadric(quad: GLUquadric) -> None:
    """Free a quadric (nothing to free in Python; kept for the API)."""


def gluQuadricNormals(quad: GLUquadric, normal: int) -> None:
    """GLU_NONE, GLU_FLAT or GLU_SMOOTH; any other value reports GLU_INVALID_ENUM."""
    normal, = _quadric(quad, "gluQuadricNormals", "e", (normal,))
    if int(normal) not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        _error(quad, GLU_INVALID_ENUM)
        return
    quad.normals = int(normal)


def gluQuadricDrawStyle(quad: GLUquadric, draw: int) -> None:
    """GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT; else GLU_INVALID_ENUM."""
    draw, = _quadric(quad, "gluQuadricDrawStyle", "e", (draw,))
    if int(draw) not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        _error(quad, GLU_INVALID_ENUM)
        return
    quad.drawStyle = int(draw)


def gluQuadricOrientation(quad: GLUquadric, orientation: int) -> None:
    """GLU_OUTSIDE or GLU_INSIDE; else GLU_INVALID_ENUM."""
    orientation, = _quadric(quad, "gluQuadricOrientation", "e", (orientation,))
    if int(orientation) not in (GLU_OUTSIDE, GLU_INSIDE):
        _error(quad, GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricTexture(quad: GLUquadric, texture: bool) -> None:
    """Request texture coordinates. softgl has no texturing, so on softgl.GL no glTexCoord is
    issued, but the flag still changes the geometry as in libGLU (a textured filled sphere has
    no pole fans)."""
    quad.textureCoords = bool(texture)


def gluQuadricCallback(quadric: GLUquadric, which: int = GLU_ERROR,
                       function: Optional[Callable[[int], object]] = None) -> None:
    """Set the GLU_ERROR callback, called with GLU_INVALID_ENUM / GLU_INVALID_VALUE."""
    if int(which) != GLU_ERROR:
        _error(quadric, GLU_INVALID_ENUM)
        return
    quadric.errorCallback = function


def gluSphere(quad: GLUquadric, radius: float, slices: int, stacks: int,
              _gl_module: Optional[ModuleType] = None) -> None:
    """Draw a sphere of ``radius`` about the origin (poles on the z axis), as libGLU."""
    radius, slices, stacks = _quadric(quad, "gluSphere", "dii", (radius, slices, stacks))
    _draw(quad, sphere_primitives(quad, radius, slices, stacks), _gl_module)


def gluCylinder(quad: GLUquadric, base: float, top: float, height: float, slices: int,
                stacks: int, _gl_module: Optional[ModuleType] = None) -> None:
    """Draw a cylinder (or cone) along +z from z = 0 (radius ``base``) to z = ``height``
    (radius ``top``), without end caps, as libGLU."""
    base, top, height, slices, stacks = _quadric(quad, "gluCylinder", "dddii", (base, top, height, slices, stacks))
    _draw(quad, cylinder_primitives(quad, base, top, height, slices, stacks), _gl_module)


def gluDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int,
            _gl_module: Optional[ModuleType] = None) -> None:
    """Draw a disk (annulus) in z = 0, as libGLU (gluPartialDisk from 0 sweeping 360)."""
    _quadric(quad, "gluDisk")
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0, _gl_module)


def gluPartialDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int,
                   start: float, sweep: float, _gl_module: Optional[ModuleType] = None) -> None:
    """Draw a disk sector in z = 0 from ``start`` degrees (measured from +y towards +x)
    sweeping ``sweep`` degrees, as libGLU."""
    inner, outer, slices, loops, start, sweep = _quadric(quad, "gluPartialDisk", "ddiidd",
                                                         (inner, outer, slices, loops, start, sweep))
    _draw(quad, partial_disk_primitives(quad, inner, outer, slices, loops, start, sweep), _gl_module)
