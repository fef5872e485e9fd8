"""Enables, viewport and depth range, depth/cull/mask state, clears, read-back, flush, errors,
and strings (GL 2.1 sections 2.11.1, 2.5, 3.5.1, 4.1.5, 4.2, 4.3.2, 6.1)."""
from __future__ import annotations

from dataclasses import fields

import numpy as np

from ..state import defaults as D
from . import core, errors
from .core import command, invalid_enum, invalid_operation, invalid_value, lookup
from .enums import CONSTANTS as C
from .enums import table
from .gl_lighting import LIGHTS, update_color_material
from ..state.enables import Enables

# Capabilities with an effect on softgl's images, by where they live in the state.
_STATE_CAPS = table(LIGHTING="lighting", NORMALIZE="normalize", RESCALE_NORMAL="rescale_normal")
_RASTER_CAPS = table(DEPTH_TEST="depth_test", CULL_FACE="cull_face")
# Capabilities GL accepts that softgl records (glIsEnabled answers) but does not apply; see
# docs/CONFORMANCE.md. Their state, initial values and attribute groups: state/enables.py.
_RECORDED_CAPS = {int(C["GL_" + f.name.upper()]): f.name for f in fields(Enables)}
GL_COLOR_MATERIAL = int(C["GL_COLOR_MATERIAL"])


def _set_cap(ctx, cap, enabled: bool) -> None:
    try:
        cap = int(cap)
    except (TypeError, ValueError):
        raise invalid_enum("bad capability") from None
    state = ctx.state
    if cap in _STATE_CAPS:
        setattr(state, _STATE_CAPS[cap], enabled)
    elif cap in _RASTER_CAPS:
        setattr(state.raster, _RASTER_CAPS[cap], enabled)
    elif cap in LIGHTS:
        state.lights[LIGHTS[cap]].enabled = enabled
    elif cap == GL_COLOR_MATERIAL:
        state.color_material.enabled = enabled
        if enabled:
            # Section 2.14.3: from the moment it is enabled, the material follows the current colour.
            update_color_material(ctx)
    elif cap in _RECORDED_CAPS:
        setattr(state.enables, _RECORDED_CAPS[cap], enabled)
    else:
        raise invalid_enum("bad capability")


def is_enabled(ctx, cap) -> bool:
    from .gl_vertex import CLIENT_STATES
    cap = int(cap)
    state = ctx.state
    if cap in _STATE_CAPS:
        return bool(getattr(state, _STATE_CAPS[cap]))
    if cap in _RASTER_CAPS:
        return bool(getattr(state.raster, _RASTER_CAPS[cap]))
    if cap in LIGHTS:
        return state.lights[LIGHTS[cap]].enabled
    if cap == GL_COLOR_MATERIAL:
        return state.color_material.enabled
    if cap in CLIENT_STATES:
        return getattr(state.client, CLIENT_STATES[cap]).enabled
    if cap in _RECORDED_CAPS:
        return getattr(state.enables, _RECORDED_CAPS[cap])
    raise invalid_enum("bad capability")


@command
def glEnable(ctx, cap):
    _set_cap(ctx, cap, True)


@command
def glDisable(ctx, cap):
    _set_cap(ctx, cap, False)


@command(error_result=0)
def glIsEnabled(ctx, cap):
    try:
        return int(is_enabled(ctx, cap))
    except (TypeError, ValueError):
        raise invalid_enum("bad capability") from None


# --- viewport, depth, culling, masks -----------------------------------------------------

DEPTH_FUNCS = table(NEVER="never", LESS="less", EQUAL="equal", LEQUAL="lequal", GREATER="greater",
                    NOTEQUAL="notequal", GEQUAL="gequal", ALWAYS="always")
CULL_MODES = table(FRONT="front", BACK="back", FRONT_AND_BACK="front_and_back")
FRONT_FACES = table(CCW=True, CW=False)


def _clamp01(value) -> float:
    v = float(value)
    return 0.0 if np.isnan(v) else min(max(v, 0.0), 1.0)


