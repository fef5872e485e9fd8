"""Tests of softgl.pipeline.draw: the indexed triangle path (draw_triangles, which lets the
rasteriser read lit vertices through corner indices and decide facing, culling and colours
itself) gives bit-identical pixels to the stage-by-stage path (screen_triangles, whose numpy
stages are checked against Mesa and by hand elsewhere) on random scenes with clipping, culling,
two-sided lighting, flat shading and every primitive mode."""
from __future__ import annotations

import numpy as np
import pytest

import softgl
from softgl import GL
from softgl.framebuffer import Framebuffer
from softgl.pipeline.draw import _project, _transform, draw_triangles, rasterize, screen_triangles
from softgl.pipeline.records import VertexBatch

MODES = ["triangles", "triangle_strip", "triangle_fan", "quads", "quad_strip", "polygon"]


def _scene(rng: np.random.Generator, flat: bool, two_side: bool, cull: int | None, ccw: bool):
    ctx = softgl.Context(48, 40).make_current()
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.3, 0.5, 1.0, 0.0])
    GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, [0.1, 0.9, 0.2, 1.0])
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, [0.7, 0.6, 0.5, 1.0])
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 12.0)
    if rng.random() < 0.5:       # the secondary colour: colour sum in the rasteriser
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    GL.glShadeModel(GL.GL_FLAT if flat else GL.GL_SMOOTH)
    GL.glFrontFace(GL.GL_CCW if ccw else GL.GL_CW)
    if cull is not None:
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace(cull)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-1, 1, -1, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0, 0, -3)
    return ctx


def _batch(rng: np.random.Generator, mode: str, n: int, indexed: bool) -> VertexBatch:
    # Spread beyond the view volume (and behind the eye) so many triangles are clipped.
    positions = np.ones((n, 4))
    positions[:, :3] = rng.uniform(-4.0, 4.0, (n, 3))
    normals = rng.normal(size=(n, 3))
    colors = np.ones((n, 4))
    # glDrawElements keeps GL_UNSIGNED_INT indices as they are, converts the others to int64
    dtype = np.uint32 if rng.random() < 0.5 else np.int64
    elements = rng.integers(0, n, 2 * n).astype(dtype) if indexed else None
    return VertexBatch(mode, positions, normals, colors, elements=elements)


@pytest.mark.parametrize("seed", range(24))
def test_indexed_path_equals_stage_by_stage_path(seed):
    rng = np.random.default_rng(seed)
    mode = MODES[seed % len(MODES)]
    ctx = _scene(rng, flat=seed % 3 == 0, two_side=seed % 2 == 1,
                 cull=[None, GL.GL_BACK, GL.GL_FRONT, GL.GL_FRONT_AND_BACK][seed % 4] if seed % 5 else None,
                 ccw=seed % 4 != 3)
    if seed % 3 == 2:
        GL.glDisable(GL.GL_DEPTH_TEST)       # the last triangle drawn wins: order shows
    batch = _batch(rng, mode, 60, indexed=seed % 2 == 0)
    state = ctx.state
    fast, slow = Framebuffer(48, 40), Framebuffer(48, 40)
    draw_triangles(state, fast, [(batch, None)])
    for triangles in screen_triangles(state, batch):
        rasterize(triangles, slow, state.raster)
    np.testing.assert_array_equal(fast.color, slow.color)
    np.testing.assert_array_equal(fast.depth, slow.depth)
    # The scene exercises the clipper, and draws something unless both faces are culled.
    _, clip, _ = _transform(state, batch)
    _, codes = _project(state, clip)
    assert codes.any() and not codes.all()
    if not (state.raster.cull_face and state.raster.cull_face_mode == "front_and_back"):
        assert fast.color.any()


# --- Robustness (issue 10): no vertex value makes drawing raise -------------------------------

import os  # noqa: E402

from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

_PRIMITIVES = [GL.GL_POINTS, GL.GL_LINES, GL.GL_LINE_STRIP, GL.GL_LINE_LOOP, GL.GL_TRIANGLES,
               GL.GL_TRIANGLE_STRIP, GL.GL_TRIANGLE_FAN, GL.GL_QUADS, GL.GL_QUAD_STRIP, GL.GL_POLYGON]
