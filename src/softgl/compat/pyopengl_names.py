"""The non-GL names PyOpenGL's star imports hand a program (ctypes types, helper functions,
modules such as `sys` from OpenGL.GLUT): programs use them without importing them, e.g.
`glutInit(sys.argv)` after only `from OpenGL.GLUT import *`."""
from __future__ import annotations

import ctypes
import logging
import os
import sys
import traceback
from typing import Any, Optional

import numpy as np

from . import errors as error
from .enums import CONSTANTS, Constant  # noqa: F401 (Constant exported through HELPERS)
from .errors import Error, GLError, NullFunctionError  # noqa: F401


class GLUError(Error):
    """PyOpenGL's OpenGL.error.GLUError."""


class GLUTError(Error):
    """PyOpenGL's OpenGL.error.GLUTError."""


GLerror, GLUerror, GLUTerror = GLError, GLUError, GLUTError
ArgumentError = ctypes.ArgumentError
sizeof = ctypes.sizeof
c_int, c_char_p, c_ubyte, c_void_p = ctypes.c_int, ctypes.c_char_p, ctypes.c_ubyte, ctypes.c_void_p
ctypes_version = tuple(int(p) for p in ctypes.__version__.split(".")[:3] if p.isdigit())
bytes = bytes
unicode = str
long = int
integer_types = (int,)
size_t = ctypes.c_size_t
int32_t, int64_t = ctypes.c_int32, ctypes.c_int64
void = None

# ctypes types of the GL API (PyOpenGL: OpenGL.constants / OpenGL.raw.GL._types).
GLvoid = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLshort = ctypes.c_short
GLint = ctypes.c_int
GLsizei = ctypes.c_int
GLubyte = ctypes.c_ubyte
GLushort = ctypes.c_ushort
GLuint = ctypes.c_uint
GLulong = ctypes.c_ulong
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLchar = GLcharARB = ctypes.c_char
GLfixed = GLclampx = ctypes.c_int32
GLhalfARB = GLhalfNV = ctypes.c_ushort
GLhandle = GLhandleARB = ctypes.c_uint
GLint64 = GLint64EXT = ctypes.c_int64
GLuint64 = GLuint64EXT = ctypes.c_uint64
GLintptr = GLintptrARB = ctypes.c_ssize_t
GLsizeiptr = GLsizeiptrARB = ctypes.c_ssize_t
GLvoidp = ctypes.c_void_p
GLsync = ctypes.c_void_p
GLvdpauSurfaceNV = ctypes.c_ssize_t
GLeglImageOES = ctypes.c_void_p
GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLubyte_3 = GLubyte * 3


def as_8_bit(value, encoding: str = "utf-8") -> bytes:
    """PyOpenGL's OpenGL._bytes.as_8_bit: str -> bytes, bytes unchanged."""
    if isinstance(value, str):
        return value.encode(encoding)
    return value if isinstance(value, (bytes, bytearray)) else str(value).encode(encoding)


# Callback and handle types (OpenGL.raw.GL._types); GL_CHAR and GL_VOID_P are PyOpenGL's
# array-type markers, not enums.
GLDEBUGPROC = GLDEBUGPROCARB = GLDEBUGPROCKHR = ctypes.CFUNCTYPE(
    None, GLenum, GLenum, GLuint, GLenum, GLsizei, ctypes.c_char_p, ctypes.c_void_p)
GLDEBUGPROCAMD = ctypes.CFUNCTYPE(None, GLuint, GLenum, GLenum, GLsizei, ctypes.c_char_p, ctypes.c_void_p)
GLVULKANPROCNV = ctypes.CFUNCTYPE(None)
GLeglClientBufferEXT = ctypes.c_void_p
GLenumArray = ctypes.POINTER(GLenum)
GLintArray = ctypes.POINTER(GLint)
GL_CHAR = bytes
GL_VOID_P = object()
ARRAY_TYPE_TO_CONSTANT = [(name, CONSTANTS[enum]) for name, enum in (
    ("GLclampd", "GL_DOUBLE"), ("GLclampf", "GL_FLOAT"), ("GLfloat", "GL_FLOAT"), ("GLdouble", "GL_DOUBLE"),
    ("GLbyte", "GL_BYTE"), ("GLshort", "GL_SHORT"), ("GLint", "GL_INT"), ("GLubyte", "GL_UNSIGNED_BYTE"),
    ("GLushort", "GL_UNSIGNED_SHORT"), ("GLuint", "GL_UNSIGNED_INT"), ("GLenum", "GL_UNSIGNED_INT"))]


