"""Triangle rasteriser kernel (numba): coverage, interpolation, depth test, colour write.

Frame: *window coordinates* as GL defines them (GL 2.1 section 2.11 / 3.5): x_w, y_w in pixels
with the origin at the bottom-left corner of the framebuffer, pixel (i, j) covering
[i, i+1) x [j, j+1) and sampled at its centre (i + 0.5, j + 0.5); z_w already mapped by
glDepthRange into [0, 1].  Buffers are indexed ``[row, column]`` with row 0 the bottom row.

What is reproduced from Mesa llvmpipe (Mesa 22.3, ``lp_setup_tri.c`` / ``lp_rast_tri*.c`` /
``lp_bld_interp.c``), verified against OSMesa in ``tests/kernels/test_raster.py``
(coverage, colour and depth conversion pixel-for-pixel):

* Vertex positions are snapped to fixed point with 8 sub-pixel bits *after* subtracting the
  half-pixel centre offset: ``X = rint(float32(float32(x_w) - 0.5) * 256)`` with
  round-half-to-even (SSE ``cvtps2dq``).  Pixel (i, j) is then sampled at the integer point
  (256 i, 256 j) of that fixed-point space, so all coverage decisions are exact integer math.
* A triangle whose fixed-point area is 0 produces no fragments; otherwise it is reoriented to
  counter-clockwise (in GL's y-up frame) and a sample is inside when every edge function
  E = dx * (Y - ay) - dy * (X - ax) is > 0, or == 0 on an *inclusive* edge.  With GL's
  lower-left origin llvmpipe's "bottom edge rule" applies: in the y-up frame, edges going
  down (dy < 0, i.e. left edges of a CCW triangle) and horizontal edges going right (dy == 0,
  dx > 0, i.e. bottom edges) are inclusive; right and top edges are exclusive.  Edges shared
  by two triangles are therefore drawn exactly once.
* Attributes use plane equations set up from the *unsnapped* (float) vertex positions,
  evaluated at the pixel centre.  Colours are interpolated perspective-correctly: 1/w_c is
  interpolated linearly in window space and each attribute is (a/w)_interp / (1/w)_interp.
  Depth z_w is interpolated linearly in window space (GL 2.1 section 3.5.1, eq. 3.10), clamped
  to [0, 1].  (llvmpipe does this in float32 with its own evaluation order; our float64
  depth agrees with its to a few units of 2^-24, colours to at most 1/255 on rare pixels.)
* Colour sum (GL 2.1 section 3.9): rgb = clamp(primary + secondary), alpha = primary alpha.
* Colour to UNORM8: ``rint(float32(c) * 255.0f)`` (round-half-even, float32 product).
* Depth to UNORM24: ``rint(float32(z) * 16777215.0f)`` (round-half-even, float32 product).

Structure: :func:`raster_rows` walks indexed triangles (corner indices into per-vertex
window coordinates and colours, as the vertex stages leave them), decides each one's facing,
culling and colours, sets it up (:func:`setup_one`: fixed-point CCW vertices, clipped bounding
box, fill-rule biases, attribute gradients), finds each row's covered span exactly with
integer edge functions, and shades the span without branches (:func:`_shade_span`).
Triangles are processed in submission order in every row band, so bands can run in parallel
threads with bit-identical results.

Public entry points: :func:`raster_indexed` (the pipeline's), and :func:`raster_triangles` /
:func:`raster_triangles_parallel` for triangles given as (T, 3, 4) window and (T, 3, 8)
varyings arrays.  :func:`setup_triangles` and :func:`row_span` serve kernels that walk
triangles more than once (kernels/phong.py).  The readable numpy twin is
:func:`softgl.kernels.raster_reference.raster_triangles_reference`.
"""
from __future__ import annotations

from enum import IntEnum

import numba
import numpy as np

from .triangles import CULL_BACK, CULL_BOTH, CULL_FRONT, CULL_NONE

# Depth comparison codes: GL_NEVER .. GL_ALWAYS minus 0x0200 (GL 2.1 section 4.1.5).
DEPTH_NEVER = 0
DEPTH_LESS = 1
DEPTH_EQUAL = 2
DEPTH_LEQUAL = 3
DEPTH_GREATER = 4
DEPTH_NOTEQUAL = 5
DEPTH_GEQUAL = 6
DEPTH_ALWAYS = 7


class DepthFunc(IntEnum):
    """glDepthFunc's comparisons by name, valued as the kernels' DEPTH_* codes."""
    NEVER = DEPTH_NEVER
    LESS = DEPTH_LESS
    EQUAL = DEPTH_EQUAL
    LEQUAL = DEPTH_LEQUAL
    GREATER = DEPTH_GREATER
    NOTEQUAL = DEPTH_NOTEQUAL
    GEQUAL = DEPTH_GEQUAL
    ALWAYS = DEPTH_ALWAYS


