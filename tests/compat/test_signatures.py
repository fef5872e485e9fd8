"""help(softgl.GL.glLightfv) shows PyOpenGL's signature (no ctx) and a one-line docstring
citing the GL 2.1 spec section. Argument names are PyOpenGL's own (its wrappers'
pyConverterNames / argNames, or its Python signature), asked of PyOpenGL on Mesa."""
from __future__ import annotations

import inspect

import pytest

from tests.compat.test_pyopengl_arity import probe, softgl_names  # noqa: F401 (fixture)


def _positional(fn) -> list[str]:
    params = inspect.signature(fn).parameters.values()
    return [p.name for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]


def test_no_ctx_in_signatures():
    import softgl.GL as GL

    with_ctx = [n for n in softgl_names() if "ctx" in inspect.signature(getattr(GL, n)).parameters]
    assert not with_ctx, with_ctx


def test_argument_names_are_pyopengls(probe):  # noqa: F811
    import softgl.GL as GL

    different = []
    for name, theirs in sorted(probe["names"].items()):
        if theirs is None or name not in softgl_names():
            continue
        ours = _positional(getattr(GL, name))
        if ours != list(theirs):
            different.append(f"{name}: softgl {ours}, PyOpenGL {list(theirs)}")
    assert not different, "\n".join(different)


@pytest.mark.parametrize("name", ["glLightfv", "glMaterial", "glColor3f", "glVertex3f", "glBegin", "glGetFloatv"])
def test_help_shows_pyopengl_signature(name, probe):  # noqa: F811
    import pydoc

    import softgl.GL as GL

    text = pydoc.render_doc(getattr(GL, name), renderer=pydoc.plaintext)
    assert f"{name}(" + ", ".join(probe["names"][name]) in text, text
    assert "ctx" not in text


def test_every_command_has_a_one_line_docstring_citing_the_spec():
    import softgl.GL as GL

    missing = []
    for name in softgl_names():
        doc = inspect.getdoc(getattr(GL, name)) or ""
        first = doc.splitlines()[0] if doc else ""
        # An alias (glRotate = glRotated) shows the command it is.
        if "section" not in first or not first.startswith(getattr(GL, name).__name__ + "("):
            missing.append(f"{name}: {first!r}")
    assert not missing, "\n".join(missing)
