"""``softgl run --lenient``: a skipped call returns a value of the type PyOpenGL 3.1.10 returns
for it (measured by making the same calls on PyOpenGL + Mesa), so the program gets further."""
from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
import pytest

import softgl.commands.run  # noqa: F401  (registers the subcommand)
import softgl.GL
import softgl.GLU
from conformance.mesa import _context, require_mesa
from softgl.cli import main
from softgl.glut import stubs as glut_stubs
from softgl.runner import RunOptions, run_program
from softgl.runner.lenient import Results

# calls softgl does not implement, with arguments valid on Mesa; GL/GLU names as the programs spell them
SAMPLES = {
    "gen1": "glGenTextures(1)",
    "gen3": "glGenTextures(3)",
    "genbuf1": "glGenBuffers(1)",
    "genq1": "glGenQueries(1)",
    "is_texture": "glIsTexture(1)",
    "tex_param_i": "glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER)",
    "tex_param_f4": "glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR)",
    "tex_level_i": "glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH)",
    "tex_env_f4": "glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR)",
    "tex_gen_i": "glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE)",
    "clip_plane": "glGetClipPlane(GL_CLIP_PLANE0)",
    "create_shader": "glCreateShader(GL_VERTEX_SHADER)",
    "create_program": "glCreateProgram()",
    "uniform_location": "glGetUniformLocation(glCreateProgram(), 'x')",
    "attrib_location": "glGetAttribLocation(glCreateProgram(), 'x')",
    "shader_iv": "glGetShaderiv(glCreateShader(GL_VERTEX_SHADER), GL_COMPILE_STATUS)",
    "program_iv": "glGetProgramiv(glCreateProgram(), GL_LINK_STATUS)",
    "shader_log": "glGetShaderInfoLog(glCreateShader(GL_VERTEX_SHADER))",
    "fbo_status": "glCheckFramebufferStatus(GL_FRAMEBUFFER)",
    "pixel_map": "glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R)",
    "resident": "glAreTexturesResident([1])",
    "tex_image": "glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE)",
    "new_tess": "gluNewTess()",
    "new_nurbs": "gluNewNurbsRenderer()",
    "project": "gluProject(0.0, 0.0, 0.0)",
    "mipmaps": "gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, b'abc')",
}


def _unimplemented(expr: str) -> bool:
    name = expr.split("(", 1)[0]
    mod = softgl.GLU if name.startswith("glu") else softgl.GL
    fn = getattr(mod, name, None)
    return fn is None or bool(getattr(fn, "softgl_unimplemented", False))


def _kind(value: object) -> tuple:
    """What has to agree: the Python type, and an array's shape and dtype. PyOpenGL's opaque
    handles (GLUtesselator ...) only have to be objects that are not None."""
    if isinstance(value, np.ndarray):
        return ("ndarray", value.shape, value.dtype)
    if isinstance(value, (bool, int, float, bytes, str, tuple, list, np.generic)) or value is None:
        return (type(value),)
    return ("object",)


def _real_results() -> dict[str, tuple]:
    from OpenGL import GL, GLU

    ns = {**vars(GL), **vars(GLU)}
    with _context(8, 8):
        return {key: _kind(eval(expr, ns)) for key, expr in SAMPLES.items()}  # noqa: S307 (our literals)


def test_skipped_calls_return_pyopengls_types(tmp_path: Path) -> None:
    require_mesa()
    samples = {k: e for k, e in SAMPLES.items() if _unimplemented(e)}
    assert len(samples) >= 20  # the test is about calls softgl skips
    program = tmp_path / "lenient_values.py"
    program.write_text("import sys\nfrom OpenGL.GL import *\nfrom OpenGL.GLU import *\nfrom OpenGL.GLUT import *\n"
                       "glutInit(sys.argv)\nglutCreateWindow(b'w')\n"
                       + "".join(f"RESULT[{k!r}] = {e}\n" for k, e in samples.items()))
    import builtins

    builtins.RESULT = ours = {}
    try:
        run_program(RunOptions(program, out=tmp_path / "f", lenient=True), stderr=open(tmp_path / "err", "w"))
    finally:
        del builtins.RESULT
    real = _real_results()
    mismatched = {k: (_kind(ours[k]), real[k]) for k in samples if _kind(ours[k]) != real[k]}
    assert mismatched == {}
    assert ours["gen3"].tolist() == [2, 3, 4] and int(ours["gen1"]) == 1  # new ids, as Mesa numbers them
    assert ours["fbo_status"] == 0x8CD5 and ours["shader_iv"] == 1  # the program proceeds


def _restype_kind(fn: object):
    restype = getattr(fn, "restype", None)
    if restype is None or getattr(fn, "wrappedOperation", None) is not None:
        return None  # void, or PyOpenGL wraps the output (covered by the samples above)
    if isinstance(restype, type) and issubclass(restype, ctypes._SimpleCData):
        code = restype._type_
        if code in "bBhHiIlLqQ?":
            return (int, np.integer)
        if code in "fdg":
            return (float, np.floating)
        if code == "z":
            return (bytes,)
    return None  # pointers and opaque handles: PyOpenGL's None or an object


@pytest.mark.parametrize("module", ["GL", "GLU", "GLUT"])
def test_every_skipped_value_returning_call_has_the_c_return_type(module: str) -> None:
    """Every function softgl lacks whose PyOpenGL entry point returns a C integer, float or
    string gets one from --lenient."""
    import importlib

    real = importlib.import_module(f"OpenGL.{module}")
    if module == "GLUT":
        names = list(glut_stubs._NOT_IMPLEMENTED)
    else:
        mine = softgl.GL if module == "GL" else softgl.GLU
        names = [n for n in dir(real) if n.startswith(("gl", "glu")) and _unimplemented(n + "()")
                 and (module == "GLU") == n.startswith("glu") and (hasattr(mine, n) or module == "GLU")]
    results = Results()
    checked, wrong = 0, {}
    for name in names:
        expected = _restype_kind(getattr(real, name, None))
        if expected is None:
            continue
        checked += 1
        value = results.value(name, ())
        if not isinstance(value, expected):
            wrong[name] = value
    assert checked > 0 and wrong == {}


PROGRAM = '''
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, textures[0])
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glutSwapBuffers()

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(16, 16)
glutCreateWindow(b"textured")
textures = glGenTextures(2)
glBindTexture(GL_TEXTURE_2D, textures[1])
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, b"abc")
if glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) < 0:
    raise SystemExit("bad width")
shader = glCreateShader(GL_VERTEX_SHADER)
if not glGetShaderiv(shader, GL_COMPILE_STATUS):
    raise RuntimeError(glGetShaderInfoLog(shader))
tess = gluNewTess()
gluTessCallback(tess, GLU_TESS_VERTEX, glVertex3dv)
print("set up", len(textures), type(shader).__name__, tess is not None)
glutDisplayFunc(display)
glutMainLoop()
'''


def test_lenient_program_using_textures_shaders_and_tessellators_gets_to_its_frames(tmp_path, capsys) -> None:
    program = tmp_path / "textured.py"
    program.write_text(PROGRAM)
    assert main(["run", "--headless", "--lenient", "--out", str(tmp_path / "f"), str(program)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "set up 2 int True"
    assert [p.name for p in (tmp_path / "f").iterdir()] == ["frame_0001.png"]