FIXED_ORDER = 8
"""llvmpipe's sub-pixel precision: 8 fractional bits."""
FIXED_ONE = 1 << FIXED_ORDER
PIXEL_OFFSET = 0.5
"""GL's half-pixel centres: llvmpipe subtracts this before snapping (``pixel_offset``)."""
MAX_COORD = float(1 << 20)
"""Triangles with |x_w| or |y_w| beyond this are skipped so int64 edge math cannot overflow
(Mesa's GL_MAX_VIEWPORT_DIMS is 16384, so clipped geometry never gets near it)."""
DEPTH_MAX = (1 << 24) - 1
"""Largest value of the 24-bit depth buffer (depth 1.0)."""

N_VARYINGS = 8
"""varyings layout: [0:4] primary RGBA, [4:7] secondary RGB, [7] unused."""

_F32_255 = np.float32(255.0)
_F32_DEPTH = np.float32(DEPTH_MAX)


@numba.njit("int64(float64)", cache=True)
def snap(coord: float) -> int:
    """Window coordinate (pixels) -> llvmpipe fixed point: rint((f32(c) - 0.5) * 256), ties even."""
    c32 = np.float32(coord) - np.float32(PIXEL_OFFSET)
    return np.int64(np.rint(c32 * np.float32(FIXED_ONE)))