@command
def glViewport(ctx, x, y, width, height):
    width, height = int(width), int(height)
    if width < 0 or height < 0:
        raise invalid_value("negative viewport size")
    max_w, max_h = D.MAX_VIEWPORT_DIMS
    ctx.state.raster.viewport = (int(x), int(y), min(width, max_w), min(height, max_h))


@command
def glDepthRange(ctx, near, far):
    ctx.state.raster.depth_range = (_clamp01(near), _clamp01(far))


@command
def glDepthFunc(ctx, func):
    ctx.state.raster.depth_func = lookup(DEPTH_FUNCS, func, "bad depth function")


@command
def glDepthMask(ctx, flag):
    ctx.state.raster.depth_mask = bool(flag)


@command
def glColorMask(ctx, red, green, blue, alpha):
    ctx.state.raster.color_mask = (bool(red), bool(green), bool(blue), bool(alpha))


POLYGON_MODES = table(POINT="point", LINE="line", FILL="fill")
POLYGON_MODE_FACES = table(FRONT="front", BACK="back", FRONT_AND_BACK="front_and_back")


@command
def glPolygonMode(ctx, face, mode):
    face = lookup(POLYGON_MODE_FACES, face, "face must be GL_FRONT, GL_BACK or GL_FRONT_AND_BACK")
    mode = lookup(POLYGON_MODES, mode, "mode must be GL_POINT, GL_LINE or GL_FILL")
    if face in ("front", "front_and_back"):
        ctx.state.raster.polygon_mode_front = mode
    if face in ("back", "front_and_back"):
        ctx.state.raster.polygon_mode_back = mode


def _positive_glfloat(value, what: str) -> float:
    """value as the GLfloat GL receives, which must be > 0 (5e-324 is 0 as a GLfloat). Tested
    as Mesa tests it (size <= 0), so NaN passes: section 2.1.1 leaves NaN unspecified."""
    with np.errstate(over="ignore"):
        size = float(np.float32(float(value)))
    if size <= 0.0:
        raise invalid_value(f"{what} must be positive")
    return size


@command
def glLineWidth(ctx, width):
    # Section 3.4.2: width > 0. Read back as given; kernels/lines.py clamps and rounds it as llvmpipe.
    ctx.state.raster.line_width = _positive_glfloat(width, "line width")


@command
def glPointSize(ctx, size):
    # Section 3.3: size > 0. Read back as given; kernels/lines.py clamps and rounds it as llvmpipe.
    ctx.state.raster.point_size = _positive_glfloat(size, "point size")


@command
def glCullFace(ctx, mode):
    ctx.state.raster.cull_face_mode = lookup(CULL_MODES, mode, "bad cull face mode")


@command
def glFrontFace(ctx, mode):
    ctx.state.raster.front_face_ccw = lookup(FRONT_FACES, mode, "front face must be GL_CW or GL_CCW")


@command
def glClearColor(ctx, red, green, blue, alpha):
    ctx.state.raster.clear_color = tuple(_clamp01(c) for c in (red, green, blue, alpha))


@command
def glClearDepth(ctx, depth):
    ctx.state.raster.clear_depth = _clamp01(depth)


glClearDepthf = command(glClearDepth.__wrapped_command__)
glClearDepthf.__name__ = "glClearDepthf"

@command
def glClearStencil(ctx, s):
    # Stored as given (Mesa reads back 261 and -1); glClear masks it to the buffer's bits.
    ctx.state.raster.clear_stencil = int(s)


_CLEAR_BITS = {"color": int(C["GL_COLOR_BUFFER_BIT"]), "depth": int(C["GL_DEPTH_BUFFER_BIT"]),
               "stencil": int(C["GL_STENCIL_BUFFER_BIT"]), "accum": int(C["GL_ACCUM_BUFFER_BIT"])}
_ALL_CLEAR_BITS = sum(_CLEAR_BITS.values())


