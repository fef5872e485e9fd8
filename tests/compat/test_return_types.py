"""softgl.GL's queries return what PyOpenGL's do on Mesa: the same Python type, numpy dtype
and shape, for every glGet* pname softgl answers and the other value-returning commands."""
from __future__ import annotations

import numpy as np

from softgl.compat import gl_get
from tests.conformance.mesa import mesa_run, require_mesa
from tests.conformance.softgl_side import softgl_run

# PyOpenGL 3.1.10 has no size for GL_CURRENT_SECONDARY_COLOR and reads its 4 values into a
# 1-value buffer (heap corruption on Mesa): softgl returns the 4 values; not asked of Mesa here.
_NOT_ASKED = {"GL_CURRENT_SECONDARY_COLOR"}
LIGHT_PNAMES = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION", "GL_SPOT_EXPONENT",
                "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION")
MATERIAL_PNAMES = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS", "GL_COLOR_INDEXES")


def _shape(value):
    if isinstance(value, np.ndarray):
        return ("ndarray", str(value.dtype), value.shape)
    if isinstance(value, tuple):
        return ("tuple", tuple(_shape(v) for v in value))
    return (type(value).__name__,)


def _guarded(step):
    def run(GL):
        try:
            return step(GL)
        except Exception as exc:   # compared like a value
            return f"raised {type(exc).__name__}"
    return run


def _steps():
    steps = {}
    for pname in sorted(set(gl_get._GETTERS) - _NOT_ASKED):
        if "SOFTGL" in pname:
            continue
        for get in ("glGetFloatv", "glGetDoublev", "glGetIntegerv", "glGetBooleanv"):
            steps[f"{get}({pname})"] = lambda GL, get=get, pname=pname: getattr(GL, get)(getattr(GL, pname))
    for get in ("glGetLightfv", "glGetLightiv"):
        for pname in LIGHT_PNAMES:
            steps[f"{get}({pname})"] = lambda GL, get=get, pname=pname: getattr(GL, get)(GL.GL_LIGHT0, getattr(GL, pname))
    for get in ("glGetMaterialfv", "glGetMaterialiv"):
        for pname in MATERIAL_PNAMES:
            steps[f"{get}({pname})"] = lambda GL, get=get, pname=pname: getattr(GL, get)(GL.GL_FRONT, getattr(GL, pname))
    steps.update({
        "glGetString": lambda GL: GL.glGetString(GL.GL_VENDOR),
        "glIsEnabled": lambda GL: GL.glIsEnabled(GL.GL_LIGHTING),
        "glIsList": lambda GL: GL.glIsList(1),
        "glGenLists": lambda GL: GL.glGenLists(1),
        "glGetError": lambda GL: GL.glGetError(),
        "glRenderMode": lambda GL: GL.glRenderMode(GL.GL_RENDER),
        "glReadPixels ubyte": lambda GL: GL.glReadPixels(0, 0, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
        "glReadPixels float": lambda GL: GL.glReadPixels(0, 0, 2, 1, GL.GL_RGB, GL.GL_FLOAT),
        "glReadPixelsf": lambda GL: GL.glReadPixelsf(0, 0, 2, 3, GL.GL_RGBA),
        "glReadPixelsub": lambda GL: GL.glReadPixelsub(0, 0, 2, 3, GL.GL_RGB),
        "glMaterial": lambda GL: GL.glMaterial(GL.GL_FRONT, GL.GL_SHININESS, 1.0),
        "glColor": lambda GL: GL.glColor(0.5, 0.5, 0.5),
        "glInitGl21VERSION": lambda GL: GL.glInitGl21VERSION(),
        "glVertexPointerf": lambda GL: GL.glVertexPointerf(np.zeros((2, 3))),
        "glColorPointerub": lambda GL: GL.glColorPointerub(np.zeros((2, 4))),
        "glLightfv": lambda GL: GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (1, 1, 1, 1)),
        "glCallLists": lambda GL: GL.glCallLists([1]),
    })
    return steps


def test_return_types_match_pyopengl():
    require_mesa()
    steps = _steps()
    calls = [_guarded(s) for s in steps.values()]
    mesa, ours = mesa_run(calls), softgl_run(calls)
    different = [f"{name}: PyOpenGL {_shape(m.value)}, softgl {_shape(o.value)}"
                 for name, m, o in zip(steps, mesa, ours) if not m.error and _shape(m.value) != _shape(o.value)]
    assert len(steps) > 300
    assert not different, "\n".join(different)
