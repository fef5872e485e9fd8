"""softgl.GLU: PyOpenGL's ``OpenGL.GLU`` namespace over softgl.

The matrix helpers are defined here; quadrics (gluNewQuadric ... gluSphere, vertex for
vertex as Mesa's libGLU) live in :mod:`softgl.glu.quadrics`; the GLU commands softgl
lacks (tessellators, NURBS, gluProject & co., mipmaps) exist and raise
``softgl.GL.NullFunctionError`` naming the call (:mod:`softgl.glu`).

Each function computes its matrix exactly as Mesa's libGLU (SGI GLU,
``src/libutil/project.c``) does -- including which parts are done in single
precision -- and then hands it to :mod:`softgl.GL` through the same GL call
libGLU uses (``glMultMatrixd``, ``glMultMatrixf`` + ``glTranslated``,
``glOrtho``), so the current matrix ends up bit-compatible with Mesa's.

Matrices are column-major (4, 4) arrays indexed ``m[column, row]``, as GL's
``m[16]`` memory layout; they act on eye/clip-space column vectors.
"""
from __future__ import annotations

import math
from typing import Optional

import numpy as np

from .compat.convert import c_arguments

__all__ = [
    "gluPerspective",
    "gluLookAt",
    "gluOrtho2D",
    "gluErrorString",
    "GLU_FALSE",
    "GLU_TRUE",
    "GLU_VERSION",
    "GLU_EXTENSIONS",
    "GLU_INVALID_ENUM",
    "GLU_INVALID_VALUE",
    "GLU_OUT_OF_MEMORY",
    "GLU_INCOMPATIBLE_GL_VERSION",
    "GLU_INVALID_OPERATION",
]

# Values as in OpenGL.GLU / <GL/glu.h>.
GLU_FALSE = 0
GLU_TRUE = 1
GLU_VERSION = 100800
GLU_EXTENSIONS = 100801
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902
GLU_INCOMPATIBLE_GL_VERSION = 100903
GLU_INVALID_OPERATION = 100904

# libGLU's own constant (project.c); deliberately not math.pi's spelling so the
# provenance is clear -- both are the same double.
_GLU_PI = 3.14159265358979323846


def _gl():  # imported lazily so `import softgl.GLU` never depends on import order
    from softgl import GL

    return GL


# --------------------------------------------------------------------------- matrices


def perspective_matrix(fovy: float, aspect: float, zNear: float, zFar: float) -> Optional[np.ndarray]:
    """The matrix gluPerspective multiplies onto the current matrix.

    Returns a float64 (4, 4) column-major array ``m[col, row]`` (eye -> clip), or
    None when libGLU returns without doing anything (zFar == zNear,
    sin(fovy/2) == 0, or aspect == 0).
    """
    # libGLU project.c: computed in double, cot(fovy/2) from cos/sin, then glMultMatrixd.
    # As C's double arithmetic: an infinite fovy gives sin = NaN and a NaN matrix (libGLU
    # multiplies it on), never Python's "math domain error"; arguments as ctypes takes them.
    fovy, aspect, zNear, zFar = (np.float64(v) for v in c_arguments("dddd", (fovy, aspect, zNear, zFar)))
    with np.errstate(all="ignore"):
        radians = fovy / 2 * _GLU_PI / 180
        delta_z = zFar - zNear
        sine = np.sin(radians)
        if delta_z == 0 or sine == 0 or aspect == 0:
            return None
        cotangent = np.cos(radians) / sine
        m = np.eye(4, dtype=np.float64)
        m[0, 0] = cotangent / aspect
        m[1, 1] = cotangent
        m[2, 2] = -(zFar + zNear) / delta_z
        m[2, 3] = -1.0
        m[3, 2] = -2 * zNear * zFar / delta_z
        m[3, 3] = 0.0
    return m


