"""Tests of glPolygonMode's decomposition (softgl.pipeline.polygon_mode): by hand (GL 2.1
section 3.5.4, Mesa's order) and rendered against Mesa llvmpipe through the whole
line/point path (clipping with edge flags, float32 viewport, line and point kernels)."""
from __future__ import annotations

import numpy as np
import pytest

from softgl.kernels import raster as R
from softgl.kernels.lines import raster_lines, raster_points
from softgl.pipeline.clip_lines import to_window_f32
from softgl.pipeline.clipping import clip_triangles_with_edges
from softgl.pipeline.polygon_mode import FILL, LINE, POINT, mode_runs, polygon_edges
from tests.kernels.mesa_ref import require_mesa
from tests.kernels.test_lines import ALL, GL_TRIANGLES, buffers, mesa_draw, varyings_of, win_clip

GL_QUADS, GL_POLYGON = 7, 9


@pytest.fixture
def mesa():
    require_mesa()


# --------------------------------------------------------------------------- by hand


def _tri(n: int = 1):
    """n triangles whose window coordinates encode (triangle, vertex) as x = 10 t + v."""
    win = np.zeros((n, 3, 4))
    win[:, :, 0] = 10 * np.arange(n)[:, None] + np.arange(3)[None, :]
    win[:, :, 3] = 1.0
    var = win[:, :, :1].copy()
    return win, var


def test_line_mode_order_and_edge_flags_by_hand():
    """Mesa emits v2->v0, v0->v1, v1->v2, each only if its start vertex's flag is set."""
    win, var = _tri(2)
    flags = np.array([[True, True, True], [False, True, True]])
    p = polygon_edges(win, var, flags, np.array([True, True]), LINE, POINT)
    assert p.lines_window[:, :, 0].tolist() == [[2, 0], [0, 1], [1, 2], [12, 10], [11, 12]]
    assert p.lines_varyings[:, :, 0].tolist() == p.lines_window[:, :, 0].tolist()
    assert p.lines_source.tolist() == [0, 0, 0, 1, 1]
    assert p.points_window.shape == (0, 4) and not p.fill.any()


def test_point_mode_and_faces_by_hand():
    """Back faces use the back mode; points v0, v1, v2 in order, flags respected."""
    win, var = _tri(3)
    flags = np.array([[True, False, True], [True, True, True], [True, True, True]])
    p = polygon_edges(win, var, flags, np.array([False, True, False]), "line", "point")
    assert p.points_window[:, 0].tolist() == [0, 2, 20, 21, 22]
    assert p.points_source.tolist() == [0, 0, 2, 2, 2]
    assert p.lines_window[:, :, 0].tolist() == [[12, 10], [10, 11], [11, 12]]
    assert p.mode.tolist() == [POINT, LINE, POINT]


def test_fill_and_runs_by_hand():
    win, var = _tri(5)
    flags = np.ones((5, 3), bool)
    front = np.array([True, True, False, True, False])
    p = polygon_edges(win, var, flags, front, FILL, LINE)
    assert p.fill.tolist() == front.tolist()
    runs = mode_runs(p)
    assert [(m, t.start, t.stop, s.start, s.stop) for m, t, s in runs] == [
        (FILL, 0, 2, 0, 0), (LINE, 2, 3, 0, 3), (FILL, 3, 4, 0, 0), (LINE, 4, 5, 3, 6)]


def test_bad_mode_and_shapes():
    win, var = _tri(1)
    with pytest.raises(ValueError):
        polygon_edges(win, var, np.ones((1, 3), bool), np.ones(1, bool), 0x1234, LINE)
    with pytest.raises(ValueError):
        polygon_edges(win, var, np.ones((2, 3), bool), np.ones(1, bool), LINE, LINE)


# --------------------------------------------------------------------------- vs Mesa


def softgl_polygons(w: int, h: int, clip: np.ndarray, rgba: np.ndarray, flags: np.ndarray,
                    front_mode: int, back_mode: int, *, flat: bool = False,
                    depth_func: int = R.DEPTH_ALWAYS):
    """Our path: clip with edge flags, float32 viewport, facing, polygon_edges, then the
    runs in Mesa's order through the line / point / triangle kernels.

    clip (T, 3, 4), rgba (T, 3, 4), flags (T, 3).  Facing as Mesa: counter-clockwise in the
    y-up window frame is front (glFrontFace(GL_CCW)), zero area counts as clockwise."""
    clip32 = np.asarray(clip, np.float32).astype(np.float64)
    var = varyings_of(rgba)
    if flat:  # Mesa's flatshade stage (before unfilled) copies the provoking vertex (v2)
        var = np.repeat(var[:, 2:3], 3, axis=1)
    pos, v, f2, src = clip_triangles_with_edges(clip32, var, flags)
    # Vertices the clipper made are not bitwise copies of their triangle's inputs.
    new = ~(pos[:, :, None, :] == clip32[src][:, None, :, :]).all(-1).any(-1)
    win = to_window_f32(pos, (0, 0, w, h), (0.0, 1.0), h, from_clipper=new)
    e1 = win[:, 1, :2] - win[:, 0, :2]
    e2 = win[:, 2, :2] - win[:, 0, :2]
    front = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] > 0
    prims = polygon_edges(win, v, f2, front, front_mode, back_mode)
    c, d = buffers(w, h)
    for mode, tris, sl in mode_runs(prims):
        args = (c, d, True, depth_func, True, ALL)
        if mode == LINE:
            raster_lines(np.ascontiguousarray(prims.lines_window[sl]),
                         np.ascontiguousarray(prims.lines_varyings[sl]), *args, 1.0)
        elif mode == POINT:
            raster_points(np.ascontiguousarray(prims.points_window[sl]),
                          np.ascontiguousarray(prims.points_varyings[sl]), *args, 1.0)
        else:
            R.raster_triangles(np.ascontiguousarray(win[tris]), np.ascontiguousarray(v[tris]),
                               *args)
    return c, d, prims


