"""Tests of the line and point kernels and of line/point clipping: vs Mesa llvmpipe, vs the
numpy twins, and by hand.

Frames: window coordinates, origin bottom-left; buffers [row, column] with row 0 at the
bottom (OSMesa's layout too).  Mesa scenes use identity matrices and clip coordinates; the
window coordinates our side rasterises come from the same float32 clip coordinates through
:func:`softgl.pipeline.clip_lines.to_window_f32` (Mesa's arithmetic), so scenes whose
window coordinates lie on a 1/256 grid are exact on both sides.

This module also holds the Mesa / softgl drawing helpers the line-assembly and polygon-mode
tests use.
"""
from __future__ import annotations

import numpy as np
import pytest

from softgl.kernels import raster as R
from softgl.kernels.lines import raster_lines, raster_points
from softgl.kernels.lines_reference import (
    line_setup_reference,
    point_pixel_reference,
    raster_lines_reference,
    raster_points_reference,
)
from softgl.pipeline.clip_lines import clip_lines, clip_points, to_window_f32
from softgl.pipeline.line_assembly import assemble_lines

from .mesa_ref import DEPTH_FUNCS, require_mesa, window_to_clip

try:  # pragma: no cover - depends on the machine
    from OpenGL import GL

    from tests.conformance.mesa import _context
except Exception:  # noqa: BLE001
    GL = None

ALL = np.ones(4, dtype=bool)
FAR = R.DEPTH_MAX
GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES = 0, 1, 2, 3, 4


@pytest.fixture
def mesa():
    require_mesa()


# --------------------------------------------------------------------------- helpers


