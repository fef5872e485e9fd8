"""The current raster position, glBitmap and the pixel store modes (GL 2.1 sections 2.13, 3.6.1,
3.7): glRasterPos*, glWindowPos*, glBitmap, glPixelStore*, and their glGet* answers.

Frames: the raster position is kept in window coordinates (x, y in pixels from the bottom-left
corner, z after glDepthRange) plus the clip w, as float32 the way Mesa stores it. Bitmaps are
(height, width) bit arrays, row 0 the bottom row; the framebuffer is (H, W, 4) uint8 and
(H, W) uint32 24-bit depth, row 0 the bottom row.

Mesa behaviour matched (OSMesa / llvmpipe, checked by tests/compat/test_gl_pixels.py):
- glRasterPos outside the view volume only clears the valid flag: position, colour and
  distance keep their previous values; glBitmap with an invalid position neither draws nor moves.
- A bitmap's lower-left pixel is floor(x_r - x_o + 0.0001): Mesa adds that epsilon so that
  positions like 10.9999 reached by float round-off land on pixel 11.
- The fragments' depth is rint(float32(z_ndc * 0.5 + 0.5) * (2^24 - 1)) in float32, z_ndc =
  2 z_r - 1 (llvmpipe draws the bitmap as a quad at the raster z); the depth buffer is written
  only when the depth test is enabled (section 4.1.6).
- Bitmaps are clipped to the window, not the viewport.
- Quirk not reproduced: llvmpipe's bitmap cache may draw a glBitmap late, with the depth state
  of a later call (glBitmap, glDepthFunc(GL_GREATER), glBitmap at another colour: the first one
  is tested with GL_GREATER). softgl draws each bitmap with the state of its own call, as the
  spec says; the tests glFlush before such state changes.
- Without lighting glRasterPos keeps the current colour unclamped (glGet returns e.g. 1.5;
  fragment writes clamp it), while glWindowPos clamps it to [0, 1].
"""
from __future__ import annotations

import ctypes

import numpy as np

from ..framebuffer import DEPTH_MAX
from ..pipeline.lighting import clamp_colors, light_batch
from ..pipeline.transform import eye_normals
from ..state.raster_pos import PixelStore, pixel_store_of, raster_pos_of
from . import core, gl_get
from .convert import exactly, vector
from .core import command, invalid_enum, invalid_value
from .enums import CONSTANTS as C

# Section 3.7: Mesa's nudge before flooring the bitmap origin (see the module docstring).
BITMAP_EPSILON = np.float32(0.0001)


# --- raster position ---------------------------------------------------------------------

def set_raster_pos(ctx, obj: np.ndarray) -> None:
    """Section 2.13: transform object coordinates obj (4,) like a vertex, clip the point against
    the view volume, map it to window coordinates; colour and distance as for a vertex.
    NaN and infinite input is legal GL (the point is clipped), so numpy's warnings are silenced."""
    with np.errstate(all="ignore"):
        _set_raster_pos(ctx, obj)


def _set_raster_pos(ctx, obj: np.ndarray) -> None:
    state = ctx.state
    rp = raster_pos_of(ctx)
    modelview = state.modelview.top
    eye = modelview @ obj
    clip = state.projection.top @ eye
    w = clip[3]
    # Point clipping, section 2.12: -w_c <= x_c, y_c, z_c <= w_c.
    inside = bool(np.all(np.abs(clip[:3]) <= w)) if w > 0 else False
    if not inside:
        rp.valid = False
        return
    vx, vy, vw, vh = state.raster.viewport
    near, far = state.raster.depth_range
    ndc = clip[:3] / w
    rp.position = np.array([(ndc[0] + 1.0) * (vw / 2.0) + vx, (ndc[1] + 1.0) * (vh / 2.0) + vy,
                            ndc[2] * ((far - near) / 2.0) + (near + far) / 2.0, w], np.float32)
    rp.valid = True
    rp.distance = float(np.sqrt(eye[:3] @ eye[:3]))
    color = np.asarray(state.current_color, np.float64)[None, :]
    if state.lighting:
        normals = eye_normals(np.asarray(state.current_normal, np.float64)[None, :], modelview,
                              state.normalize, state.rescale_normal)
        primary, secondary, _, _ = light_batch(eye[None, :], normals, color, state.lights,
                                               state.light_model, state.front_material,
                                               state.back_material, state.color_material)
        rp.color = primary[0].astype(np.float32)
        rp.secondary_color = secondary[0].astype(np.float32)
    else:
        # Mesa keeps the unlit colour unclamped (glGet reads 1.5 back); writes clamp it.
        rp.color = color[0].astype(np.float32)
        rp.secondary_color = np.asarray(state.current_secondary_color, np.float32)


