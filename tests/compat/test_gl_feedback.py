"""GL_4D_COLOR_TEXTURE feedback (softgl.compat.gl_feedback, GL 2.1 section 5.3) against Mesa."""
import ctypes

import numpy as np

from tests.conformance.mesa import _GL, _context, _raw, require_mesa

import softgl
from softgl import GL


def _points(gl):
    gl.glBegin(gl.GL_POINTS)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glVertex4f(0.5, 0.0, 0.0, 2.0)        # window ((0.25 + 1) 4, 4) at 8 x 8; clip w 2
    gl.glVertex4f(0.0, 0.0, 0.0, 0.0)        # on every plane at w = 0: NaN window, w 0
    gl.glEnd()


def _mesa_values(draw, size=100):
    with _context(8, 8):
        buffer = (ctypes.c_float * size)()
        _raw.glFeedbackBuffer(size, _GL.GL_4D_COLOR_TEXTURE, buffer)
        _raw.glRenderMode(_GL.GL_FEEDBACK)
        draw(_GL)
        count = int(_raw.glRenderMode(_GL.GL_RENDER))
        return np.frombuffer(buffer, np.float32, count=count).copy()


def test_4d_feedback_gives_the_clip_w_like_mesa():
    require_mesa()
    mesa = _mesa_values(_points)
    with softgl.Context(8, 8):
        buffer = GL.glFeedbackBuffer(100, GL.GL_4D_COLOR_TEXTURE)
        GL.glRenderMode(GL.GL_FEEDBACK)
        _points(GL)
        GL.glRenderMode(GL.GL_RENDER)
        ours = np.asarray(buffer, np.float32)[:len(mesa)]
    assert len(mesa) == 26                    # two GL_POINT_TOKEN records of 1 + 12 values
    np.testing.assert_array_equal(mesa[1:5], [5.0, 4.0, 0.5, 2.0])
    np.testing.assert_allclose(ours, mesa, rtol=1e-6, equal_nan=True)
