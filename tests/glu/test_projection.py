"""softgl.GLU's gluProject, gluUnProject, gluUnProject4 and gluPickMatrix against PyOpenGL's
wrappers over real libGLU: with explicit matrices, with the current ones (set by the same GL
calls on Mesa and on softgl), and where libGLU fails (ValueError("Projection failed!"))."""
from __future__ import annotations

import numpy as np
import pytest

from tests.conformance.mesa import mesa_run, require_mesa
from tests.conformance.softgl_side import softgl_run


def _glu(GL):
    if GL.__name__.startswith("softgl"):
        import softgl.GLU as GLU
    else:
        import OpenGL.GLU as GLU
    return GLU


def _camera(GL):
    GLU = _glu(GL)
    GL.glViewport(3, 5, 50, 40)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.25, 0.5, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(1.0, 2.0, 6.0, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0)
    GL.glRotated(25.0, 0.3, 1.0, 0.2)


POINTS = [(0.0, 0.0, 0.0), (1.0, -0.5, 0.25), (-2.0, 1.5, 3.0), (0.3, 0.7, -4.0)]
WINDOWS = [(10.0, 12.0, 0.25), (28.0, 25.0, 0.9), (52.5, 44.0, 0.0), (3.0, 5.0, 1.0)]


def _unproject4(GL, *args):
    """gluUnProject4. PyOpenGL 3.1.10's wrapper passes libGLU 10 of its 13 arguments (it always
    raises TypeError), so the Mesa side calls libGLU's entry point itself."""
    if GL.__name__.startswith("softgl"):
        return _glu(GL).gluUnProject4(*args)
    import ctypes

    from OpenGL.raw import GLU as raw
    out = [ctypes.c_double() for _ in range(4)]
    *scalars, model, proj, view, near, far = args
    ok = raw.gluUnProject4(*scalars, model, proj, view, near, far, *[ctypes.byref(o) for o in out])
    if not ok:
        raise ValueError("Projection failed!")
    return tuple(o.value for o in out)


def test_pyopengl_gluunproject4_is_broken():
    """Why softgl's gluUnProject4 is checked against libGLU's entry point, not PyOpenGL's wrapper."""
    require_mesa()
    import OpenGL.GLU as GLU

    with pytest.raises(TypeError):
        GLU.gluUnProject4(1.0, 1.0, 0.5, 1.0, np.eye(4), np.eye(4), (0, 0, 10, 10), 0.0, 1.0)


def _calls(GL):
    GLU = _glu(GL)
    _camera(GL)
    out = [GLU.gluProject(*p) for p in POINTS]
    out += [GLU.gluUnProject(*w) for w in WINDOWS]
    model = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX)
    proj = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)
    view = GL.glGetIntegerv(GL.GL_VIEWPORT)
    out += [_unproject4(GL, *w, 1.0, model, proj, view, 0.2, 0.8) for w in WINDOWS]
    out += [GLU.gluProject(1.0, 2.0, 3.0, model, proj, (0, 0, 100, 80))]
    out += [GLU.gluUnProject(40.0, 30.0, 0.5, model, proj, [0, 0, 100, 80])]
    return out


def test_projection_with_the_current_matrices_matches_libglu():
    """The GL matrices themselves agree to float32 precision (Mesa keeps GLfloat matrices)."""
    require_mesa()
    mesa = mesa_run([_calls])[0].value
    ours = softgl_run([_calls])[0].value
    assert len(ours) == len(mesa)
    for got, want in zip(ours, mesa):
        assert type(got) is tuple and all(type(v) is float for v in got)
        assert np.allclose(got, want, rtol=1e-5, atol=1e-5), (got, want)   # float32 inputs, inverted


def _explicit(GL):
    """The same matrices and viewport on both sides: only the GLU arithmetic differs."""
    GLU = _glu(GL)
    rng = np.random.default_rng(7)
    out = []
    for _ in range(20):
        model = np.eye(4) + 0.4 * rng.standard_normal((4, 4))
        model[:3, 3] = 0.0
        proj = np.eye(4) + 0.3 * rng.standard_normal((4, 4))
        view = (int(rng.integers(-5, 5)), int(rng.integers(-5, 5)), int(rng.integers(20, 90)), int(rng.integers(20, 90)))
        obj = rng.standard_normal(3)
        win = (float(rng.uniform(0, 80)), float(rng.uniform(0, 80)), float(rng.uniform(0, 1)))
        out.append(GLU.gluProject(*obj, model.ravel(), proj.ravel(), view))
        out.append(GLU.gluUnProject(*win, model, proj, view))
        out.append(_unproject4(GL, *win, 0.7, model.ravel(), proj.ravel(), view, 0.1, 0.9))
    return out


def test_projection_arithmetic_matches_libglu():
    require_mesa()
    mesa = mesa_run([_explicit])[0].value
    ours = softgl_run([_explicit])[0].value
    for got, want in zip(ours, mesa):
        assert np.allclose(got, want, rtol=1e-10, atol=1e-10), (got, want)


def _failures(GL):
    GLU = _glu(GL)
    zero = np.zeros(16)
    identity = np.eye(4).ravel()
    w_zero = np.eye(4)
    w_zero[3, 3] = 0.0          # maps (0, 0, 0, 1) to w = 0
    outcomes = []
    for call in (lambda: GLU.gluUnProject(1.0, 1.0, 0.5, identity, zero, (0, 0, 10, 10)),
                 lambda: _unproject4(GL, 1.0, 1.0, 0.5, 1.0, zero, identity, (0, 0, 10, 10), 0.0, 1.0),
                 lambda: GLU.gluProject(0.0, 0.0, 0.0, identity, w_zero.ravel(), (0, 0, 10, 10))):
        try:
            outcomes.append(("ok", call()))
        except ValueError as exc:
            outcomes.append(("ValueError", str(exc)))
    return outcomes


def test_projection_failures_like_libglu():
    require_mesa()
    mesa = mesa_run([_failures])[0].value
    assert [o[0] for o in mesa] == ["ValueError"] * 3
    assert softgl_run([_failures])[0].value == mesa


@pytest.mark.parametrize("region", [(20.0, 15.0, 5.0, 4.0), (3.0, 44.0, 10.0, 2.5), (0.0, 0.0, 0.0, 4.0)])
def test_glupickmatrix_matches_libglu(region):
    require_mesa()

    def pick(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        _glu(GL).gluPickMatrix(*region, (3, 5, 50, 40))
        _glu(GL).gluPerspective(40.0, 1.0, 1.0, 10.0)
        return GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)

    mesa = mesa_run([pick])[0]
    ours = softgl_run([pick])[0]
    assert ours.error == mesa.error == 0
    assert np.allclose(ours.value, mesa.value, rtol=1e-6)