_SHADING = ["flat", "smooth", "phong", "feedback", "polygon_line"]
# Finite in and around the view volume, huge, non-finite, and around the near plane of
# glFrustum(-1, 1, -1, 1, 1, 10) after glTranslatef(0, 0, -3) (eye z = -1 is object z = 2).
_COORDINATE = st.one_of(
    st.floats(-3.0, 3.0),
    st.sampled_from([1e30, -1e30, 3.4e38, -3.4e38, 1e300, -1e300, 5e-324]),
    st.sampled_from([float("nan"), float("inf"), float("-inf")]),
    st.floats(1.9, 3.1),
)
_VERTEX = st.tuples(_COORDINATE, _COORDINATE, _COORDINATE, st.one_of(st.just(1.0), st.sampled_from([0.0, -1.0]), _COORDINATE))


def _robust_context(shading: str, perspective: bool):
    ctx = softgl.Context(24, 20)
    GL.glEnable(GL.GL_DEPTH_TEST)
    if perspective:
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glTranslatef(0, 0, -3)
    if shading in ("phong", "smooth", "polygon_line"):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
    GL.glShadeModel({"flat": GL.GL_FLAT, "phong": GL.GL_PHONG_SOFTGL}.get(shading, GL.GL_SMOOTH))
    if shading == "polygon_line":
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    if shading == "feedback":
        GL.glFeedbackBuffer(100000, GL.GL_4D_COLOR_TEXTURE)
        GL.glRenderMode(GL.GL_FEEDBACK)
    return ctx


@pytest.mark.filterwarnings("error::RuntimeWarning")      # nor print numpy's overflow warnings
@settings(max_examples=int(os.environ.get("SOFTGL_ROBUST_EXAMPLES", 150)), deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mode=st.sampled_from(_PRIMITIVES), shading=st.sampled_from(_SHADING), perspective=st.booleans(),
       vertices=st.lists(_VERTEX, min_size=1, max_size=12), indexed=st.booleans())
def test_any_vertex_values_draw_without_raising(monkeypatch, mode, shading, perspective, vertices, indexed):
    # Section 2.12 drops or clips whatever lies outside the view volume, NaN and inf included:
    # drawing never raises, and no error is left for a later, unrelated call to report.
    monkeypatch.setattr(softgl, "ERROR_CHECKING", True)
    with _robust_context(shading, perspective):
        if indexed:
            GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
            GL.glVertexPointer(4, GL.GL_DOUBLE, 0, np.array(vertices, np.float64))
            GL.glDrawElements(mode, len(vertices), GL.GL_UNSIGNED_INT, np.arange(len(vertices), dtype=np.uint32))
        else:
            for _ in range(2):       # twice: consecutive GL_TRIANGLES / GL_QUADS batches are queued
                GL.glBegin(mode)
                for v in vertices:
                    GL.glNormal3f(v[1], v[2], v[0])
                    GL.glVertex4f(*v)
                GL.glEnd()
        GL.glFinish()
        if shading == "feedback":
            GL.glRenderMode(GL.GL_RENDER)
        assert GL.glGetError() == GL.GL_NO_ERROR


