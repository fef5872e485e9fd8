"""GLU given bad input: GL's behaviour or one clear line, never a Python error from inside softgl
(issue 10: gluPerspective(inf, ...) raised "math domain error", gluSphere(None, ...) an
AttributeError). libGLU's results measured through PyOpenGL on Mesa in the same test."""
from __future__ import annotations

import ctypes
import math
import warnings

import numpy as np
import pytest

import softgl
from softgl import GL, GLU
from tests.conformance.mesa import mesa_run, require_mesa
from tests.conformance.softgl_side import softgl_run


def _after(call):
    def step(GL_):
        import OpenGL.GLU as mesa_glu  # noqa: F401 (the Mesa side's GLU)
        glu = GLU if GL_ is GL else __import__("OpenGL.GLU", fromlist=["GLU"])
        GL_.glMatrixMode(GL_.GL_PROJECTION)
        call(glu)
        return GL_.glGetDoublev(GL_.GL_PROJECTION_MATRIX)
    return step


@pytest.mark.parametrize("args", [(math.inf, 1.0, 1.0, 10.0), (math.nan, 1.0, 1.0, 10.0), (45.0, math.inf, 1.0, 10.0),
                                  (45.0, 1.0, -math.inf, math.inf), (1e308, 1.0, 1.0, 10.0)],
                         ids=["inf_fovy", "nan_fovy", "inf_aspect", "inf_planes", "huge_fovy"])
def test_perspective_of_non_finite_input_is_libglus(args):
    require_mesa()
    steps = [_after(lambda glu: glu.gluPerspective(*args))]
    with warnings.catch_warnings():
        warnings.simplefilter("error")   # no numpy warning escapes either
        ours = softgl_run(steps)
    mesa = mesa_run(steps)
    assert ours[0].error == mesa[0].error == 0
    assert np.allclose(np.asarray(ours[0].value, np.float64), np.asarray(mesa[0].value, np.float64), rtol=1e-6,
                       equal_nan=True)   # Mesa keeps GLfloat matrices


def test_look_at_from_infinity_gives_nan_without_warnings():
    require_mesa()
    steps = [_after(lambda glu: glu.gluLookAt(math.inf, 0, 0, 0, 0, 0, 0, 1, 0))]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ours = softgl_run(steps)
    mesa = mesa_run(steps)
    assert np.allclose(np.asarray(ours[0].value, np.float64), np.asarray(mesa[0].value, np.float64), rtol=1e-6,
                       equal_nan=True)   # Mesa keeps GLfloat matrices


@pytest.mark.parametrize("call", [
    lambda q: GLU.gluSphere(q, 1.0, 8, 8), lambda q: GLU.gluCylinder(q, 1.0, 1.0, 1.0, 8, 8),
    lambda q: GLU.gluDisk(q, 0.0, 1.0, 8, 8), lambda q: GLU.gluPartialDisk(q, 0.0, 1.0, 8, 8, 0.0, 90.0),
    lambda q: GLU.gluQuadricDrawStyle(q, GLU.GLU_FILL), lambda q: GLU.gluQuadricNormals(q, GLU.GLU_SMOOTH),
    lambda q: GLU.gluQuadricOrientation(q, GLU.GLU_INSIDE)],
    ids=["sphere", "cylinder", "disk", "partial_disk", "draw_style", "normals", "orientation"])
def test_no_quadric_is_one_clear_type_error(call):
    """libGLU through PyOpenGL dereferences the NULL quadric and the process dies (segfault); softgl
    says what is wrong in one line and draws nothing."""
    with softgl.Context(8, 8):
        with pytest.raises(TypeError, match=r"quad must be a quadric from gluNewQuadric\(\), got NoneType") as info:
            call(None)
        assert "\n" not in str(info.value)
        assert GL.glGetError() == 0


@pytest.mark.parametrize("args, position", [(("1", 8, 8), 2), ((1.0, 8.5, 8), 3), ((1.0, 8, None), 4)])
def test_quadric_arguments_of_the_wrong_type_raise_argument_error(args, position):
    """PyOpenGL's gluSphere is a ctypes function: the same ctypes.ArgumentError for the same argument."""
    with softgl.Context(8, 8):
        with pytest.raises(ctypes.ArgumentError, match=f"argument {position}: TypeError: wrong type"):
            GLU.gluSphere(GLU.gluNewQuadric(), *args)