def set_window_pos(ctx, x: float, y: float, z: float) -> None:
    """GL 2.1 section 2.13 (glWindowPos): window coordinates as given, z_w = n + clamp(z) (f - n),
    w_c = 1, always valid, colour the current colour clamped (no lighting), distance 0."""
    state = ctx.state
    rp = raster_pos_of(ctx)
    near, far = state.raster.depth_range
    z = min(max(float(z), 0.0), 1.0)
    with np.errstate(over="ignore"):          # a double beyond GLfloat's range becomes inf
        rp.position = np.array([x, y, near + z * (far - near), 1.0], np.float32)
    rp.valid = True
    rp.distance = 0.0
    rp.color = clamp_colors(np.asarray(state.current_color, np.float64)).astype(np.float32)
    rp.secondary_color = clamp_colors(
        np.asarray(state.current_secondary_color, np.float64)).astype(np.float32)


# PyOpenGL converts every suffix (d, f, i, s) to the coordinates alike: positions are not normalised.
_SUFFIXES = ("d", "f", "i", "s")


def _coordinates(name: str, args, size: int, vector_form: bool):
    """The coordinates of a glRasterPos / glWindowPos call. Arguments past the last are ignored,
    as PyOpenGL's ctypes entry points ignore them; None is no number (ctypes refuses it)."""
    needed = 1 if vector_form else size
    if len(args) < needed:
        raise TypeError(f"{name} takes {needed} argument{'s' if needed > 1 else ''}, got {len(args)}")
    args = args[:needed]
    if any(a is None for a in args):
        raise TypeError(f"{name}: coordinates must be numbers, got None")
    return exactly(args[0], size) if vector_form else vector(args, size)


def _raster_pos_command(size: int, suffix: str, vector_form: bool):
    name = f"glRasterPos{size}{suffix}{'v' if vector_form else ''}"

    def raster_pos(ctx, *_coordinates_and_surplus):
        values = _coordinates(name, _coordinates_and_surplus, size, vector_form)
        obj = np.array([0.0, 0.0, 0.0, 1.0])
        obj[:size] = values
        set_raster_pos(ctx, obj)

    raster_pos.__name__ = raster_pos.__qualname__ = name
    return command(raster_pos)


def _window_pos_command(size: int, suffix: str, vector_form: bool):
    name = f"glWindowPos{size}{suffix}{'v' if vector_form else ''}"

    def window_pos(ctx, *_coordinates_and_surplus):
        values = _coordinates(name, _coordinates_and_surplus, size, vector_form)
        set_window_pos(ctx, values[0], values[1], values[2] if size == 3 else 0.0)

    window_pos.__name__ = window_pos.__qualname__ = name
    return command(window_pos)


_generated: dict[str, object] = {}
for _suffix in _SUFFIXES:
    for _vector_form in (False, True):
        for _size in (2, 3, 4):
            _cmd = _raster_pos_command(_size, _suffix, _vector_form)
            _generated[_cmd.__name__] = _cmd
        for _size in (2, 3):
            _cmd = _window_pos_command(_size, _suffix, _vector_form)
            _generated[_cmd.__name__] = _cmd
globals().update(_generated)


def glRasterPos(*args):
    """PyOpenGL's glRasterPos: 2, 3 or 4 coordinates, or one sequence of them."""
    if len(args) == 1:
        args = tuple(vector(args[0]))
    if len(args) not in (2, 3, 4):
        raise TypeError(f"glRasterPos takes 2 to 4 coordinates, got {len(args)}")
    return _generated[f"glRasterPos{len(args)}d"](*args)


# --- pixel store -------------------------------------------------------------------------

_STORE_FIELDS = ("swap_bytes", "lsb_first", "row_length", "skip_rows", "skip_pixels",
                 "alignment", "image_height", "skip_images")
_STORE_PNAMES = {int(C[f"GL_{direction.upper()}_{f.upper()}"]): (direction, f)
                 for direction in ("pack", "unpack") for f in _STORE_FIELDS}


def _pixel_store(ctx, pname, param) -> None:
    """Section 3.6.1: alignment must be 1, 2, 4 or 8, lengths and skips non-negative."""
    try:
        direction, name = _STORE_PNAMES[int(pname)]
    except (KeyError, TypeError, ValueError):
        raise invalid_enum("bad pixel store parameter") from None
    store = getattr(pixel_store_of(ctx), direction)
    if name in ("swap_bytes", "lsb_first"):
        setattr(store, name, float(param) != 0.0)
        return
    value = int(round(float(param)))
    if name == "alignment" and value not in (1, 2, 4, 8):
        raise invalid_value("unpack alignment must be 1, 2, 4 or 8")
    if value < 0:
        raise invalid_value(f"negative pixel store {name}")
    setattr(store, name, value)


@command
def glPixelStorei(ctx, pname, param):
    _pixel_store(ctx, pname, param)