def _outside_then_visible(GL, GLU=None):
    """The issue's triangle (outside the view volume, crossing the x = w and y = w planes), a
    NaN rectangle, a NaN-cornered and a near-plane-crossing triangle, all queued in one
    GL_TRIANGLES draw with a visible one, so the comparison shows the draw went on."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-1, 1, -1, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0, 0, -2)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.9, 0.6, 0.2)
    for v in [(4, 1, 0), (1, 4, 0), (4, 4, 0), (0.2, 0.1, float("nan")), (0.5, 0.2, 0), (0.1, 0.6, 0)]:
        GL.glVertex3f(*v)
    GL.glEnd()
    GL.glRectf(float("nan"), 0.0, 0.5, 0.5)
    GL.glBegin(GL.GL_TRIANGLE_FAN)          # crosses the near plane (eye z = -1 at object z = 1)
    GL.glColor3f(0.2, 0.5, 0.9)
    for v in [(-0.8, -0.8, 0.0), (-0.2, -0.8, 0.0), (-0.2, -0.2, 1.5), (-0.8, -0.2, 1.5)]:
        GL.glVertex3f(*v)
    GL.glEnd()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.3, 0.9, 0.4)
    for v in [(-0.9, 0.2, 0), (-0.3, 0.2, 0), (-0.6, 0.8, 0)]:
        GL.glVertex3f(*v)
    GL.glEnd()


@pytest.mark.parametrize("shade_model", ["GL_FLAT", "GL_SMOOTH"])
def test_triangles_clipped_to_nothing_draw_like_mesa(shade_model):
    from tests.conformance.compare import assert_images_match
    from tests.conformance.mesa import render_mesa, require_mesa
    from tests.conformance.softgl_side import render_softgl

    require_mesa()

    def scene(GL, GLU):
        GL.glShadeModel(getattr(GL, shade_model))
        _outside_then_visible(GL)

    mesa = render_mesa(scene, 48, 40)
    assert mesa.any()
    assert_images_match(render_softgl(scene, 48, 40), mesa, f"clipped_to_nothing_{shade_model}")


def test_triangles_clipped_to_nothing_feed_back_like_mesa():
    from tests.conformance.compare import assert_feedback_match
    from tests.conformance.mesa import mesa_feedback, require_mesa
    from tests.conformance.softgl_side import softgl_feedback

    require_mesa()
    assert_feedback_match(softgl_feedback(_outside_then_visible, 48, 40),
                          mesa_feedback(_outside_then_visible, 48, 40))


def test_triangles_clipped_to_nothing_phong_covers_what_mesa_does(monkeypatch):
    # Per-pixel Phong has no Mesa counterpart; its coverage is Mesa's smooth-shaded coverage.
    from tests.conformance.mesa import render_mesa, require_mesa

    require_mesa()
    monkeypatch.setattr(softgl, "ERROR_CHECKING", True)
    mesa = render_mesa(lambda GL, GLU: _outside_then_visible(GL), 48, 40)
    with softgl.Context(48, 40) as ctx:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glShadeModel(GL.GL_PHONG_SOFTGL)
        _outside_then_visible(GL)
        image = ctx.image()
    np.testing.assert_array_equal(image.any(axis=2), mesa.any(axis=2))


def test_queued_batch_leaves_the_next_call_its_own_error(monkeypatch):
    # The queued GL_TRIANGLES batch is drawn when the next command runs; that command then
    # reports its own error (here glEnable's INVALID_ENUM), nothing from the batch.
    monkeypatch.setattr(softgl, "ERROR_CHECKING", True)
    with softgl.Context(16, 16):
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(2, .5)
        GL.glVertex2f(.5, 2)
        GL.glVertex2f(2, 2)
        GL.glEnd()
        with pytest.raises(GL.GLError) as info:
            GL.glEnable(0x1234)
        assert info.value.err == GL.GL_INVALID_ENUM


def _random_cubes(GL, GLU=None):
    """Cubes as glutSolidCube draws them (freeglut and softgl: the six faces as 12 triangles, one
    glDrawElements(GL_TRIANGLES, 36)) placed at random around the eye, many of them crossing
    the near plane or two side planes at once."""
    rng = np.random.default_rng(7)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)     # (initial contents are undefined)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-1, 1, -1, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    faces = np.array([[[1, 1, 1], [1, -1, 1], [1, -1, -1], [1, 1, -1]],
                      [[-1, 1, 1], [-1, 1, -1], [-1, -1, -1], [-1, -1, 1]]], np.float32)
    corners = np.ascontiguousarray(np.concatenate([faces, faces[:, :, [1, 2, 0]], faces[:, :, [2, 0, 1]]]).reshape(24, 3))
    colours = np.ascontiguousarray(rng.uniform(0.3, 1.0, (24, 3)).astype(np.float32))
    indices = (np.arange(6)[:, None] * 4 + np.array([0, 1, 2, 0, 2, 3])).astype(np.uint32).ravel()
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, colours)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, corners)
    for _ in range(800):
        GL.glLoadIdentity()
        GL.glTranslatef(*rng.uniform([-8, -8, -12], [8, 8, 2]))
        GL.glRotatef(rng.uniform(0, 360), *rng.uniform(-1, 1, 3))
        size = rng.uniform(0.05, 1.5)
        GL.glScalef(size, size, size)
        GL.glDrawElements(GL.GL_TRIANGLES, 36, GL.GL_UNSIGNED_INT, indices)


def test_random_cubes_across_clip_planes_draw_like_mesa():
    from tests.conformance.compare import assert_images_match
    from tests.conformance.mesa import render_mesa, require_mesa
    from tests.conformance.softgl_side import render_softgl

    require_mesa()
    assert_images_match(render_softgl(_random_cubes, 64, 48), render_mesa(_random_cubes, 64, 48), "random_cubes")


GL_MODES = {"triangles": GL.GL_TRIANGLES, "triangle_strip": GL.GL_TRIANGLE_STRIP, "triangle_fan": GL.GL_TRIANGLE_FAN,
            "quads": GL.GL_QUADS, "quad_strip": GL.GL_QUAD_STRIP, "polygon": GL.GL_POLYGON,
            "lines": GL.GL_LINES, "points": GL.GL_POINTS}


def _random_program(rng: np.random.Generator, after_each_call) -> None:
    """Many small draws (glDrawElements, glDrawArrays, glBegin/glEnd) under their own
    glPushMatrix / glTranslatef / glRotatef, with now and then a state change, a draw that takes
    another route (lines, points, glPolygonMode) and an application array changed in place
    right after the draw that used it; after_each_call() runs after every GL call."""
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    for _ in range(int(rng.integers(10, 30))):
        GL.glPushMatrix()
        GL.glTranslatef(*rng.uniform(-1.2, 1.2, 3))
        GL.glRotatef(rng.uniform(0, 360), *rng.normal(size=3))
        after_each_call()
        kind = rng.random()
        mode = MODES[int(rng.integers(len(MODES)))] if kind < 0.9 else ("lines", "points")[int(rng.integers(2))]
        n = int(rng.integers(3, 14))
        positions = rng.uniform(-0.7, 0.7, (n, 3)).astype(np.float32)
        normals = rng.normal(size=(n, 3)).astype(np.float32)
        if rng.random() < 0.4:
            GL.glBegin(GL_MODES[mode])
            for p, q in zip(positions, normals):
                GL.glNormal3f(*q)
                GL.glVertex3f(*p)
            GL.glEnd()
        else:
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, positions)
            GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
            if rng.random() < 0.5:
                elements = rng.integers(0, n, 2 * n).astype(np.uint32)
                GL.glDrawElements(GL_MODES[mode], len(elements), GL.GL_UNSIGNED_INT, elements)
                after_each_call()
                elements[:] = 0                        # GL read the indices at the call
            else:
                GL.glDrawArrays(GL_MODES[mode], 0, n)
                after_each_call()
            positions[:] = 9.0                         # ... and the vertices
        after_each_call()
        GL.glPopMatrix()
        after_each_call()
        change = rng.random()
        if change < 0.04:
            GL.glShadeModel(GL.GL_FLAT if rng.random() < 0.5 else GL.GL_SMOOTH)
        elif change < 0.08:
            (GL.glEnable if rng.random() < 0.5 else GL.glDisable)(GL.GL_LIGHTING)
        elif change < 0.11:
            GL.glColor3f(*rng.uniform(0, 1, 3))
        elif change < 0.13:
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE if rng.random() < 0.5 else GL.GL_FILL)
        elif change < 0.15:
            GL.glMatrixMode(GL.GL_PROJECTION)
            GL.glTranslatef(*rng.uniform(-0.2, 0.2, 2), 0.0)
            GL.glMatrixMode(GL.GL_MODELVIEW)
        after_each_call()


@pytest.mark.parametrize("seed", range(12))
def test_recorded_draws_equal_drawing_each_call_at_once(seed):
    """Context records small triangle draws (with their matrices) and executes them together
    at the next flush: the image and depth buffer are bit-identical to flushing after every
    GL call, whatever the draws, matrices, state changes and routes in between."""
    images = []
    for each_call in (True, False):
        rng = np.random.default_rng(seed)
        ctx = _scene(rng, flat=seed % 3 == 0, two_side=seed % 2 == 1,
                     cull=[None, GL.GL_BACK][seed % 2], ccw=seed % 4 != 3)
        GL.glEnable(GL.GL_LIGHT1)
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, [0.5, -0.5, -2.0, 1.0])
        GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_CUTOFF, 40.0)
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_SPOT_DIRECTION, [0.0, 0.0, -1.0])
        recorded: list[int] = []
        _random_program(rng, ctx.flush if each_call else (lambda: recorded.append(len(ctx.pending))))
        if not each_call:
            assert max(recorded) > 2      # draws were recorded across matrix changes (the test's point)
        images.append((ctx.framebuffer.color.copy(), ctx.framebuffer.depth.copy()))
    np.testing.assert_array_equal(images[0][0], images[1][0])
    np.testing.assert_array_equal(images[0][1], images[1][1])
    assert images[0][0].any()