@command
def glClear(ctx, mask):
    mask = int(mask)
    if mask & ~_ALL_CLEAR_BITS:
        raise invalid_value("unknown bits in the clear mask")
    raster = ctx.state.raster
    ctx.framebuffer.clear(bool(mask & _CLEAR_BITS["color"]), bool(mask & _CLEAR_BITS["depth"]),
                          raster.clear_color, raster.clear_depth, raster.color_mask, raster.depth_mask,
                          bool(mask & _CLEAR_BITS["stencil"]), raster.clear_stencil)


# --- read-back ---------------------------------------------------------------------------

_READ_FORMATS = table(RGB=3, RGBA=4, RED=1, GREEN=1, BLUE=1, ALPHA=1, LUMINANCE=1,
                      DEPTH_COMPONENT=1, STENCIL_INDEX=1, BGR=3, BGRA=4)
# Table 3.5 (no GL_DOUBLE: INVALID_ENUM, as Mesa).
_READ_TYPES = {int(C["GL_UNSIGNED_BYTE"]): np.uint8, int(C["GL_FLOAT"]): np.float32,
               int(C["GL_UNSIGNED_SHORT"]): np.uint16,
               int(C["GL_UNSIGNED_INT"]): np.uint32, int(C["GL_INT"]): np.int32,
               int(C["GL_SHORT"]): np.int16, int(C["GL_BYTE"]): np.int8}


def _read_components(ctx, fmt: int, x, y, w, h) -> np.ndarray:
    """(h, w, channels) floats in [0, 1], bottom row first."""
    if fmt == C["GL_DEPTH_COMPONENT"]:
        return ctx.framebuffer.read_depth(x, y, w, h)[..., None]
    if fmt == C["GL_STENCIL_INDEX"]:
        return ctx.framebuffer.read_stencil(x, y, w, h)[..., None].astype(np.float64)
    rgba = ctx.framebuffer.read_rgba(x, y, w, h).astype(np.float64) / 255.0
    pick = {C["GL_RGB"]: [0, 1, 2], C["GL_RGBA"]: [0, 1, 2, 3], C["GL_BGR"]: [2, 1, 0],
            C["GL_BGRA"]: [2, 1, 0, 3], C["GL_RED"]: [0], C["GL_GREEN"]: [1], C["GL_BLUE"]: [2],
            C["GL_ALPHA"]: [3]}
    if fmt == C["GL_LUMINANCE"]:
        return np.clip(rgba[..., :3].sum(axis=-1, keepdims=True), 0.0, 1.0)
    return rgba[..., pick[fmt]]


@command(extra_arguments=False)   # PyOpenGL's is Python: no surplus arguments
def glReadPixels(ctx, x, y, width, height, format, type, pixels=None, outputType=bytes):
    """Section 4.3.2. As PyOpenGL: unsigned bytes come back as bytes unless outputType is not
    bytes, then as an array shaped (width, height, channels) like every other type."""
    data = _read_pixels(ctx, x, y, width, height, format, type)
    if outputType is not bytes and isinstance(data, bytes):
        channels = lookup(_READ_FORMATS, format)
        shape = (int(width), int(height)) + ((channels,) if channels > 1 else ())
        return np.frombuffer(data, np.uint8).reshape(shape).copy()
    return data