def _normalize_f32(v: tuple) -> tuple:
    """libGLU's normalize(float v[3]) on three np.float32 scalars: float32 sum of squares, sqrt
    in double rounded back to float, float32 division; a zero vector is left unchanged."""
    s = np.float32(v[0] * v[0]) + np.float32(v[1] * v[1])
    s = np.float32(s + np.float32(v[2] * v[2]))
    r = np.float32(math.sqrt(float(s)))
    if r == 0.0:
        return v
    with np.errstate(all="ignore"):   # an infinite eye gives NaN, as in C
        return v[0] / r, v[1] / r, v[2] / r


def _cross_f32(a: tuple, b: tuple) -> tuple:
    """Float32 cross product a x b of np.float32 scalar triples, rounded as C float arithmetic."""
    return (np.float32(a[1] * b[2]) - np.float32(a[2] * b[1]),
            np.float32(a[2] * b[0]) - np.float32(a[0] * b[2]),
            np.float32(a[0] * b[1]) - np.float32(a[1] * b[0]))


def lookat_rotation(
    eyeX: float, eyeY: float, eyeZ: float,
    centerX: float, centerY: float, centerZ: float,
    upX: float, upY: float, upZ: float,
) -> np.ndarray:
    """The rotation part of gluLookAt (before its ``glTranslated(-eye)``).

    Returns a float32 (4, 4) column-major array ``m[col, row]`` (world -> eye
    rotation): rows of the 3x3 block are side, up, -forward.
    """
    # libGLU project.c does the whole basis in float: forward = normalize(center - eye),
    # side = normalize(forward x up), up' = side x forward (not renormalised). Scalars, not
    # small arrays: the same float32 operations at a tenth of the cost.
    f32 = np.float32
    forward = (f32(float(centerX) - float(eyeX)), f32(float(centerY) - float(eyeY)),
               f32(float(centerZ) - float(eyeZ)))
    up = (f32(upX), f32(upY), f32(upZ))
    forward = _normalize_f32(forward)
    side = _normalize_f32(_cross_f32(forward, up))
    up = _cross_f32(side, forward)
    m = np.eye(4, dtype=np.float32)
    m[:3, 0] = side
    m[:3, 1] = up
    m[:3, 2] = (-forward[0], -forward[1], -forward[2])
    return m


def lookat_matrix(
    eyeX: float, eyeY: float, eyeZ: float,
    centerX: float, centerY: float, centerZ: float,
    upX: float, upY: float, upZ: float,
) -> np.ndarray:
    """The full matrix gluLookAt multiplies on: ``R @ T(-eye)``, float64 (4, 4)
    column-major ``m[col, row]`` (world -> eye), for tests and tools."""
    r = lookat_rotation(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ).astype(np.float64)
    t = np.eye(4)
    t[3, :3] = (-float(eyeX), -float(eyeY), -float(eyeZ))
    # column-major storage: (A B) stored = B_stored @ A_stored
    return t @ r


# --------------------------------------------------------------------------- GLU API


def gluPerspective(fovy: float, aspect: float, zNear: float, zFar: float) -> None:
    """Multiply the current matrix by a perspective projection (PyOpenGL signature).

    fovy: full vertical field of view in degrees; aspect = width / height.
    Degenerate arguments do nothing, as in libGLU (no GL error).
    """
    m = perspective_matrix(fovy, aspect, zNear, zFar)
    if m is None:
        return
    _gl().glMultMatrixd(m)


def gluLookAt(
    eyeX: float, eyeY: float, eyeZ: float,
    centerX: float, centerY: float, centerZ: float,
    upX: float, upY: float, upZ: float,
) -> None:
    """Multiply the current matrix by a viewing transform (PyOpenGL signature):
    the eye at ``eye`` looking at ``center`` with ``up`` pointing up."""
    gl = _gl()
    # libGLU: glMultMatrixf of the float basis, then glTranslated(-eye) in double.
    gl.glMultMatrixf(lookat_rotation(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ))
    gl.glTranslated(-float(eyeX), -float(eyeY), -float(eyeZ))


def gluOrtho2D(left: float, right: float, bottom: float, top: float) -> None:
    """Multiply the current matrix by a 2D orthographic projection: libGLU's
    ``glOrtho(left, right, bottom, top, -1, 1)``."""
    _gl().glOrtho(left, right, bottom, top, -1.0, 1.0)


