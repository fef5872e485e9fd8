"""`from softgl.GLU import *` gives the names `from OpenGL.GLU import *` gives, with the same
constant values and (for what softgl implements) the same argument names; the rest raise
NullFunctionError naming the call."""
from __future__ import annotations

import inspect

import pytest

import softgl
import softgl.GLU as SGLU
from softgl.GL import NullFunctionError


def _star(module: str) -> dict:
    ns: dict = {}
    exec(f"from {module} import *", ns)
    ns.pop("__builtins__", None)
    return ns


IMPLEMENTED = ["gluNewQuadric", "gluDeleteQuadric", "gluQuadricNormals", "gluQuadricDrawStyle",
               "gluQuadricOrientation", "gluQuadricTexture", "gluSphere", "gluCylinder",
               "gluDisk", "gluPartialDisk", "gluProject", "gluUnProject", "gluUnProject4", "gluPickMatrix"]


def test_star_import_names_match_pyopengl():
    theirs, ours = _star("OpenGL.GLU"), _star("softgl.GLU")
    assert sorted(set(theirs) - set(ours)) == []
    assert sorted(set(ours) - set(theirs)) == []


def test_glu_constants_have_pyopengls_values():
    theirs, ours = _star("OpenGL.GLU"), _star("softgl.GLU")
    wrong = [k for k, v in theirs.items() if k.startswith("GLU_") and ours[k] != v]
    assert wrong == []


@pytest.mark.parametrize("name", IMPLEMENTED)
def test_quadric_signatures_match_pyopengl(name):
    from OpenGL import GLU

    ours = [p for p in inspect.signature(getattr(SGLU, name)).parameters if not p.startswith("_")]
    theirs = getattr(GLU, name)
    if hasattr(theirs, "argNames"):
        assert ours == list(theirs.argNames)
    else:   # PyOpenGL's Python wrapper (gluProject & co): its signature without baseFunction
        assert ours == list(inspect.signature(theirs.wrapperFunction).parameters)[1:]


def test_quadric_callback_signature_matches_pyopengl():
    from OpenGL import GLU

    assert list(inspect.signature(SGLU.gluQuadricCallback).parameters) == list(
        inspect.signature(GLU.gluQuadricCallback).parameters)


def test_unimplemented_glu_commands_raise_naming_the_call():
    ours = _star("softgl.GLU")
    stubs = sorted(k for k, v in ours.items() if getattr(v, "softgl_unimplemented", False))
    assert {"gluNewTess", "gluTessVertex", "gluNewNurbsRenderer", "gluNurbsSurface",
            "gluScaleImage", "gluBuild2DMipmaps"} <= set(stubs)
    assert not set(stubs) & set(IMPLEMENTED)
    with softgl.Context(4, 4):
        for name in stubs:
            with pytest.raises(NullFunctionError, match=f"{name} is not implemented"):
                ours[name]()


def test_get_string_and_check_extension_vs_libglu():
    from conformance.mesa import require_mesa

    require_mesa()
    from OpenGL import GLU

    assert SGLU.gluGetString(SGLU.GLU_VERSION) == GLU.gluGetString(GLU.GLU_VERSION) == b"1.3"
    assert SGLU.gluGetString(SGLU.GLU_EXTENSIONS) == b""  # softgl has no GLU extensions
    assert SGLU.gluGetString(12345) is None is GLU.gluGetString(12345)
    cases = [(b"GLU_a", b"GLU_a GLU_b"), (b"GLU_b", b"GLU_a GLU_b "), (b"GLU", b"GLU_a"),
             (b"", b"a "), (b"a b", b"a b c"), (b"x", b"xy x"), (b"y", b"")]
    for name, string in cases:
        assert SGLU.gluCheckExtension(name, string) == GLU.gluCheckExtension(name, string), (name, string)
