"""Line and point rasteriser kernels (numba): aliased lines and points of any width / size.

Frame of the inputs: *window coordinates* as in :mod:`softgl.kernels.raster` (x_w, y_w in
pixels, origin bottom-left, pixel (i, j) covering [i, i+1) x [j, j+1); z_w in [0, 1]; w_c
the clip w).  Buffers are indexed ``[row, column]`` with row 0 the bottom row.

What is reproduced from Mesa llvmpipe (Mesa 22.3, ``lp_setup_line.c`` / ``lp_setup_point.c``),
verified pixel for pixel against OSMesa in ``tests/kernels/test_lines.py``:

* The gallium state tracker flips y for a window-system framebuffer (OSMesa's), so llvmpipe
  works in a *y-down* frame: ``y_d = H - y_w``, row ``r_d`` is buffer row ``H - 1 - r_d``.
  It uses the bottom-edge fill convention there.  Every rule below is applied in that frame
  (the diamond-exit tests are not symmetric under the flip).  The kernels take x_w, z_w
  rounded to float32 and y_d = float32(H - y_w) (subtraction in float64), which is exactly
  Mesa's float32 y_d when the window coordinates come from
  :func:`softgl.pipeline.clip_lines.to_window_f32`; endpoints are that sensitive.
* A line is a 1-pixel-wide quad: for an x-major line (|dx| >= |dy|) the segment between the
  endpoints, moved vertically by -/+ half a pixel; for a y-major line, horizontally.  Before
  that each end is shifted along the line by the offset that makes the quad include the end
  pixel exactly when the GL "diamond exit" rule says so (GL 2.1 section 3.4.1: the start
  pixel is drawn iff the segment exits its diamond, the last pixel iff the segment does not
  end inside its diamond; llvmpipe's own approximation of this with float32 tests of the
  endpoint's offset from the pixel centre).  Corners are snapped to 8 sub-pixel bits and the
  quad is scan-converted with four exact integer edge functions (left and y-down-bottom
  edges inclusive), so the shared endpoint of two segments of a strip is drawn once.
* A wide line (GL 2.1 section 3.4.2) is the same quad (llvmpipe draws wide lines and points
  itself; its draw module's wide-line and wide-point stages only take over above 10000
  pixels), its minor-axis extent the integer width instead of 1: llvmpipe rounds the width to the nearest integer, halves up (2.5 -> 3),
  at least 1, and keeps the endpoint shifts of the 1-pixel line.
* Attributes (and depth) are interpolated along the major axis only (llvmpipe's "preferred
  wide-lines formula": da/dx = (a1 - a2) / (x1 - x2), da/dy = 0 for x-major lines), from
  planes anchored at the first vertex and evaluated at pixel centres; colours
  perspective-correctly (a/w and 1/w interpolated, then divided), depth linearly.  The
  plane coefficients (gradient, value a0 at pixel (0, 0)) are computed in float32 as
  llvmpipe's C setup does.  Colours match OSMesa exactly in every tested scene; depth is
  exact for endpoints on a 1/256 grid and within 2 units of 2^-24 otherwise (llvmpipe's
  JIT evaluation order of the depth plane is not reproduced bit for bit).
* Points use llvmpipe's legacy GL point rule (GL 2.1 section 3.3.1): the size rounded to the
  nearest integer (halves down: 5.5 -> 5), then an odd-sized point is the square of that many pixels centred on the pixel
  containing the point (a point on a pixel boundary goes to the pixel to its right and, in
  GL's y-up frame, above), an even-sized one the square whose corner nearest the point's
  position rounded to the pixel grid is its centre.  Colour and depth are the vertex's.
* Colour to UNORM8 and depth to UNORM24 as in :mod:`softgl.kernels.raster`.

Public entry points: :func:`raster_lines`, :func:`raster_points` (sequential, primitives in
submission order).  Readable numpy twins: :mod:`softgl.kernels.lines_reference`.
"""
from __future__ import annotations

import numba
import numpy as np

from softgl.kernels.raster import (
    DEPTH_NEVER,
    FIXED_ONE,
    FIXED_ORDER,
    MAX_COORD,
    depth_passes,
    float_to_unorm8,
    float_to_unorm24,
)
from softgl.state.defaults import ALIASED_WIDTH_RANGE

HALF_WIDTH = FIXED_ONE // 2
"""Half of the 1-pixel line width in fixed point (``fixed_width / 2``)."""


@numba.njit("float64(float64)", cache=True)
def _f32(x: float) -> float:
    """Round to float32 (llvmpipe's setup arithmetic); float64 ops rounded this way after each
    step give exactly the float32 results."""
    return np.float64(np.float32(x))


