"""`from softgl.GL import *` gives a PyOpenGL program the names `from OpenGL.GL import *` gives."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import softgl
import softgl.GL as SG
from softgl import _gl_names
from tests.conformance._requires import unavailable




REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
import gen_gl_names  # noqa: E402  (tools/gen_gl_names.py: the committed name lists)

RELEASES = {names["pyopengl"]: names for names in gen_gl_names.releases()}
# PyOpenGL's implementation modules and platform objects (OpenGL.GL.ARB, OpenGL.platform, the
# freeglut CDLL, ...) that its star imports leak; they are not API, and softgl has no such modules.
NOT_API = {"ARB", "KHR", "OpenGL", "VERSION", "arrays", "constant", "constants", "contextdata",
           "converters", "exceptional", "extensions", "glget", "images", "imaging", "platform",
           "pointers", "vboimplementation", "wrapper", "GLUT", "PLATFORM", "fonts", "freeglut",
           "logs", "osx", "special"}
# Where the releases give one enum two values, softgl has 3.1.10's (docs/CONFORMANCE.md).
VALUE_FROM_3_1_10 = {"GL_TIMEOUT_IGNORED"}
# Where PyOpenGL 4.0.0 is installed beside 3.1.10 for this test (make test puts it there).
PYOPENGL_4 = Path(os.environ.get("SOFTGL_PYOPENGL4", REPO / ".venv" / "pyopengl-4.0.0"))


def star(module_name: str) -> dict:
    ns: dict = {}
    exec(f"from {module_name} import *", ns)
    ns.pop("__builtins__", None)
    return ns


def test_both_pyopengl_lines_are_listed():
    assert {"3.1.10", "4.0.0"} <= set(RELEASES)


@pytest.mark.parametrize("release", sorted(RELEASES))
@pytest.mark.parametrize("module", gen_gl_names.MODULES)
def test_every_name_of_every_release_exists(release, module):
    ours = star(module.replace("OpenGL", "softgl"))
    missing = sorted(set(RELEASES[release][module]) - set(ours) - NOT_API)
    assert not missing, missing[:20]


@pytest.mark.parametrize("release", sorted(RELEASES))
@pytest.mark.parametrize("module", gen_gl_names.MODULES)
def test_every_constant_of_every_release_has_its_value(release, module):
    ours = star(module.replace("OpenGL", "softgl"))
    theirs = {k: v for k, v in RELEASES[release][module].items() if isinstance(v, int)}
    wrong = sorted(k for k, v in theirs.items() if int(ours[k]) != v
                   and not (k in VALUE_FROM_3_1_10 and release != "3.1.10"))
    assert not wrong, wrong[:20]
    for k in VALUE_FROM_3_1_10 & set(theirs):
        assert int(ours[k]) == RELEASES["3.1.10"][module][k]


def test_generated_table_is_the_union_of_the_lists():
    enums, commands = gen_gl_names.union_table(list(RELEASES.values()))
    assert _gl_names.ENUMS == enums and list(_gl_names.COMMANDS) == commands
    assert "GL_INT64" in enums  # only in 4.0.0


def test_installed_pyopengl_matches_its_committed_list():
    import OpenGL
    assert gen_gl_names.dump() == RELEASES[OpenGL.__version__]


def test_pyopengl_4_matches_its_committed_list():
    if not (PYOPENGL_4 / "OpenGL" / "version.py").exists():
        unavailable(f"PyOpenGL 4.0.0 is not installed in {PYOPENGL_4} (make test installs it)")
    env = {**os.environ, "PYTHONPATH": str(PYOPENGL_4), "PYOPENGL_PLATFORM": "osmesa"}
    out = subprocess.run([sys.executable, str(REPO / "tools" / "gen_gl_names.py"), "dump"], env=env,
                         capture_output=True, text=True, check=True).stdout
    assert json.loads(out) == RELEASES["4.0.0"]


def test_every_gl_constant_has_pyopengls_value():
    theirs = {k: v for k, v in star("OpenGL.GL").items() if k.startswith("GL_") and isinstance(v, int)}
    ours = star("softgl.GL")
    missing = sorted(set(theirs) - set(ours))
    assert not missing, missing[:20]
    wrong = [k for k, v in theirs.items() if int(ours[k]) != int(v)]
    assert not wrong, wrong[:20]


def test_every_gl_command_name_exists():
    theirs = {k for k, v in star("OpenGL.GL").items() if k.startswith("gl") and callable(v)}
    ours = star("softgl.GL")
    assert not sorted(theirs - set(ours))


def test_gl_types_and_errors_exist():
    ours = star("softgl.GL")
    for name in ("GLfloat", "GLdouble", "GLint", "GLuint", "GLubyte", "GLenum", "GLboolean",
                 "GLfloat_3", "GLfloat_4", "GLdouble_4", "GLError", "Error"):
        assert name in ours, name
    assert (ours["GLfloat_4"](1, 0, 0, 1))[0] == 1.0


def test_constants_print_their_name():
    assert repr(SG.GL_LIGHT0) == "GL_LIGHT0" and SG.GL_LIGHT0 == 0x4000


def test_unimplemented_command_says_which_one():
    with softgl.Context(4, 4):
        with pytest.raises(SG.NullFunctionError, match="glTexImage2D is not implemented"):
            SG.glTexImage2D(SG.GL_TEXTURE_2D, 0, SG.GL_RGB, 1, 1, 0, SG.GL_RGB, SG.GL_UNSIGNED_BYTE, b"\0\0\0")
