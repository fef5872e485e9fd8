"""softgl's GLUT stroke fonts (softgl.GLUT.glutStroke*, drawn through softgl.GL) against real
freeglut 3.4 + Mesa (llvmpipe, GLX under Xvfb).

``_freeglut_stroke.py`` runs the cases of ``_stroke_cases.py`` in a subprocess
(PYOPENGL_PLATFORM=glx while this pytest process uses osmesa); the same cases run here on
softgl.Context. Compared, read back in feedback mode: every code 0..255 (and -1, 256) drawn
alone with glutStrokeCharacter, vertex for vertex, and the translation it leaves on the
modelview; GLUT_STROKE_FONT_DRAW_JOIN_DOTS; a multi-line glutStrokeString (also running off
the view volume, clipped), the matrix after it and its pixels (1-pixel lines, pixel for pixel against llvmpipe); glutStrokeHeight,
glutStrokeWidth of every code, glutStrokeLength.

Known differences (docs/CONFORMANCE.md): softgl's glyphs are Hershey's. Six of freeglut's are
not (SHAPE_DIFFERENCES: ' and ` straight, '/' shorter and reversed, '@' in two strokes, '_' a
box, DEL a slashed circle): their vertices differ, their advances do not. In MonoRoman, some
vertices differ from freeglut's in the 4th decimal (freeglut rounded its centred coordinates
differently): MONO_LAST_DIGIT lists those glyphs, each vertex at most 2e-4 units off.
llvmpipe's feedback never writes GL_LINE_RESET_TOKEN (softgl writes it at each strip's first
segment, as the spec says), so tokens are compared with it read as GL_LINE_TOKEN.
"""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from xserver import run_on_freeglut

import softgl
import softgl.GL as GL
import softgl.GLUT as GLUT
from softgl import fonts

from . import _stroke_cases as cases

HELPER = Path(__file__).with_name("_freeglut_stroke.py")
SHAPE_DIFFERENCES = {39, 47, 64, 95, 96, 127}
MONO_LAST_DIGIT = {35, 38, 52, 54, 57, 67, 71, 109, 111}   # 47 of their vertices
KNOWN = {"ROMAN": SHAPE_DIFFERENCES, "MONO_ROMAN": SHAPE_DIFFERENCES | MONO_LAST_DIGIT}

SOFTGL_GLUT = SimpleNamespace(
    character=GLUT.glutStrokeCharacter, string=GLUT.glutStrokeString, width=GLUT.glutStrokeWidth,
    length=GLUT.glutStrokeLength, height=GLUT.glutStrokeHeight,
    join_dots=lambda on: GLUT.glutSetOption(cases.JOIN_DOTS_OPTION, int(on)))


@pytest.fixture(scope="module")
def freeglut(tmp_path_factory: pytest.TempPathFactory) -> dict[str, np.ndarray]:
    return run_on_freeglut(HELPER, tmp_path_factory.mktemp("freeglut_stroke") / "stroke.npz")


def _font(name: str):
    return getattr(GLUT, "GLUT_STROKE_" + name)


def _tokens(tokens: np.ndarray) -> np.ndarray:
    return np.where(tokens == int(GL.GL_LINE_RESET_TOKEN), int(GL.GL_LINE_TOKEN), tokens)


def _run(case, name: str) -> dict[str, np.ndarray]:
    with softgl.Context(256, 256):
        return case(GL, SOFTGL_GLUT, _font(name))


@pytest.mark.parametrize("name", cases.FONTS)
def test_metrics_match_freeglut(freeglut, name):
    ours = cases.metrics(SOFTGL_GLUT, _font(name))
    for key, value in ours.items():
        np.testing.assert_array_equal(value, freeglut[f"{name}/metrics/{key}"], err_msg=f"{name} {key}")


@pytest.mark.parametrize("name", cases.FONTS)
def test_glyphs_match_freeglut(freeglut, name):
    ours = _run(cases.glyphs, name)
    theirs = {k: freeglut[f"{name}/glyphs/{k}"] for k in ours}
    assert theirs["counts"].sum() > 800, "freeglut drew (almost) nothing"
    # Every advance (and none for codes without a glyph) is freeglut's, to the float.
    np.testing.assert_array_equal(ours["moves"], theirs["moves"])
    ends = lambda counts: np.concatenate([[0], np.cumsum(counts)])  # noqa: E731
    ours_at, theirs_at = ends(ours["counts"]), ends(theirs["counts"])
    different, worst = set(), 0.0
    for i, code in enumerate(cases.CODES):
        a, b = slice(ours_at[i], ours_at[i + 1]), slice(theirs_at[i], theirs_at[i + 1])
        same_shape = (ours["counts"][i] == theirs["counts"][i]
                      and np.array_equal(_tokens(ours["tokens"][a]), _tokens(theirs["tokens"][b])))
        if not same_shape:
            different.add(code)
            assert code in SHAPE_DIFFERENCES, f"{name} {code}: different strokes"
            continue
        off = np.abs(ours["verts"][a] - theirs["verts"][b]).max(initial=0.0)
        if off > 0:
            different.add(code)
            if code not in SHAPE_DIFFERENCES:
                worst = max(worst, off)
    assert different == KNOWN[name], sorted(different)
    assert worst <= 2.0001e-4