@numba.njit("int64(int64, int64)", cache=True)
def _ceil_div(a: int, b: int) -> int:
    """ceil(a / b) for b > 0 (exact integer)."""
    return -((-a) // b)


@numba.njit(cache=True)
def _unorm8(c: float) -> int:
    """Clamp c to [0, 1] (fmax/fmin: NaN -> 0, no branches) and convert as llvmpipe does:
    rint(f32(c) * 255f), as an int32."""
    c = np.fmin(np.fmax(c, 0.0), 1.0)
    return np.int32(np.rint(np.float32(c) * _F32_255))


@numba.njit(cache=True)
def _unorm24(z: float) -> int:
    """Clamp z to [0, 1] (NaN -> 0, no branches) and convert to 24-bit depth:
    rint(f32(z) * (2^24 - 1)f), as an int32."""
    z = np.fmin(np.fmax(z, 0.0), 1.0)
    return np.int32(np.rint(np.float32(z) * _F32_DEPTH))


@numba.njit("uint8(float64)", cache=True)
def float_to_unorm8(c: float) -> int:
    """:func:`_unorm8` as the colour buffer's uint8."""
    return np.uint8(_unorm8(c))


@numba.njit("uint32(float64)", cache=True)
def float_to_unorm24(z: float) -> int:
    """:func:`_unorm24` as the depth buffer's uint32."""
    return np.uint32(_unorm24(z))


@numba.njit("boolean(int64, uint32, uint32)", cache=True)
def depth_passes(func: int, frag: int, stored: int) -> bool:
    """GL 2.1 section 4.1.5: compare the fragment's depth with the stored one using `func`."""
    if func == DEPTH_LESS:
        return frag < stored
    if func == DEPTH_LEQUAL:
        return frag <= stored
    if func == DEPTH_GREATER:
        return frag > stored
    if func == DEPTH_GEQUAL:
        return frag >= stored
    if func == DEPTH_EQUAL:
        return frag == stored
    if func == DEPTH_NOTEQUAL:
        return frag != stored
    if func == DEPTH_ALWAYS:
        return True
    return False


# Per-triangle setup records (see setup_triangles).
I_PY0, I_PY1, I_PX0, I_PX1 = 0, 1, 2, 3      # inclusive pixel bounding box (py0 > py1: none)
I_AX, I_AY, I_BX, I_BY, I_CX, I_CY = 4, 5, 6, 7, 8, 9   # CCW fixed-point vertices
I_BIAS0, I_BIAS1, I_BIAS2 = 10, 11, 12       # fill-rule bias of edges A->B, B->C, C->A
N_ISETUP = 13
F_X0, F_Y0, F_L1DX, F_L1DY, F_L2DX, F_L2DY, F_IW0, F_IW1, F_IW2 = range(9)
N_FSETUP = 9


@numba.njit("int64(int64, int64)", cache=True)
def _fill_bias(dx: int, dy: int) -> int:
    """1 for an inclusive edge of a CCW triangle (llvmpipe, GL lower-left origin), else 0.

    Edges going down (left edges) and horizontal edges going right (bottom edges) own the
    samples exactly on them; "E + bias > 0" then means "E >= 0"."""
    if dy < 0 or (dy == 0 and dx > 0):
        return 1
    return 0


@numba.njit(cache=True, error_model="numpy", inline="always")
def setup_one(x0f: float, y0f: float, z0: float, q0: float, x1f: float, y1f: float, z1: float,
              q1: float, x2f: float, y2f: float, z2: float, q2: float, width: int, height: int):
    """Triangle setup from three window vertices (x_w, y_w, z_w, w_c): snapping, culling of
    unrasterisable triangles, CCW edges, attribute planes.

    Returns (ints, floats): ints the 13 int64 values of an isetup record (bounding box clipped
    to the width x height buffer, CCW fixed-point vertices, fill biases), floats the 9 float64
    values of an fsetup record (float vertex 0, screen-barycentric gradients of vertices 1 and
    2, 1/w_c). Triangles that produce no fragments (degenerate in fixed point, non-finite,
    w_c <= 0, off the buffer, beyond MAX_COORD) get an empty box (ints[0] > ints[1]).
    """
    empty = (np.int64(1), np.int64(0), np.int64(0), np.int64(0), np.int64(0), np.int64(0),
             np.int64(0), np.int64(0), np.int64(0), np.int64(0), np.int64(0), np.int64(0),
             np.int64(0))
    no_planes = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    # NaN fails every comparison, so this also rejects non-finite positions.
    if not (abs(x0f) <= MAX_COORD and abs(x1f) <= MAX_COORD and abs(x2f) <= MAX_COORD
            and abs(y0f) <= MAX_COORD and abs(y1f) <= MAX_COORD and abs(y2f) <= MAX_COORD):
        return empty, no_planes
    if not (abs(z0) < np.inf and abs(z1) < np.inf and abs(z2) < np.inf):
        return empty, no_planes
    if not (q0 > 0.0 and q1 > 0.0 and q2 > 0.0 and q0 < np.inf and q1 < np.inf
            and q2 < np.inf):
        return empty, no_planes
    sx0 = snap(x0f)
    sy0 = snap(y0f)
    sx1 = snap(x1f)
    sy1 = snap(y1f)
    sx2 = snap(x2f)
    sy2 = snap(y2f)
    area = (sx1 - sx0) * (sy2 - sy0) - (sx2 - sx0) * (sy1 - sy0)
    if area == 0:
        return empty, no_planes
    # Samples of pixel (i, j) sit at fixed point (256 i, 256 j).
    py0 = max(_ceil_div(min(sy0, min(sy1, sy2)), FIXED_ONE), 0)
    py1 = min(max(sy0, max(sy1, sy2)) >> FIXED_ORDER, height - 1)
    px0 = max(_ceil_div(min(sx0, min(sx1, sx2)), FIXED_ONE), 0)
    px1 = min(max(sx0, max(sx1, sx2)) >> FIXED_ORDER, width - 1)
    if py0 > py1 or px0 > px1:
        return empty, no_planes
    # Counter-clockwise order A, B, C in the y-up frame (llvmpipe swaps two vertices of
    # clockwise triangles; coverage does not depend on which two).
    if area < 0:
        sx1, sx2 = sx2, sx1
        sy1, sy2 = sy2, sy1
    ints = (py0, py1, px0, px1, sx0, sy0, sx1, sy1, sx2, sy2,
            _fill_bias(sx1 - sx0, sy1 - sy0), _fill_bias(sx2 - sx1, sy2 - sy1),
            _fill_bias(sx0 - sx2, sy0 - sy2))
    # Attribute planes from the float positions (llvmpipe's setup uses the unsnapped
    # vertices): screen barycentrics l1, l2 are affine in the pixel centre.
    fx0 = np.float64(np.float32(x0f))
    fy0 = np.float64(np.float32(y0f))
    ex1 = np.float64(np.float32(x1f)) - fx0
    ey1 = np.float64(np.float32(y1f)) - fy0
    ex2 = np.float64(np.float32(x2f)) - fx0
    ey2 = np.float64(np.float32(y2f)) - fy0
    det = ex1 * ey2 - ex2 * ey1
    if det != 0.0 and abs(det) < np.inf:
        inv_det = 1.0 / det
    else:
        inv_det = 0.0  # float-degenerate sliver: constant attributes of vertex 0
    floats = (fx0, fy0, ey2 * inv_det, -ex2 * inv_det, -ey1 * inv_det, ex1 * inv_det,
              1.0 / q0, 1.0 / q1, 1.0 / q2)
    return ints, floats


@numba.njit(
    "void(float64[:,:,::1], int64, int64, int64[:,::1], float64[:,::1], int64, int64)",
    cache=True,
    error_model="numpy",
)
def setup_triangles(
    window: np.ndarray,
    width: int,
    height: int,
    isetup: np.ndarray,
    fsetup: np.ndarray,
    t0: int,
    t1: int,
) -> None:
    """:func:`setup_one` for triangles [t0, t1) of window (T, 3, 4), into the records isetup
    (T, 13) int64 and fsetup (T, 9) float64 (for kernels that walk triangles more than once,
    e.g. kernels/phong.py)."""
    for t in range(t0, t1):
        ints, floats = setup_one(window[t, 0, 0], window[t, 0, 1], window[t, 0, 2], window[t, 0, 3],
                                 window[t, 1, 0], window[t, 1, 1], window[t, 1, 2], window[t, 1, 3],
                                 window[t, 2, 0], window[t, 2, 1], window[t, 2, 2], window[t, 2, 3],
                                 width, height)
        for k in range(N_ISETUP):
            isetup[t, k] = ints[k]
        for k in range(N_FSETUP):
            fsetup[t, k] = floats[k]


@numba.njit(cache=True)
def balanced_bands(isetup: np.ndarray, height: int, n_bands: int, triangle_cost: float) -> np.ndarray:
    """Row bounds (n_bands + 1,) int64 cutting [0, height) into bands of about equal work, for
    one thread each: a set-up triangle costs `triangle_cost` plus its box's half-area, counted
    at its box's middle row (exact balance does not matter, only that no thread idles long)."""
    work = np.zeros(height + 1)
    total = 0.0
    for t in range(isetup.shape[0]):
        py0, py1 = isetup[t, I_PY0], isetup[t, I_PY1]
        if py0 > py1:
            continue
        w = triangle_cost + 0.5 * (py1 - py0 + 1) * (isetup[t, I_PX1] - isetup[t, I_PX0] + 1)
        work[(py0 + py1) // 2] += w
        total += w
    bounds = np.empty(n_bands + 1, np.int64)
    bounds[0] = 0
    bounds[n_bands] = height
    k = 1
    acc = 0.0
    for row in range(height):
        acc += work[row]
        while k < n_bands and acc >= total * k / n_bands:
            bounds[k] = row + 1
            k += 1
    while k < n_bands:
        bounds[k] = height
        k += 1
    return bounds


@numba.njit("int64(int64, int64, float64)", cache=True)
def _floor_div(n: int, d: int, inv_d: float) -> int:
    """Exact floor(n / d) for d > 0: a float estimate (no slow int64 division), then fixed up."""
    q = np.int64(np.floor(n * inv_d))
    while q * d > n:
        q -= 1
    while (q + 1) * d <= n:
        q += 1
    return q


@numba.njit(cache=True, inline="always")
def _edge_span(lo: int, hi: int, dy: int, m: int, d: int, inv_d: float):
    """The columns lo..hi narrowed to where one edge's E + bias = m - 256 dy px is > 0 on this
    row: an upper bound from an edge with dy > 0, a lower one from dy < 0, all or nothing for
    dy == 0 (d = 256 |dy|, inv_d = 1 / d)."""
    if dy > 0:
        hi = min(hi, _floor_div(m - 1, d, inv_d))
    elif dy < 0:
        lo = max(lo, _floor_div(-m, d, inv_d) + 1)
    elif m <= 0:
        hi = -1
    return lo, hi


@numba.njit("UniTuple(int64, 2)(int64[:,::1], int64, int64)", cache=True)
def row_span(isetup: np.ndarray, t: int, py: int):
    """(first, last) column of triangle t's samples on row py (last < first: none), by the
    exact integer edge functions and fill rule of :func:`raster_rows` (for kernels that shade
    fragments differently, e.g. kernels/phong.py)."""
    lo = isetup[t, I_PX0]
    hi = isetup[t, I_PX1]
    y_fix = py << FIXED_ORDER
    for k in range(3):
        ox = isetup[t, I_AX + 2 * k]
        oy = isetup[t, I_AY + 2 * k]
        nxt = (k + 1) % 3
        dx = isetup[t, I_AX + 2 * nxt] - ox
        dy = isetup[t, I_AY + 2 * nxt] - oy
        m = dx * (y_fix - oy) + dy * ox + isetup[t, I_BIAS0 + k]
        d = abs(dy) << FIXED_ORDER
        lo, hi = _edge_span(lo, hi, dy, m, d, 1.0 / d if d != 0 else 0.0)
    return lo, hi


@numba.njit(cache=True, error_model="numpy", inline="always")
def _shade_span(depth_buffer, color32, py, lo, hi, ry, planes, vertex_colours, depth_func,
                write_depth, color_bits):
    """Fragments lo..hi of row py: interpolation, depth test, colour write, without branches.

    GL's depth functions are bit sets (GL_NEVER..GL_ALWAYS - 0x200: 1 less, 2 equal,
    4 greater); a failing fragment stores back what was there. Same arithmetic, in the same
    order, as raster_reference._raster_one."""
    fx0, l1dx, l1dy, l2dx, l2dy, z0, z1, z2, iw0, iw1, iw2 = planes
    r0, r1, r2, g0, g1, g2, b0, b1, b2, a0, a1, a2 = vertex_colours
    pass_less = (depth_func & 1) != 0
    pass_equal = (depth_func & 2) != 0
    pass_greater = (depth_func & 4) != 0
    keep_bits = ~color_bits
    drow = depth_buffer[py]
    crow = color32[py]
    x_centre = lo + 0.5
    for i in range(hi - lo + 1):
        px = np.uint64(lo + i)                       # unsigned: no negative-index wraparound
        # A float induction (exact: integers + 0.5) keeps LLVM from vectorising: spans are
        # a few pixels long, shorter than a vector loop's set-up pays for.
        rx = x_centre - fx0
        x_centre += 1.0
        l1 = l1dx * rx + l1dy * ry
        l2 = l2dx * rx + l2dy * ry
        l0 = 1.0 - l1 - l2
        # Depth is linear in window space (GL 2.1 eq. 3.10), not perspective.
        zi = _unorm24(z0 * l0 + z1 * l1 + z2 * l2)
        stored = np.int32(drow[px])                   # 24-bit values: signed compares are exact
        passed = ((pass_less & (zi < stored)) | (pass_equal & (zi == stored))
                  | (pass_greater & (zi > stored)))
        # Perspective-correct weights (GL 2.1 eq. 3.6): (l_i / w_i) / sum(l_j / w_j).
        p0 = l0 * iw0
        p1 = l1 * iw1
        p2 = l2 * iw2
        q = p0 + p1 + p2
        inv_q = 1.0 / q
        inv_q = inv_q if q != 0.0 else 0.0      # 0 only for absurd extrapolation
        p0 *= inv_q
        p1 *= inv_q
        p2 *= inv_q
        packed = np.uint32(_unorm8(p0 * r0 + p1 * r1 + p2 * r2)
                           | (_unorm8(p0 * g0 + p1 * g1 + p2 * g2) << 8)
                           | (_unorm8(p0 * b0 + p1 * b1 + p2 * b2) << 16)
                           | (_unorm8(p0 * a0 + p1 * a1 + p2 * a2) << 24))
        old = crow[px]
        crow[px] = ((packed & color_bits) | (old & keep_bits)) if passed else old
        drow[px] = np.uint32(zi) if (passed and write_depth) else np.uint32(stored)


@numba.njit(cache=True, error_model="numpy")
def raster_rows(window, codes, colours, corners, provoking, piece_window, piece_colours,
                piece_after, flat, secondary, back_offset, front_ccw, cull_mode, color32,
                depth_buffer, depth_func, write_depth, color_bits, row0, row1):
    """Rasterise triangles, in order, into buffer rows [row0, row1) only.

    window (N, 4) float64 per vertex (x_w, y_w, z_w, w_c); codes (N,) uint8 clip outcodes (a
    triangle with a non-zero code at any corner is skipped: it is outside, or clipped into
    pieces); colours (N, K) float64 per vertex (primary RGBA, secondary RGB, unused; the back
    face's from column back_offset, or back_offset -1; secondary False: primary RGBA only);
    corners (T, 3) and provoking (T,) vertex indices; piece_window (3P, 4), piece_colours
    (3P, K): the clipped pieces' corners, piece p drawn right after triangle piece_after[p]
    (non-decreasing); flat: every corner takes the provoking vertex's colours (a piece's
    corners already carry them); front_ccw, cull_mode
    (CULL_*): glFrontFace and glCullFace; color32 (H, W) uint32 view of the RGBA8 buffer;
    depth_buffer (H, W) uint32; depth_func the comparison's bits (DEPTH_ALWAYS with the test
    off); write_depth 0/1; color_bits the uint32 mask of the colour bytes written.
    Disjoint row ranges touch disjoint pixels, so bands may run concurrently.
    """
    height = color32.shape[0]
    width = color32.shape[1]
    n_triangles = corners.shape[0]
    n_pieces = piece_after.shape[0]
    t = 0
    p = 0
    for _ in range(n_triangles + n_pieces):
        # The next triangle in primitive order: a piece of triangle t - 1, or triangle t.
        if p < n_pieces and (piece_after[p] < t or t == n_triangles):
            vertices, vertex_rgba = piece_window, piece_colours
            a, b, c = np.int64(3 * p), np.int64(3 * p + 1), np.int64(3 * p + 2)
            va, vb, vc = a, b, c            # a piece's corners carry their own colours
            p += 1
        else:
            vertices, vertex_rgba = window, colours
            a, b, c = np.int64(corners[t, 0]), np.int64(corners[t, 1]), np.int64(corners[t, 2])
            va, vb, vc = a, b, c
            if flat:
                va = vb = vc = provoking[t]
            t += 1
            if codes[a] | codes[b] | codes[c]:
                continue
        x0f, y0f, z0, q0 = vertices[a, 0], vertices[a, 1], vertices[a, 2], vertices[a, 3]
        x1f, y1f, z1, q1 = vertices[b, 0], vertices[b, 1], vertices[b, 2], vertices[b, 3]
        x2f, y2f, z2, q2 = vertices[c, 0], vertices[c, 1], vertices[c, 2], vertices[c, 3]
        if not (max(y0f, max(y1f, y2f)) >= row0 - 1.0 and min(y0f, min(y1f, y2f)) <= row1 + 1.0):
            continue     # outside the band (snapping moves a vertex by less than a pixel)
        # Facing (section 3.5.1) from the float32 window-space area, as Mesa.
        area = ((np.float32(x1f) - np.float32(x0f)) * (np.float32(y2f) - np.float32(y0f))
                - (np.float32(x2f) - np.float32(x0f)) * (np.float32(y1f) - np.float32(y0f)))
        if not front_ccw:
            area = -area
        if cull_mode == CULL_BOTH or (cull_mode == CULL_FRONT and not (area < 0)) \
                or (cull_mode == CULL_BACK and not (area > 0)):
            continue
        ints, floats = setup_one(x0f, y0f, z0, q0, x1f, y1f, z1, q1, x2f, y2f, z2, q2,
                                 width, height)
        py_lo = max(ints[I_PY0], row0)
        py_hi = min(ints[I_PY1], row1 - 1)
        if py_lo > py_hi:
            continue
        px_lo, px_hi = ints[I_PX0], ints[I_PX1]
        ax, ay, bx, by, cx, cy = ints[I_AX], ints[I_AY], ints[I_BX], ints[I_BY], ints[I_CX], ints[I_CY]
        fx0, fy0 = floats[F_X0], floats[F_Y0]
        l1dx, l1dy, l2dx, l2dy = floats[F_L1DX], floats[F_L1DY], floats[F_L2DX], floats[F_L2DY]
        iw0, iw1, iw2 = floats[F_IW0], floats[F_IW1], floats[F_IW2]
        # Two-sided lighting: a triangle showing its back takes the back colours.
        base = back_offset if (back_offset >= 0 and not (area >= 0)) else 0
        r0, g0 = vertex_rgba[va, base], vertex_rgba[va, base + 1]
        b0, a0 = vertex_rgba[va, base + 2], vertex_rgba[va, base + 3]
        r1, g1 = vertex_rgba[vb, base], vertex_rgba[vb, base + 1]
        b1, a1 = vertex_rgba[vb, base + 2], vertex_rgba[vb, base + 3]
        r2, g2 = vertex_rgba[vc, base], vertex_rgba[vc, base + 1]
        b2, a2 = vertex_rgba[vc, base + 2], vertex_rgba[vc, base + 3]
        if secondary:
            # Colour sum (GL 2.1 section 3.9) per vertex; interpolation is linear in it.
            r0 += vertex_rgba[va, base + 4]
            r1 += vertex_rgba[vb, base + 4]
            r2 += vertex_rgba[vc, base + 4]
            g0 += vertex_rgba[va, base + 5]
            g1 += vertex_rgba[vb, base + 5]
            g2 += vertex_rgba[vc, base + 5]
            b0 += vertex_rgba[va, base + 6]
            b1 += vertex_rgba[vb, base + 6]
            b2 += vertex_rgba[vc, base + 6]
        planes = (fx0, l1dx, l1dy, l2dx, l2dy, z0, z1, z2, iw0, iw1, iw2)
        vertex_colours = (r0, r1, r2, g0, g1, g2, b0, b1, b2, a0, a1, a2)
        # Per edge, E(px) + bias = m - 256 dy px on the current row, with
        # m = dx (Y - oy) + dy ox + bias growing by 256 dx per row (exact ints).  The row's
        # span is where all three are > 0: an upper bound on px from edges with dy > 0, a
        # lower bound from dy < 0, all-or-nothing for dy == 0.
        e0dx, e0dy = bx - ax, by - ay
        e1dx, e1dy = cx - bx, cy - by
        e2dx, e2dy = ax - cx, ay - cy
        y_fix = py_lo << FIXED_ORDER
        m0 = e0dx * (y_fix - ay) + e0dy * ax + ints[I_BIAS0]
        m1 = e1dx * (y_fix - by) + e1dy * bx + ints[I_BIAS1]
        m2 = e2dx * (y_fix - cy) + e2dy * cx + ints[I_BIAS2]
        d0 = abs(e0dy) << FIXED_ORDER
        d1 = abs(e1dy) << FIXED_ORDER
        d2 = abs(e2dy) << FIXED_ORDER
        inv_d0 = 1.0 / d0 if d0 != 0 else 0.0
        inv_d1 = 1.0 / d1 if d1 != 0 else 0.0
        inv_d2 = 1.0 / d2 if d2 != 0 else 0.0
        for py in range(py_lo, py_hi + 1):
            lo, hi = _edge_span(px_lo, px_hi, e0dy, m0, d0, inv_d0)
            lo, hi = _edge_span(lo, hi, e1dy, m1, d1, inv_d1)
            lo, hi = _edge_span(lo, hi, e2dy, m2, d2, inv_d2)
            m0 += e0dx << FIXED_ORDER
            m1 += e1dx << FIXED_ORDER
            m2 += e2dx << FIXED_ORDER
            if lo > hi:
                continue
            _shade_span(depth_buffer, color32, py, lo, hi, (py + 0.5) - fy0, planes,
                        vertex_colours, depth_func, write_depth, color_bits)


@numba.njit(cache=True, parallel=True, error_model="numpy")
def _raster_bands(window, codes, colours, corners, provoking, piece_window, piece_colours,
                  piece_after, flat, secondary, back_offset, front_ccw, cull_mode, color32,
                  depth_buffer, depth_func, write_depth, color_bits, bounds):
    """raster_rows over the row bands [bounds[k], bounds[k+1]), one per thread."""
    for k in numba.prange(len(bounds) - 1):
        raster_rows(window, codes, colours, corners, provoking, piece_window, piece_colours,
                    piece_after, flat, secondary, back_offset, front_ccw, cull_mode, color32,
                    depth_buffer, depth_func, write_depth, color_bits, bounds[k], bounds[k + 1])


def _check_buffers(color_buffer: np.ndarray, depth_buffer: np.ndarray) -> None:
    if (color_buffer.dtype != np.uint8 or color_buffer.ndim != 3 or color_buffer.shape[2] != 4
            or not color_buffer.flags.c_contiguous):
        raise ValueError("color_buffer must be a C-contiguous (H, W, 4) uint8 array")
    if (depth_buffer.dtype != np.uint32 or depth_buffer.shape != color_buffer.shape[:2]
            or not depth_buffer.flags.c_contiguous):
        raise ValueError("depth_buffer must be a C-contiguous (H, W) uint32 array")


def raster_indexed(window: np.ndarray, codes: np.ndarray, colours: np.ndarray,
                   corners: np.ndarray, provoking: np.ndarray, flat: bool, back_offset: int,
                   front_ccw: bool, cull_mode: int, color_buffer: np.ndarray,
                   depth_buffer: np.ndarray, depth_test: bool, depth_func: int,
                   depth_mask: bool, color_mask: np.ndarray, bands: int = 1,
                   pieces: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None,
                   secondary: bool = True) -> None:
    """Rasterise indexed triangles in order into the framebuffer, like llvmpipe (module
    docstring), with facing, culling and the front/back and flat/smooth colour choice of each
    triangle decided here from its corners (so no per-triangle arrays are built).

    window (N, 4) float64 [x_w, y_w, z_w, w_c]; codes (N,) uint8 (triangles touching a non-zero
    code are skipped); colours (N, K) float64 [primary RGBA, secondary RGB, unused], or with
    secondary=False [primary RGBA] only, and the back face's from column back_offset >= 0;
    corners (T, 3) integer (uint32 used in place); provoking (T,) int64 (read only when flat);
    cull_mode CULL_*; color_buffer (H, W, 4) uint8; depth_buffer (H, W) uint32; depth_func
    DEPTH_*; color_mask (4,) write enables. bands > 1 splits the rows into that many bands
    drawn by parallel threads (identical result). pieces: clipped triangles as
    (window (3P, 4), colours (3P, K), after (P,)): piece p is drawn right after triangle
    after[p] (non-decreasing), its corners carrying their own colours.
    """
    if not DEPTH_NEVER <= int(depth_func) <= DEPTH_ALWAYS:
        raise ValueError(f"depth_func must be 0..7 (GL_NEVER..GL_ALWAYS - 0x200), got {depth_func}")
    _check_buffers(color_buffer, depth_buffer)
    mask = np.asarray(color_mask).astype(bool).reshape(4)
    color_bits = np.uint32(sum(0xFF << (8 * i) for i in range(4) if mask[i]))
    write_depth = np.uint32(bool(depth_test) and bool(depth_mask))
    func = np.uint32(depth_func if depth_test else DEPTH_ALWAYS)
    if len(corners) == 0 or func == DEPTH_NEVER or not (color_bits or write_depth):
        return
    height = color_buffer.shape[0]
    colours = np.ascontiguousarray(colours, np.float64)
    if pieces is None:
        pieces = (np.zeros((0, 4)), np.zeros((0, colours.shape[1])), np.zeros(0, np.int64))
    piece_window, piece_colours, piece_after = pieces
    args = (np.ascontiguousarray(window, np.float64), np.ascontiguousarray(codes, np.uint8),
            colours, np.ascontiguousarray(corners, np.uint32),    # as glDrawElements' indices
            np.ascontiguousarray(provoking, np.int64) if flat else np.zeros(0, np.int64),
            np.ascontiguousarray(piece_window, np.float64),
            np.ascontiguousarray(piece_colours, np.float64).reshape(-1, colours.shape[1]),
            np.ascontiguousarray(piece_after, np.int64), bool(flat), bool(secondary),
            int(back_offset),
            bool(front_ccw), int(cull_mode), color_buffer.view(np.uint32).reshape(height, -1),
            depth_buffer, func, write_depth, color_bits)
    if bands > 1:
        bounds = np.linspace(0, height, min(bands, height) + 1).astype(np.int64)
        _raster_bands(*args, bounds)
    else:
        raster_rows(*args, 0, height)


def _as_indexed(window: np.ndarray, varyings: np.ndarray):
    """(T, 3, 4) window and (T, 3, 8) varyings -> the per-vertex arrays of raster_indexed."""
    win = np.asarray(window, dtype=np.float64)
    var = np.asarray(varyings, dtype=np.float64)
    if win.ndim != 3 or win.shape[1:] != (3, 4):
        raise ValueError(f"window must be (T, 3, 4), got {win.shape}")
    if var.shape != (win.shape[0], 3, N_VARYINGS):
        raise ValueError(f"varyings must be ({win.shape[0]}, 3, 8), got {var.shape}")
    n = 3 * win.shape[0]
    corners = np.arange(n, dtype=np.uint32).reshape(-1, 3)
    return win.reshape(n, 4), np.zeros(n, np.uint8), var.reshape(n, N_VARYINGS), corners


def raster_triangles(window: np.ndarray, varyings: np.ndarray, color_buffer: np.ndarray,
                     depth_buffer: np.ndarray,
                     depth_test: bool, depth_func: int, depth_mask: bool,
                     color_mask: np.ndarray, bands: int = 1) -> None:
    """Rasterise triangles in order into the framebuffer, like llvmpipe (see module docstring).

    window: (T, 3, 4) float64 per vertex (x_w, y_w, z_w, w_c), window pixels, origin
    bottom-left; varyings: (T, 3, 8) float32/float64 (primary RGBA, secondary RGB, unused);
    color_buffer: (H, W, 4) uint8, row 0 = bottom; depth_buffer: (H, W) uint32 24-bit depth;
    depth_func: DEPTH_NEVER..DEPTH_ALWAYS; color_mask: (4,) bool/uint8 write enables for RGBA.
    Writes the buffers in place. (Facing and colour choice are already made: no culling.)
    """
    win, codes, colours, corners = _as_indexed(window, varyings)
    raster_indexed(win, codes, colours, corners, corners[:, 2], False, -1, True, CULL_NONE,
                   color_buffer, depth_buffer, depth_test, depth_func, depth_mask, color_mask,
                   bands)


def raster_triangles_parallel(window: np.ndarray, varyings: np.ndarray,
                              color_buffer: np.ndarray, depth_buffer: np.ndarray,
                              depth_test: bool, depth_func: int, depth_mask: bool,
                              color_mask: np.ndarray, bands: int = 0) -> None:
    """Same arguments and bit-identical result as :func:`raster_triangles`, on row bands drawn
    by parallel threads (bands = 0: one per numba thread). Bands own disjoint pixels and walk
    the triangles in submission order, hence the identical output."""
    raster_triangles(window, varyings, color_buffer, depth_buffer, depth_test, depth_func,
                     depth_mask, color_mask, bands or max(2, numba.get_num_threads()))
