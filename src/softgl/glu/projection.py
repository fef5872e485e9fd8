"""PyOpenGL's ``OpenGL.GLU.projection``: gluProject, gluUnProject, gluUnProject4 (its Python
wrappers: the matrices and viewport default to the current ones, the result is a tuple of
floats, a failure raises ValueError("Projection failed!")) and gluPickMatrix, computed as
libGLU does (GLU 1.3 sections 4.2 and 4.3). The image and mipmap helpers need texturing:
each raises :class:`softgl.GL.NullFunctionError` naming the call.

(gluPerspective, gluLookAt and gluOrtho2D are implemented in :mod:`softgl.GLU`.)
"""
from __future__ import annotations

import numpy as np

from ._unimplemented import unimplemented

COMMANDS = (
    "gluScaleImage", "gluBuild1DMipmaps", "gluBuild2DMipmaps", "gluBuild3DMipmaps",
    "gluBuild1DMipmapLevels", "gluBuild2DMipmapLevels", "gluBuild3DMipmapLevels",
)

globals().update({name: unimplemented(name) for name in COMMANDS})


def _gl():  # imported lazily so `import softgl.GLU` never depends on import order
    from softgl import GL
    return GL


def _transform(matrix, vector: np.ndarray) -> np.ndarray:
    """matrix (16 values, column-major as glGetDoublev gives it) times a column vector."""
    return vector @ np.asarray(matrix, np.float64).reshape(4, 4)


def _matrices(model, proj, view):
    GL = _gl()
    if model is None:
        model = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)
    if view is None:
        view = GL.glGetIntegerv(GL.GL_VIEWPORT)
    view = np.asarray(view, np.float64).ravel()
    if view.size != 4 or np.asarray(model).size != 16 or np.asarray(proj).size != 16:
        raise ValueError("gluProject / gluUnProject: matrices of 16 values and a viewport of 4")
    return np.asarray(model, np.float64).ravel(), np.asarray(proj, np.float64).ravel(), view


def _inverse_of_product(model, proj) -> np.ndarray:
    """(proj . model)^-1 in glGetDoublev's layout, or ValueError when it is singular."""
    final = np.asarray(model).reshape(4, 4) @ np.asarray(proj).reshape(4, 4)
    try:
        return np.linalg.inv(final)
    except np.linalg.LinAlgError:
        raise ValueError("Projection failed!") from None


def _window_to_ndc(win, view, near=0.0, far=1.0) -> np.ndarray:
    x, y, z = win
    return np.array([(x - view[0]) / view[2] * 2.0 - 1.0, (y - view[1]) / view[3] * 2.0 - 1.0,
                     (z - near) / (far - near) * 2.0 - 1.0])


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """gluProject(objX, objY, objZ, model=None, proj=None, view=None) -> (winX, winY, winZ):
    GLU 1.3 section 4.2, the window coordinates of an object point (winZ in [0, 1], not
    mapped by glDepthRange)."""
    model, proj, view = _matrices(model, proj, view)
    clip = _transform(proj, _transform(model, np.array([objX, objY, objZ, 1.0], np.float64)))
    if clip[3] == 0.0:
        raise ValueError("Projection failed!")
    ndc = clip[:3] / clip[3]
    return (float((ndc[0] * 0.5 + 0.5) * view[2] + view[0]), float((ndc[1] * 0.5 + 0.5) * view[3] + view[1]),
            float(ndc[2] * 0.5 + 0.5))


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """gluUnProject(winX, winY, winZ, model=None, proj=None, view=None) -> (objX, objY, objZ):
    GLU 1.3 section 4.3, the inverse of gluProject."""
    model, proj, view = _matrices(model, proj, view)
    inverse = _inverse_of_product(model, proj)
    obj = np.append(_window_to_ndc((winX, winY, winZ), view), 1.0) @ inverse
    if obj[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(float(v) for v in obj[:3] / obj[3])


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0, far=1.0):
    """gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0,
    far=1.0) -> (objX, objY, objZ, objW): GLU 1.3 section 4.3, homogeneous, for a depth range."""
    model, proj, view = _matrices(model, proj, view)
    inverse = _inverse_of_product(model, proj)
    obj = np.append(_window_to_ndc((winX, winY, winZ), view, near, far), clipW) @ inverse
    if obj[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(float(v) for v in obj)


def gluPickMatrix(x, y, delX, delY, viewport):
    """gluPickMatrix(x, y, delX, delY, viewport): GLU 1.3 section 4.2, multiply the current
    matrix so that the delX x delY region centred at (x, y) fills the viewport. A region of no
    size changes nothing (libGLU)."""
    if delX <= 0 or delY <= 0:
        return
    GL = _gl()
    view = np.asarray(viewport, np.float64).ravel()
    GL.glTranslatef((view[2] - 2.0 * (x - view[0])) / delX, (view[3] - 2.0 * (y - view[1])) / delY, 0.0)
    GL.glScalef(view[2] / delX, view[3] / delY, 1.0)


__all__ = ["gluProject", "gluUnProject", "gluUnProject4", "gluPickMatrix", *COMMANDS]
