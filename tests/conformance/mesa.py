"""Mesa side of the conformance harness: OSMesa (llvmpipe) driven through PyOpenGL.

Every entry point runs on a *fresh* OSMesa context (RGBA, 24 depth bits, no
stencil/accum) that is destroyed afterwards, so no GL state leaks between scenes.

Frames: images are returned top row first, i.e. row 0 is window y = height - 1
(OSMesa stores the framebuffer bottom row first, as GL does). Feedback
coordinates are GL window coordinates: x, y in pixels with the origin at the
bottom-left corner, z after glDepthRange, colours are the lit (clamped) RGBA.
"""
from __future__ import annotations

import ctypes
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from ._requires import unavailable
from .feedback import parse_feedback, polygons_of

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
if not hasattr(ctypes, "voidp"):
    ctypes.voidp = ctypes.c_void_p  # type: ignore[attr-defined]

DrawFn = Callable[[ModuleType, ModuleType], None]
"""A scene: ``draw(GL, GLU)`` issuing only PyOpenGL-API calls."""

GLCall = Callable[[ModuleType], Any]
"""One step of an error test: ``step(GL)`` may issue several GL commands (e.g.
glBegin ... glEnd); glGetError is called once after it returns."""

FEEDBACK_FLOATS = 1 << 20
"""Capacity of the GL_3D_COLOR feedback buffer (floats)."""

_import_error: str | None = None
try:
    import OpenGL

    if "OpenGL.GL" not in sys.modules:
        # Must precede the first import of OpenGL.GL (PyOpenGL binds it into its wrappers).
        OpenGL.ERROR_CHECKING = False
    from OpenGL import GL as _GL
    from OpenGL import GLU as _GLU
    from OpenGL import arrays as _arrays
    from OpenGL import contextdata as _contextdata
    from OpenGL import osmesa as _osmesa
    from OpenGL.raw.GL.VERSION import GL_1_0 as _raw
except Exception as exc:  # pragma: no cover - depends on the machine
    _import_error = f"PyOpenGL/OSMesa not importable: {exc!r}"


def require_mesa() -> None:
    """Skip (or fail under CI) the calling test when OSMesa cannot make a context."""
    if _import_error is not None:
        unavailable(_import_error)
    try:
        with _context(4, 4):
            pass
    except Exception as exc:  # pragma: no cover - depends on the machine
        unavailable(f"cannot create an OSMesa context: {exc!r}")


@contextmanager
def _context(width: int, height: int, *, depth: bool = True, stencil: bool = False,
             alpha: bool = True) -> Iterator[np.ndarray]:
    """A fresh current OSMesa context; yields its (height, width, 4) uint8 colour buffer
    (bottom row first; 3 channels without alpha). The configuration is softgl.Context's:
    OSMESA_RGBA or OSMESA_RGB, 24 or 0 depth bits, 8 or 0 stencil bits."""
    if _import_error is not None:
        raise RuntimeError(_import_error)
    ctx = _osmesa.OSMesaCreateContextExt(_osmesa.OSMESA_RGBA if alpha else _osmesa.OSMESA_RGB,
                                         24 if depth else 0, 8 if stencil else 0, 0, None)
    if not ctx:
        raise RuntimeError("OSMesaCreateContextExt failed")
    buf = _arrays.GLubyteArray.zeros((height, width, 4 if alpha else 3))
    try:
        if not _osmesa.OSMesaMakeCurrent(ctx, buf, _GL.GL_UNSIGNED_BYTE, width, height):
            raise RuntimeError("OSMesaMakeCurrent failed")
        yield buf
    finally:
        try:
            _GL.glFinish()   # OSMesaDestroyContext crashes with line primitives still queued
        except Exception:
            pass
        try:
            _contextdata.cleanupContext()
        except Exception:
            pass
        _osmesa.OSMesaDestroyContext(ctx)


def render_mesa(draw: DrawFn, width: int, height: int, **config: bool) -> np.ndarray:
    """Render ``draw(OpenGL.GL, OpenGL.GLU)`` on a fresh OSMesa context (`config`: the
    framebuffer's depth / stencil / alpha, as :func:`_context`).

    Returns the colour buffer as a (height, width, 3) uint8 array, top row first.
    """
    with _context(width, height, **config) as buf:
        draw(_GL, _GLU)
        _GL.glFinish()
        return np.ascontiguousarray(np.asarray(buf)[::-1, :, :3]).copy()


def mesa_feedback(draw: DrawFn, width: int, height: int) -> list[np.ndarray]:
    """Run ``draw`` in GL_3D_COLOR feedback mode on a fresh OSMesa context.

    Returns the polygons Mesa fed back, each an (n, 7) float64 array of window
    x, y, z and lit RGBA per vertex. (Mesa feeds back triangles: a quad
    v0 v1 v2 v3 comes back as (v0, v1, v3), (v1, v2, v3); a polygon as triangles
    (v[i], v[i+1], v0).)
    """
    with _context(width, height):
        fb = (ctypes.c_float * FEEDBACK_FLOATS)()
        # PyOpenGL's glRenderMode wrapper is broken for feedback on Python 3.11: use raw entry points.
        _raw.glFeedbackBuffer(FEEDBACK_FLOATS, _GL.GL_3D_COLOR, fb)
        _raw.glRenderMode(_GL.GL_FEEDBACK)
        draw(_GL, _GLU)
        count = int(_raw.glRenderMode(_GL.GL_RENDER))
        if count < 0:
            raise RuntimeError("feedback buffer overflow")
        values = np.frombuffer(fb, dtype=np.float32, count=count)
        return polygons_of(parse_feedback(values))


@dataclass(frozen=True)
class CallResult:
    """Outcome of one error-test step: glGetError after it, and its return value."""

    error: int
    value: Any


def mesa_run(calls: Sequence[GLCall], width: int = 64, height: int = 64, **config: bool) -> list[CallResult]:
    """Run the steps on one fresh OSMesa context (`config` as :func:`_context`) with PyOpenGL
    error checking off.

    Returns, per step, glGetError() after it and the step's return value (numpy
    arrays copied, so queries can be compared afterwards).
    """
    if _import_error is None and OpenGL.ERROR_CHECKING:
        raise RuntimeError(
            "PyOpenGL error checking is on: set OpenGL.ERROR_CHECKING = False before "
            "OpenGL.GL is first imported (tests/conftest.py does)"
        )
    results: list[CallResult] = []
    with _context(width, height, **config):
        while _GL.glGetError() != _GL.GL_NO_ERROR:
            pass
        for step in calls:
            value = step(_GL)
            if isinstance(value, np.ndarray):
                value = value.copy()
            results.append(CallResult(int(_GL.glGetError()), value))
    return results


def mesa_errors(calls: Sequence[GLCall]) -> list[int]:
    """glGetError() after each step, run on a fresh OSMesa context with error checking off."""
    return [r.error for r in mesa_run(calls)]