def mesa_draw(w: int, h: int, mode: int, clip: np.ndarray, rgba: np.ndarray, *,
              secondary: np.ndarray | None = None, depth_test: bool = False,
              depth_func: int = R.DEPTH_LESS, depth_mask: bool = True,
              color_mask=(True, True, True, True), clear_depth: float = 1.0,
              flat: bool = False, viewport=None, polygon_mode=None,
              edge_flags: np.ndarray | None = None, width: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Draw vertices (N, 4) clip coordinates with colours (N, 4) as `mode` with llvmpipe.

    polygon_mode: (front, back) GL enums; edge_flags (N,) bool (then immediate mode is used:
    glEdgeFlag per vertex).  Returns colour (H, W, 4) uint8 and depth (H, W) uint32 (24-bit).
    """
    pos = np.ascontiguousarray(clip, dtype=np.float32).reshape(-1, 4)
    col = np.ascontiguousarray(rgba, dtype=np.float32).reshape(-1, 4)
    with _context(w, h) as buf:
        GL.glViewport(*(viewport if viewport is not None else (0, 0, w, h)))
        GL.glDepthRange(0.0, 1.0)
        for m in (GL.GL_PROJECTION, GL.GL_MODELVIEW):
            GL.glMatrixMode(m)
            GL.glLoadIdentity()
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_DITHER)
        GL.glShadeModel(GL.GL_FLAT if flat else GL.GL_SMOOTH)
        GL.glLineWidth(width)
        GL.glPointSize(width)
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glClearDepth(clear_depth)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        if depth_test:
            GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(DEPTH_FUNCS[depth_func])
        GL.glDepthMask(bool(depth_mask))
        GL.glColorMask(*[bool(c) for c in color_mask])
        if polygon_mode is not None:
            GL.glPolygonMode(GL.GL_FRONT, polygon_mode[0])
            GL.glPolygonMode(GL.GL_BACK, polygon_mode[1])
        if secondary is not None:
            GL.glEnable(GL.GL_COLOR_SUM)
        sec = None if secondary is None else np.asarray(secondary, np.float32).reshape(-1, 3)
        if edge_flags is not None:
            GL.glBegin(mode)
            for i in range(len(pos)):
                GL.glEdgeFlag(bool(edge_flags[i]))
                GL.glColor4f(*col[i])
                GL.glVertex4f(*pos[i])
            GL.glEnd()
        else:
            GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
            GL.glEnableClientState(GL.GL_COLOR_ARRAY)
            GL.glVertexPointer(4, GL.GL_FLOAT, 0, pos)
            GL.glColorPointer(4, GL.GL_FLOAT, 0, col)
            if sec is not None:
                GL.glEnableClientState(GL.GL_SECONDARY_COLOR_ARRAY)
                GL.glSecondaryColorPointer(3, GL.GL_FLOAT, 0, np.ascontiguousarray(sec))
            if len(pos):
                GL.glDrawArrays(mode, 0, len(pos))
            GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
            GL.glDisableClientState(GL.GL_COLOR_ARRAY)
            if sec is not None:
                GL.glDisableClientState(GL.GL_SECONDARY_COLOR_ARRAY)
        GL.glFinish()
        GL.glColorMask(True, True, True, True)
        color = np.array(buf, dtype=np.uint8).reshape(h, w, 4).copy()
        d32 = GL.glReadPixels(0, 0, w, h, GL.GL_DEPTH_COMPONENT, GL.GL_UNSIGNED_INT)
        depth = (np.frombuffer(d32, dtype=np.uint32).reshape(h, w) >> 8).astype(np.uint32)
    return color, depth


def varyings_of(rgba: np.ndarray, secondary: np.ndarray | None = None) -> np.ndarray:
    """(..., 4) colours (+ (..., 3) secondary) -> (..., 8) varyings, rounded to float32 as
    Mesa stores them."""
    rgba = np.asarray(rgba, dtype=np.float32).astype(np.float64)
    out = np.zeros(rgba.shape[:-1] + (8,))
    out[..., :4] = rgba
    if secondary is not None:
        out[..., 4:7] = np.asarray(secondary, dtype=np.float32)
    return out


def buffers(w: int, h: int, depth: int = FAR):
    """Black (H, W, 4) colour buffer and (H, W) depth buffer filled with `depth`."""
    return np.zeros((h, w, 4), np.uint8), np.full((h, w), depth, np.uint32)


def softgl_lines(w: int, h: int, mode: str, clip: np.ndarray, rgba: np.ndarray, *,
                 secondary=None, depth_test=False, depth_func=R.DEPTH_LESS, depth_mask=True,
                 color_mask=ALL, clear_depth: int = FAR, flat=False, viewport=None,
                 kernel=raster_lines, width: float = 1.0):
    """Our pipeline for a line primitive: assemble, clip, viewport (float32), rasterise."""
    clip32 = np.asarray(clip, dtype=np.float32).astype(np.float64).reshape(-1, 4)
    var = varyings_of(np.asarray(rgba).reshape(-1, 4),
                      None if secondary is None else np.asarray(secondary).reshape(-1, 3))
    idx, prov = assemble_lines(mode, len(clip32))
    seg_var = var[idx]
    if flat:
        seg_var = np.repeat(var[prov][:, None, :], 2, axis=1)
    pos, sv, src = clip_lines(clip32[idx], seg_var)
    if flat:
        sv = np.repeat(var[prov[src]][:, None, :], 2, axis=1)
    new_ends = ~clip_points(clip32[idx][src].reshape(-1, 4)).reshape(-1, 2)
    win = to_window_f32(pos, viewport if viewport is not None else (0, 0, w, h), (0.0, 1.0),
                        h, from_clipper=new_ends)
    c, d = buffers(w, h, clear_depth)
    kernel(np.ascontiguousarray(win), np.ascontiguousarray(sv), c, d, depth_test, depth_func,
           depth_mask, np.asarray(color_mask, dtype=bool), width)
    return c, d


def softgl_points(w: int, h: int, clip: np.ndarray, rgba: np.ndarray, *, depth_test=False,
                  depth_func=R.DEPTH_LESS, depth_mask=True, color_mask=ALL,
                  clear_depth: int = FAR, viewport=None, kernel=raster_points, width: float = 1.0):
    """Our pipeline for GL_POINTS: clip (keep mask), viewport (float32), rasterise."""
    clip32 = np.asarray(clip, dtype=np.float32).astype(np.float64).reshape(-1, 4)
    var = varyings_of(np.asarray(rgba).reshape(-1, 4))
    keep = clip_points(clip32)
    win = to_window_f32(clip32[keep], viewport if viewport is not None else (0, 0, w, h),
                        (0.0, 1.0), h)
    c, d = buffers(w, h, clear_depth)
    kernel(np.ascontiguousarray(win), np.ascontiguousarray(var[keep]), c, d, depth_test,
           depth_func, depth_mask, np.asarray(color_mask, dtype=bool), width)
    return c, d


def win_clip(points_xyz, w: int, h: int) -> np.ndarray:
    """(N, 2 or 3) window x, y[, z] -> (N, 4) clip coordinates with w_c = 1 (z default 0.5)."""
    p = np.asarray(points_xyz, dtype=np.float64)
    if p.shape[-1] == 2:
        p = np.concatenate([p, np.full(p.shape[:-1] + (1,), 0.5)], axis=-1)
    return window_to_clip(p, w, h)


def lit(c: np.ndarray) -> set[tuple[int, int]]:
    """Set of (column, row) pixels with non-zero alpha."""
    return {(int(x), int(y)) for y, x in np.argwhere(c[..., 3] > 0)}


# --------------------------------------------------------------------------- by hand


def test_horizontal_line_centre_to_centre_by_hand():
    """(2.5, 4.5) -> (13.5, 4.5): GL 2.1 section 3.4.1 diamond exit -- the start pixel is
    drawn, the end pixel (whose diamond holds the endpoint) is not; red goes 0 -> 1 and is
    interpolated at pixel centres: rint(255 * (i + 0.5 - 2.5) / 11)."""
    w, h = 16, 8
    c, _ = softgl_lines(w, h, "lines", win_clip([[2.5, 4.5], [13.5, 4.5]], w, h),
                        np.array([[0, 0, 0, 1], [1, 0, 0, 1]]))
    assert lit(c) == {(i, 4) for i in range(2, 13)}
    expected = [int(np.rint(np.float32((i - 2) / 11) * np.float32(255))) for i in range(2, 13)]
    assert c[4, 2:13, 0].tolist() == expected
    assert expected[:3] == [0, 23, 46]


def test_vertical_line_both_directions_by_hand():
    """A vertical line from centre (5.5, 1.5) to (5.5, 6.5) lights rows 1..5; drawn
    downwards it lights rows 6..2 (again the start pixel but not the end pixel)."""
    w, h = 8, 8
    up, _ = softgl_lines(w, h, "lines", win_clip([[5.5, 1.5], [5.5, 6.5]], w, h), np.ones((2, 4)))
    down, _ = softgl_lines(w, h, "lines", win_clip([[5.5, 6.5], [5.5, 1.5]], w, h), np.ones((2, 4)))
    assert lit(up) == {(5, j) for j in range(1, 6)}
    assert lit(down) == {(5, j) for j in range(2, 7)}


def test_diagonal_colour_follows_major_axis_only_by_hand():
    """llvmpipe interpolates along the major axis only: on (2.5, 2.5) -> (12.5, 9.5) red at
    pixel column i is (i + 0.5 - 2.5) / 10 whatever the row (not the projection onto the
    line, which would give 17/149 at (3, 3))."""
    w, h = 16, 16
    c, _ = softgl_lines(w, h, "lines", win_clip([[2.5, 2.5], [12.5, 9.5]], w, h),
                        np.array([[0, 0, 0, 1], [1, 0, 0, 1]]))
    for x, y in lit(c):
        assert c[y, x, 0] == int(np.rint(np.float32((x - 2) / 10) * np.float32(255)))
    assert c[3, 3, 0] == 26 and c[3, 4, 0] == 51


def test_zero_length_line_draws_nothing():
    w, h = 8, 8
    c, d = softgl_lines(w, h, "lines", win_clip([[3.5, 3.5], [3.5, 3.5]], w, h), np.ones((2, 4)))
    assert not c.any() and (d == FAR).all()


def test_point_pixel_rule_by_hand():
    """Size-1 points: the pixel containing the point; on a boundary the pixel right / above
    (llvmpipe's legacy GL point rasterisation)."""
    assert point_pixel_reference(4.5, 4.5, 16) == (4, 4)
    assert point_pixel_reference(4.0, 4.0, 16) == (4, 4)
    assert point_pixel_reference(3.99, 4.01, 16) == (3, 4)
    assert point_pixel_reference(0.0, 0.0, 16) == (0, 0)
    w, h = 8, 8
    c, d = softgl_points(w, h, win_clip([[2.0, 3.0, 0.25]], w, h), np.array([[1, 0.5, 0, 1]]),
                         depth_test=True, depth_func=R.DEPTH_LESS)
    assert lit(c) == {(2, 3)}
    assert c[3, 2].tolist() == [255, 128, 0, 255]
    assert d[3, 2] == int(np.rint(np.float32(0.25) * np.float32(FAR)))


def test_clip_lines_by_hand():
    """x from -2 to 2 (w = 1) is clipped to [-1, 1]: t0 = t1 = 1/4; the colour follows."""
    pos = np.array([[[-2.0, 0.0, 0.0, 1.0], [2.0, 0.0, 0.0, 1.0]],
                    [[-2.0, 0.0, 0.0, 1.0], [-1.5, 0.5, 0.0, 1.0]],   # outside x >= -w
                    [[0.0, 0.0, -3.0, 1.0], [0.0, 0.0, 0.0, 1.0]],    # crosses the near plane
                    [[0.1, 0.2, 0.3, 1.0], [0.4, 0.5, 0.6, 1.0]]])    # inside: untouched
    var = np.array([[[0.0], [1.0]], [[0.0], [1.0]], [[0.0], [1.0]], [[0.3], [0.7]]])
    out, ov, src = clip_lines(pos, var)
    assert src.tolist() == [0, 2, 3]
    np.testing.assert_allclose(out[0, :, 0], [-1.0, 1.0])
    np.testing.assert_allclose(ov[0, :, 0], [0.25, 0.75])
    # near plane z >= -w: d0 = 1 + (-3) = -2, d1 = 1 -> t0 = 2/3, z = -1
    np.testing.assert_allclose(out[1, 0], [0.0, 0.0, -1.0, 1.0], atol=1e-7)
    np.testing.assert_allclose(ov[1, 0, 0], 2.0 / 3.0, rtol=1e-6)
    assert np.array_equal(out[2], pos[3]) and np.array_equal(ov[2], var[3])


def test_to_window_f32_by_hand():
    """Mesa's vertex path uses one fused multiply-add per axis: with a 48-pixel viewport,
    x_ndc = float32(2.5 / 24 - 1) maps to float32(x_ndc * 24 + 24) computed exactly, which
    is 2.5000005 -- not the 2.5 of a float32 multiply then add (the C clipper's path).
    y is flipped to llvmpipe's y-down frame and handed back as H - y_d."""
    x_ndc = float(np.float32(2.5 / 24 - 1))
    clip = np.array([[x_ndc, 0.25, 0.5, 1.0]])
    win = to_window_f32(clip, (0, 0, 48, 32), (0.0, 1.0), 32)
    assert win[0, 0] == float(np.float32(x_ndc * 24 + 24)) and win[0, 0] != 2.5
    assert win[0, 1] == 32 - float(np.float32(0.25 * -16 + 16)) == 20.0
    assert win[0, 2] == 0.75 and win[0, 3] == 1.0
    sep = to_window_f32(clip, (0, 0, 48, 32), (0.0, 1.0), 32, from_clipper=np.array([True]))
    assert sep[0, 0] == 2.5
    # Viewport offset and a taller framebuffer: y_d = fma(y, -h/2, H - y0 - h/2).
    vp = to_window_f32(np.array([[0.0, -1.0, 0.0, 2.0]]), (8, 4, 16, 8), (0.0, 1.0), 16)
    assert vp[0, :3].tolist() == [16.0, 6.0, 0.5]  # y_w = 4 + (1 - 0.5) * 4


def test_clip_points_by_hand():
    pos = np.array([[0, 0, 0, 1], [1, 1, 1, 1], [1.001, 0, 0, 1], [0, 0, -1.5, 1],
                    [0, 0, 0, -1], [np.nan, 0, 0, 1]], dtype=float)
    assert clip_points(pos).tolist() == [True, True, False, False, False, False]


def test_line_setup_reference_corners_by_hand():
    """x-major centre-to-centre line (2.5, 3.5) -> (13.5, 3.5) (y-down frame): in llvmpipe's
    sample space (x - 0.5, 8 fractional bits) the start stays on sample 2 (left edges are
    inclusive: drawn), the end is pulled back half a pixel from sample 13 to 12.5 (its
    pixel is not drawn); y spans +/- half a pixel around the line."""
    xq, yq, major = line_setup_reference(2.5, 3.5, 13.5, 3.5)
    assert major == "x"
    assert sorted(set(xq.tolist())) == [2 * 256, 12 * 256 + 128]
    assert sorted(set(yq.tolist())) == [3 * 256 - 128, 3 * 256 + 128]


# --------------------------------------------------------------------------- vs Mesa

HAND_LINES = [
    ((2.5, 4.5), (13.5, 4.5)),   # horizontal, centres
    ((13.5, 4.5), (2.5, 4.5)),   # reversed
    ((5.5, 1.5), (5.5, 12.5)),   # vertical
    ((5.5, 12.5), (5.5, 1.5)),
    ((2.5, 2.5), (12.5, 12.5)),  # 45 degrees
    ((12.5, 2.5), (2.5, 12.5)),
    ((2.0, 2.0), (12.0, 12.0)),  # 45 degrees through pixel corners
    ((2.0, 4.0), (14.0, 4.0)),   # on a pixel boundary row
    ((4.0, 2.0), (4.0, 14.0)),   # on a pixel boundary column
    ((1.25, 3.75), (14.5, 7.0)),  # x-major
    ((3.75, 1.25), (7.0, 14.5)),  # y-major
    ((14.5, 7.0), (1.25, 3.75)),
    ((7.0, 14.5), (3.75, 1.25)),
    ((3.0, 5.5), (11.0, 5.5)),   # endpoints on vertical pixel edges
    ((4.5, 3.0), (4.5, 11.0)),   # endpoints on horizontal pixel edges
    ((2.5, 2.5), (3.5, 2.5)),    # one pixel long
    ((2.25, 2.25), (2.75, 2.5)),  # inside one diamond
    ((0.0, 0.0), (16.0, 16.0)),  # corner to corner
    ((1.5, 14.5), (14.5, 1.5)),
    # Ends at a pixel-centre column on a horizontal pixel edge (and the transposes): the
    # tie cases of llvmpipe's "already drawing this end?" tests, in all four directions.
    ((13.5, 6.0), (2.5, 4.0)),
    ((13.5, 4.0), (2.5, 6.0)),
    ((2.5, 4.0), (13.5, 6.0)),
    ((13.5, 5.0), (2.5, 5.0)),
    ((2.5, 5.0), (13.5, 5.0)),
    ((6.0, 13.5), (4.0, 2.5)),
    ((4.0, 13.5), (6.0, 2.5)),
    ((4.0, 2.5), (6.0, 13.5)),
    ((5.0, 13.5), (5.0, 2.5)),
    ((5.0, 2.5), (5.0, 13.5)),
]


@pytest.mark.parametrize("a,b", HAND_LINES)
def test_line_vs_mesa(mesa, a, b):
    """Coverage, colour and depth of single lines, pixel for pixel."""
    w, h = 16, 16
    clip = win_clip([[a[0], a[1], 0.2], [b[0], b[1], 0.9]], w, h)
    rgba = np.array([[1.0, 0.0, 0.25, 1.0], [0.0, 1.0, 0.75, 0.5]])
    mc, md = mesa_draw(w, h, GL_LINES, clip, rgba, depth_test=True, depth_func=R.DEPTH_ALWAYS)
    oc, od = softgl_lines(w, h, "lines", clip, rgba, depth_test=True,
                          depth_func=R.DEPTH_ALWAYS)
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


def _random_lines(rng, n: int, w: int, h: int, grid: float, margin: float = 1.0):
    p = rng.integers(0, int((w - 2 * margin) / grid), size=(n, 2, 2)) * grid + margin
    p[..., 1] = np.minimum(p[..., 1], h - margin)
    z = rng.random((n, 2, 1))
    return np.concatenate([p, z], axis=-1)


@pytest.mark.parametrize("grid", [0.5, 0.25, 1 / 64, 1 / 256])
def test_random_lines_vs_mesa(mesa, grid):
    """Many overlapping lines with sub-pixel endpoints (exact float32 window coordinates):
    coverage, colours and depth pixel for pixel, drawing order included."""
    rng = np.random.default_rng(int(1 / grid))
    w, h = 48, 32
    win = _random_lines(rng, 60, w, h, grid)
    clip = win_clip(win.reshape(-1, 3), w, h)
    rgba = rng.random((120, 4))
    mc, md = mesa_draw(w, h, GL_LINES, clip, rgba, depth_test=True, depth_func=R.DEPTH_ALWAYS)
    oc, od = softgl_lines(w, h, "lines", clip, rgba, depth_test=True,
                          depth_func=R.DEPTH_ALWAYS)
    assert (md < FAR).sum() > 300
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


def test_arbitrary_lines_vs_mesa(mesa):
    """Endpoints anywhere (arbitrary float32), w_c != 1: coverage and colour exact; depth
    within 2 units of 2^-24 (llvmpipe's float32 evaluation order is not reproduced
    bit-exactly for arbitrary positions)."""
    rng = np.random.default_rng(5)
    w, h = 48, 32
    clip = rng.uniform(-0.95, 0.95, size=(80, 4))
    clip[:, 3] = rng.uniform(0.5, 2.0, size=80)
    clip[:, :3] *= clip[:, 3:]
    rgba = rng.random((80, 4))
    mc, md = mesa_draw(w, h, GL_LINES, clip, rgba, depth_test=True, depth_func=R.DEPTH_ALWAYS)
    oc, od = softgl_lines(w, h, "lines", clip, rgba, depth_test=True,
                          depth_func=R.DEPTH_ALWAYS)
    np.testing.assert_array_equal(od < FAR, md < FAR)
    np.testing.assert_array_equal(oc, mc)
    diff = np.abs(od.astype(np.int64) - md.astype(np.int64))
    assert diff.max() <= 2


def test_perspective_colour_vs_mesa(mesa):
    """Colours are interpolated perspective-correctly: endpoints with w_c = 1 and 4."""
    w, h = 32, 16
    base = win_clip([[1.5, 3.5], [30.5, 9.5], [2.5, 14.5], [29.5, 1.5]], w, h)
    clip = base * np.array([1.0, 4.0, 4.0, 1.0])[:, None]
    rgba = np.array([[1, 0, 0, 1], [0, 0, 1, 1], [0, 1, 0, 1], [1, 1, 1, 0]], float)
    mc, _ = mesa_draw(w, h, GL_LINES, clip, rgba)
    oc, _ = softgl_lines(w, h, "lines", clip, rgba)
    np.testing.assert_array_equal(oc, mc)
    # ... and this is not what linear interpolation would give.
    lin, _ = softgl_lines(w, h, "lines", base, rgba)
    assert not np.array_equal(lin, mc)


def test_secondary_colour_and_masks_vs_mesa(mesa):
    w, h = 16, 16
    clip = win_clip([[1.5, 2.5], [14.5, 12.25], [2.5, 14.5], [13.0, 1.0]], w, h)
    rgba = np.array([[0.5, 0.1, 0.2, 1.0], [0.1, 0.6, 0.3, 0.25]] * 2)
    sec = np.array([[0.25, 0.5, 0.1], [0.6, 0.2, 0.4]] * 2)
    for mask in [(True, True, True, True), (True, False, True, False), (False, True, False, True)]:
        mc, md = mesa_draw(w, h, GL_LINES, clip, rgba, secondary=sec, color_mask=mask,
                           depth_test=True)
        oc, od = softgl_lines(w, h, "lines", clip, rgba, secondary=sec, color_mask=mask,
                              depth_test=True)
        np.testing.assert_array_equal(oc, mc)
        np.testing.assert_array_equal(od, md)


@pytest.mark.parametrize("func", range(8))
@pytest.mark.parametrize("mask", [True, False])
def test_depth_funcs_vs_mesa(mesa, func, mask):
    """Lines sloping in z across a depth buffer cleared to 0.5, then a second set crossing
    them: every depth function, with and without depth writes."""
    w, h = 32, 32
    first = np.array([[1.5, 4.5, 0.0], [30.5, 4.5, 1.0], [4.5, 1.5, 1.0], [4.5, 30.5, 0.0],
                      [1.5, 1.5, 0.25], [30.5, 30.5, 0.75]])
    second = np.array([[1.5, 6.5, 1.0], [30.5, 2.5, 0.0], [2.5, 1.5, 0.0], [6.5, 30.5, 1.0],
                       [30.5, 1.5, 0.5], [1.5, 30.5, 0.5]])
    clip = win_clip(np.concatenate([first, second]), w, h)
    rgba = np.tile(np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]], float),
                   (3, 1))
    half = int(np.rint(np.float32(0.5) * np.float32(FAR)))
    mc, md = mesa_draw(w, h, GL_LINES, clip, rgba, depth_test=True, depth_func=func,
                       depth_mask=mask, clear_depth=0.5)
    oc, od = softgl_lines(w, h, "lines", clip, rgba, depth_test=True, depth_func=func,
                          depth_mask=mask, clear_depth=half)
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


