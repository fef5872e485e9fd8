"""Argument conversion as PyOpenGL does it: vectors may be lists, tuples, numpy arrays or ctypes
arrays; integer colour and normal components are mapped to floats by GL 2.1 table 2.9."""
from __future__ import annotations

import ctypes

import numpy as np



def vector(values, count: int | None = None) -> np.ndarray:
    """A flat float64 array of the first `count` values (all when None); scalars allowed.
    Elements are numbers as ctypes takes them for PyOpenGL's arrays: a string or None is a
    TypeError ("must be real number, not str"), never read as the number it spells."""
    try:
        arr = np.asarray(values)
        if arr.dtype.kind == "O":
            arr = np.array([ctypes.c_double(v).value for v in arr.ravel()])
        elif arr.dtype.kind not in "biuf":
            raise TypeError(f"must be real number, not {type(arr.ravel()[0].item()).__name__}"
                            if arr.size else "must be real number")
        arr = arr.astype(np.float64).ravel()
    except ValueError:
        raise TypeError(f"expected a sequence of numbers, got {type(values).__name__}") from None
    if count is not None:
        if arr.size < count:
            raise TypeError(f"expected at least {count} values, got {arr.size}")
        arr = arr[:count]
    return arr


def exactly(values, count: int) -> np.ndarray:
    """A fixed-size vector argument (glColor3fv's, glLoadMatrixf's): exactly `count` values,
    else ValueError, as PyOpenGL's wrappers check."""
    arr = vector(values)
    if arr.size != count:
        raise ValueError(f"expected {count} values, got {arr.size}")
    return arr


def padded(values, count: int) -> np.ndarray:
    """The first `count` values, a short sequence completed with zeros. C GL reads `count`
    values whatever PyOpenGL's glLight*v / glLightModel*v / glMaterial*v were given; with
    PyOpenGL + Mesa the missing ones read as 0 in practice (a 3-element GL_POSITION is
    directional, w = 0), measured in tests/compat/test_short_vectors.py (docs/CONFORMANCE.md)."""
    arr = vector(values)
    if arr.size < count:
        arr = np.concatenate([arr, np.zeros(count - arr.size)])
    return arr[:count]


def scalar(value) -> float:
    arr = vector(value)
    if arr.size < 1:
        raise TypeError("expected a number")
    return float(arr[0])


# Table 2.9: component conversion of integer types to floats (GL 2.1).
def unsigned_to_float(values, bits: int):
    scale = 1.0 / ((1 << bits) - 1)
    return tuple(float(v) * scale for v in values)


def signed_to_float(values, bits: int):
    scale = 1.0 / ((1 << bits) - 1)
    return tuple((2.0 * float(v) + 1.0) * scale for v in values)


def float_to_int_color(values, stored_as_float: bool = True) -> np.ndarray:
    """Section 6.1.2: a colour, normal or depth value c read as an integer maps [-1, 1]
    linearly onto the int32 range. Computed as Mesa does, trunc(c (2^31 - 1)), which is within
    one unit of the spec's ((2^32 - 1) c - 1) / 2 and gives 2^31 - 1 for 1. GL keeps most such
    state as GLfloat (the clear depth as GLclampd: stored_as_float=False)."""
    c = np.asarray(values, dtype=np.float64)
    if stored_as_float:
        c = c.astype(np.float32).astype(np.float64)
    i = np.trunc(np.clip(c, -1.0, 1.0) * 2147483647.0)
    return i.astype(np.int32)