@command
def glPixelStoref(ctx, pname, param):
    _pixel_store(ctx, pname, param)


# --- bitmaps -----------------------------------------------------------------------------

def _as_bytes(bitmap) -> np.ndarray:
    """The bitmap argument as a flat uint8 array: bytes-like, numpy, ctypes array or ints."""
    if bitmap is None:
        return np.zeros(0, np.uint8)
    if isinstance(bitmap, str):
        bitmap = bitmap.encode("latin-1")
    if isinstance(bitmap, (bytes, bytearray, memoryview)):
        return np.frombuffer(bitmap, np.uint8)
    if isinstance(bitmap, ctypes.Array):
        return np.frombuffer(memoryview(bitmap).cast("B"), np.uint8)
    arr = np.asarray(bitmap)
    if arr.dtype != np.uint8 and arr.dtype.kind in "iub":
        arr = arr.astype(np.uint8)
    return np.ascontiguousarray(arr).view(np.uint8).ravel()


def unpack_bitmap(data: np.ndarray, width: int, height: int, store: PixelStore) -> np.ndarray:
    """Sections 3.6.4 and 3.7: a bitmap's bits as (height, width) bool, row 0 the first row in
    memory (the bottom row drawn). Rows are ceil(l / 8) bytes padded to a multiple of the
    alignment, l = GL_UNPACK_ROW_LENGTH or width; SKIP_ROWS skips whole rows, SKIP_PIXELS bits
    at the start of each row; LSB_FIRST reads bit 0 of each byte first. Missing data reads 0."""
    if width == 0 or height == 0:
        return np.zeros((height, width), bool)
    length = store.row_length if store.row_length > 0 else width
    a = store.alignment
    stride = -(-(-(-length // 8)) // a) * a
    start = store.skip_rows * stride
    needed = start + height * stride
    if data.size < needed:
        data = np.concatenate([data, np.zeros(needed - data.size, np.uint8)])
    rows = data[start:needed].reshape(height, stride)
    bits = np.unpackbits(rows, axis=1, bitorder="little" if store.lsb_first else "big")
    bits = bits[:, store.skip_pixels:store.skip_pixels + width]
    if bits.shape[1] < width:
        bits = np.pad(bits, ((0, 0), (0, width - bits.shape[1])))
    return bits.astype(bool)


def bitmap_color(color: np.ndarray) -> np.ndarray:
    """RGBA (4,) float -> (4,) uint8 as llvmpipe converts: rint(float32(c) * 255f), c clamped
    to [0, 1] (the same rule as softgl.kernels.raster)."""
    c = np.clip(np.nan_to_num(np.asarray(color, np.float32), nan=0.0), 0.0, 1.0).astype(np.float32)
    return np.rint(c * np.float32(255.0)).astype(np.uint8)


def bitmap_depth(z: np.float32) -> int:
    """The 24-bit depth of bitmap fragments at raster z (llvmpipe's float32 path, see above)."""
    f32 = np.float32
    window_z = (z * f32(2.0) - f32(1.0)) * f32(0.5) + f32(0.5)
    return int(np.rint(window_z * f32(DEPTH_MAX)))


_DEPTH_TESTS = {
    "never": lambda a, b: np.zeros_like(a, bool), "less": np.less, "equal": np.equal,
    "lequal": np.less_equal, "greater": np.greater, "notequal": np.not_equal,
    "gequal": np.greater_equal, "always": lambda a, b: np.ones_like(a, bool),
}


def write_bitmap(color_buffer: np.ndarray, depth_buffer: np.ndarray, bits: np.ndarray,
                 x0: int, y0: int, color: np.ndarray, depth: int, raster, depth_test: bool) -> None:
    """Write a fragment for every set bit of bits (h, w) at window (x0 + i, y0 + j): colour
    (4,) uint8 under the colour mask, through the depth test with 24-bit depth when depth_test.
    color_buffer (H, W, 4) uint8 and depth_buffer (H, W) uint32, row 0 at the bottom."""
    height, width = depth_buffer.shape
    h, w = bits.shape
    # Clip the bitmap's rectangle to the window (section 4.1.1, pixel ownership).
    i0, j0 = max(0, -x0), max(0, -y0)
    i1, j1 = min(w, width - x0), min(h, height - y0)
    if i1 <= i0 or j1 <= j0:
        return
    cover = bits[j0:j1, i0:i1]
    ys = slice(y0 + j0, y0 + j1)
    xs = slice(x0 + i0, x0 + i1)
    if depth_test:
        stored = depth_buffer[ys, xs]
        cover = cover & _DEPTH_TESTS[raster.depth_func](np.uint32(depth), stored)
        if raster.depth_mask:
            stored[cover] = depth
    mask = np.asarray(raster.color_mask, bool)
    if not mask.any():
        return
    target = color_buffer[ys, xs]
    if mask.all():
        target[cover] = color
    else:
        sub = target[cover]
        sub[:, mask] = color[mask]
        target[cover] = sub


def _draw_bitmap(ctx, width, height, xorig, yorig, xmove, ymove, bits_of) -> None:
    """Section 3.7: draw the bits at the raster position, then advance it by (xmove, ymove).
    bits_of() gives the (height, width) bool bits; it is only called when something is drawn."""
    width, height = int(width), int(height)
    if width < 0 or height < 0:
        raise invalid_value("negative bitmap size")
    rp = raster_pos_of(ctx)
    if not rp.valid:
        return
    f32 = np.float32
    # GLfloat arithmetic as Mesa's: 1e300 becomes inf, inf - inf NaN, without numpy warnings.
    with np.errstate(over="ignore", invalid="ignore"):
        x = rp.position[0] + BITMAP_EPSILON - f32(xorig)
        y = rp.position[1] + BITMAP_EPSILON - f32(yorig)
        # Section 2.1.1: a non-finite origin gives an unspecified result; softgl draws nothing.
        if width and height and ctx.state.render_mode == "render" and np.isfinite(x) and np.isfinite(y):
            x0, y0 = int(np.floor(x)), int(np.floor(y))
            fb = ctx.framebuffer
            write_bitmap(fb.color, fb.depth, bits_of(), x0, y0, bitmap_color(rp.color),
                         bitmap_depth(rp.position[2]), ctx.state.raster, fb.tests_depth(ctx.state.raster.depth_test))
        rp.position = rp.position.copy()
        rp.position[0] += f32(xmove)
        rp.position[1] += f32(ymove)


def _bitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap=None):
    _draw_bitmap(ctx, width, height, xorig, yorig, xmove, ymove,
                 lambda: unpack_bitmap(_as_bytes(bitmap), int(width), int(height),
                                       pixel_store_of(ctx).unpack))


def _unpacked_bitmap(ctx, width, height, xorig, yorig, xmove, ymove, bits):
    _draw_bitmap(ctx, width, height, xorig, yorig, xmove, ymove, lambda: bits)


_bitmap.__name__ = _unpacked_bitmap.__name__ = "glBitmap"
_bitmap_command = command(_bitmap)
# What a display list records for glBitmap: the bits as unpacked when it was compiled.
_unpacked_bitmap_command = command(_unpacked_bitmap)


def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap, *_ignored):
    """glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap): section 3.7. bitmap is
    bytes-like, a numpy / ctypes array or None; rows as the GL_UNPACK_* modes say."""
    ctx = core.current()
    if ctx.compiling_list is not None and not ctx.replaying_list:
        # Section 5.4: a display list keeps pixel data unpacked with the modes of compile time.
        try:
            w, h = int(width), int(height)
        except (TypeError, ValueError):
            w = h = -1
        if w >= 0 and h >= 0:
            bits = unpack_bitmap(_as_bytes(bitmap), w, h, pixel_store_of(ctx).unpack)
            return _unpacked_bitmap_command(width, height, xorig, yorig, xmove, ymove, bits)
    return _bitmap_command(width, height, xorig, yorig, xmove, ymove, bitmap)


# --- glGet -------------------------------------------------------------------------------

def _store_getter(direction: str, name: str):
    def get(ctx):
        value = getattr(getattr(pixel_store_of(ctx), direction), name)
        return value, ("bool" if isinstance(value, bool) else "int")
    return get


_GETTERS = {
    "GL_CURRENT_RASTER_POSITION": lambda ctx: (raster_pos_of(ctx).position, "float"),
    "GL_CURRENT_RASTER_POSITION_VALID": lambda ctx: (raster_pos_of(ctx).valid, "bool"),
    "GL_CURRENT_RASTER_COLOR": lambda ctx: (raster_pos_of(ctx).color, "color"),
    "GL_CURRENT_RASTER_SECONDARY_COLOR": lambda ctx: (raster_pos_of(ctx).secondary_color, "color"),
    "GL_CURRENT_RASTER_DISTANCE": lambda ctx: (raster_pos_of(ctx).distance, "float"),
    "GL_CURRENT_RASTER_TEXTURE_COORDS": lambda ctx: (raster_pos_of(ctx).texture_coords, "float"),
    "GL_CURRENT_RASTER_INDEX": lambda ctx: (1.0, "float"),
}
# gl_get owns the table; registering here keeps every raster / pixel store query in this module.
gl_get.GETTERS.update({int(C[name]): getter for name, getter in _GETTERS.items()})
gl_get.GETTERS.update({pname: _store_getter(direction, name)
                       for pname, (direction, name) in _STORE_PNAMES.items()})

__all__ = sorted([*_generated, "glRasterPos", "glPixelStorei", "glPixelStoref", "glBitmap"])