def test_clipped_lines_vs_mesa(mesa):
    """Lines crossing every view-volume plane (x, y, near, far), w_c != 1; clipped in clip
    space.  Coverage and colour exact, depth within 4 units of 2^-24."""
    rng = np.random.default_rng(11)
    w, h = 32, 32
    clip = rng.uniform(-1.8, 1.8, size=(120, 4))
    clip[:, 3] = rng.uniform(0.5, 2.0, size=120)
    clip[:, :3] *= clip[:, 3:]
    rgba = rng.random((120, 4))
    mc, md = mesa_draw(w, h, GL_LINES, clip, rgba, depth_test=True, depth_func=R.DEPTH_ALWAYS)
    oc, od = softgl_lines(w, h, "lines", clip, rgba, depth_test=True,
                          depth_func=R.DEPTH_ALWAYS)
    np.testing.assert_array_equal(od < FAR, md < FAR)
    np.testing.assert_array_equal(oc, mc)
    assert np.abs(od.astype(np.int64) - md.astype(np.int64)).max() <= 4
    # The scene really clips: some segments are dropped, some shortened.
    _, _, src = clip_lines(np.asarray(clip, np.float32).astype(float).reshape(-1, 2, 4),
                           np.zeros((60, 2, 0)))
    assert 0 < len(src) < 60