def float_to_int(values) -> np.ndarray:
    """Section 6.1.2: any other float read as an integer is rounded to the nearest one (halves
    away from zero, as Mesa's IROUND)."""
    arr = np.asarray(values, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        rounded = np.where(arr >= 0.0, np.floor(arr + 0.5), np.ceil(arr - 0.5))
    return np.clip(np.nan_to_num(rounded), -2147483648, 2147483647).astype(np.int32)


# --- scalar arguments as ctypes converts them ------------------------------------------------
#
# PyOpenGL hands each scalar argument to ctypes with the C type of the GL prototype, so a
# program's arguments reach GL as ctypes makes them: a GLfloat rounds to float32 (1e39 is inf),
# integers wrap to their width (glEnable(2**32 + GL_LIGHTING) is glEnable(GL_LIGHTING)), and a
# value ctypes cannot convert (None, a string, a float for an integer) raises
# ctypes.ArgumentError before GL sees the call. softgl converts the same way, once, in the
# command wrapper (core.command) and the immediate-mode functions.

# One letter per GL type of a prototype's parameters: e GLenum / GLbitfield, u GLuint,
# i GLint, z GLsizei (signed: -1 is an error GL can see), b GLboolean, c GLbyte, C GLubyte,
# s GLshort, S GLushort, f GLfloat / GLclampf, d GLdouble / GLclampd, p a pointer (converted by
# the command itself, or a size PyOpenGL's own Python code reads before ctypes: glReadPixels'
# width and height, glFeedbackBuffer's size).
_CTYPES = {"e": ctypes.c_uint, "u": ctypes.c_uint, "i": ctypes.c_int, "z": ctypes.c_int, "b": ctypes.c_ubyte,
           "c": ctypes.c_byte, "C": ctypes.c_ubyte, "s": ctypes.c_short, "S": ctypes.c_ushort,
           "f": ctypes.c_float, "d": ctypes.c_double}
# GL type suffixes of command names (glColor3ub) -> parameter letters.
SUFFIX_TYPES = {"b": "c", "s": "s", "i": "i", "f": "f", "d": "d", "ub": "C", "us": "S", "ui": "u"}

PARAMETERS: dict[str, str] = {
    "glArrayElement": "i", "glBegin": "e", "glBitmap": "zzffffp", "glCallList": "u", "glClear": "e",
    "glClearColor": "ffff", "glClearDepth": "d", "glClearDepthf": "f", "glClearStencil": "i",
    "glColorMask": "bbbb", "glColorMaterial": "ee", "glColorPointer": "iezp", "glCullFace": "e",
    "glDeleteLists": "uz", "glDepthFunc": "e", "glDepthMask": "b", "glDepthRange": "dd",
    "glDisable": "e", "glDisableClientState": "e", "glDrawArrays": "eiz", "glDrawBuffer": "e",
    "glDrawElements": "ezep", "glEdgeFlag": "b", "glEnable": "e", "glEnableClientState": "e",
    "glFeedbackBuffer": "pep", "glFrontFace": "e", "glFrustum": "dddddd", "glGenLists": "z",
    "glGetBooleanv": "ep", "glGetDoublev": "ep", "glGetFloatv": "ep", "glGetIntegerv": "ep",
    "glGetLightfv": "eep", "glGetLightiv": "eep", "glGetMaterialfv": "eep", "glGetMaterialiv": "eep",
    "glGetPointerv": "ep", "glGetString": "e", "glHint": "ee", "glInterleavedArrays": "ezp",
    "glIsEnabled": "e", "glIsList": "u", "glLightModelf": "ef", "glLightModelfv": "ep",
    "glLightModeli": "ei", "glLightModeliv": "ep", "glLightf": "eef", "glLightfv": "eep",
    "glLighti": "eei", "glLightiv": "eep", "glLineWidth": "f", "glListBase": "u",
    "glMaterialf": "eef", "glMaterialfv": "eep", "glMateriali": "eei", "glMaterialiv": "eep",
    "glMatrixMode": "e", "glNewList": "ue", "glNormalPointer": "ezp", "glOrtho": "dddddd",
    "glPassThrough": "f", "glPixelStoref": "ef", "glPixelStorei": "ei", "glPointSize": "f",
    "glPolygonMode": "ee", "glPushAttrib": "e", "glPushClientAttrib": "e", "glReadBuffer": "e",
    "glReadPixels": "iippeep", "glRenderMode": "e", "glRotated": "dddd", "glRotatef": "ffff",
    "glScaled": "ddd", "glScalef": "fff", "glShadeModel": "e", "glTexCoordPointer": "iezp",
    "glTranslated": "ddd", "glTranslatef": "fff", "glVertexPointer": "iezp", "glViewport": "iizz",
    **{f"glRasterPos{n}{t}": SUFFIX_TYPES[t] * n for n in (2, 3, 4) for t in "dfis"},
    **{f"glWindowPos{n}{t}": SUFFIX_TYPES[t] * n for n in (2, 3) for t in "dfis"},
    **{f"glVertex{n}{t}": SUFFIX_TYPES[t] * n for n in (2, 3, 4) for t in "dfis"},
    **{f"glRect{t}": SUFFIX_TYPES[t] * 4 for t in "dfis"},
    **{f"glNormal3{t}": SUFFIX_TYPES[t] * 3 for t in "bdfis"},
    **{f"glColor{n}{t}": SUFFIX_TYPES[t] * n for n in (3, 4) for t in SUFFIX_TYPES},
}
"""The scalar parameters of each command softgl implements, from the GL 2.1 prototypes
(tests/compat/test_convert.py checks each against PyOpenGL's ctypes argument types)."""


def c_value(code: str, value, position: int):
    """`value` as ctypes passes it for a parameter of type `code` (1-based `position`), or
    ctypes.ArgumentError as PyOpenGL raises it."""
    try:
        return _CTYPES[code](value).value
    except TypeError:
        raise ctypes.ArgumentError(f"argument {position}: TypeError: wrong type") from None


def c_array(values, dtype):
    """A Python sequence (nested ones too) as PyOpenGL converts it for a pointer argument of
    `dtype`: a ctypes array built element by element, so each element follows ctypes' rules
    (integers wrap, a float for an integer type or a string is a TypeError)."""
    flat = np.asarray(values, dtype=object).ravel().tolist()
    return (np.ctypeslib.as_ctypes_type(np.dtype(dtype)) * len(flat))(*flat)


def real(value, position: int) -> float:
    """A GLfloat / GLdouble argument kept in double precision (vertex coordinates): what ctypes
    accepts for it, else ctypes.ArgumentError."""
    return value if type(value) is float else c_value("d", value, position)


def reals(values) -> tuple:
    """GLfloat / GLdouble arguments kept in double precision (colours, normals, vertices: the
    hot immediate-mode calls): Python floats as they are, anything else through real."""
    values = tuple(values)
    for v in values:
        if type(v) is not float:
            return tuple(real(v, i + 1) for i, v in enumerate(values))
    return values


def c_arguments(codes: str, args: tuple) -> tuple:
    """Each scalar argument converted by c_value; pointers and arguments past the prototype as given."""
    return tuple(value if i >= len(codes) or codes[i] == "p" else c_value(codes[i], value, i + 1)
                 for i, value in enumerate(args))
