"""Feedback mode (GL 2.1 section 5.3): glFeedbackBuffer, glRenderMode, glPassThrough, and the
records a draw's screen primitives leave in the feedback buffer (PyOpenGL's parsed form when
leaving feedback mode)."""
from __future__ import annotations

import numpy as np

from .core import Signal, command, invalid_operation, invalid_value, lookup, require_memory
from .enums import CONSTANTS as C
from .enums import table

FEEDBACK_TYPES = table(**{"2D": "2d", "3D": "3d", "3D_COLOR": "3d_color",
                          "3D_COLOR_TEXTURE": "3d_color_texture", "4D_COLOR_TEXTURE": "4d_color_texture"})
RENDER_MODES = table(RENDER="render", FEEDBACK="feedback", SELECT="select")


class Vertex:
    """One feedback vertex, as PyOpenGL's OpenGL.GL.feedback.Vertex."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex = vertex
        self.color = color
        self.texture = texture

    def __repr__(self) -> str:
        return f"Vertex(vertex={self.vertex!r}, color={self.color!r})"


def _buffer_as_pyopengl(args):
    """What PyOpenGL's glFeedbackBuffer returns when GL refuses the call: the caller's buffer,
    or the zero buffer of `size` floats it allocated (none when that is no size or too large)."""
    if len(args) > 2 and args[2] is not None:
        return args[2]
    try:
        size = int(args[0])
        require_memory(size * 4, "glFeedbackBuffer")
    except (Signal, TypeError, ValueError, OverflowError, IndexError):
        return None
    return np.zeros(size, np.float32) if size >= 0 else None


@command(error_result=_buffer_as_pyopengl, extra_arguments=False)   # PyOpenGL's is Python: no surplus arguments
def glFeedbackBuffer(ctx, size, type, buffer=None):
    size = int(size)
    if size < 0:
        raise invalid_value("negative size")
    kind = lookup(FEEDBACK_TYPES, type, "bad feedback type")
    if ctx.state.render_mode == "feedback":
        raise invalid_operation("already in feedback mode")
    if buffer is None:
        require_memory(size * 4, "glFeedbackBuffer")
    fb = ctx.state.feedback
    fb.size, fb.kind, fb.values, fb.overflow = size, kind, [], False
    fb.buffer = np.zeros(size, np.float32) if buffer is None else buffer
    return fb.buffer


def _vertex_floats(kind: str, window_vertex, color) -> list[float]:
    x, y, z, w = window_vertex
    out = {"2d": [x, y], "3d": [x, y, z]}.get(kind)
    if out is None:
        # Section 5.3: window x, y, z and, for GL_4D_COLOR_TEXTURE, the clip w (as Mesa).
        out = ([x, y, z] if kind != "4d_color_texture" else [x, y, z, w]) + list(color[:4])
        if kind.endswith("texture"):
            out += [0.0, 0.0, 0.0, 1.0]
    return out


def record_feedback(ctx, primitives) -> None:
    """Append the feedback records (section 5.3) of one draw's screen primitives: polygons
    (GL_POLYGON_TOKEN, 3, vertices), line segments (GL_LINE_RESET_TOKEN for the first of a
    primitive, else GL_LINE_TOKEN) or points (GL_POINT_TOKEN)."""
    fb = ctx.state.feedback
    window, varyings = primitives.window.tolist(), primitives.varyings.tolist()
    if np.ndim(primitives.window) == 2:                               # points
        for v, c in zip(window, varyings):
            fb.values.append(float(C["GL_POINT_TOKEN"]))
            fb.values.extend(_vertex_floats(fb.kind, v, c))
        return
    firsts = getattr(primitives, "first", None)
    for i, (ends, colours) in enumerate(zip(window, varyings)):
        if len(ends) == 2:
            reset = firsts is None or bool(firsts[i])
            fb.values.append(float(C["GL_LINE_RESET_TOKEN"] if reset else C["GL_LINE_TOKEN"]))
        else:
            fb.values.extend((float(C["GL_POLYGON_TOKEN"]), 3.0))
        for v, c in zip(ends, colours):
            fb.values.extend(_vertex_floats(fb.kind, v, c))


def _parse_feedback(values: list[float], kind: str) -> list:
    per_vertex = {"2d": 2, "3d": 3, "3d_color": 7, "3d_color_texture": 11, "4d_color_texture": 12}[kind]
    position = {"2d": 2, "3d": 3, "3d_color": 3, "3d_color_texture": 3, "4d_color_texture": 4}[kind]
    with np.errstate(over="ignore"):          # beyond GLfloat's range: inf, as C's float
        arr = np.asarray(values, np.float32)
    out, i = [], 0
    while i < len(arr):
        token = int(arr[i])
        if token == C["GL_POLYGON_TOKEN"]:
            count = int(arr[i + 1])
            i += 2
            record = [C["GL_POLYGON_TOKEN"]]
            for _ in range(count):
                v = arr[i:i + per_vertex]
                color = v[position:position + 4] if per_vertex > position else None
                texture = v[position + 4:position + 8] if per_vertex > position + 4 else None
                record.append(Vertex(v[:position], color, texture))
                i += per_vertex
            out.append(tuple(record))
        elif token in (C["GL_LINE_TOKEN"], C["GL_LINE_RESET_TOKEN"], C["GL_POINT_TOKEN"]):
            count = 1 if token == C["GL_POINT_TOKEN"] else 2
            record = [token]
            i += 1
            for _ in range(count):
                v = arr[i:i + per_vertex]
                color = v[position:position + 4] if per_vertex > position else None
                record.append(Vertex(v[:position], color, None))
                i += per_vertex
            out.append(tuple(record))
        elif token == C["GL_PASS_THROUGH_TOKEN"]:
            out.append((C["GL_PASS_THROUGH_TOKEN"], arr[i + 1]))
            i += 2
        else:
            break
    return out


@command(error_result=0, extra_arguments=False)
def glRenderMode(ctx, mode):
    """Section 5.3. Leaving feedback mode returns PyOpenGL's parsed records (a list of
    (GL_POLYGON_TOKEN, Vertex, ...) tuples) and fills the glFeedbackBuffer array."""
    mode = lookup(RENDER_MODES, mode, "bad render mode")
    previous = ctx.state.render_mode
    if mode == "feedback" and ctx.state.feedback.buffer is None:
        raise invalid_operation("glFeedbackBuffer was not called")
    ctx.state.render_mode = mode
    if previous != "feedback":
        return 0
    fb = ctx.state.feedback
    values = fb.values
    overflow = len(values) > fb.size
    written = values[:fb.size]
    try:
        target = np.asarray(fb.buffer).reshape(-1)
        with np.errstate(over="ignore"):
            target[:len(written)] = written
    except (ValueError, TypeError):
        pass
    fb.values = []
    if overflow:
        return -1
    return _parse_feedback(written, fb.kind)


@command
def glPassThrough(ctx, token):
    if ctx.state.render_mode == "feedback":
        ctx.state.feedback.values.extend([float(C["GL_PASS_THROUGH_TOKEN"]), float(token)])



__all__ = [n for n in dir() if n.startswith("gl")] + ["Vertex"]