def test_clipped_to_small_viewport_vs_mesa(mesa):
    """Clipping is against the view volume, so lines stop at the viewport's edges even
    though the window is larger; lines ending exactly on the edges too."""
    w, h = 32, 16
    vp = (8, 4, 16, 8)
    clip = np.array([[-2.0, 0.125, 0, 1], [2.0, 0.125, 0, 1],
                     [0.3, -3.0, 0, 1], [-0.2, 3.0, 0, 1],
                     [-1.0, -1.0, 0, 1], [1.0, 1.0, 0, 1],
                     [1.0, -0.5, 0, 1], [1.0, 0.5, 0, 1]])
    rgba = np.array([[1, 0, 0, 1], [0, 1, 0, 1]] * 4, float)
    mc, _ = mesa_draw(w, h, GL_LINES, clip, rgba, viewport=vp)
    oc, _ = softgl_lines(w, h, "lines", clip, rgba, viewport=vp)
    np.testing.assert_array_equal(oc, mc)
    cols = np.flatnonzero(oc[..., 3].any(axis=0))
    # The vertical line lies exactly on x = 24 (the viewport's right edge): a line on a
    # pixel boundary column lights the pixels to its left, so nothing leaves the viewport.
    assert cols.min() == 8 and cols.max() == 23


def test_lines_outside_one_plane_vs_mesa(mesa):
    """Section 2.12: a segment with both ends outside the same view-volume plane is discarded,
    also when it runs parallel to that plane (vertical beyond x = w, horizontal beyond y = -w,
    beyond the far plane), where a small viewport leaves window pixels it could light."""
    w, h = 32, 16
    vp = (0, 0, 16, 8)
    clip = np.array([[1.5, -0.5, 0, 1], [1.5, 0.5, 0, 1],
                     [-0.5, -1.25, 0, 1], [0.5, -1.25, 0, 1],
                     [-0.5, 0.25, 1.5, 1], [0.5, 0.25, 1.5, 1],
                     [1.5, 0.75, 0, 1], [1.75, -0.5, 0, 1]])
    rgba = np.array([[1, 0, 0, 1], [0, 1, 0, 1]] * 4, float)
    mc, _ = mesa_draw(w, h, GL_LINES, clip, rgba, viewport=vp)
    oc, _ = softgl_lines(w, h, "lines", clip, rgba, viewport=vp)
    assert not mc.any()
    np.testing.assert_array_equal(oc, mc)


