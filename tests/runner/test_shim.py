"""The OpenGL stand-ins: what a program's imports resolve to during a run, and that the
real PyOpenGL modules, sys.meta_path and softgl.ERROR_CHECKING are back afterwards."""
from __future__ import annotations

import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import softgl
from softgl import GL, GLUT
from softgl.runner import RunOptions, run_program

PROBE = '''
import json, sys
import OpenGL
flags_before = OpenGL.ERROR_CHECKING
OpenGL.ERROR_CHECKING = False
OpenGL.ERROR_ON_COPY = True
OpenGL.FULL_LOGGING = False
import softgl
import OpenGL.GL
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL import error, constants, arrays, _bytes
from OpenGL.arrays import GLfloatArray, GLubyteArray
from OpenGL.error import GLError, NullFunctionError
try:
    from OpenGL.arrays import vbo
    has_vbo = True
except ImportError:
    has_vbo = False
try:
    import OpenGL.GL.shaders
    shaders = "imported"
except ImportError as exc:
    shaders = str(exc)
import softgl.GL, softgl.GLUT
RESULT.update(
    flags_before=flags_before, checking=softgl.ERROR_CHECKING, gl_is_softgl=glBegin is softgl.GL.glBegin,
    glut_shape=glutSolidTeapot is softgl.GLUT.glutSolidTeapot, glu=gluPerspective.__module__,
    enum=int(GL_LIGHTING), ctypes_type=constants.GLfloat is softgl.GL.GLfloat,
    floats=GLfloatArray.zeros((2, 3)), ubytes=GLubyteArray.asArray([1, 2, 300 % 256]),
    as8=_bytes.as_8_bit("ab"), null_error=NullFunctionError, gl_error=GLError, vbo=has_vbo, shaders=shaders,
    attr=OpenGL.GL is sys.modules["OpenGL.GL"], argv=list(sys.argv),
    null_is_false=not glAccum and not gluNurbsCurve, implemented_is_true=bool(glBegin) and bool(gluLookAt),
)
try:
    glAccum(GL_LOAD, 1.0)
except NullFunctionError as exc:
    RESULT["null_call"] = str(exc)
'''


def _run_probe(tmp_path: Path, code: str, **kw) -> dict:
    program = tmp_path / "probe_imports.py"
    program.write_text(code)
    result: dict = {}
    import builtins

    builtins.RESULT = result  # the program has no other way out (it runs as __main__)
    try:
        run_program(RunOptions(program, out=tmp_path / "frames", **kw))
    finally:
        del builtins.RESULT
    return result


def test_imports_resolve_to_softgl(tmp_path: Path) -> None:
    r = _run_probe(tmp_path, PROBE, args=["--size", "3"])
    assert r["flags_before"] is True and r["checking"] is False
    assert r["gl_is_softgl"] and r["glut_shape"] and r["ctypes_type"] and r["attr"]
    assert r["glu"] == "softgl.GLU"
    assert r["enum"] == 0x0B50  # GL_LIGHTING (gl.h)
    assert r["floats"].dtype == np.float32 and r["floats"].shape == (2, 3) and not r["floats"].any()
    assert r["ubytes"].dtype == np.uint8 and r["ubytes"].tolist() == [1, 2, 44]
    assert r["as8"] == b"ab"
    assert r["null_error"] is softgl.compat.errors.NullFunctionError
    assert r["gl_error"] is softgl.compat.errors.GLError
    assert r["vbo"] is False
    # PyOpenGL's null function pointers are false ("if glGenBuffers:" probes) and raise when called
    assert r["null_is_false"] and r["implemented_is_true"]
    assert r["null_call"].startswith("softgl: glAccum is not implemented")
    assert r["shaders"] == "OpenGL.GL.shaders is not implemented by softgl (GLSL shaders: compileShader, compileProgram)"
    assert r["argv"][1:] == ["--size", "3"] and r["argv"][0].endswith("probe_imports.py")


def test_everything_restored_after_the_run(tmp_path: Path) -> None:
    import OpenGL  # the real PyOpenGL (tests/conftest.py imported it for the Mesa side)

    before = {k: v for k, v in sys.modules.items() if k == "OpenGL" or k.startswith("OpenGL.")}
    meta_path, argv, path0 = list(sys.meta_path), list(sys.argv), list(sys.path)
    checking = softgl.ERROR_CHECKING
    _run_probe(tmp_path, PROBE)
    after = {k: v for k, v in sys.modules.items() if k == "OpenGL" or k.startswith("OpenGL.")}
    assert after == before and sys.modules["OpenGL"] is OpenGL
    assert OpenGL.__file__.endswith("OpenGL/__init__.py")  # still the real package
    assert sys.meta_path == meta_path and sys.argv == argv and sys.path == path0
    assert softgl.ERROR_CHECKING is checking
    assert GL.glFlush.__module__ != "softgl.runner.shim"  # softgl.GL itself is untouched


def test_restored_after_a_failing_program(tmp_path: Path) -> None:
    from softgl.runner import ProgramError

    program = tmp_path / "boom.py"
    program.write_text("import OpenGL\nOpenGL.ERROR_CHECKING = False\nfrom OpenGL.GL import *\nraise KeyError('x')\n")
    before = dict(sys.modules)
    checking = softgl.ERROR_CHECKING
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(program, out=tmp_path / "f"))
    assert info.value.message == "KeyError: 'x'"
    assert any('boom.py", line 4' in line for line in info.value.context)
    assert not any("softgl" + "/runner" in line for line in info.value.context)
    assert softgl.ERROR_CHECKING is checking
    assert {k: v for k, v in sys.modules.items() if k.startswith("OpenGL")} == \
        {k: v for k, v in before.items() if k.startswith("OpenGL")}


def test_no_real_pyopengl_needed_or_touched(tmp_path: Path) -> None:
    """With no OpenGL imported before the run, none is left behind after it."""
    saved = {k: sys.modules.pop(k) for k in list(sys.modules) if k == "OpenGL" or k.startswith("OpenGL.")}
    try:
        _run_probe(tmp_path, textwrap.dedent(PROBE))
        assert not [k for k in sys.modules if k == "OpenGL" or k.startswith("OpenGL.")]
    finally:
        sys.modules.update(saved)


def test_glut_state_reset_after_run(tmp_path: Path) -> None:
    program = Path(__file__).with_name("programs") / "static_teapot.py"
    run_program(RunOptions(program, out=tmp_path / "frames"))
    from softgl.glut import session as glut_session

    # GLUT uninitialised, no window, and no session left installed
    assert GLUT.glutGet(GLUT.GLUT_INIT_STATE) == 0 and GLUT.glutGetWindow() == 0
    assert glut_session.installed() is None
