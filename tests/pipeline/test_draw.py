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
    draw_triangles(state, fast, batch)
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