@pytest.mark.parametrize("grid", [0.5, 0.25, 1 / 256, 1 / 512])
def test_points_vs_mesa(mesa, grid):
    """Points on pixel centres, edges, corners and anywhere; colours and depth exact."""
    rng = np.random.default_rng(int(1 / grid) + 7)
    w, h = 32, 16
    p = rng.integers(0, int(32 / grid), size=(80, 2)) * grid
    p[:, 1] %= 16
    win = np.concatenate([p, rng.random((80, 1))], axis=1)
    clip = win_clip(win, w, h)
    rgba = rng.random((80, 4))
    mc, md = mesa_draw(w, h, GL_POINTS, clip, rgba, depth_test=True, depth_func=R.DEPTH_ALWAYS)
    oc, od = softgl_points(w, h, clip, rgba, depth_test=True, depth_func=R.DEPTH_ALWAYS)
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


def test_clipped_points_vs_mesa(mesa):
    """Points outside the view volume (x, y, near, far) are dropped, points on its boundary
    drawn; a smaller viewport does not scissor (a point at its right edge lights the pixel
    just outside it)."""
    w, h = 32, 16
    vp = (8, 4, 16, 8)
    clip = np.array([[1.0625, 0.125, 0, 1], [-1.0625, 0.125, 0, 1], [0.5, 1.0625, 0, 1],
                     [1.0, 0.125, 0, 1], [-1.0, -1.0, 0, 1], [0.25, 0.25, 1.01, 1],
                     [0.25, -0.25, -1.01, 1], [0.5, 0.5, 1.0, 1], [0.0, 0.0, 0.0, -1.0]])
    rgba = np.ones((len(clip), 4))
    mc, md = mesa_draw(w, h, GL_POINTS, clip, rgba, viewport=vp, depth_test=True,
                       depth_func=R.DEPTH_LEQUAL)
    oc, od = softgl_points(w, h, clip, rgba, viewport=vp, depth_test=True,
                           depth_func=R.DEPTH_LEQUAL)
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)
    # x = 1 (right edge, pixel 24 just outside), (-1, -1) (corner), z = 1 (far plane).
    assert lit(oc) == {(24, 8), (8, 4), (20, 10)}