@pytest.mark.parametrize("name", cases.FONTS)
def test_join_dots_match_freeglut(freeglut, name):
    ours = _run(cases.join_dots, name)
    for key in ("", "string_"):
        theirs_tokens = freeglut[f"{name}/join_dots/{key}tokens"]
        np.testing.assert_array_equal(_tokens(ours[f"{key}tokens"]), theirs_tokens, err_msg=key)
        np.testing.assert_allclose(ours[f"{key}verts"], freeglut[f"{name}/join_dots/{key}verts"],
                                   rtol=0, atol=1.0001e-4, err_msg=key)
    assert (freeglut[f"{name}/join_dots/tokens"] == int(GL.GL_POINT_TOKEN)).sum() > 20
    assert not (freeglut[f"{name}/join_dots/string_tokens"] == int(GL.GL_POINT_TOKEN)).any()


@pytest.mark.parametrize("name", cases.FONTS)
def test_text_matches_freeglut(freeglut, name):
    ours = _run(cases.text, name)
    assert len(freeglut[f"{name}/text/tokens"]) > 300
    np.testing.assert_array_equal(_tokens(ours["tokens"]), freeglut[f"{name}/text/tokens"])
    np.testing.assert_allclose(ours["verts"], freeglut[f"{name}/text/verts"], rtol=0, atol=1e-4)
    np.testing.assert_allclose(ours["matrix"], freeglut[f"{name}/text/matrix"], rtol=0, atol=1e-4)
    theirs = freeglut[f"{name}/text/clipped_tokens"]
    assert 100 < len(theirs) < len(freeglut[f"{name}/text/tokens"])
    np.testing.assert_array_equal(_tokens(ours["clipped_tokens"]), theirs)
    np.testing.assert_allclose(ours["clipped_verts"], freeglut[f"{name}/text/clipped_verts"],
                               rtol=0, atol=1e-3)
    assert freeglut[f"{name}/text/pixels"].sum() > 1000
    np.testing.assert_array_equal(ours["pixels"], freeglut[f"{name}/text/pixels"])


def test_metrics_by_hand():
    """Hershey's 32-unit body at 100/21 units a Hershey unit: glutStrokeHeight is 3200/21 to
    freeglut's 6 significant digits, 152.381 (a GLfloat); every MonoRoman character advances
    2200/21 = 104.762, glutStrokeWidth rounds it to 105 and a string's length is its widest
    line; codes without a glyph are 0 wide."""
    for font in (GLUT.GLUT_STROKE_ROMAN, GLUT.GLUT_STROKE_MONO_ROMAN):
        assert GLUT.glutStrokeHeight(font) == float(np.float32(152.381))
    mono = GLUT.GLUT_STROKE_MONO_ROMAN
    assert fonts.stroke_widthf(mono, "x") == float(np.float32(104.762))
    assert GLUT.glutStrokeWidth(mono, ord("W")) == 105
    assert GLUT.glutStrokeLength(mono, b"abc\nhello\nx") == int(np.float32(5 * 104.762) + 0.5) == 524
    assert GLUT.glutStrokeWidth(mono, 10) == GLUT.glutStrokeWidth(mono, 128) == 0
    assert GLUT.glutStrokeWidth(mono, -5) == 0
    with pytest.raises(ValueError):
        fonts.glut_stroke.font_of(GLUT.GLUT_BITMAP_8_BY_13)
    for bad in (float("nan"), 65.0, "AB", None):      # PyOpenGL's c_int refuses these too
        with pytest.raises(TypeError, match="^softgl: a GLUT character is an int"):
            GLUT.glutStrokeWidth(mono, bad)


def test_string_translates_the_modelview():
    """glutStrokeString: each character translates by its advance, '\\n' back by the line's
    width and down by the font height; the modelview keeps where the string ended."""
    mono = GLUT.GLUT_STROKE_MONO_ROMAN
    advance, height = np.float32(104.762), np.float32(152.381)
    with softgl.Context(64, 64):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GLUT.glutStrokeString(mono, "ab\ncde")
        moved = np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)).reshape(4, 4)[3, :2]
        np.testing.assert_allclose(moved, [3 * advance, -height], rtol=1e-6)
        GLUT.glutStrokeCharacter(mono, "\n")      # no glyph: nothing drawn, nothing moved
        after = np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)).reshape(4, 4)[3, :2]
        np.testing.assert_array_equal(after, moved)
