"""Argument conversion as PyOpenGL does it: vectors may be lists, tuples, numpy arrays or ctypes
arrays; integer colour and normal components are mapped to floats by GL 2.1 table 2.9."""
from __future__ import annotations

import numpy as np



def vector(values, count: int | None = None) -> np.ndarray:
    """A flat float64 array of the first `count` values (all when None); scalars allowed."""
    try:
        arr = np.asarray(values, dtype=np.float64).ravel()
    except (TypeError, ValueError):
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