def as_int(value) -> int:
    """PyOpenGL 4's OpenGL._scalar.as_int: a size-1 query result (scalar or 1-element array) as int."""
    try:
        len(value)
    except TypeError:
        pass
    else:
        value = value[0]
    return int(getattr(value, "value", value))


def buffer_offset(value):
    """PyOpenGL 4's buffer_offset: a Python int (not bool) as a byte offset into a bound buffer."""
    return ctypes.c_void_p(value) if type(value) is int else None


class ArrayDatatype:
    """PyOpenGL's array-type helpers (``GLfloatArray.zeros((4,))``, ``.asArray(seq)``) on numpy."""

    dtype: Optional[np.dtype] = None  # the typed subclasses (GLfloatArray, ...) set theirs

    @classmethod
    def zeros(cls, dims: Any, typeCode: Any = None) -> np.ndarray:
        """A zeroed array of shape ``dims``."""
        return np.zeros(dims, dtype=cls.dtype or np.float64)

    @classmethod
    def asArray(cls, value: Any, typeCode: Any = None) -> np.ndarray:
        """``value`` as a contiguous array of this type (the base class keeps a numpy array's own)."""
        return np.ascontiguousarray(value, dtype=cls.dtype)

    @classmethod
    def arraySize(cls, value: Any, typeCode: Any = None) -> int:
        """Number of elements."""
        return int(np.asarray(value).size)

    @classmethod
    def arrayByteCount(cls, value: Any) -> int:
        """Size in bytes once converted to this type."""
        return int(cls.asArray(value).nbytes)

    @classmethod
    def dimensions(cls, value: Any) -> tuple[int, ...]:
        """The array's shape."""
        return tuple(np.asarray(value).shape)

    @classmethod
    def unitSize(cls, value: Any = None, typeCode: Any = None) -> int:
        """Bytes per element."""
        return int((cls.dtype or np.asarray(value).dtype).itemsize)

    @classmethod
    def dataPointer(cls, value: Any) -> int:
        """Address of the array's data (a numpy array, or anything ctypes can address)."""
        if isinstance(value, np.ndarray):
            return int(value.ctypes.data)
        return ctypes.addressof(value)



def lazy(base_function):
    """PyOpenGL's OpenGL.lazywrapper.lazy: `@lazy(f) def g(f, *args)` calls g with f first."""
    def wrap(wrapper):
        def with_base(*args, **kwargs):
            return wrapper(base_function, *args, **kwargs)
        with_base.__name__ = with_base.__qualname__ = wrapper.__name__
        with_base.__doc__ = wrapper.__doc__
        with_base.wrappedOperation = base_function
        return with_base
    return wrap


TYPES = [n for n in dir() if n.startswith("GL") and n[2:3].islower()] + [
    "GLDEBUGPROC", "GLDEBUGPROCAMD", "GLDEBUGPROCARB", "GLDEBUGPROCKHR", "GLVULKANPROCNV"]
MODULES = {"ctypes": ctypes, "sys": sys, "os": os, "traceback": traceback, "logging": logging, "error": error}
HELPERS = ["Constant", "Error", "GLError", "NullFunctionError", "GLUError", "GLUTError", "GLerror",
           "GLUerror", "GLUTerror", "ArgumentError", "sizeof", "c_int", "c_char_p", "c_ubyte",
           "c_void_p", "ctypes_version", "bytes", "unicode", "long", "integer_types", "size_t",
           "int32_t", "int64_t", "void", "as_8_bit", "as_int", "buffer_offset", "GL_CHAR", "GL_VOID_P",
           "ARRAY_TYPE_TO_CONSTANT", "ArrayDatatype"]
