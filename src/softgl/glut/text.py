"""GLUT's bitmap fonts (glutBitmapCharacter & co), drawn through softgl.GL's glBitmap exactly as
freeglut does, and its stroke fonts (glutStrokeCharacter & co), drawn as freeglut's line strips
(the glyphs and metrics are in softgl/fonts)."""
from __future__ import annotations


def _gl():
    import softgl.GL
    return softgl.GL


def glutBitmapCharacter(font, character):
    from ..fonts import glut_bitmap
    glut_bitmap.bitmap_character(_gl(), font, character)


def glutBitmapString(font, string):
    from ..fonts import glut_bitmap
    glut_bitmap.bitmap_string(_gl(), font, string)


def glutBitmapWidth(font, character):
    from ..fonts import glut_bitmap
    return glut_bitmap.bitmap_width(font, character)


def glutBitmapLength(font, string):
    from ..fonts import glut_bitmap
    return glut_bitmap.bitmap_length(font, string)


def glutBitmapHeight(font):
    from ..fonts import glut_bitmap
    return glut_bitmap.bitmap_height(font)


def _join_dots() -> bool:
    """freeglut's glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 1): dots at stroke vertices."""
    from ..fonts import glut_stroke
    from .state import _state
    return bool(_state.options.get(glut_stroke.JOIN_DOTS_OPTION, 0))


def glutStrokeCharacter(font, character):
    from ..fonts import glut_stroke
    glut_stroke.stroke_character(_gl(), font, character, _join_dots())


def glutStrokeString(font, string):
    from ..fonts import glut_stroke
    glut_stroke.stroke_string(_gl(), font, string)


def glutStrokeWidth(font, character):
    from ..fonts import glut_stroke
    return glut_stroke.stroke_width(font, character)


def glutStrokeLength(font, string):
    from ..fonts import glut_stroke
    return glut_stroke.stroke_length(font, string)


def glutStrokeHeight(font):
    from ..fonts import glut_stroke
    return glut_stroke.stroke_height(font)


__all__ = ["glutBitmapCharacter", "glutBitmapString", "glutBitmapWidth", "glutBitmapLength",
           "glutBitmapHeight", "glutStrokeCharacter", "glutStrokeString", "glutStrokeWidth",
           "glutStrokeLength", "glutStrokeHeight"]
