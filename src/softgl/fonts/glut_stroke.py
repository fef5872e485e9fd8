"""glutStrokeCharacter / glutStrokeString / glutStrokeWidth(f) / glutStrokeLength(f) /
glutStrokeHeight over softgl's GL, drawing as freeglut 3.4 does.

freeglut draws a stroke character as one GL_LINE_STRIP (glVertex2f) per stroke, then
glTranslatef(advance, 0, 0); with the freeglut option GLUT_STROKE_FONT_DRAW_JOIN_DOTS set,
glutStrokeCharacter (not glutStrokeString) also draws each strip's vertices as GL_POINTS. In a
string, '\\n' translates back by the line's width (a float sum of the advances) and down by the
font height. The fonts have characters 32..127; codes 0..31 draw nothing and have width 0,
codes outside 0..127 are ignored. Widths and lengths are GLfloat sums; glutStrokeWidth and
glutStrokeLength round them as freeglut does, (int)(value + 0.5f).

Font data: the Hershey fonts' Roman Simplex, laid out as freeglut's fonts by
tools/gen_stroke_fonts.py (softgl.fonts.stroke_data).
"""
from __future__ import annotations

import functools
from typing import Any, NamedTuple

import numpy as np

from .glut_bitmap import _code, _text, font_key
from .stroke_data import FONTS

QUANTITY = 128              # freeglut's table size: codes 0..127
JOIN_DOTS_OPTION = 0x0206   # freeglut_ext.h's GLUT_STROKE_FONT_DRAW_JOIN_DOTS


class StrokeGlyph(NamedTuple):
    """One character: its advance and its strokes, each an (n, 2) float32 array of vertices
    drawn as one GL_LINE_STRIP."""
    advance: np.float32
    strokes: tuple[np.ndarray, ...]


class StrokeFont(NamedTuple):
    name: str              # softgl.GLUT's constant, e.g. "GLUT_STROKE_ROMAN"
    font_name: str         # freeglut's own name ("Roman", "MonoRoman")
    height: np.float32
    glyphs: tuple[StrokeGlyph | None, ...]    # QUANTITY entries, None where freeglut has none


def _strokes(text: str) -> tuple[np.ndarray, ...]:
    return tuple(np.array([p.split(",") for p in s.split(" ")], np.float32)
                 for s in text.split(";") if s)


@functools.lru_cache(maxsize=None)
def _load(key: str) -> StrokeFont:
    font_name, height, first, glyphs = FONTS[key]
    table: list[StrokeGlyph | None] = [None] * QUANTITY
    for code, (advance, text) in enumerate(glyphs, start=first):
        table[code] = StrokeGlyph(np.float32(advance), _strokes(text))
    return StrokeFont("GLUT_STROKE_" + key, font_name, np.float32(height), tuple(table))


def font_of(font: Any) -> StrokeFont:
    """The stroke font of a GLUT font handle (softgl.GLUT.GLUT_STROKE_*, or its name)."""
    return _load(font_key(font, "stroke", FONTS))


def _glyph(f: StrokeFont, code: int) -> StrokeGlyph | None:
    return f.glyphs[code] if 0 <= code < QUANTITY else None


def _draw(gl, glyph: StrokeGlyph, join_dots: bool) -> None:
    for stroke in glyph.strokes:
        for mode in (gl.GL_LINE_STRIP, gl.GL_POINTS) if join_dots else (gl.GL_LINE_STRIP,):
            gl.glBegin(mode)
            for x, y in stroke.tolist():
                gl.glVertex2f(x, y)
            gl.glEnd()


def stroke_character(gl, font: Any, character: Any, join_dots: bool = False) -> None:
    """glutStrokeCharacter(font, character) drawn through gl (softgl.GL): the strokes, then the
    modelview (current matrix) translated by the advance."""
    glyph = _glyph(font_of(font), _code(character))
    if glyph is None:
        return
    _draw(gl, glyph, join_dots)
    gl.glTranslatef(float(glyph.advance), 0.0, 0.0)


def stroke_string(gl, font: Any, string: Any) -> None:
    """glutStrokeString(font, string): characters in a row, '\\n' starting a new line."""
    f = font_of(font)
    length = np.float32(0.0)
    for code in _text(string):
        if code == 0x0A:
            gl.glTranslatef(-float(length), -float(f.height), 0.0)
            length = np.float32(0.0)
            continue
        glyph = _glyph(f, code)
        if glyph is not None:
            _draw(gl, glyph, False)
            length = np.float32(length + glyph.advance)
            gl.glTranslatef(float(glyph.advance), 0.0, 0.0)


def stroke_widthf(font: Any, character: Any) -> float:
    """glutStrokeWidthf: the character's advance in font units (0 where there is none)."""
    glyph = _glyph(font_of(font), _code(character))
    return float(glyph.advance) if glyph is not None else 0.0


def stroke_lengthf(font: Any, string: Any) -> float:
    """glutStrokeLengthf: the advance sum of the string's widest line (GLfloat sums)."""
    f = font_of(font)
    longest = line = np.float32(0.0)
    for code in _text(string):
        if code == 0x0A:
            longest, line = max(longest, line), np.float32(0.0)
        elif (glyph := _glyph(f, code)) is not None:
            line = np.float32(line + glyph.advance)
    return float(max(longest, line))


def _rounded(value: float) -> int:
    return int(np.float32(value) + np.float32(0.5))


def stroke_width(font: Any, character: Any) -> int:
    """glutStrokeWidth: glutStrokeWidthf rounded as freeglut does."""
    return _rounded(stroke_widthf(font, character))


def stroke_length(font: Any, string: Any) -> int:
    """glutStrokeLength: glutStrokeLengthf rounded as freeglut does."""
    return _rounded(stroke_lengthf(font, string))


def stroke_height(font: Any) -> float:
    """glutStrokeHeight: the font's line height in font units (a GLfloat)."""
    return float(font_of(font).height)
