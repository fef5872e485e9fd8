"""The functions PyOpenGL writes in Python on top of the C API (OpenGL/GL/exceptional.py,
images.py, the VERSION modules), re-implemented over softgl's commands with PyOpenGL's
argument forms: glMaterial, glColor, glVertex, the typed glReadPixels*, glInitGl*VERSION.
(glRasterPos is in gl_pixels, glCallLists in gl_lists, the typed gl*Pointer* in gl_vertex.)"""
from __future__ import annotations

import numpy as np

from .._gl_names import COMMANDS
from . import gl_lighting, gl_raster, gl_vertex
from .convert import vector
from .enums import CONSTANTS as C


def glMaterial(face, pname, *args):
    """glMaterial(face, pname, value): GL 2.1 section 2.14.2. One value sequence calls
    glMaterialfv, scalars call glMaterialf (PyOpenGL's OpenGL.GL.exceptional.glMaterial)."""
    if len(args) == 1:
        if args[0] is None:
            raise ValueError(f"Null value in glMaterial: {args}")
        return gl_lighting.glMaterialfv(face, pname, args[0])
    return gl_lighting.glMaterialf(face, pname, *args)


def glColor(*args):
    """glColor(r, g, b[, a]) or glColor(sequence): GL 2.1 section 2.7. Three or four numbers
    call glColor3d / glColor4d, one sequence of 3 or 4 glColor3fv / glColor4fv, as PyOpenGL."""
    if len(args) == 1:
        values = vector(args[0])
        if values.size not in (3, 4):
            raise ValueError(f"glColor: a sequence of 3 or 4 components, got {values.size}")
        # PyOpenGL passes the sequence as GLfloats.
        return gl_vertex._generated[f"glColor{values.size}fv"](values.astype(np.float32))
    if len(args) not in (3, 4):
        raise ValueError(f"Don't know how to handle arguments: {args}")
    return gl_vertex._generated[f"glColor{len(args)}d"](*args)


def glVertex(*args):
    """glVertex(x, y[, z[, w]]) or glVertex(sequence): GL 2.1 section 2.7, glVertex2d/3d/4d
    by the number of coordinates (PyOpenGL's OpenGL.GL.exceptional.glVertex)."""
    if len(args) == 1:
        args = tuple(args[0])
    if len(args) not in (2, 3, 4):
        raise TypeError(f"glVertex takes 2 to 4 coordinates, got {len(args)}")
    if any(a is None for a in args):
        raise TypeError("glVertex: coordinates must be numbers, got None")
    return gl_vertex._generated[f"glVertex{len(args)}d"](*args)


_READ_SUFFIXES = {"b": "GL_BYTE", "d": "GL_DOUBLE", "f": "GL_FLOAT", "i": "GL_INT", "s": "GL_SHORT",
                  "ub": "GL_UNSIGNED_BYTE", "ui": "GL_UNSIGNED_INT", "us": "GL_UNSIGNED_SHORT"}


_TYPES = {C[name] for name in _READ_SUFFIXES.values()}


def _typed_read_pixels(suffix: str):
    gl_type = C[_READ_SUFFIXES[suffix]]

    def read(x, y, width, height, format, type=gl_type, array=None, outputType=bytes):
        if type not in _TYPES:
            # PyOpenGL looks the array type up before calling GL.
            raise KeyError(f"glReadPixels{suffix}: unknown pixel type {type!r}")
        return gl_raster.glReadPixels(x, y, width, height, format, type, array, outputType)
    read.__name__ = read.__qualname__ = f"glReadPixels{suffix}"
    read.__doc__ = (f"glReadPixels{suffix}(x, y, width, height, format): GL 2.1 section 4.3.2, "
                    f"glReadPixels with type {_READ_SUFFIXES[suffix]}.")
    return read


def _version_query(major: int, minor: int):
    """glInitGlXYVERSION(): whether the context offers GL X.Y, as PyOpenGL decides from the
    GL_VERSION string (softgl reports 2.1)."""
    def query():
        version = gl_raster.glGetString(C["GL_VERSION"]).split()[0]
        have = tuple(int(p) for p in version.split(b".")[:2])
        return have >= (major, minor)
    query.__name__ = query.__qualname__ = f"glInitGl{major}{minor}VERSION"
    query.__doc__ = f"glInitGl{major}{minor}VERSION(): whether GL {major}.{minor} is available (GL_VERSION, section 6.1.11)."
    return query


_generated = {}
for _suffix in _READ_SUFFIXES:
    _f = _typed_read_pixels(_suffix)
    _generated[_f.__name__] = _f
for _name in COMMANDS:
    if _name.startswith("glInitGl") and _name.endswith("VERSION") and _name[8:10].isdigit():
        _f = _version_query(int(_name[8]), int(_name[9]))
        _generated[_f.__name__] = _f
globals().update(_generated)

__all__ = ["glMaterial", "glColor", "glVertex", *sorted(_generated)]
