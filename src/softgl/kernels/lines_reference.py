"""Readable numpy twin of :mod:`softgl.kernels.lines` (the test oracle).

Same contract and frames as :func:`softgl.kernels.lines.raster_lines` /
:func:`softgl.kernels.lines.raster_points`: window coordinates with origin bottom-left,
buffers indexed ``[row, column]`` with row 0 at the bottom.  Internally, as llvmpipe does,
geometry is handled in the *y-down* frame the gallium state tracker hands the driver for a
window-system framebuffer (OSMesa's): ``y_d = H - y_w`` and buffer row ``H - 1 - r_d``.

Where the kernel walks exact integer spans row by row, this twin evaluates the four integer
edge functions of each line's quad at every sample of its bounding box, and the endpoint
("diamond exit") setup is written out separately in plain float32 scalar code, so both
the setup and the coverage computations are independent of the kernel's.
"""
from __future__ import annotations

import numpy as np

from softgl.kernels.raster import DEPTH_NEVER, FIXED_ONE, FIXED_ORDER, MAX_COORD
from softgl.kernels.raster_reference import _COMPARE, unorm8_reference, unorm24_reference

def _f(x: float) -> float:
    """Round to float32 (llvmpipe's setup arithmetic), returned as a Python float."""
    return float(np.float32(x))


def _snap(a: float) -> int:
    """llvmpipe subpixel_snap: rint(256 * a) with ties to even."""
    return int(np.rint(np.float32(FIXED_ONE) * np.float32(a)))


def _sign(x: float) -> bool:
    """llvmpipe's sign(): True for x >= 0."""
    return x >= 0


