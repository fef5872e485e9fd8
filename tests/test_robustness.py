"""NaN, infinities, huge values and degenerate geometry never crash, hang or leave softgl in a
broken state: random call sequences with such arguments, then a clean frame that must still
render exactly (checked against a fresh context)."""
import math
import random
import warnings

import numpy as np
import pytest

import softgl
import softgl.GL as GL
from softgl.GLUT import glutSolidSphere

VALUES = [0.0, 1.0, -1.0, math.nan, math.inf, -math.inf, 1e30, -1e-30, 1e300, 7.5]
MODES = [GL.GL_TRIANGLES, GL.GL_QUADS, GL.GL_POLYGON, GL.GL_LINES, GL.GL_POINTS, GL.GL_LINE_LOOP,
         GL.GL_TRIANGLE_STRIP, GL.GL_TRIANGLE_FAN, GL.GL_QUAD_STRIP, GL.GL_LINE_STRIP]


def clean_frame():
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glViewport(0, 0, 64, 48)
    GL.glDepthRange(0.0, 1.0)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.5, 0.25)
    GL.glVertex2f(-0.9, -0.8)
    GL.glVertex2f(0.8, -0.7)
    GL.glVertex2f(0.1, 0.9)
    GL.glEnd()


@pytest.mark.parametrize("seed", range(3))
def test_random_degenerate_calls_never_break_softgl(seed, monkeypatch):
    monkeypatch.setattr(softgl, "ERROR_CHECKING", False)
    rng = random.Random(seed)

    def v():
        return rng.choice(VALUES)

    ctx = softgl.Context(64, 48)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        for _ in range(250):
            op = rng.randrange(11)
            if op == 0:
                GL.glRotatef(v(), v(), v(), v())
            elif op == 1:
                GL.glMatrixMode(GL.GL_PROJECTION)
                GL.glFrustum(v(), v(), v(), v(), v(), v())
                GL.glMatrixMode(GL.GL_MODELVIEW)
            elif op == 2:
                GL.glLightfv(GL.GL_LIGHT0 + rng.randrange(8), GL.GL_POSITION, [v(), v(), v(), v()])
            elif op == 3:
                (GL.glEnable if rng.random() < 0.7 else GL.glDisable)(rng.choice(
                    [GL.GL_LIGHTING, GL.GL_LIGHT0, GL.GL_CULL_FACE, GL.GL_NORMALIZE, GL.GL_DEPTH_TEST]))
            elif op == 4:
                GL.glShadeModel(rng.choice([GL.GL_FLAT, GL.GL_SMOOTH, GL.GL_PHONG_SOFTGL]))
            elif op == 5:
                GL.glBegin(rng.choice(MODES))
                for _ in range(rng.randrange(9)):
                    GL.glNormal3f(v(), v(), v())
                    GL.glColor4f(v(), v(), v(), v())
                    GL.glVertex4f(v(), v(), v(), v())
                GL.glEnd()
            elif op == 6:
                GL.glScalef(v(), v(), v())
            elif op == 7:
                glutSolidSphere(rng.choice([0.0, 1.0, 1e6]), rng.randrange(0, 6), rng.randrange(0, 5))
            elif op == 8:
                GL.glPolygonMode(GL.GL_FRONT_AND_BACK, rng.choice([GL.GL_LINE, GL.GL_POINT, GL.GL_FILL]))
            elif op == 9:
                GL.glViewport(rng.randrange(-100, 100), rng.randrange(-100, 100), rng.randrange(0, 20000),
                              rng.randrange(0, 200))
            else:
                GL.glLightf(GL.GL_LIGHT0, rng.choice([GL.GL_SPOT_CUTOFF, GL.GL_SPOT_EXPONENT,
                                                      GL.GL_CONSTANT_ATTENUATION]), v())
    assert ctx.image().shape == (48, 64, 3)
    clean_frame()
    after = ctx.image()
    with softgl.Context(64, 48) as fresh:
        clean_frame()
        assert np.array_equal(after, fresh.image())


@pytest.mark.parametrize("shade_model", [GL.GL_SMOOTH, GL.GL_FLAT, GL.GL_PHONG_SOFTGL])
@pytest.mark.parametrize("position", [(0.0, 0.0, 5.0, 1.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0),
                                      (math.nan, 0.0, 1.0, 1.0), (math.inf, 1.0, 0.0, 0.0)])
def test_zero_attenuation_and_degenerate_lights_render(shade_model, position):
    # k_c = k_l = k_q = 0 is legal (the attenuation is then infinite); a light at the surface,
    # NaN or infinite positions too. Every shading model renders the frame: no exception, no
    # warning, no GL error.
    images = []
    for model in (shade_model,):
        with softgl.Context(32, 32) as ctx:
            GL.glEnable(GL.GL_LIGHTING)
            GL.glEnable(GL.GL_LIGHT0)
            GL.glEnable(GL.GL_DEPTH_TEST)
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, position)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, 0.0)
            GL.glShadeModel(model)
            GL.glMatrixMode(GL.GL_PROJECTION)
            GL.glOrtho(-2, 2, -2, 2, -10, 10)
            GL.glMatrixMode(GL.GL_MODELVIEW)
            with warnings.catch_warnings():
                warnings.simplefilter("error", RuntimeWarning)
                glutSolidSphere(1.0, 16, 16)
            assert GL.glGetError() == GL.GL_NO_ERROR
            images.append(ctx.image())
    assert images[0].shape == (32, 32, 3)