# libGLU error.c strings (checked against the installed libGLU.so.1 through PyOpenGL).
_ERROR_STRINGS: dict[int, bytes] = {
    0: b"no error",
    0x0500: b"invalid enumerant",
    0x0501: b"invalid value",
    0x0502: b"invalid operation",
    0x0503: b"stack overflow",
    0x0504: b"stack underflow",
    0x0505: b"out of memory",
    0x0506: b"invalid framebuffer operation",
    0x8031: b"table too large",
    GLU_INVALID_ENUM: b"invalid enumerant",
    GLU_INVALID_VALUE: b"invalid value",
    GLU_OUT_OF_MEMORY: b"out of memory",
    GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    GLU_INVALID_OPERATION: b"invalid operation",
    100151: b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    100152: b"gluTessBeginContour() must precede a gluTessEndContour()",
    100153: b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    100154: b"gluTessEndContour() must follow a gluTessBeginContour()",
    100155: b"a coordinate is too large",
    100156: b"need combine callback",
    100251: b"spline order un-supported",
    100252: b"too few knots",
    100253: b"valid knot range is empty",
    100254: b"decreasing knot sequence knot",
    100255: b"knot multiplicity greater than order of spline",
    100256: b"gluEndCurve() must follow gluBeginCurve()",
    100257: b"gluBeginCurve() must precede gluEndCurve()",
    100258: b"missing or extra geometric data",
    100259: b"can't draw piecewise linear trimming curves",
    100260: b"missing or extra domain data",
    100261: b"missing or extra domain data",
    100262: b"gluEndTrim() must precede gluEndSurface()",
    100263: b"gluBeginSurface() must precede gluEndSurface()",
    100264: b"curve of improper type passed as trim curve",
    100265: b"gluBeginSurface() must precede gluBeginTrim()",
    100266: b"gluEndTrim() must follow gluBeginTrim()",
    100267: b"gluBeginTrim() must precede gluEndTrim()",
    100268: b"invalid or missing trim curve",
    100269: b"gluBeginTrim() must precede gluPwlCurve()",
    100270: b"piecewise linear trimming curve referenced twice",
    100271: b"piecewise linear trimming curve and nurbs curve mixed",
    100272: b"improper usage of trim data type",
    100273: b"nurbs curve referenced twice",
    100274: b"nurbs curve and piecewise linear trimming curve mixed",
    100275: b"nurbs surface referenced twice",
    100276: b"invalid property",
    100277: b"gluEndSurface() must follow gluBeginSurface()",
    100278: b"intersecting or misoriented trim curves",
    100279: b"intersecting trim curves",
    100280: b"UNUSED",
    100281: b"unconnected trim curves",
    100282: b"unknown knot error",
    100283: b"negative vertex count encountered",
    100284: b"negative byte-stride encounteed",  # sic, libGLU's spelling
    100285: b"unknown type descriptor",
    100286: b"null control point reference",
    100287: b"duplicate point on piecewise linear trimming curve",
}


def gluErrorString(error: int) -> Optional[bytes]:
    """The libGLU message for a GL or GLU error code, as bytes (PyOpenGL returns
    ``c_char_p`` results as bytes); None for an unknown code (libGLU's NULL)."""
    return _ERROR_STRINGS.get(int(error))


# --------------------------------------------------------------------------- the rest of GLU
# Quadrics (implemented), gluGetString / gluCheckExtension, and the commands softgl lacks
# (tessellators, NURBS, gluProject & co., mipmaps: they raise NullFunctionError naming the
# call), so that `from softgl.GLU import *` gives the names `from OpenGL.GLU import *` gives.

import ctypes  # noqa: E402  (PyOpenGL's GLU star import exports the ctypes module too)
from ctypes import ArgumentError  # noqa: E402