MODE_PAIRS = [(LINE, LINE), (POINT, POINT), (LINE, POINT), (POINT, LINE), (FILL, LINE),
              (POINT, FILL)]


@pytest.mark.parametrize("front_mode,back_mode", MODE_PAIRS)
@pytest.mark.parametrize("seed", range(3))
def test_triangles_with_edge_flags_vs_mesa(mesa, front_mode, back_mode, seed):
    """Overlapping front and back triangles with random edge flags (glEdgeFlag per vertex),
    every combination of modes; drawing order matters (GL_ALWAYS)."""
    rng = np.random.default_rng(seed)
    w, h, t = 32, 32, 6
    win = np.concatenate([rng.integers(4, 31 * 4, size=(t * 3, 2)) / 4,
                          rng.random((t * 3, 1))], axis=1)
    clip = win_clip(win, w, h).reshape(t, 3, 4)
    rgba = rng.random((t, 3, 4))
    flags = rng.random((t, 3)) < 0.7
    mc, md = mesa_draw(w, h, GL_TRIANGLES, clip.reshape(-1, 4), rgba.reshape(-1, 4),
                       depth_test=True, depth_func=R.DEPTH_ALWAYS,
                       polygon_mode=(front_mode, back_mode), edge_flags=flags.reshape(-1))
    oc, od, prims = softgl_polygons(w, h, clip, rgba, flags, front_mode, back_mode)
    assert (md < R.DEPTH_MAX).sum() > 8
    np.testing.assert_array_equal(oc, mc)
    # Depth: lines within 2 units of 2^-24 (see tests/kernels/test_lines.py); filled
    # triangles come from softgl.kernels.raster, whose own depth tolerance is looser.
    tol = 8 if FILL in (front_mode, back_mode) else 2
    assert np.abs(od.astype(np.int64) - md.astype(np.int64)).max() <= tol


@pytest.mark.parametrize("flat", [False, True])
def test_quads_vs_mesa(mesa, flat):
    """GL_QUADS in GL_LINE mode: Mesa's draw module splits quad (v0, v1, v2, v3) into
    (v0, v1, v3) and (v1, v2, v3) with the v1-v3 diagonal flagged off, so the outline is
    v3->v0, v0->v1, v1->v2, v2->v3 (direction matters for the end pixels)."""
    w, h = 32, 32
    quads = np.array([[[3.5, 3.5], [27.25, 5.5], [25.0, 27.0], [4.5, 24.5]],
                      [[10.0, 10.0], [10.0, 20.0], [20.0, 20.0], [20.0, 10.0]]])  # clockwise
    z = np.linspace(0.2, 0.8, 8).reshape(2, 4, 1)
    clip = win_clip(np.concatenate([quads, z], axis=-1).reshape(-1, 3), w, h).reshape(2, 4, 4)
    rgba = np.random.default_rng(1).random((2, 4, 4))
    mc, md = mesa_draw(w, h, GL_QUADS, clip.reshape(-1, 4), rgba.reshape(-1, 4), flat=flat,
                       depth_test=True, depth_func=R.DEPTH_ALWAYS, polygon_mode=(LINE, LINE))
    order = np.array([[0, 1, 3], [1, 2, 3]])
    tri_clip = clip[:, order].reshape(-1, 3, 4)
    tri_rgba = rgba[:, order].reshape(-1, 3, 4)
    if flat:  # the quad's provoking vertex is its last (table 2.12)
        tri_rgba[:] = np.repeat(rgba[:, 3][:, None, None, :], 2, axis=1).reshape(-1, 1, 4)
    flags = np.tile(np.array([[True, False, True], [True, True, False]]), (2, 1))
    oc, od, _ = softgl_polygons(w, h, tri_clip, tri_rgba, flags, LINE, LINE)
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


