"""Tests of the triangle rasteriser kernel: vs Mesa llvmpipe, vs its numpy twin, by hand.

Frames: window coordinates, origin bottom-left; buffers [row, column] with row 0 at the
bottom (OSMesa's layout too).  Mesa scenes use identity matrices and clip coordinates
chosen so that the window coordinates are exact in float32 (see ``mesa_ref``).
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from softgl.kernels import raster as R
from softgl.kernels.raster_reference import (
    coverage_reference,
    raster_triangles_reference,
    unorm8_reference,
    unorm24_reference,
)

from .mesa_ref import clip_to_window, mesa_render, require_mesa, window_to_clip

ALL = np.ones(4, dtype=bool)
FAR = R.DEPTH_MAX


@pytest.fixture
def mesa():
    require_mesa()


def new_buffers(w: int, h: int, depth: int = FAR):
    """Black (H, W, 4) colour buffer and (H, W) depth buffer filled with `depth`."""
    return np.zeros((h, w, 4), np.uint8), np.full((h, w), depth, np.uint32)


def with_w(win3: np.ndarray, w: float | np.ndarray = 1.0) -> np.ndarray:
    """(T, 3, 3) window x, y, z -> (T, 3, 4) kernel window array with w_c."""
    out = np.empty(win3.shape[:-1] + (4,))
    out[..., :3] = win3
    out[..., 3] = w
    return out


def flat_varyings(rgba: np.ndarray) -> np.ndarray:
    """(T, 4) colours -> (T, 3, 8) varyings with the same primary colour at all 3 vertices."""
    var = np.zeros((rgba.shape[0], 3, 8))
    var[:, :, :4] = rgba[:, None, :]
    return var


def draw(win3, rgba, w: int, h: int, **kw):
    """Rasterise (T,3,3) window triangles with flat (T,4) colours via the kernel."""
    c, d = new_buffers(w, h)
    R.raster_triangles(with_w(np.asarray(win3, float)), flat_varyings(np.asarray(rgba, float)),
                       c, d, kw.get("depth_test", False), kw.get("depth_func", R.DEPTH_LESS),
                       True, ALL)
    return c, d


def coverage_of(win3, w: int, h: int) -> np.ndarray:
    """(H, W) bool coverage of one (3, 3) triangle by the kernel."""
    c, _ = draw(np.asarray(win3, float)[None], np.ones((1, 4)), w, h)
    return c[..., 0] == 255


def random_soup(rng, n, w, h, grid, size=12.0):
    """(n, 3, 3) window triangles inside [0, w] x [0, h], x, y on a 1/grid lattice, extent
    up to `size` pixels, z = 0.5; plus (n, 4) random opaque colours."""
    x = rng.uniform(0, w, (n, 1)) + rng.uniform(-size, size, (n, 3))
    y = rng.uniform(0, h, (n, 1)) + rng.uniform(-size, size, (n, 3))
    x = np.clip(np.round(x * grid) / grid, 0, w)
    y = np.clip(np.round(y * grid) / grid, 0, h)
    axis_aligned(rng, x, y)
    win = np.stack([x, y, np.full((n, 3), 0.5)], -1)
    rgba = np.concatenate([rng.random((n, 3)), np.ones((n, 1))], -1)
    return win, rgba


def axis_aligned(rng, x: np.ndarray, y: np.ndarray) -> None:
    """In place on (n, 3) vertex x, y: give about a third of the triangles a horizontal edge
    (v1.y = v0.y) and a third a vertical one (v2.x = v1.x), to exercise the fill rule."""
    n = x.shape[0]
    pick = rng.integers(0, 3, n)
    y[pick == 1, 1] = y[pick == 1, 0]
    x[pick == 2, 2] = x[pick == 2, 1]


# --------------------------------------------------------------------------- by hand


def test_fill_rule_square_halves_by_hand():
    # Square with corners at pixel centres (2.5, 2.5)-(8.5, 8.5) cut along its diagonal.
    # Lower-right half: bottom edge and the (down-going, left) diagonal are inclusive,
    # the right edge x = 8.5 is not: pixels 2 <= y <= x <= 7.
    lower = coverage_of([[2.5, 2.5, 0.5], [8.5, 2.5, 0.5], [8.5, 8.5, 0.5]], 16, 16)
    # Upper-left half (clockwise here on purpose): left edge x = 2.5 inclusive; the top
    # edge y = 8.5 and the shared diagonal are not: pixels 2 <= x < y <= 7.
    upper = coverage_of([[2.5, 2.5, 0.5], [2.5, 8.5, 0.5], [8.5, 8.5, 0.5]], 16, 16)
    yy, xx = np.mgrid[0:16, 0:16]
    np.testing.assert_array_equal(lower, (yy >= 2) & (yy <= xx) & (xx <= 7))
    np.testing.assert_array_equal(upper, (xx >= 2) & (xx < yy) & (yy <= 7))
    assert not (lower & upper).any()


def test_snap_ties_round_half_even_by_hand():
    # x - 0.5 = 2 + 1/512 -> 512.5 fixed units -> 512 (even): the left edge sits exactly on
    # pixel 2's centre and, being inclusive, covers it.  2 + 3/512 -> 513.5 -> 514: not.
    assert R.snap(2.5 + 1 / 512) == 512 and R.snap(2.5 + 3 / 512) == 514
    assert R.snap(-0.5 - 1 / 512) == -256 - 0  # -256.5 -> -256 (even)
    for xl, covered in [(2.5 + 1 / 512, True), (2.5 + 3 / 512, False)]:
        cov = coverage_of([[xl, 2, 0.5], [8, 2, 0.5], [xl, 8, 0.5]], 16, 16)
        assert cov[4, 2] == covered and cov[4, 3]


def test_unorm_conversions_by_hand():
    # 0.5 * 255 = 127.5 -> 128 (ties to even); 0.5 * (2^24 - 1) = 8388607.5 -> 8388608;
    # 0.75 * (2^24 - 1) rounds to 12582911.0 in float32 first; 0.25 -> 4194303.75 -> 4194304.
    assert R.float_to_unorm8(0.5) == 128 and R.float_to_unorm8(1.5) == 255
    assert R.float_to_unorm8(-0.1) == 0 and R.float_to_unorm8(float("nan")) == 0
    assert R.float_to_unorm8(0.2) == 51 and R.float_to_unorm8(1 / 255) == 1
    assert R.float_to_unorm24(0.5) == 8388608 and R.float_to_unorm24(0.75) == 12582911
    assert R.float_to_unorm24(0.25) == 4194304 and R.float_to_unorm24(1.0) == FAR
    assert R.float_to_unorm24(2.0) == FAR and R.float_to_unorm24(-1.0) == 0
    np.testing.assert_array_equal(unorm8_reference(np.array([0.5, 0.2, 2.0, np.nan])),
                                  [128, 51, 255, 0])
    np.testing.assert_array_equal(unorm24_reference(np.array([0.5, 0.75, 0.25])),
                                  [8388608, 12582911, 4194304])


def test_perspective_correct_colour_by_hand():
    # Window (0,0), (8,0), (0,8) with w_c = 1, 3, 1 and red = 0, 1, 0.  Pixel (5, 1), centre
    # (5.5, 1.5): screen barycentrics l = (1/8, 11/16, 3/16); eq. 3.6 weight of vertex 1 is
    # (11/16 / 3) / (1/8 + 11/48 + 3/16) = 11/26 -> 255 * 11/26 = 107.88 -> 108
    # (screen-linear would give 175).
    win = with_w(np.array([[[0, 0, 0.5], [8, 0, 0.5], [0, 8, 0.5]]], float),
                 np.array([[1.0, 3.0, 1.0]]))
    var = np.zeros((1, 3, 8))
    var[0, 1, 0] = 1.0
    var[0, :, 3] = 1.0
    c, _ = new_buffers(8, 8)
    d = np.zeros((8, 8), np.uint32)
    R.raster_triangles(win, var, c, d, False, R.DEPTH_LESS, True, ALL)
    assert c[1, 5, 0] == 108 and c[1, 5, 3] == 255
    # Depth is linear in window space: z = 0.5 everywhere -> 8388608; disabled test: no write.
    assert (d == 0).all()


def test_colour_sum_clamps_by_hand():
    win = with_w(np.array([[[0, 0, 0.5], [8, 0, 0.5], [0, 8, 0.5]]], float))
    var = np.zeros((1, 3, 8))
    var[0, :, :4] = [0.75, 0.25, 0.0, 0.5]
    var[0, :, 4:7] = [0.5, 0.25, 0.2]
    c, d = new_buffers(8, 8)
    R.raster_triangles(win, var, c, d, False, R.DEPTH_LESS, True, ALL)
    # rgb = min(prim + sec, 1): 1.0 -> 255, 0.5 -> 128, 0.2 -> 51; alpha 0.5 -> 128.
    np.testing.assert_array_equal(c[0, 0], [255, 128, 51, 128])


@pytest.mark.parametrize(
    "func, z, passes",
    [
        (R.DEPTH_NEVER, 0.25, False), (R.DEPTH_LESS, 0.25, True), (R.DEPTH_LESS, 0.5, False),
        (R.DEPTH_EQUAL, 0.5, True), (R.DEPTH_EQUAL, 0.25, False),
        (R.DEPTH_LEQUAL, 0.5, True), (R.DEPTH_LEQUAL, 0.75, False),
        (R.DEPTH_GREATER, 0.75, True), (R.DEPTH_GREATER, 0.5, False),
        (R.DEPTH_NOTEQUAL, 0.5, False), (R.DEPTH_NOTEQUAL, 0.75, True),
        (R.DEPTH_GEQUAL, 0.5, True), (R.DEPTH_GEQUAL, 0.25, False),
        (R.DEPTH_ALWAYS, 0.75, True),
    ],
)
def test_depth_funcs_by_hand(func, z, passes):
    # Stored depth 0.5 -> 8388608; fragment depths 0.25 -> 4194304, 0.75 -> 12582911.
    frag = {0.25: 4194304, 0.5: 8388608, 0.75: 12582911}[z]
    quad = np.array([[[0, 0, z], [4, 0, z], [4, 4, z]], [[0, 0, z], [4, 4, z], [0, 4, z]]])
    for depth_mask in (True, False):
        c, d = new_buffers(4, 4, 8388608)
        R.raster_triangles(with_w(quad), flat_varyings(np.ones((2, 4))), c, d, True, func,
                           depth_mask, ALL)
        assert (c[..., 0] == (255 if passes else 0)).all()
        assert (d == (frag if passes and depth_mask else 8388608)).all()
    # Depth test disabled: always drawn, depth buffer never written.
    c, d = new_buffers(4, 4, 8388608)
    R.raster_triangles(with_w(quad), flat_varyings(np.ones((2, 4))), c, d, False, func, True,
                       ALL)
    assert (c[..., 0] == 255).all() and (d == 8388608).all()


def test_color_mask_and_order():
    quad = np.array([[[0, 0, 0.5], [4, 0, 0.5], [4, 4, 0.5]], [[0, 0, 0.5], [4, 4, 0.5],
                                                              [0, 4, 0.5]]])
    c, d = new_buffers(4, 4)
    c[:] = 7
    R.raster_triangles(with_w(quad), flat_varyings(np.ones((2, 4))), c, d, False, 1, True,
                       np.array([1, 0, 1, 0], np.uint8))
    assert (c[..., 0] == 255).all() and (c[..., 1] == 7).all()
    assert (c[..., 2] == 255).all() and (c[..., 3] == 7).all()
    # Later triangles overwrite earlier ones (no depth test): the second quad wins.
    both = np.concatenate([quad, quad])
    rgba = np.array([[1, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1], [0, 1, 0, 1]], float)
    c, d = new_buffers(4, 4)
    R.raster_triangles(with_w(both), flat_varyings(rgba), c, d, False, 1, True, ALL)
    assert (c[..., 1] == 255).all() and (c[..., 0] == 0).all()


@pytest.mark.parametrize(
    "tri",
    [
        [[1, 1, 0.5, 1], [5, 5, 0.5, 1], [9, 9, 0.5, 1]],  # collinear
        [[3, 3, 0.5, 1], [3, 3, 0.5, 1], [8, 1, 0.5, 1]],  # repeated vertex
        [[3, 3, 0.5, 1], [3.001, 3.001, 0.5, 1], [3.002, 3.0, 0.5, 1]],  # snaps to a point
        [[np.nan, 1, 0.5, 1], [8, 1, 0.5, 1], [1, 8, 0.5, 1]],
        [[1, 1, 0.5, 1], [np.inf, 1, 0.5, 1], [1, 8, 0.5, 1]],
        [[1, 1, 0.5, 1], [8, -np.inf, 0.5, 1], [1, 8, 0.5, 1]],
        [[1, 1, np.nan, 1], [8, 1, 0.5, 1], [1, 8, 0.5, 1]],
        [[1, 1, 0.5, np.nan], [8, 1, 0.5, 1], [1, 8, 0.5, 1]],
        [[1, 1, 0.5, 0.0], [8, 1, 0.5, 1], [1, 8, 0.5, 1]],
        [[1, 1, 0.5, 1], [8, 1, 0.5, -1], [1, 8, 0.5, 1]],
        [[-1e30, -1e30, 0.5, 1], [1e30, -1e30, 0.5, 1], [0, 1e30, 0.5, 1]],
        [[-30, -30, 0.5, 1], [-20, -30, 0.5, 1], [-20, -20, 0.5, 1]],  # off the buffer
    ],
)
def test_degenerate_and_nonfinite_draw_nothing(tri):
    win = np.array([tri], float)
    for fn in (R.raster_triangles, R.raster_triangles_parallel, raster_triangles_reference):
        c, d = new_buffers(10, 10)
        fn(win, flat_varyings(np.ones((1, 4))), c, d, True, R.DEPTH_ALWAYS, True, ALL)
        assert not c.any() and (d == FAR).all()


def test_huge_triangle_is_clipped_to_buffer():
    # Inside a 2^20-pixel viewport but far beyond the 16x8 buffer: every pixel covered.
    win = with_w(np.array([[[-5e5, -5e5, 0.5], [5e5, -5e5, 0.5], [0, 5e5, 0.5]]]))
    c, d = new_buffers(16, 8)
    R.raster_triangles(win, flat_varyings(np.ones((1, 4))), c, d, True, R.DEPTH_LESS, True, ALL)
    assert (c == 255).all() and (d == 8388608).all()


def _fan(center, radius, n, rng, jitter_grid=256):
    """n triangles around `center`, rim vertices on a 1/jitter_grid lattice (rim shared)."""
    ang = np.sort(rng.uniform(0, 2 * np.pi, n))
    rim = np.round(np.stack([center[0] + radius * np.cos(ang), center[1] + radius * np.sin(ang)],
                            -1) * jitter_grid) / jitter_grid
    tris = [[[*center, 0.5], [*rim[i], 0.5], [*rim[(i + 1) % n], 0.5]] for i in range(n)]
    return np.array(tris, float), rim


@pytest.mark.parametrize("center", [(16.5, 16.5), (16.0, 16.0), (15.73046875, 16.5)])
def test_shared_edges_drawn_exactly_once(center):
    rng = np.random.default_rng(3)
    tris, rim = _fan(center, 11.0, 12, rng)
    # Two rectangles with corners on pixel centres, each split along a diagonal.
    rects = np.array([
        [[4.5, 4.5, 0.5], [10.5, 4.5, 0.5], [10.5, 1.5, 0.5]],
        [[4.5, 4.5, 0.5], [10.5, 1.5, 0.5], [4.5, 1.5, 0.5]],
        [[28.5, 1.5, 0.5], [28.5, 7.5, 0.5], [22.5, 1.5, 0.5]],
        [[28.5, 7.5, 0.5], [22.5, 7.5, 0.5], [22.5, 1.5, 0.5]],
    ])
    count = np.zeros((32, 32), int)
    for tri in tris:
        count += coverage_of(tri, 32, 32)
    assert count.max() == 1
    # Every pixel whose centre is strictly inside the rim polygon is covered once.
    yy, xx = np.mgrid[0:32, 0:32] + 0.5
    inside = np.ones((32, 32), bool)
    n = len(rim)
    for i in range(n):
        a, b = rim[i], rim[(i + 1) % n]
        inside &= (b[0] - a[0]) * (yy - a[1]) - (b[1] - a[1]) * (xx - a[0]) > 1e-9
    assert (count[inside] == 1).all()
    # The 6x3 and 6x6 rectangles (corners at pixel centres, split along a diagonal) own
    # exactly columns 4..9 x rows 1..3 and columns 22..27 x rows 1..6 (left/bottom rule).
    count = np.zeros((32, 32), int)
    for tri in rects:
        count += coverage_of(tri, 32, 32)
    expect = np.zeros((32, 32), int)
    expect[1:4, 4:10] = 1
    expect[1:7, 22:28] = 1
    np.testing.assert_array_equal(count, expect)


# --------------------------------------------------------------------------- twin / parallel


def _soup_strategy():
    return st.tuples(
        st.integers(0, 2**32 - 1),           # rng seed
        st.integers(1, 12),                  # triangles
        st.sampled_from([1, 2, 256, 0]),     # lattice (0 = arbitrary floats)
        st.integers(0, 7),                   # depth func
        st.booleans(), st.booleans(),        # depth test, depth mask
        st.integers(0, 15),                  # colour mask bits
    )


def _random_inputs(seed, n, grid, w=24, h=20):
    rng = np.random.default_rng(seed)
    xy = rng.uniform(-6, max(w, h) + 6, (n, 3, 2))
    if grid:
        xy = np.round(xy * grid) / grid + (0.5 if rng.random() < 0.5 else 0.0)
    axis_aligned(rng, xy[..., 0], xy[..., 1])
    z = rng.uniform(-0.1, 1.1, (n, 3, 1)) if rng.random() < 0.7 else np.full((n, 3, 1), 0.5)
    wc = rng.uniform(0.2, 4.0, (n, 3, 1)) if rng.random() < 0.6 else np.ones((n, 3, 1))
    win = np.concatenate([xy, z, wc], -1)
    var = rng.uniform(-0.1, 1.1, (n, 3, 8))
    if rng.random() < 0.3:  # flat shading: caller copies the provoking vertex
        var[:] = var[:, 2:3]
    if rng.random() < 0.2:
        win[rng.integers(n), rng.integers(3), rng.integers(4)] = np.nan
    c0 = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    d0 = rng.integers(0, FAR + 1, (h, w), dtype=np.uint32)
    return win, var.astype(np.float32 if rng.random() < 0.5 else np.float64), c0, d0


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_soup_strategy())
def test_kernel_matches_twin_exactly(params):
    seed, n, grid, func, dtest, dmask, cmask_bits = params
    win, var, c0, d0 = _random_inputs(seed, n, grid)
    cmask = np.array([(cmask_bits >> i) & 1 for i in range(4)], np.uint8)
    results = []
    for fn in (R.raster_triangles, raster_triangles_reference):
        c, d = c0.copy(), d0.copy()
        fn(win, var, c, d, dtest, func, dmask, cmask)
        results.append((c, d))
    np.testing.assert_array_equal(results[0][0], results[1][0])
    np.testing.assert_array_equal(results[0][1], results[1][1])


@settings(max_examples=25, deadline=None)
@given(_soup_strategy(), st.integers(2, 7))
def test_parallel_bands_match_sequential(params, bands):
    seed, n, grid, func, dtest, dmask, _ = params
    win, var, c0, d0 = _random_inputs(seed, n, grid)
    c1, d1, c2, d2 = c0.copy(), d0.copy(), c0.copy(), d0.copy()
    R.raster_triangles(win, var, c1, d1, dtest, func, dmask, ALL)
    R.raster_triangles_parallel(win, var, c2, d2, dtest, func, dmask, ALL, bands)
    np.testing.assert_array_equal(c1, c2)
    np.testing.assert_array_equal(d1, d2)


def test_coverage_twin_counts_by_hand():
    # A 4x3 axis-aligned rectangle from (1,1) to (5,4) (corners on pixel corners, no
    # centre on an edge) covers exactly 12 pixels, whichever way its halves wind.
    px0, _ = coverage_reference(np.array([[1, 1], [5, 1], [5, 4]], float), 8, 8)
    px1, _ = coverage_reference(np.array([[1, 1], [1, 4], [5, 4]], float), 8, 8)
    assert px0.size + px1.size == 12


# --------------------------------------------------------------------------- vs Mesa


def test_fill_rule_vs_mesa(mesa):
    cases = [
        [[2.5, 2.5, 0.5], [8.5, 2.5, 0.5], [8.5, 8.5, 0.5]],
        [[2.5, 2.5, 0.5], [2.5, 8.5, 0.5], [8.5, 8.5, 0.5]],
        [[2.5 + 1 / 512, 2, 0.5], [8, 2, 0.5], [2.5 + 1 / 512, 8, 0.5]],
        [[2.5 + 3 / 512, 2, 0.5], [8, 2, 0.5], [2.5 + 3 / 512, 8, 0.5]],
        [[2, 2, 0.5], [8.5 + 1 / 512, 2, 0.5], [8.5 + 1 / 512, 8, 0.5]],
        [[2, 2.5 + 1 / 512, 0.5], [8, 2.5 + 1 / 512, 0.5], [2, 8.5 + 1 / 512, 0.5]],
        [[2, 3.5, 0.5], [14.5, 9.5, 0.5], [4, 12, 0.5]],   # slanted edge through centres
        [[14.5, 9.5, 0.5], [2, 3.5, 0.5], [12, 1, 0.5]],   # its neighbour across the edge
    ]
    for tri in cases:
        win = np.array([tri], float)
        mc, _ = mesa_render(16, 16, window_to_clip(win, 16, 16), np.ones((1, 3, 4)))
        np.testing.assert_array_equal(coverage_of(win[0], 16, 16), mc[..., 0] == 255,
                                      err_msg=str(tri))


@pytest.mark.parametrize("grid, offset", [(2, 0.0), (256, 0.0), (512, 0.0), (256, 1 / 512),
                                           (1024, 0.0)])
def test_random_soup_coverage_vs_mesa(mesa, grid, offset):
    # Triangles inside the viewport (Mesa clips nothing), many vertices/edges exactly on
    # pixel centres or on fixed-point rounding ties; flat colours, so only coverage and
    # drawing order matter: must be pixel-exact.
    rng = np.random.default_rng(grid)
    w = h = 64
    win, rgba = random_soup(rng, 400, w, h, grid)
    win[..., :2] = np.clip(win[..., :2] + offset, 0, w)
    mc, _ = mesa_render(w, h, window_to_clip(win, w, h), np.repeat(rgba[:, None], 3, 1))
    oc, _ = draw(win, rgba, w, h)
    np.testing.assert_array_equal(oc, mc)


def test_viewport_larger_than_buffer_vs_mesa(mesa):
    # Viewport (-32, -64, 128, 256) around a 64x64 buffer: triangles extend past the buffer.
    rng = np.random.default_rng(11)
    vp = (-32, -64, 128, 256)
    n = 40
    x = rng.integers(-32 * 2, 96 * 2, (n, 3)) / 2
    y = rng.integers(-64 * 256, 192 * 256, (n, 3)) / 256
    axis_aligned(rng, x, y)
    win = np.stack([x, y, np.full((n, 3), 0.5)], -1)
    rgba = np.concatenate([rng.random((n, 3)), np.ones((n, 1))], -1)
    mc, _ = mesa_render(64, 64, window_to_clip(win, 64, 64, vp), np.repeat(rgba[:, None], 3, 1),
                        viewport=vp)
    oc, _ = draw(win, rgba, 64, 64)
    np.testing.assert_array_equal(oc, mc)


def test_shared_edges_union_vs_mesa(mesa):
    tris, _ = _fan((16.5, 16.5), 11.0, 12, np.random.default_rng(3))
    rgba = np.concatenate([np.linspace(0.1, 0.9, len(tris))[:, None].repeat(3, 1),
                           np.ones((len(tris), 1))], -1)
    mc, _ = mesa_render(32, 32, window_to_clip(tris, 32, 32), np.repeat(rgba[:, None], 3, 1))
    oc, _ = draw(tris, rgba, 32, 32)
    np.testing.assert_array_equal(oc, mc)


def test_unorm8_conversion_vs_mesa(mesa):
    # One constant-colour pixel-sized quad per pixel; values include exact ties (k+0.5)/255
    # and their float32 neighbours: Mesa's bytes equal rint(f32(c) * 255f) exactly.
    w = h = 32
    n = w * h
    rng = np.random.default_rng(4)
    k = rng.integers(0, 255, n)
    tie = ((k + 0.5) / 255).astype(np.float32)
    vals = np.stack([rng.random(n).astype(np.float32), tie,
                     np.nextafter(tie, np.float32(2)), np.nextafter(tie, np.float32(-1))], -1)
    ys, xs = np.divmod(np.arange(n), w)
    corners = [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)]
    win = np.stack([np.stack([xs + a, ys + b, np.full(n, 0.5)], -1) for a, b in corners], 1)
    win = win.reshape(2 * n, 3, 3).astype(float)
    rgba = np.repeat(vals.astype(np.float64), 2, 0)
    mc, _ = mesa_render(w, h, window_to_clip(win, w, h), np.repeat(rgba[:, None], 3, 1))
    oc, _ = draw(win, rgba, w, h)
    np.testing.assert_array_equal(oc, mc)


def test_unorm24_depth_conversion_vs_mesa(mesa):
    w = h = 32
    n = w * h
    rng = np.random.default_rng(6)
    k = rng.integers(0, FAR, n)
    z = np.where(np.arange(n) % 2 == 0, (k + 0.5) / FAR, rng.random(n)).astype(np.float32)
    z[:4] = [0.0, 1.0, 0.5, 0.75]
    ys, xs = np.divmod(np.arange(n), w)
    corners = [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)]
    win = np.stack([np.stack([xs + a, ys + b, z], -1) for a, b in corners], 1)
    win = win.reshape(2 * n, 3, 3).astype(float)
    clip = window_to_clip(win, w, h)
    rgba = np.ones((2 * n, 4))
    _, md = mesa_render(w, h, clip, np.ones((2 * n, 3, 4)), depth_test=True,
                        depth_func=R.DEPTH_ALWAYS)
    # Use Mesa's own float32 viewport transform of z so both sides convert the same value.
    _, od = draw(clip_to_window(clip, w, h)[..., :3], rgba, w, h, depth_test=True,
                 depth_func=R.DEPTH_ALWAYS)
    np.testing.assert_array_equal(od, md)


@pytest.mark.parametrize("func", range(8))
def test_depth_funcs_vs_mesa(mesa, func):
    # Overlapping flat triangles at a few constant depths, drawn in order with each func.
    rng = np.random.default_rng(20 + func)
    win, rgba = random_soup(rng, 40, 32, 32, 2)
    win[..., 2] = rng.choice([0.25, 0.5, 0.75, 0.5 + 1 / 1024], (40, 1))
    mc, md = mesa_render(32, 32, window_to_clip(win, 32, 32), np.repeat(rgba[:, None], 3, 1),
                         depth_test=True, depth_func=func, clear_depth=0.5)
    oc, od = new_buffers(32, 32, 8388608)
    R.raster_triangles(with_w(win), flat_varyings(rgba), oc, od, True, func, True, ALL)
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


@pytest.mark.parametrize("secondary", [False, True])
def test_perspective_smooth_vs_mesa(mesa, secondary):
    # glFrustum-like clip coordinates (w_c from 0.3 to 5), smooth colours, depth LESS.
    w = h = 64
    rng = np.random.default_rng(9)
    n = 50
    wc = rng.uniform(0.3, 5, (n, 3, 1))
    clip = np.concatenate([rng.uniform(-1, 1, (n, 3, 3)) * wc, wc], -1)
    prim = rng.random((n, 3, 4))
    sec = rng.random((n, 3, 3)) * 0.5 if secondary else None
    mc, md = mesa_render(w, h, clip, prim, sec, depth_test=True, depth_func=R.DEPTH_LESS)
    var = np.zeros((n, 3, 8))
    var[..., :4] = prim
    if secondary:
        var[..., 4:7] = sec
    oc, od = new_buffers(w, h)
    R.raster_triangles(clip_to_window(clip, w, h), var, oc, od, True, R.DEPTH_LESS, True, ALL)
    diff = np.abs(oc.astype(int) - mc.astype(int)).max(-1)
    assert (md < FAR).sum() > 2000  # the scene covers a good part of the image
    assert (diff > 2).mean() <= 0.0005
    assert np.percentile(diff, 99.9) <= 1
    assert diff.max() <= 1
    # Depth: same coverage; values agree to float32 interpolation noise (< 2^-18).
    np.testing.assert_array_equal(od < FAR, md < FAR)
    assert np.abs(od.astype(np.int64) - md.astype(np.int64)).max() <= 64


def test_empty_input_and_shape_validation():
    c, d = new_buffers(4, 4)
    for fn in (R.raster_triangles, R.raster_triangles_parallel):
        fn(np.zeros((0, 3, 4)), np.zeros((0, 3, 8), np.float32), c, d, True, 1, True, ALL)
        with pytest.raises(ValueError):
            fn(np.zeros((1, 3, 3)), np.zeros((1, 3, 8)), c, d, True, 1, True, ALL)
        with pytest.raises(ValueError):
            fn(np.zeros((1, 3, 4)), np.zeros((1, 3, 8)), c, d.astype(np.float32), True, 1,
               True, ALL)
    assert not c.any() and (d == FAR).all()


def test_attribute_planes_use_float_positions_vs_mesa(mesa):
    # Small triangles at arbitrary float32 positions with steep colour gradients.  Planes
    # set up from the unsnapped vertices reproduce Mesa; set up from the snapped ones
    # (emulated by feeding snapped positions) they miss on dozens of pixels.
    w = h = 64
    rng = np.random.default_rng(12)
    n = 300
    xy = (rng.uniform(4, 60, (n, 1, 2)) + rng.uniform(-3, 3, (n, 3, 2)))
    xy = xy.astype(np.float32).astype(np.float64)
    win = np.concatenate([xy, np.full((n, 3, 1), 0.5)], -1)
    prim = rng.random((n, 3, 4))
    prim[..., 3] = 1.0
    mc, _ = mesa_render(w, h, window_to_clip(win, w, h), prim)
    snapped = win.copy()
    snapped[..., :2] = R.FIXED_ONE ** -1 * np.rint(
        (xy.astype(np.float32) - np.float32(0.5)) * np.float32(256)) + 0.5
    var = np.zeros((n, 3, 8))
    var[..., :4] = prim
    mismatches = []
    for positions in (win, snapped):
        oc, od = new_buffers(w, h)
        R.raster_triangles(with_w(positions), var, oc, od, False, 1, True, ALL)
        diff = np.abs(oc.astype(int) - mc.astype(int)).max(-1)
        assert diff.max() <= 1
        mismatches.append(int((diff > 0).sum()))
    assert mismatches[0] <= 2 and mismatches[1] >= 20, mismatches


def test_balanced_bands_split_the_work_by_hand():
    # Two equal 9x9-pixel boxes, one low (rows 2..10) and one high (rows 60..68) on a 100-row
    # buffer: two bands meet just above the lower box's middle row (6), where half the work is.
    win = with_w(np.array([[[2, 2, 0.5], [11, 2, 0.5], [2, 11, 0.5]],
                           [[2, 60, 0.5], [11, 60, 0.5], [2, 69, 0.5]]], float))
    isetup = np.empty((2, R.N_ISETUP), np.int64)
    fsetup = np.empty((2, R.N_FSETUP))
    R.setup_triangles(win, 20, 100, isetup, fsetup, 0, 2)
    assert isetup[:, :2].tolist() == [[2, 10], [60, 68]]
    assert R.balanced_bands(isetup, 100, 2, 0.0).tolist() == [0, 7, 100]
    # Three bands: the third boundary falls at the upper box's middle row (64).
    assert R.balanced_bands(isetup, 100, 3, 0.0).tolist() == [0, 7, 65, 100]
    # Nothing to draw: all work is zero, bands still cover the rows in order.
    empty = np.array([[1, 0] + [0] * (R.N_ISETUP - 2)], np.int64)
    b = R.balanced_bands(empty, 100, 4, 1.0)
    assert b[0] == 0 and b[-1] == 100 and (np.diff(b) >= 0).all()


def test_depth_func_codes_are_gl_enums_minus_0x200():
    # Section 4.1.5's comparisons, GL_NEVER (0x0200) .. GL_ALWAYS (0x0207), by name; the
    # pipeline hands the kernels DepthFunc[name] for the state's glDepthFunc.
    from softgl import GL
    from softgl.kernels.raster import DepthFunc
    from softgl.pipeline.rasterize import depth_code
    from softgl.state.raster_state import DEPTH_FUNCS, RasterState

    assert [int(getattr(GL, f"GL_{f.name}")) - 0x200 for f in DepthFunc] == [int(f) for f in DepthFunc]
    assert [depth_code(RasterState(depth_func=name)) for name in DEPTH_FUNCS] == list(range(8))
