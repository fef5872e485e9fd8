"""softgl's GLError keeps PyOpenGL's attributes and says why the command failed."""
from __future__ import annotations

import numpy as np

from tests.compat.test_pyopengl_arity import run_probe


def test_glerror_has_pyopengls_attributes_and_softgls_reason():
    theirs = run_probe([])["error"]          # PyOpenGL on Mesa, error checking on
    import softgl
    import softgl.GL as GL

    with softgl.Context(4, 4):
        try:
            GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 200.0)
        except GL.GLError as exc:
            err = exc
        else:
            raise AssertionError("glMaterialf(GL_SHININESS, 200) raised nothing")
        assert np.allclose(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_SHININESS), 0.0)   # state untouched
    assert err.err == theirs["err"] == GL.GL_INVALID_VALUE
    assert err.description.decode() == theirs["description"]
    assert err.baseOperation.__name__ == theirs["baseOperation"]
    assert [float(a) for a in err.cArguments] == theirs["cArguments"]
    message = str(err)
    assert "GL_SHININESS must be in [0, 128]" in message and err.reason in message
    assert "invalid value" in message and "glMaterialf" in message
    assert err.__suppress_context__     # no chained traceback from inside softgl


def test_deferred_error_keeps_its_reason():
    """An error between glBegin and glEnd is raised by glEnd (as PyOpenGL) with its reason."""
    import softgl
    import softgl.GL as GL

    with softgl.Context(4, 4):
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, -1.0)
        try:
            GL.glEnd()
        except GL.GLError as exc:
            assert exc.err == GL.GL_INVALID_VALUE and "GL_SHININESS must be in [0, 128]" in str(exc)
        else:
            raise AssertionError("glEnd raised nothing")