def _read_pixels(ctx, x, y, width, height, format, type):
    width, height = int(width), int(height)
    if width < 0 or height < 0:
        raise invalid_value("negative size")
    channels = lookup(_READ_FORMATS, format, "bad pixel format")
    dtype = lookup(_READ_TYPES, type, "bad pixel type")
    # The float64 components are the largest array made on the way.
    core.require_memory(width * height * channels * 8, "glReadPixels")
    fb = ctx.framebuffer
    if (int(format) == C["GL_DEPTH_COMPONENT"] and not fb.depth_bits) or \
            (int(format) == C["GL_STENCIL_INDEX"] and not fb.stencil_bits):
        raise invalid_operation("no depth / stencil buffer to read (section 4.3.2)")
    if dtype == np.uint8 and int(format) in (C["GL_RGBA"], C["GL_RGB"]):
        # The common case straight from the RGBA8 buffer, no float round trip.
        rgba = ctx.framebuffer.read_rgba(int(x), int(y), width, height)
        return (rgba if channels == 4 else np.ascontiguousarray(rgba[..., :3])).tobytes()
    values = _read_components(ctx, int(format), int(x), int(y), width, height)
    if int(format) == C["GL_STENCIL_INDEX"]:
        # Indices are not normalised (section 4.3.2): 5 reads as 5 in every type.
        out = values.astype(dtype)
        return out.tobytes() if dtype == np.uint8 else np.ascontiguousarray(out).reshape(width, height)
    if dtype == np.uint8:
        # PyOpenGL returns unsigned bytes as a bytes string, rows bottom first.
        return np.floor(values * 255.0 + 0.5).astype(np.uint8).tobytes()
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        out = np.floor(values * float(info.max) + 0.5).astype(dtype)
    else:
        out = values.astype(dtype)
    # PyOpenGL shapes the array (width, height[, channels]) over GL's row-major memory.
    shape = (width, height) if channels == 1 else (width, height, channels)
    return np.ascontiguousarray(out).reshape(shape)


@command
def glFlush(ctx):
    if ctx.present_hook is not None:
        ctx.present_hook("flush")


@command
def glFinish(ctx):
    if ctx.present_hook is not None:
        ctx.present_hook("finish")


def glGetError(*_ignored):
    """Return and clear the error flag (section 2.5). Inside glBegin/glEnd it is itself an error."""
    ctx = core.current()
    if ctx.in_begin_end:
        core.fail(ctx, errors.INVALID_OPERATION, glGetError, ())
        return 0
    code, ctx.error = ctx.error, errors.NO_ERROR
    return int(code)


def _strings():
    import softgl
    return {int(C["GL_VENDOR"]): b"softgl",
            int(C["GL_RENDERER"]): b"softgl (numpy + numba, fixed-function)",
            int(C["GL_VERSION"]): f"2.1 softgl {softgl.__version__}".encode(),
            int(C["GL_SHADING_LANGUAGE_VERSION"]): b"",
            int(C["GL_EXTENSIONS"]): b"GL_EXT_separate_specular_color GL_EXT_rescale_normal"}


@command(error_result=None)
def glGetString(ctx, name):
    return lookup(_strings(), name, "bad string name")


HINT_TARGETS = table(PERSPECTIVE_CORRECTION_HINT="perspective_correction", POINT_SMOOTH_HINT="point_smooth",
                     LINE_SMOOTH_HINT="line_smooth", POLYGON_SMOOTH_HINT="polygon_smooth", FOG_HINT="fog",
                     GENERATE_MIPMAP_HINT="generate_mipmap", TEXTURE_COMPRESSION_HINT="texture_compression",
                     FRAGMENT_SHADER_DERIVATIVE_HINT="fragment_shader_derivative")
HINT_MODES = table(FASTEST="fastest", NICEST="nicest", DONT_CARE="dont_care")


@command
def glHint(ctx, target, mode):
    # Hints are accepted and recorded; softgl always renders the one exact way.
    target = lookup(HINT_TARGETS, target, "bad hint target")
    setattr(ctx.state.hints, target, lookup(HINT_MODES, mode, "bad hint mode"))


COLOR_BUFFERS = table(NONE="none", FRONT="front", BACK="back", FRONT_LEFT="front_left", BACK_LEFT="back_left",
                      FRONT_RIGHT="front_right", BACK_RIGHT="back_right", LEFT="left", RIGHT="right",
                      FRONT_AND_BACK="front_and_back")


@command
def glDrawBuffer(ctx, mode):
    # One colour buffer: every accepted buffer names it.
    ctx.state.draw_buffer = lookup(COLOR_BUFFERS, mode, "bad draw buffer")


@command
def glReadBuffer(ctx, mode):
    mode = lookup(COLOR_BUFFERS, mode, "bad read buffer")
    if mode == "none":
        raise invalid_enum("bad read buffer")
    ctx.state.read_buffer = mode


__all__ = [n for n in dir() if n.startswith("gl")]