@pytest.mark.parametrize("func", [R.DEPTH_LESS, R.DEPTH_EQUAL, R.DEPTH_GEQUAL, R.DEPTH_NEVER])
def test_points_depth_vs_mesa(mesa, func):
    w, h = 8, 8
    win = np.array([[2.5, 2.5, 0.25], [2.5, 2.5, 0.5], [2.5, 2.5, 0.75], [5.0, 5.0, 0.5],
                    [5.0, 5.0, 0.5]])
    clip = win_clip(win, w, h)
    rgba = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1], [0, 1, 1, 1]], float)
    half = int(np.rint(np.float32(0.5) * np.float32(FAR)))
    mc, md = mesa_draw(w, h, GL_POINTS, clip, rgba, depth_test=True, depth_func=func,
                       clear_depth=0.5)
    oc, od = softgl_points(w, h, clip, rgba, depth_test=True, depth_func=func, clear_depth=half)
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


# --------------------------------------------------------------------------- kernel vs twin


@pytest.mark.parametrize("seed", range(4))
def test_lines_kernel_matches_reference(seed):
    """The numba kernel and its numpy twin agree bit for bit (random lines, some partly off
    the buffer, depth funcs, masks, w_c != 1)."""
    rng = np.random.default_rng(seed)
    w, h = 40, 24
    n = 50
    win = np.empty((n, 2, 4))
    win[..., 0] = rng.uniform(-5, w + 5, size=(n, 2))
    win[..., 1] = rng.uniform(-5, h + 5, size=(n, 2))
    win[: n // 3, :, :2] = np.round(win[: n // 3, :, :2] * 2) / 2  # centres and edges
    win[..., 2] = rng.random((n, 2))
    win[..., 3] = rng.uniform(0.5, 3.0, size=(n, 2))
    var = rng.random((n, 2, 8))
    var[n // 2:, 1, :] = var[n // 2:, 0, :]  # flat segments
    func = int(rng.integers(0, 8))
    mask = rng.random(4) < 0.7
    for depth_test in (False, True):
        oc, od = buffers(w, h, FAR // 2)
        rc, rd = buffers(w, h, FAR // 2)
        raster_lines(win, var, oc, od, depth_test, func, True, mask, 1.0)
        raster_lines_reference(win, var, rc, rd, depth_test, func, True, mask)
        np.testing.assert_array_equal(oc, rc)
        np.testing.assert_array_equal(od, rd)
        if not depth_test and mask.any():
            assert oc.any()  # the scene draws something


def test_points_kernel_matches_reference():
    rng = np.random.default_rng(3)
    w, h = 20, 12
    win = np.empty((200, 4))
    win[:, 0] = rng.uniform(-2, w + 2, 200)
    win[:, 1] = rng.uniform(-2, h + 2, 200)
    win[:100, :2] = np.round(win[:100, :2] * 2) / 2
    win[:, 2] = rng.random(200)
    win[:, 3] = 1.0
    var = rng.random((200, 8))
    for func in range(8):
        oc, od = buffers(w, h, FAR // 2)
        rc, rd = buffers(w, h, FAR // 2)
        raster_points(win, var, oc, od, True, func, func % 2 == 0, ALL, 1.0)
        raster_points_reference(win, var, rc, rd, True, func, func % 2 == 0, ALL)
        np.testing.assert_array_equal(oc, rc)
        np.testing.assert_array_equal(od, rd)


def test_kernels_skip_bad_input():
    """Non-finite coordinates, w_c <= 0 and absurd coordinates draw nothing (clip first)."""
    w, h = 8, 8
    win = np.array([[[1.5, 1.5, 0.5, 1.0], [np.nan, 5.5, 0.5, 1.0]],
                    [[1.5, 1.5, 0.5, -1.0], [6.5, 5.5, 0.5, 1.0]],
                    [[1.5, 1.5, 0.5, 1.0], [1e30, 5.5, 0.5, 1.0]]])
    c, d = buffers(w, h)
    raster_lines(win, np.ones((3, 2, 8)), c, d, True, R.DEPTH_LESS, True, ALL, 1.0)
    assert not c.any()
    pts = np.array([[np.inf, 1.0, 0.5, 1.0], [1e30, 1.0, 0.5, 1.0]])
    raster_points(pts, np.ones((2, 8)), c, d, True, R.DEPTH_LESS, True, ALL, 1.0)
    assert not c.any()


# --------------------------------------------------------------------------- wide lines, points

WIDTHS = [1.5, 2.0, 2.5, 3.0, 5.0, 7.5]
SIZES = [2.0, 2.5, 4.0, 5.0, 5.5]


def test_integer_width_by_hand():
    """GL 2.1 sections 3.3.1 / 3.4.2: aliased sizes round to the nearest integer, at least 1;
    llvmpipe (measured in test_wide_*_vs_mesa) rounds a line width's halves up, a point
    size's down, and clamps both to its range [1, 255]."""
    from softgl.kernels.lines import integer_width
    from softgl.kernels.lines_reference import width_reference
    for width, line, point in [(0.1, 1, 1), (1.0, 1, 1), (1.49, 1, 1), (1.5, 2, 1), (1.51, 2, 2),
                               (2.0, 2, 2), (2.5, 3, 2), (2.6, 3, 3), (7.5, 8, 7), (300.0, 255, 255)]:
        assert integer_width(width, False) == line == width_reference(width, False), width
        assert integer_width(width, True) == point == width_reference(width, True), width


def test_wide_point_squares_by_hand():
    """Size 3 at (10.3, 5.7): the 3 x 3 square around pixel (10, 5); size 2 at (10.3, 5.7):
    centred on the nearest pixel corner (10, 6), i.e. columns 9-10, rows 5-6; size 4 on a
    centre (10.5, 5.5): the corner rounds up, columns 9-12, rows 4-7 (y-down bias)."""
    w, h = 20, 12
    for size, xy, cols, rows in [(3.0, (10.3, 5.7), (9, 11), (4, 6)),
                                 (2.0, (10.3, 5.7), (9, 10), (5, 6)),
                                 (4.0, (10.5, 5.5), (9, 12), (4, 7))]:
        c, d = buffers(w, h)
        raster_points(np.array([[xy[0], xy[1], 0.5, 1.0]]), np.ones((1, 8)), c, d, False, 0,
                      True, ALL, size)
        rr, cc = np.nonzero(c[..., 0])
        assert (cc.min(), cc.max(), rr.min(), rr.max(), len(rr)) == (*cols, *rows, int(size) ** 2)


def test_wide_horizontal_line_by_hand():
    """Width 3 from pixel centre (2.5, 4.5) to (13.5, 4.5): columns 2..12 (the last pixel not
    drawn, as at width 1) of rows 3..5."""
    c, d = buffers(16, 10)
    raster_lines(np.array([[[2.5, 4.5, 0.5, 1.0], [13.5, 4.5, 0.5, 1.0]]]), np.ones((1, 2, 8)), c, d,
                 False, 0, True, ALL, 3.0)
    rr, cc = np.nonzero(c[..., 0])
    assert (cc.min(), cc.max(), rr.min(), rr.max(), len(rr)) == (2, 12, 3, 5, 33)


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("grid", [0.5, 1 / 64])
def test_wide_lines_vs_mesa(mesa, width, grid):
    """Wide lines at every slope (sub-pixel endpoints, overlapping, smooth colours, depth)
    pixel for pixel against llvmpipe, strips too."""
    rng = np.random.default_rng(int(width * 10) + int(1 / grid))
    w, h = 64, 48
    win = _random_lines(rng, 24, w, h, grid, margin=3.0)
    clip = win_clip(win.reshape(-1, 3), w, h)
    rgba = rng.random((48, 4))
    for mode, name in ((GL_LINES, "lines"), (GL_LINE_STRIP, "line_strip")):
        mc, md = mesa_draw(w, h, mode, clip, rgba, depth_test=True, width=width)
        oc, od = softgl_lines(w, h, name, clip, rgba, depth_test=True, width=width)
        assert (md < FAR).sum() > 500
        np.testing.assert_array_equal(oc, mc)
        np.testing.assert_array_equal(od, md)


@pytest.mark.parametrize("width", [3.0, 7.5])
def test_wide_lines_clipped_vs_mesa(mesa, width):
    """Wide lines crossing the edges of a smaller viewport and the near / far planes: the
    segment is clipped first, its width then reaches outside the viewport (no scissor)."""
    rng = np.random.default_rng(int(width))
    w, h = 64, 48
    clip = rng.uniform(-1.6, 1.6, size=(60, 4))
    clip[:, 3] = rng.uniform(0.6, 1.8, size=60)
    clip[:, :3] *= clip[:, 3:]
    rgba = rng.random((60, 4))
    for viewport in (None, (8, 8, 32, 32)):
        mc, md = mesa_draw(w, h, GL_LINES, clip, rgba, viewport=viewport, width=width)
        oc, od = softgl_lines(w, h, "lines", clip, rgba, viewport=viewport, width=width)
        np.testing.assert_array_equal(oc, mc)


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("grid", [0.5, 1 / 256])
def test_wide_points_vs_mesa(mesa, size, grid):
    """Points of every size on pixel centres, edges and anywhere, overlapping, with depth;
    some outside a smaller viewport (dropped with their centre), some inside it near its
    edge (drawn across it)."""
    rng = np.random.default_rng(int(size * 10) + int(1 / grid))
    w, h = 48, 32
    p = rng.integers(0, int(w / grid), size=(60, 2)) * grid
    p[:, 1] %= h
    win = np.concatenate([p, rng.random((60, 1))], axis=1)
    rgba = rng.random((60, 4))
    for viewport in (None, (6, 4, 32, 16)):
        clip = window_to_clip(win, w, h, viewport)
        mc, md = mesa_draw(w, h, GL_POINTS, clip, rgba, depth_test=True, viewport=viewport, width=size)
        oc, od = softgl_points(w, h, clip, rgba, depth_test=True, viewport=viewport, width=size)
        assert (md < FAR).sum() > 50
        np.testing.assert_array_equal(oc, mc)
        np.testing.assert_array_equal(od, md)


@pytest.mark.parametrize("width", WIDTHS)
def test_wide_kernels_match_reference(width):
    """The numba kernels and their numpy twins agree bit for bit at every width / size."""
    rng = np.random.default_rng(int(width * 4))
    w, h = 40, 24
    win = np.empty((30, 2, 4))
    win[..., 0] = rng.uniform(-5, w + 5, size=(30, 2))
    win[..., 1] = rng.uniform(-5, h + 5, size=(30, 2))
    win[:10, :, :2] = np.round(win[:10, :, :2] * 2) / 2
    win[..., 2] = rng.random((30, 2))
    win[..., 3] = rng.uniform(0.5, 3.0, size=(30, 2))
    var = rng.random((30, 2, 8))
    for func in (R.DEPTH_LESS, R.DEPTH_GEQUAL):
        oc, od = buffers(w, h, FAR // 2)
        rc, rd = buffers(w, h, FAR // 2)
        raster_lines(win, var, oc, od, True, func, True, ALL, width)
        raster_lines_reference(win, var, rc, rd, True, func, True, ALL, width)
        np.testing.assert_array_equal(oc, rc)
        np.testing.assert_array_equal(od, rd)
        pts = np.ascontiguousarray(win[:, 0])
        pv = np.ascontiguousarray(var[:, 0])
        oc, od = buffers(w, h, FAR // 2)
        rc, rd = buffers(w, h, FAR // 2)
        raster_points(pts, pv, oc, od, True, func, True, ALL, width)
        raster_points_reference(pts, pv, rc, rd, True, func, True, ALL, width)
        np.testing.assert_array_equal(oc, rc)
        np.testing.assert_array_equal(od, rd)
        assert oc.any()