@numba.njit("int64(float64)", cache=True)
def _snap(a: float) -> int:
    """llvmpipe subpixel_snap: rint(256 * a), ties to even."""
    return np.int64(np.rint(_f32(a) * FIXED_ONE))


@numba.njit("float64(float64)", cache=True)
def _centre_offset(c: float) -> float:
    """Offset of c from the centre of its pixel, in float32: c - floor(c) - 0.5."""
    return _f32(_f32(c - np.floor(c)) - 0.5)


MAX_WIDTH = ALIASED_WIDTH_RANGE[1]
"""The largest aliased line width and point size (GL_ALIASED_LINE_WIDTH_RANGE and
GL_ALIASED_POINT_SIZE_RANGE are llvmpipe's [1, 255]); wider ones are clamped (GL 2.1 sections
3.3, 3.4.2)."""


@numba.njit("int64(float64, boolean)", cache=True)
def integer_width(width: float, point: bool) -> int:
    """The whole number of pixels an aliased line width or point size rasterises as (GL 2.1
    sections 3.3.1, 3.4.2: clamped to [1, MAX_WIDTH], rounded to the nearest integer), with
    llvmpipe's roundings (measured): a line width's halves round up (2.5 -> 3), a point
    size's, on the 8-bit sub-pixel grid, down (2.5 -> 2)."""
    if not width <= MAX_WIDTH:  # NaN too
        width = MAX_WIDTH
    if point:
        return max(np.int64(1), (_snap(width) + FIXED_ONE // 2 - 1) >> FIXED_ORDER)
    return max(np.int64(1), np.int64(np.floor(_f32(_f32(width) + 0.5))))


@numba.njit(
    "boolean(float64, float64, float64, float64, int64[::1], int64[::1], int64)", cache=True
)
def setup_line(x1: float, y1: float, x2: float, y2: float, xq: np.ndarray,
               yq: np.ndarray, half_width: int) -> bool:
    """llvmpipe line setup: fixed-point quad corners xq, yq (4,) of line (x1,y1)->(x2,y2).

    Coordinates are float32 values in the y-down frame; half_width is half the integer line
    width in fixed point (HALF_WIDTH for 1 pixel).  Returns False (nothing drawn) for a
    zero-length line; otherwise True with the corners of the quad in llvmpipe's order
    (counter-clockwise on screen), whose covered samples are the line's fragments.
    """
    dx = _f32(x1 - x2)
    dy = _f32(y1 - y2)
    if _f32(_f32(dx * dx) + _f32(dy * dy)) == 0.0:
        return False
    x1d = _centre_offset(x1)
    y1d = _centre_offset(y1)
    x2d = _centre_offset(x2)
    y2d = _centre_offset(y2)
    xo = 0.0
    yo = 0.0
    xoe = 0.0
    yoe = 0.0
    if abs(dx) >= abs(dy):
        slope = _f32(dy / dx)
        if y2d == -0.5 and dy < 0.0:
            y2d = 0.5
        # Diamond exit (GL 2.1 section 3.4.1) as llvmpipe approximates it.
        if _f32(abs(x1d) + abs(y1d)) < 0.5:
            draw_start = True
        elif (x1d >= 0.0) == (-dx >= 0.0):
            draw_start = False
        elif (-y1d >= 0.0) != (dy >= 0.0):
            draw_start = True
        else:
            yi = _f32(_f32(y1 - np.floor(y1)) + _f32(x1d * slope))
            draw_start = 0.0 < yi < 1.0
        if _f32(abs(x2d) + abs(y2d)) < 0.5:
            draw_end = False
        elif (x2d >= 0.0) != (-dx >= 0.0):
            draw_end = False
        elif (-y2d >= 0.0) == (dy >= 0.0):
            draw_end = True
        else:
            yi = _f32(_f32(y2 - np.floor(y2)) + _f32(x2d * slope))
            draw_end = 0.0 < yi < 1.0
        # Shift an end by half a pixel along x when the quad would get its pixel wrong.
        if dx < 0.0:
            x1, y1, x2, y2 = x2, y2, x1, y1
            if (x1d <= 0.0) != draw_start:
                xoe = _f32(-x1d - 0.5)
                yoe = _f32(xoe * slope)
            if (x2d >= 0.0) != draw_end:
                xo = _f32(-x2d - 0.5)
                yo = _f32(xo * slope)
        else:
            if (x1d > 0.0) != draw_start:
                xo = _f32(-x1d + 0.5)
                yo = _f32(xo * slope)
            if (x2d <= 0.0) != draw_end:
                xoe = _f32(-x2d + 0.5)
                yoe = _f32(xoe * slope)
        a = _snap(_f32(_f32(x1 + xo) - 0.5))
        b = _snap(_f32(_f32(x2 + xoe) - 0.5))
        ya = _snap(_f32(_f32(y1 + yo) - 0.5))
        yb = _snap(_f32(_f32(y2 + yoe) - 0.5))
        xq[0] = a
        xq[1] = b
        xq[2] = b
        xq[3] = a
        yq[0] = ya - half_width
        yq[1] = yb - half_width
        yq[2] = yb + half_width
        yq[3] = ya + half_width
        return True
    slope = _f32(dx / dy)
    if x2d == -0.5 and dx < 0.0:
        x2d = 0.5
    if _f32(abs(x1d) + abs(y1d)) < 0.5:
        draw_start = True
    elif (-y1d >= 0.0) == (dy >= 0.0):
        draw_start = False
    elif (x1d >= 0.0) != (-dx >= 0.0):
        draw_start = True
    else:
        xi = _f32(_f32(x1 - np.floor(x1)) + _f32(y1d * slope))
        draw_start = 0.0 < xi < 1.0
    if _f32(abs(x2d) + abs(y2d)) < 0.5:
        draw_end = False
    elif (-y2d >= 0.0) != (dy >= 0.0):
        draw_end = False
    elif (x2d >= 0.0) == (-dx >= 0.0):
        draw_end = True
    else:
        xi = _f32(_f32(x2 - np.floor(x2)) + _f32(y2d * slope))
        draw_end = 0.0 <= xi < 1.0  # sic: llvmpipe's end test is inclusive at 0 here
    if dy > 0.0:
        x1, y1, x2, y2 = x2, y2, x1, y1
        if (y1d >= 0.0) != draw_start:
            yoe = _f32(-y1d + 0.5)
            xoe = _f32(yoe * slope)
        if (y2d <= 0.0) != draw_end:
            yo = _f32(-y2d + 0.5)
            xo = _f32(yo * slope)
    else:
        if (y1d < 0.0) != draw_start:
            yo = _f32(-y1d - 0.5)
            xo = _f32(yo * slope)
        if (y2d >= 0.0) != draw_end:
            yoe = _f32(-y2d - 0.5)
            xoe = _f32(yoe * slope)
    a = _snap(_f32(_f32(x1 + xo) - 0.5))
    b = _snap(_f32(_f32(x2 + xoe) - 0.5))
    ya = _snap(_f32(_f32(y1 + yo) - 0.5))
    yb = _snap(_f32(_f32(y2 + yoe) - 0.5))
    xq[0] = a - half_width
    xq[1] = b - half_width
    xq[2] = b + half_width
    xq[3] = a + half_width
    yq[0] = ya
    yq[1] = yb
    yq[2] = yb
    yq[3] = ya
    return True


@numba.njit("float64(float64, float64, float64, float64)", cache=True)
def _gradient(a1: float, a2: float, d: float, ooa: float) -> float:
    """llvmpipe linear_coef gradient in float32: (a1 - a2) * d * (1 / |v1 - v2|^2)."""
    return _f32(_f32(_f32(a1 - a2) * d) * ooa)


@numba.njit("float64(float64, float64, float64, float64, float64)", cache=True)
def _plane_a0(a1: float, gx: float, gy: float, x1: float, y1: float) -> float:
    """llvmpipe linear_coef a0 in float32: the plane's value at pixel index (0, 0), so that
    a(i, j) = a0 + gx i + gy j is the value at the centre of pixel (i, j)."""
    return _f32(a1 - _f32(_f32(gx * _f32(x1 - 0.5)) + _f32(gy * _f32(y1 - 0.5))))


@numba.njit(
    "void(float64[:,:,::1], float64[:,:,::1], uint8[:,:,::1], uint32[:,::1], boolean, int64,"
    " boolean, boolean[::1], float64)",
    cache=True,
    error_model="numpy",
)
def raster_lines(
    window: np.ndarray,
    varyings: np.ndarray,
    color_buffer: np.ndarray,
    depth_buffer: np.ndarray,
    depth_test: bool,
    depth_func: int,
    depth_mask: bool,
    color_mask: np.ndarray,
    width: float,
) -> None:
    """Rasterise aliased lines of glLineWidth `width` in submission order (GL 2.1 section 3.4).

    window (L, 2, 4) float64 [x_w, y_w, z_w, w_c] per endpoint; varyings (L, 2, 8) float64
    [primary RGBA, secondary RGB, unused]; color_buffer (H, W, 4) uint8 and depth_buffer
    (H, W) uint32 (24-bit) updated in place; depth_func 0..7 (GL_NEVER + code); color_mask
    (4,) bool.  Lines with a non-finite coordinate, w_c <= 0 or |x_w|, |y_w| > MAX_COORD are
    skipped (clip first).  Flat shading: give both endpoints the provoking vertex's colour.
    """
    h = depth_buffer.shape[0]
    w = depth_buffer.shape[1]
    if depth_test and depth_func == DEPTH_NEVER:
        return
    write_depth = depth_test and depth_mask
    xq = np.zeros(4, np.int64)
    yq = np.zeros(4, np.int64)
    half_width = integer_width(width, False) * FIXED_ONE // 2
    hf = np.float64(h)
    for li in range(window.shape[0]):
        ok = True
        for e in range(2):
            if not (abs(window[li, e, 0]) <= MAX_COORD and abs(window[li, e, 1]) <= MAX_COORD
                    and abs(window[li, e, 2]) < np.inf and window[li, e, 3] > 0.0
                    and window[li, e, 3] < np.inf):
                ok = False
        if not ok:
            continue
        x1 = _f32(window[li, 0, 0])
        x2 = _f32(window[li, 1, 0])
        # y-down frame; the subtraction is exact for y_w from to_window_f32 (H - y_d).
        y1 = _f32(hf - window[li, 0, 1])
        y2 = _f32(hf - window[li, 1, 1])
        if not setup_line(x1, y1, x2, y2, xq, yq, half_width):
            continue
        # Bounding box (llvmpipe rounding for the bottom-edge convention), clipped to the buffer.
        px0 = max((min(min(xq[0], xq[1]), min(xq[2], xq[3])) + FIXED_ONE - 1) >> FIXED_ORDER, 0)
        px1 = min(((max(max(xq[0], xq[1]), max(xq[2], xq[3])) + FIXED_ONE - 1) >> FIXED_ORDER)
                  - 1, w - 1)
        py0 = max((min(min(yq[0], yq[1]), min(yq[2], yq[3])) + FIXED_ONE) >> FIXED_ORDER, 0)
        py1 = min(((max(max(yq[0], yq[1]), max(yq[2], yq[3])) + FIXED_ONE) >> FIXED_ORDER) - 1,
                  h - 1)
        if px0 > px1 or py0 > py1:
            continue
        # Attribute planes along the major axis, anchored at the first vertex (see module doc).
        dx = _f32(x1 - x2)
        dy = _f32(y1 - y2)
        ooa = _f32(1.0 / _f32(_f32(dx * dx) + _f32(dy * dy)))
        if abs(dx) >= abs(dy):
            m = _f32(dy / dx)
            ddx = _f32(dx * _f32(1.0 + _f32(m * m)))
            ddy = 0.0
        else:
            m = _f32(dx / dy)
            ddx = 0.0
            ddy = _f32(dy * _f32(1.0 + _f32(m * m)))
        z1 = _f32(window[li, 0, 2])
        z2 = _f32(window[li, 1, 2])
        zgx = _gradient(z1, z2, ddx, ooa)
        zgy = _gradient(z1, z2, ddy, ooa)
        z0 = _plane_a0(z1, zgx, zgy, x1, y1)
        iw1 = _f32(1.0 / window[li, 0, 3])
        iw2 = _f32(1.0 / window[li, 1, 3])
        wgx = _gradient(iw1, iw2, ddx, ooa)
        wgy = _gradient(iw1, iw2, ddy, ooa)
        w0 = _plane_a0(iw1, wgx, wgy, x1, y1)
        c1 = np.empty(4)
        cgx = np.empty(4)
        cgy = np.empty(4)
        const = np.empty(4, np.bool_)
        for ch in range(4):
            a = varyings[li, 0, ch]
            b = varyings[li, 1, ch]
            if ch < 3:
                a += varyings[li, 0, 4 + ch]
                b += varyings[li, 1, 4 + ch]
            const[ch] = a == b
            if const[ch]:
                c1[ch] = a
            else:
                # Perspective-correct: the plane of colour / w (divided by the 1/w plane).
                a = _f32(a * iw1)
                b = _f32(b * iw2)
                cgx[ch] = _gradient(a, b, ddx, ooa)
                cgy[ch] = _gradient(a, b, ddy, ooa)
                c1[ch] = _plane_a0(a, cgx[ch], cgy[ch], x1, y1)
        # Edge functions E_k = c_k + 256 dcdy_k j - 256 dcdx_k i > 0 (bias makes inclusive
        # edges >= 0); per row each gives a bound on i.
        for j in range(py0, py1 + 1):
            lo = px0
            hi = px1
            for k in range(4):
                n = (k + 1) & 3
                dcdy = xq[k] - xq[n]
                dcdx = yq[k] - yq[n]
                c = dcdx * xq[k] - dcdy * yq[k]
                if dcdx < 0 or (dcdx == 0 and dcdy < 0):
                    c += 1
                mrow = c + dcdy * FIXED_ONE * j
                d = dcdx * FIXED_ONE
                if d > 0:
                    hi = min(hi, (mrow - 1) // d)
                elif d < 0:
                    lo = max(lo, (-mrow) // (-d) + 1)
                elif mrow <= 0:
                    hi = lo - 1
            if lo > hi:
                continue
            row = h - 1 - j
            for i in range(lo, hi + 1):
                zi = float_to_unorm24(z0 + zgx * i + zgy * j)
                if depth_test:
                    if not depth_passes(depth_func, zi, depth_buffer[row, i]):
                        continue
                    if write_depth:
                        depth_buffer[row, i] = zi
                iw = w0 + wgx * i + wgy * j
                for ch in range(4):
                    if not color_mask[ch]:
                        continue
                    if const[ch]:
                        val = c1[ch]
                    else:
                        val = (c1[ch] + cgx[ch] * i + cgy[ch] * j) / iw
                    color_buffer[row, i, ch] = float_to_unorm8(val)


@numba.njit(
    "void(float64[:,::1], float64[:,::1], uint8[:,:,::1], uint32[:,::1], boolean, int64,"
    " boolean, boolean[::1], float64)",
    cache=True,
    error_model="numpy",
)
def raster_points(
    window: np.ndarray,
    varyings: np.ndarray,
    color_buffer: np.ndarray,
    depth_buffer: np.ndarray,
    depth_test: bool,
    depth_func: int,
    depth_mask: bool,
    color_mask: np.ndarray,
    size: float,
) -> None:
    """Rasterise aliased points of glPointSize `size` in submission order (GL 2.1 section
    3.3.1).

    window (P, 4) float64 [x_w, y_w, z_w, w_c]; varyings (P, 8) float64; buffers, depth and
    mask arguments as :func:`raster_lines`.  llvmpipe's legacy rule, in its y-down frame on
    the 8-bit sub-pixel grid with a = snap(x), b = snap(y_d) - 1: a point of integer size n
    covers columns from floor(a) - (n - 1) / 2 (odd n) or floor(a + 1/2) - n / 2 (even n), n
    of them, and the rows from b likewise; size 1 is column floor(x), row floor(y_d - 1/256),
    i.e. boundary points go right and up in GL terms.  Clip points first
    (:func:`softgl.pipeline.clip_lines.clip_points`: a point is dropped with its centre).
    """
    h = depth_buffer.shape[0]
    w = depth_buffer.shape[1]
    if depth_test and depth_func == DEPTH_NEVER:
        return
    n = integer_width(size, True)
    hf = np.float64(h)
    for pi in range(window.shape[0]):
        x = window[pi, 0]
        y = window[pi, 1]
        if not (abs(x) <= MAX_COORD and abs(y) <= MAX_COORD and abs(window[pi, 2]) < np.inf):
            continue
        a = _snap(x)
        b = _snap(_f32(hf - y)) - 1
        if n & 1:
            col0 = (a >> FIXED_ORDER) - (n - 1) // 2
            row0 = (b >> FIXED_ORDER) - (n - 1) // 2
        else:
            col0 = ((a + FIXED_ONE // 2) >> FIXED_ORDER) - n // 2
            row0 = ((b + FIXED_ONE // 2) >> FIXED_ORDER) - n // 2
        zi = float_to_unorm24(_f32(window[pi, 2]))
        rgba = np.empty(4, np.uint8)
        for ch in range(4):
            val = varyings[pi, ch]
            if ch < 3:
                val += varyings[pi, 4 + ch]
            rgba[ch] = float_to_unorm8(val)
        # rows row0 .. row0 + n - 1 of the y-down frame are buffer rows h - 1 - r
        for r in range(max(row0, 0), min(row0 + n, h)):
            row = h - 1 - r
            for col in range(max(col0, 0), min(col0 + n, w)):
                if depth_test:
                    if not depth_passes(depth_func, zi, depth_buffer[row, col]):
                        continue
                    if depth_mask:
                        depth_buffer[row, col] = zi
                for ch in range(4):
                    if color_mask[ch]:
                        color_buffer[row, col, ch] = rgba[ch]
