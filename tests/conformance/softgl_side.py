"""softgl side of the conformance harness: the same entry points as :mod:`.mesa`.

Frames match :mod:`.mesa`: images top row first, feedback in GL window
coordinates (origin bottom-left, z after glDepthRange) with lit RGBA.
"""
from __future__ import annotations

from collections.abc import Sequence
from types import ModuleType
from typing import Any

import numpy as np

from ._requires import unavailable
from .feedback import parse_feedback, polygons_of
from .mesa import FEEDBACK_FLOATS, CallResult, DrawFn, GLCall

_import_error: str | None = None
try:
    import softgl
    import softgl.GL as _GL
    import softgl.GLU as _GLU
except Exception as exc:  # softgl's facade lands while the harness is developed
    _import_error = f"softgl.GL/softgl.GLU not importable: {exc!r}"


def require_softgl() -> None:
    """Skip (or fail under CI) the calling test when softgl's GL facade is missing."""
    if _import_error is not None:
        unavailable(_import_error)


def _release(ctx: Any) -> None:
    """Free a softgl.Context if it offers a way to (the API does not require one)."""
    for name in ("destroy", "close", "release"):
        fn = getattr(ctx, name, None)
        if callable(fn):
            fn()
            return


def _new_context(width: int, height: int, **config: bool) -> Any:
    if _import_error is not None:
        raise RuntimeError(_import_error)
    return softgl.Context(width, height, **config)


def render_softgl(draw: DrawFn, width: int, height: int, **config: bool) -> np.ndarray:
    """Render ``draw(softgl.GL, softgl.GLU)`` on a fresh softgl.Context (`config`: its
    depth / stencil / alpha keywords).

    Returns a (height, width, 3) uint8 array, top row first.
    """
    ctx = _new_context(width, height, **config)
    try:
        draw(_GL, _GLU)
        _GL.glFinish()
        img = np.asarray(ctx.image())
        return np.ascontiguousarray(img[..., :3], dtype=np.uint8).copy()
    finally:
        _release(ctx)


def softgl_feedback(draw: DrawFn, width: int, height: int) -> list[np.ndarray]:
    """Run ``draw`` in GL_3D_COLOR feedback mode on a fresh softgl.Context.

    Returns the polygons fed back, each an (n, 7) float64 array of window x, y, z
    and lit RGBA per vertex. Uses PyOpenGL's call shapes: glFeedbackBuffer(size,
    type, buffer=None) returns the float buffer it fills; glRenderMode(GL_RENDER)
    returns the value count (C API) or, like PyOpenGL's high-level wrapper, the
    parsed records, in which case the zero-filled buffer is parsed up to its end.
    """
    ctx = _new_context(width, height)
    try:
        buf = _GL.glFeedbackBuffer(FEEDBACK_FLOATS, _GL.GL_3D_COLOR)
        _GL.glRenderMode(_GL.GL_FEEDBACK)
        draw(_GL, _GLU)
        result = _GL.glRenderMode(_GL.GL_RENDER)
        values = np.asarray(buf, dtype=np.float64).ravel()
        if isinstance(result, (int, np.integer)):
            if result < 0:
                raise RuntimeError("feedback buffer overflow")
            return polygons_of(parse_feedback(values[: int(result)]))
        return polygons_of(parse_feedback(values, stop_at_zero=True))
    finally:
        _release(ctx)


def softgl_run(calls: Sequence[GLCall], width: int = 64, height: int = 64, **config: bool) -> list[CallResult]:
    """Run the steps on a fresh softgl.Context (`config`: its depth / stencil / alpha keywords)
    with ``softgl.ERROR_CHECKING = False``.

    Returns, per step, glGetError() after it and the step's return value.
    """
    ctx = _new_context(width, height, **config)
    saved = getattr(softgl, "ERROR_CHECKING", True)
    softgl.ERROR_CHECKING = False
    try:
        while _GL.glGetError() != _GL.GL_NO_ERROR:
            pass
        results: list[CallResult] = []
        for step in calls:
            value = step(_GL)
            if isinstance(value, np.ndarray):
                value = value.copy()
            results.append(CallResult(int(_GL.glGetError()), value))
        return results
    finally:
        softgl.ERROR_CHECKING = saved
        _release(ctx)


def softgl_errors(calls: Sequence[GLCall]) -> list[int]:
    """glGetError() after each step, run on a fresh softgl.Context with error checking off."""
    return [r.error for r in softgl_run(calls)]


def softgl_module() -> ModuleType:
    """softgl.GL itself (for tests that exercise its error-checking-on behaviour)."""
    require_softgl()
    return _GL