def test_polygon_vs_mesa(mesa):
    """GL_POLYGON in GL_LINE mode: Mesa fans it as (v[i+1], v[i+2], v0); the boundary is
    v0->v1 (first triangle's edge 2), v[i+1]->v[i+2], and v[n-1]->v0 (last triangle)."""
    w, h = 32, 32
    poly = np.array([[16.5, 2.5], [28.25, 12.0], [24.0, 28.5], [8.0, 28.0], [3.5, 12.5]])
    clip = win_clip(poly, w, h)
    rgba = np.random.default_rng(2).random((5, 4))
    mc, md = mesa_draw(w, h, GL_POLYGON, clip, rgba, depth_test=True,
                       depth_func=R.DEPTH_ALWAYS, polygon_mode=(LINE, LINE))
    n = len(poly)
    order = np.array([[i + 1, i + 2, 0] for i in range(n - 2)])
    flags = np.zeros((n - 2, 3), bool)
    flags[:, 0] = True        # v[i+1] -> v[i+2]
    flags[-1, 1] = True       # v[n-1] -> v0 on the last triangle
    flags[0, 2] = True        # v0 -> v1 on the first triangle
    oc, od, prims = softgl_polygons(w, h, clip[order], rgba[order], flags, LINE, LINE)
    assert len(prims.lines_window) == n
    np.testing.assert_array_equal(oc, mc)
    np.testing.assert_array_equal(od, md)


@pytest.mark.parametrize("modes", [(LINE, LINE), (POINT, POINT)])
def test_clipped_triangles_vs_mesa(mesa, modes):
    """Triangles crossing the window's edges and the near plane: the edges the clipper adds
    along frustum planes are not outlined (nor their new vertices drawn as points)."""
    w, h = 32, 32
    tris = np.array([[[-0.5, -0.5, 0.0, 1.0], [1.6, -0.25, 0.0, 1.0], [0.25, 0.8, 0.0, 1.0]],
                     [[-1.5, 0.2, 0.5, 1.0], [0.6, -1.7, -0.2, 1.0], [0.2, 0.9, 0.1, 1.0]],
                     [[-0.6, 0.6, -2.0, 1.0], [0.7, 0.5, 0.5, 1.0], [-0.2, -0.7, 0.4, 1.0]]])
    rgba = np.random.default_rng(4).random((3, 3, 4))
    flags = np.ones((3, 3), bool)
    mc, md = mesa_draw(w, h, GL_TRIANGLES, tris.reshape(-1, 4), rgba.reshape(-1, 4),
                       depth_test=True, depth_func=R.DEPTH_ALWAYS, polygon_mode=modes)
    oc, od, prims = softgl_polygons(w, h, tris, rgba, flags, *modes)
    np.testing.assert_array_equal(oc, mc)
    assert np.abs(od.astype(np.int64) - md.astype(np.int64)).max() <= 4


def test_flat_shaded_lines_vs_mesa(mesa):
    """Flat shading in GL_LINE mode: every edge of a triangle takes the triangle's provoking
    (last) vertex's colour, not its own second endpoint's."""
    w, h = 32, 32
    win = np.array([[3.5, 3.5, 0.5], [28.5, 6.5, 0.5], [12.5, 27.5, 0.5],
                    [20.5, 28.5, 0.5], [29.5, 14.0, 0.5], [6.0, 20.0, 0.5]])
    clip = win_clip(win, w, h).reshape(2, 3, 4)
    rgba = np.array([[[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]],
                     [[1, 1, 0, 1], [0, 1, 1, 1], [1, 0, 1, 1]]], float)
    flags = np.ones((2, 3), bool)
    mc, _ = mesa_draw(w, h, GL_TRIANGLES, clip.reshape(-1, 4), rgba.reshape(-1, 4), flat=True,
                      polygon_mode=(LINE, LINE))
    oc, _, _ = softgl_polygons(w, h, clip, rgba, flags, LINE, LINE, flat=True)
    np.testing.assert_array_equal(oc, mc)
    colours = {tuple(px) for px in oc.reshape(-1, 4) if px[3]}
    assert colours == {(0, 0, 255, 255), (255, 0, 255, 255)}


def test_zero_area_triangle_is_back_facing_vs_mesa(mesa):
    """A degenerate (collinear) triangle counts as clockwise: with glFrontFace(GL_CCW) it
    takes the back mode (here GL_POINT: three points, no lines)."""
    w, h = 16, 16
    clip = win_clip([[2.5, 2.5], [8.5, 8.5], [12.5, 12.5]], w, h).reshape(1, 3, 4)
    rgba = np.ones((1, 3, 4))
    mc, _ = mesa_draw(w, h, GL_TRIANGLES, clip.reshape(-1, 4), rgba.reshape(-1, 4),
                      polygon_mode=(LINE, POINT))
    oc, _, prims = softgl_polygons(w, h, clip, rgba, np.ones((1, 3), bool), LINE, POINT)
    assert len(prims.points_window) == 3 and len(prims.lines_window) == 0
    np.testing.assert_array_equal(oc, mc)
