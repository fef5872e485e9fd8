"""The GLUT stroke-font cases, run on both sides: by _freeglut_stroke.py with PyOpenGL's GL and
freeglut (under Xvfb), and by test_glut_stroke.py with softgl.GL and softgl.GLUT.

Nothing here imports OpenGL: each side passes its own GL module and GLUT functions (an object
with character, string, width, length, height taking freeglut's arguments, and join_dots(on)
setting freeglut's GLUT_STROKE_FONT_DRAW_JOIN_DOTS option).

What freeglut draws is read back in feedback mode (GL 2.1 section 5.3, GL_2D): the line
segments (GL_LINE_RESET_TOKEN starts each GL_LINE_STRIP, GL_LINE_TOKEN continues it) and
points, in window coordinates. The viewport glViewport(-128, -128, 256, 256) under
glOrtho(-128, 128, -128, 128, -1, 1) makes window coordinates equal object coordinates exactly
(scales by powers of two, no offset), so a single character's vertices are freeglut's floats.
"""
from __future__ import annotations

import numpy as np

try:                                  # in the test package, or run from tests/fonts by the helper
    from ._text_cases import _red
except ImportError:
    from _text_cases import _red

FONTS = ("ROMAN", "MONO_ROMAN")
CODES = range(-1, 257)          # every unsigned char, and just outside
JOIN_DOTS_OPTION = 0x0206       # freeglut_ext.h's GLUT_STROKE_FONT_DRAW_JOIN_DOTS
JOIN_DOTS_TEXT = b"A%gH"
TEXT = b"Hello, softgl! 0123456789\nquick brown fox jumps over\n\na lazy dog (x|y) ~ [z] {#}"
LENGTHS = (b"", b"a", b"Hello", b"two\nlines here", b"\n\n", b"tab\tand\xe9\xff", b"trailing\n",
           b"mmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmm")
FEEDBACK_SIZE = 200_000


def _setup(GL) -> None:
    GL.glViewport(-128, -128, 256, 256)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-128, 128, -128, 128, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _capture(GL, draw) -> tuple[np.ndarray, np.ndarray]:
    """Feedback records of draw(): (tokens (n,), vertices (n, 2, 2)), a point's second vertex
    NaN."""
    GL.glFeedbackBuffer(FEEDBACK_SIZE, GL.GL_2D)
    GL.glRenderMode(GL.GL_FEEDBACK)
    draw()
    records = GL.glRenderMode(GL.GL_RENDER)
    tokens, verts = [], []
    for record in records:
        token, *vertices = record
        pair = [np.asarray(v.vertex, np.float32)[:2] for v in vertices]
        if len(pair) == 1:
            pair.append(np.full(2, np.nan, np.float32))
        tokens.append(int(token))
        verts.append(pair)
    return np.array(tokens, np.int32), np.array(verts, np.float32).reshape(-1, 2, 2)


def _translation(GL) -> np.ndarray:
    return np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), np.float32).reshape(4, 4)[3, :2]


def metrics(glut, font) -> dict[str, np.ndarray]:
    return {"height": np.array(glut.height(font), np.float32),
            "widths": np.array([glut.width(font, c) for c in CODES]),
            "lengths": np.array([glut.length(font, s) for s in LENGTHS])}


def glyphs(GL, glut, font) -> dict[str, np.ndarray]:
    """Each code of CODES drawn alone with glutStrokeCharacter: its feedback records (tokens and
    vertices concatenated, with per-code counts) and the modelview translation after it."""
    out_tokens, out_verts, counts, moves = [], [], [], []
    for code in CODES:
        _setup(GL)
        tokens, verts = _capture(GL, lambda: glut.character(font, code))
        out_tokens.append(tokens)
        out_verts.append(verts)
        counts.append(len(tokens))
        moves.append(_translation(GL))
    return {"tokens": np.concatenate(out_tokens), "verts": np.concatenate(out_verts),
            "counts": np.array(counts), "moves": np.array(moves)}


def join_dots(GL, glut, font) -> dict[str, np.ndarray]:
    """glutStrokeCharacter with GLUT_STROKE_FONT_DRAW_JOIN_DOTS on (lines, then each strip's
    vertices as points), and glutStrokeString with it on (freeglut draws no dots there); scaled
    to stay inside the view volume."""
    def draw(strokes):
        _setup(GL)
        GL.glTranslatef(-120.0, 0.0, 0.0)
        GL.glScalef(0.5, 0.5, 1.0)
        return _capture(GL, strokes)

    glut.join_dots(True)
    try:
        tokens, verts = draw(lambda: [glut.character(font, c) for c in JOIN_DOTS_TEXT])
        s_tokens, s_verts = draw(lambda: glut.string(font, JOIN_DOTS_TEXT))
    finally:
        glut.join_dots(False)
    return {"tokens": tokens, "verts": verts, "string_tokens": s_tokens, "string_verts": s_verts}


def text(GL, glut, font) -> dict[str, np.ndarray]:
    """TEXT with glutStrokeString, scaled to fit: its records and the modelview afterwards, and
    the pixels it draws (1-pixel lines) in a 256 x 256 window."""
    def place():
        _setup(GL)
        GL.glTranslatef(-120.0, 80.0, 0.0)
        GL.glScalef(0.0625, 0.25, 1.0)

    place()
    tokens, verts = _capture(GL, lambda: glut.string(font, TEXT))
    matrix = np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), np.float32).reshape(4, 4)
    _setup(GL)                      # larger: the lines run off the view volume and are clipped
    GL.glTranslatef(-100.0, 60.0, 0.0)
    GL.glScalef(0.25, 0.5, 1.0)
    clipped_tokens, clipped_verts = _capture(GL, lambda: glut.string(font, TEXT))
    place()
    GL.glViewport(0, 0, 256, 256)
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor3f(1, 1, 1)
    glut.string(font, TEXT)
    return {"tokens": tokens, "verts": verts, "matrix": matrix, "pixels": _red(GL, 256, 256),
            "clipped_tokens": clipped_tokens, "clipped_verts": clipped_verts}