from .compat.errors import Error, GLError  # noqa: E402
from .glu import glunurbs, glustruct, platform, projection, quadrics, tess  # noqa: E402
from .glu.glunurbs import *  # noqa: E402,F401,F403
from .glu.projection import *  # noqa: E402,F401,F403
from .glu.quadrics import (  # noqa: E402,F401
    GLU_ERROR, GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT,
    GLU_SILHOUETTE, GLU_SMOOTH, GLUQuadric, GLUquadric, GLUquadricObj, gluCylinder,
    gluDeleteQuadric, gluDisk, gluNewQuadric, gluPartialDisk, gluQuadricCallback,
    gluQuadricDrawStyle, gluQuadricNormals, gluQuadricOrientation, gluQuadricTexture, gluSphere,
)
from .glu.strings import gluCheckExtension, gluGetString  # noqa: E402,F401
from .glu.tess import *  # noqa: E402,F401,F403
from .glut.state import GLUTError  # noqa: E402


class GLUError(Error):
    """A GLU error (PyOpenGL's ``OpenGL.error.GLUError``)."""


GLUerror = GLUError
GLUTerror = GLUTError
GLerror = GLError

# ctypes types PyOpenGL's GLU namespace exports (its GLsizei is unsigned, unlike OpenGL.GL's).
GLvoid = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLint = ctypes.c_int
GLsizei = ctypes.c_uint
GLubyte = ctypes.c_ubyte
GLfloat = ctypes.c_float
GLdouble = ctypes.c_double