def width_reference(width: float, point: bool) -> int:
    """The integer width of an aliased line / size of a point, clamped to [1, 255] and rounded
    to nearest as llvmpipe does: a line width with halves up, a point size on the 8-bit
    sub-pixel grid with halves down."""
    w = min(max(_f(width), 1.0), 255.0)
    if not point:
        return int(_f(w + 0.5) // 1)
    return max(1, int(np.ceil(_snap(w) / FIXED_ONE - 0.5)))


def line_setup_reference(x1: float, y1: float, x2: float, y2: float, width: int = 1):
    """llvmpipe line setup in the y-down frame (Mesa 22.3 ``lp_setup_line.c``).

    (x1, y1) -> (x2, y2): endpoint window coordinates with y already flipped (y_d); width
    the integer line width (the quad's extent along the minor axis).
    Returns ``None`` for a zero-length line, else ``(X (4,), Y (4,), major)`` with X, Y the
    fixed-point corners of the quad whose covered samples are the line's fragments (after
    the diamond-exit adjustment of both ends) and major ``"x"`` or ``"y"``.
    """
    half = width * FIXED_ONE // 2
    x1, y1, x2, y2 = _f(x1), _f(y1), _f(x2), _f(y2)
    dx = _f(x1 - x2)
    dy = _f(y1 - y2)
    if _f(_f(dx * dx) + _f(dy * dy)) == 0.0:
        return None
    x1d = _f(_f(x1 - np.floor(x1)) - 0.5)
    y1d = _f(_f(y1 - np.floor(y1)) - 0.5)
    x2d = _f(_f(x2 - np.floor(x2)) - 0.5)
    y2d = _f(_f(y2 - np.floor(y2)) - 0.5)
    xo = yo = xoe = yoe = 0.0
    if abs(dx) >= abs(dy):
        slope = _f(dy / dx)
        if y2d == -0.5 and dy < 0:
            y2d = 0.5
        # Start pixel drawn iff the line leaves its diamond (GL 2.1 section 3.4.1).
        if _f(abs(x1d) + abs(y1d)) < 0.5:
            draw_start = True
        elif _sign(x1d) == _sign(-dx):
            draw_start = False
        elif _sign(-y1d) != _sign(dy):
            draw_start = True
        else:
            yi = _f(_f(y1 - np.floor(y1)) + _f(x1d * slope))
            draw_start = 0.0 < yi < 1.0
        if _f(abs(x2d) + abs(y2d)) < 0.5:
            draw_end = False
        elif _sign(x2d) != _sign(-dx):
            draw_end = False
        elif _sign(-y2d) == _sign(dy):
            draw_end = True
        else:
            yi = _f(_f(y2 - np.floor(y2)) + _f(x2d * slope))
            draw_end = 0.0 < yi < 1.0
        if dx < 0:
            x1, y1, x2, y2 = x2, y2, x1, y1
            if (x1d <= 0) != draw_start:
                xoe = _f(-x1d - 0.5)
                yoe = _f(xoe * slope)
            if (x2d >= 0) != draw_end:
                xo = _f(-x2d - 0.5)
                yo = _f(xo * slope)
        else:
            if (x1d > 0) != draw_start:
                xo = _f(-x1d + 0.5)
                yo = _f(xo * slope)
            if (x2d <= 0) != draw_end:
                xoe = _f(-x2d + 0.5)
                yoe = _f(xoe * slope)
        a = _snap(_f(_f(x1 + xo) - 0.5))
        b = _snap(_f(_f(x2 + xoe) - 0.5))
        ya = _snap(_f(_f(y1 + yo) - 0.5))
        yb = _snap(_f(_f(y2 + yoe) - 0.5))
        return (np.array([a, b, b, a]), np.array([ya - half, yb - half, yb + half, ya + half]),
                "x")
    slope = _f(dx / dy)
    if x2d == -0.5 and dx < 0:
        x2d = 0.5
    if _f(abs(x1d) + abs(y1d)) < 0.5:
        draw_start = True
    elif _sign(-y1d) == _sign(dy):
        draw_start = False
    elif _sign(x1d) != _sign(-dx):
        draw_start = True
    else:
        xi = _f(_f(x1 - np.floor(x1)) + _f(y1d * slope))
        draw_start = 0.0 < xi < 1.0
    if _f(abs(x2d) + abs(y2d)) < 0.5:
        draw_end = False
    elif _sign(-y2d) != _sign(dy):
        draw_end = False
    elif _sign(x2d) == _sign(-dx):
        draw_end = True
    else:
        xi = _f(_f(x2 - np.floor(x2)) + _f(y2d * slope))
        draw_end = 0.0 <= xi < 1.0
    if dy > 0:
        x1, y1, x2, y2 = x2, y2, x1, y1
        if (y1d >= 0) != draw_start:
            yoe = _f(-y1d + 0.5)
            xoe = _f(yoe * slope)
        if (y2d <= 0) != draw_end:
            yo = _f(-y2d + 0.5)
            xo = _f(yo * slope)
    else:
        if (y1d < 0) != draw_start:
            yo = _f(-y1d - 0.5)
            xo = _f(yo * slope)
        if (y2d >= 0) != draw_end:
            yoe = _f(-y2d - 0.5)
            xoe = _f(yoe * slope)
    a = _snap(_f(_f(x1 + xo) - 0.5))
    b = _snap(_f(_f(x2 + xoe) - 0.5))
    ya = _snap(_f(_f(y1 + yo) - 0.5))
    yb = _snap(_f(_f(y2 + yoe) - 0.5))
    return (np.array([a - half, b - half, b + half, a + half]), np.array([ya, yb, yb, ya]),
            "y")


def quad_coverage_reference(xq: np.ndarray, yq: np.ndarray, width: int, height: int):
    """Samples covered by llvmpipe's 4-plane line quad, in the y-down frame.

    xq, yq (4,) int fixed-point corners.  Returns (px, py_down) int64 arrays.  The bounding
    box rounding and the fill rule are llvmpipe's with the bottom-edge convention: left
    edges and (y-down) bottom edges own the samples on them.
    """
    x0 = max((int(xq.min()) + FIXED_ONE - 1) >> FIXED_ORDER, 0)
    x1 = min(((int(xq.max()) + FIXED_ONE - 1) >> FIXED_ORDER) - 1, width - 1)
    y0 = max((int(yq.min()) + FIXED_ONE) >> FIXED_ORDER, 0)
    y1 = min(((int(yq.max()) + FIXED_ONE) >> FIXED_ORDER) - 1, height - 1)
    if x0 > x1 or y0 > y1:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    jj, ii = np.mgrid[y0:y1 + 1, x0:x1 + 1].astype(np.int64)
    inside = np.ones(ii.shape, dtype=bool)
    for k in range(4):
        n = (k + 1) % 4
        dcdy = int(xq[k] - xq[n])
        dcdx = int(yq[k] - yq[n])
        c = dcdx * int(xq[k]) - dcdy * int(yq[k])
        if dcdx < 0 or (dcdx == 0 and dcdy < 0):
            c += 1
        inside &= c + dcdy * FIXED_ONE * jj - dcdx * FIXED_ONE * ii > 0
    return ii[inside], jj[inside]


def _line_coef(a1: float, a2: float, ddx: float, ddy: float, ooa: float):
    """llvmpipe linear_coef gradients in float32: (da/dx, da/dy)."""
    da = _f(a1 - a2)
    return _f(_f(da * ddx) * ooa), _f(_f(da * ddy) * ooa)


def raster_lines_reference(window, varyings, color_buffer, depth_buffer, depth_test: bool,
                           depth_func: int, depth_mask: bool, color_mask, width: float = 1.0) -> None:
    """Numpy twin of :func:`softgl.kernels.lines.raster_lines` (same arguments, in place)."""
    h, w = depth_buffer.shape
    cmask = np.asarray(color_mask, dtype=bool)
    if depth_test and depth_func == DEPTH_NEVER:
        return
    for li in range(window.shape[0]):
        p = window[li]
        if not (np.all(np.abs(p[:, :2]) <= MAX_COORD) and np.all(np.isfinite(p[:, 2]))
                and np.all(p[:, 3] > 0) and np.all(np.isfinite(p[:, 3]))):
            continue
        x1, x2 = _f(p[0, 0]), _f(p[1, 0])
        y1, y2 = _f(h - p[0, 1]), _f(h - p[1, 1])  # y-down frame
        setup = line_setup_reference(x1, y1, x2, y2, width_reference(width, False))
        if setup is None:
            continue
        xq, yq, major = setup
        px, pyd = quad_coverage_reference(xq, yq, w, h)
        if px.size == 0:
            continue
        # Attribute planes along the major axis only ("preferred wide-lines formula" of
        # llvmpipe: da/dx = (a1 - a2) / dx for x-major lines), anchored at vertex 1.
        dx = _f(x1 - x2)
        dy = _f(y1 - y2)
        ooa = _f(1.0 / _f(_f(dx * dx) + _f(dy * dy)))
        if major == "x":
            ddx, ddy = _f(dx * _f(1.0 + _f(_f(dy / dx) * _f(dy / dx)))), 0.0
        else:
            ddx, ddy = 0.0, _f(dy * _f(1.0 + _f(_f(dx / dy) * _f(dx / dy))))
        def interp(a1, a2):
            # llvmpipe's plane a0 + da/dx i + da/dy j (pixel indices), a0 rounded to float32.
            gx, gy = _line_coef(a1, a2, ddx, ddy, ooa)
            a0 = _f(a1 - _f(_f(gx * _f(x1 - 0.5)) + _f(gy * _f(y1 - 0.5))))
            return a0 + gx * px + gy * pyd

        z = interp(_f(p[0, 2]), _f(p[1, 2]))
        zi = unorm24_reference(z)
        rows = h - 1 - pyd
        keep = np.ones(px.shape, dtype=bool)
        if depth_test:
            keep = _COMPARE[depth_func](zi, depth_buffer[rows, px])
            if depth_mask:
                depth_buffer[rows[keep], px[keep]] = zi[keep]
        iw1, iw2 = _f(1.0 / p[0, 3]), _f(1.0 / p[1, 3])
        iw = interp(iw1, iw2)
        v = varyings[li]
        for ch in range(4):
            if not cmask[ch]:
                continue
            c1 = v[0, ch] + (v[0, 4 + ch] if ch < 3 else 0.0)
            c2 = v[1, ch] + (v[1, 4 + ch] if ch < 3 else 0.0)
            if c1 == c2:
                val = np.full(px.shape, c1)
            else:
                # Perspective-correct (colour / w interpolated, then divided by 1 / w).
                val = interp(_f(c1 * iw1), _f(c2 * iw2)) / iw
            color_buffer[rows[keep], px[keep], ch] = unorm8_reference(val[keep])


def point_pixel_reference(x: float, y: float, height: int) -> tuple[int, int]:
    """(column, row) of the pixel a size-1 point at window (x, y) lights, llvmpipe style.

    llvmpipe's legacy GL point rule (GL 2.1 section 3.3.1) in its y-down frame: the
    fixed-point position without the half-pixel offset, y biased by one unit for the
    bottom-left convention, floored.  In GL terms: a point on a pixel corner lights the
    pixel above-right of it.
    """
    col = _snap(_f(x)) >> FIXED_ORDER
    yd = _f(height - y)
    row_d = (_snap(yd) - 1) >> FIXED_ORDER
    return col, height - 1 - row_d


def point_square_reference(x: float, y: float, height: int, size: float):
    """(columns, rows) ranges a point of `size` at window (x, y) covers, llvmpipe style: an
    odd n x n square centred on the size-1 pixel, an even one centred on the pixel corner
    nearest the position (in llvmpipe's y-down frame, y biased as for size 1)."""
    n = width_reference(size, True)
    if n % 2:
        col, row = point_pixel_reference(x, y, height)
        return range(col - n // 2, col + n // 2 + 1), range(row - n // 2, row + n // 2 + 1)
    corner_x = int(np.floor(_snap(_f(x)) / FIXED_ONE + 0.5))
    corner_yd = int(np.floor((_snap(_f(height - y)) - 1) / FIXED_ONE + 0.5))
    rows_d = range(corner_yd - n // 2, corner_yd + n // 2)
    return range(corner_x - n // 2, corner_x + n // 2), range(height - rows_d[-1] - 1, height - rows_d[0])


def raster_points_reference(window, varyings, color_buffer, depth_buffer, depth_test: bool,
                            depth_func: int, depth_mask: bool, color_mask, size: float = 1.0) -> None:
    """Numpy twin of :func:`softgl.kernels.lines.raster_points` (same arguments, in place)."""
    h, w = depth_buffer.shape
    cmask = np.asarray(color_mask, dtype=bool)
    if depth_test and depth_func == DEPTH_NEVER:
        return
    for pi in range(window.shape[0]):
        p = window[pi]
        if not (np.all(np.abs(p[:2]) <= MAX_COORD) and np.isfinite(p[2])):
            continue
        cols, rows = point_square_reference(p[0], p[1], h, size)
        zi = unorm24_reference(np.array([_f(p[2])]))
        v = varyings[pi]
        out = unorm8_reference(np.array([v[0] + v[4], v[1] + v[5], v[2] + v[6], v[3]]))
        for row in rows:
            for col in cols:
                if not (0 <= col < w and 0 <= row < h):
                    continue
                if depth_test:
                    if not _COMPARE[depth_func](zi, depth_buffer[row:row + 1, col])[0]:
                        continue
                    if depth_mask:
                        depth_buffer[row, col] = zi[0]
                color_buffer[row, col, cmask] = out[cmask]