# <GL/glu.h> constants besides the quadric ones above, with OpenGL.GLU's values.
_GLU_CONSTANTS: dict[str, int] = {
    "GLU_VERSION_1_1": 1, "GLU_VERSION_1_2": 1, "GLU_VERSION_1_3": 1,
    "GLU_TESS_BEGIN": 100100, "GLU_BEGIN": 100100, "GLU_TESS_VERTEX": 100101,
    "GLU_VERTEX": 100101, "GLU_TESS_END": 100102, "GLU_END": 100102,
    "GLU_TESS_ERROR": 100103, "GLU_TESS_EDGE_FLAG": 100104, "GLU_EDGE_FLAG": 100104,
    "GLU_TESS_COMBINE": 100105, "GLU_TESS_BEGIN_DATA": 100106, "GLU_TESS_VERTEX_DATA": 100107,
    "GLU_TESS_END_DATA": 100108, "GLU_TESS_ERROR_DATA": 100109,
    "GLU_TESS_EDGE_FLAG_DATA": 100110, "GLU_TESS_COMBINE_DATA": 100111,
    "GLU_CW": 100120, "GLU_CCW": 100121, "GLU_INTERIOR": 100122, "GLU_EXTERIOR": 100123,
    "GLU_UNKNOWN": 100124,
    "GLU_TESS_WINDING_RULE": 100140, "GLU_TESS_BOUNDARY_ONLY": 100141,
    "GLU_TESS_TOLERANCE": 100142,
    "GLU_TESS_ERROR1": 100151, "GLU_TESS_ERROR2": 100152, "GLU_TESS_ERROR3": 100153,
    "GLU_TESS_ERROR4": 100154, "GLU_TESS_ERROR5": 100155, "GLU_TESS_ERROR6": 100156,
    "GLU_TESS_ERROR7": 100157, "GLU_TESS_ERROR8": 100158,
    "GLU_TESS_MISSING_BEGIN_POLYGON": 100151, "GLU_TESS_MISSING_BEGIN_CONTOUR": 100152,
    "GLU_TESS_MISSING_END_POLYGON": 100153, "GLU_TESS_MISSING_END_CONTOUR": 100154,
    "GLU_TESS_COORD_TOO_LARGE": 100155, "GLU_TESS_NEED_COMBINE_CALLBACK": 100156,
    "GLU_TESS_WINDING_ODD": 100130, "GLU_TESS_WINDING_NONZERO": 100131,
    "GLU_TESS_WINDING_POSITIVE": 100132, "GLU_TESS_WINDING_NEGATIVE": 100133,
    "GLU_TESS_WINDING_ABS_GEQ_TWO": 100134,
    "GLU_AUTO_LOAD_MATRIX": 100200, "GLU_CULLING": 100201, "GLU_SAMPLING_TOLERANCE": 100203,
    "GLU_DISPLAY_MODE": 100204, "GLU_PARAMETRIC_TOLERANCE": 100202,
    "GLU_SAMPLING_METHOD": 100205, "GLU_U_STEP": 100206, "GLU_V_STEP": 100207,
    "GLU_NURBS_MODE": 100160, "GLU_NURBS_MODE_EXT": 100160,
    "GLU_NURBS_TESSELLATOR": 100161, "GLU_NURBS_TESSELLATOR_EXT": 100161,
    "GLU_NURBS_RENDERER": 100162, "GLU_NURBS_RENDERER_EXT": 100162,
    "GLU_OBJECT_PARAMETRIC_ERROR": 100208, "GLU_OBJECT_PARAMETRIC_ERROR_EXT": 100208,
    "GLU_OBJECT_PATH_LENGTH": 100209, "GLU_OBJECT_PATH_LENGTH_EXT": 100209,
    "GLU_PATH_LENGTH": 100215, "GLU_PARAMETRIC_ERROR": 100216, "GLU_DOMAIN_DISTANCE": 100217,
    "GLU_MAP1_TRIM_2": 100210, "GLU_MAP1_TRIM_3": 100211,
    "GLU_OUTLINE_POLYGON": 100240, "GLU_OUTLINE_PATCH": 100241,
    "GLU_NURBS_ERROR": 100103,
    "GLU_NURBS_BEGIN": 100164, "GLU_NURBS_BEGIN_EXT": 100164,
    "GLU_NURBS_VERTEX": 100165, "GLU_NURBS_VERTEX_EXT": 100165,
    "GLU_NURBS_NORMAL": 100166, "GLU_NURBS_NORMAL_EXT": 100166,
    "GLU_NURBS_COLOR": 100167, "GLU_NURBS_COLOR_EXT": 100167,
    "GLU_NURBS_TEXTURE_COORD": 100168, "GLU_NURBS_TEX_COORD_EXT": 100168,
    "GLU_NURBS_END": 100169, "GLU_NURBS_END_EXT": 100169,
    "GLU_NURBS_BEGIN_DATA": 100170, "GLU_NURBS_BEGIN_DATA_EXT": 100170,
    "GLU_NURBS_VERTEX_DATA": 100171, "GLU_NURBS_VERTEX_DATA_EXT": 100171,
    "GLU_NURBS_NORMAL_DATA": 100172, "GLU_NURBS_NORMAL_DATA_EXT": 100172,
    "GLU_NURBS_COLOR_DATA": 100173, "GLU_NURBS_COLOR_DATA_EXT": 100173,
    "GLU_NURBS_TEXTURE_COORD_DATA": 100174, "GLU_NURBS_TEX_COORD_DATA_EXT": 100174,
    "GLU_NURBS_END_DATA": 100175, "GLU_NURBS_END_DATA_EXT": 100175,
    "GLU_TESS_MAX_COORD": 1e150,
}
_GLU_CONSTANTS.update({f"GLU_NURBS_ERROR{k}": 100250 + k for k in range(1, 38)})
globals().update(_GLU_CONSTANTS)

__all__ += [
    *_GLU_CONSTANTS,
    *quadrics.__all__[quadrics.__all__.index("gluNewQuadric"):],
    "GLUQuadric", "GLUquadric", "GLUquadricObj",
    *tess.__all__, *glunurbs.__all__, *projection.__all__,
    "gluGetString", "gluCheckExtension",
    "ctypes", "ArgumentError", "Error", "GLError", "GLerror", "GLUError", "GLUerror",
    "GLUTError", "GLUTerror",
    "GLvoid", "GLboolean", "GLenum", "GLint", "GLsizei", "GLubyte", "GLfloat", "GLdouble",
    "glunurbs", "glustruct", "platform", "projection", "quadrics", "tess",
]
__all__ = list(dict.fromkeys(__all__))
