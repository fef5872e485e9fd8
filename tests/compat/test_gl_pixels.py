"""glRasterPos / glWindowPos / glBitmap / glPixelStore (softgl.compat.gl_pixels) against Mesa
(OSMesa, llvmpipe) and against values worked by hand from GL 2.1 sections 2.13, 3.6 and 3.7.

Images are compared pixel for pixel (bitmaps have no rounding latitude: a fragment is there or
not); raster-position queries to float32 precision.
"""
from __future__ import annotations

import numpy as np
import pytest

from softgl.compat.gl_pixels import bitmap_depth, unpack_bitmap
from softgl.state.raster_pos import PixelStore
from tests.conformance.mesa import mesa_run, render_mesa, require_mesa
from tests.conformance.softgl_side import render_softgl, require_softgl, softgl_run

W, H = 48, 40

# An 'F' (10 x 12, rows bottom first, two bytes per row), the Red Book's glBitmap example.
LETTER_F = bytes([0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xFF, 0x00,
                  0xFF, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xC0, 0x00, 0xFF, 0xC0, 0xFF, 0xC0])
# 13 x 5 bitmap with an irregular pattern: rows of 2 bytes (alignment 1) / 4 bytes (alignment 4).
PATTERN = bytes([0b10110011, 0b10101000, 0b01011100, 0b01110000, 0b11100001, 0b10011000,
                 0b00111110, 0b11011000, 0b10000000, 0b00001000])


@pytest.fixture(autouse=True)
def _both():
    require_mesa()
    require_softgl()


def _same_image(draw, width: int = W, height: int = H) -> np.ndarray:
    mesa = render_mesa(lambda GL, GLU: draw(GL), width, height)
    ours = render_softgl(lambda GL, GLU: draw(GL), width, height)
    assert mesa.any(), "the scene drew nothing on Mesa: the test would prove nothing"
    np.testing.assert_array_equal(ours, mesa)
    return ours


# --- raster position state -----------------------------------------------------------------

def _queries(GL):
    return (np.asarray(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION), np.float64).ravel().tolist()
            + [int(GL.glGetBooleanv(GL.GL_CURRENT_RASTER_POSITION_VALID))]
            + np.asarray(GL.glGetFloatv(GL.GL_CURRENT_RASTER_COLOR), np.float64).ravel().tolist()
            + [float(GL.glGetFloatv(GL.GL_CURRENT_RASTER_DISTANCE))])


def _perspective(GL):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1, 1, -0.75, 0.75, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.25, -0.5, -3)
    GL.glRotatef(30, 0, 1, 0)


def _lit(GL):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1, 2, 3, 0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.9, 0.5, 0.25, 0.5))
    GL.glNormal3f(0.2, 0.3, 1.0)


RASTER_STEPS = {
    "initial": [],
    "ortho 2f": [lambda GL: GL.glRasterPos2f(0.25, -0.5)],
    "perspective 3f": [_perspective, lambda GL: GL.glRasterPos3f(0.5, 0.25, 0.5)],
    "perspective 4d w": [_perspective, lambda GL: GL.glRasterPos4d(0.5, 0.5, 0.25, 2.0)],
    "integer 3i": [_perspective, lambda GL: GL.glRasterPos3i(1, 0, 1)],
    "vector 3fv": [_perspective, lambda GL: GL.glRasterPos3fv((0.1, 0.2, 0.3))],
    "short 2s": [lambda GL: GL.glRasterPos2s(0, 0)],
    "depth range": [lambda GL: GL.glDepthRange(0.25, 0.75), lambda GL: GL.glRasterPos3f(0, 0, 0.5)],
    "viewport": [lambda GL: GL.glViewport(5, 7, 20, 16), lambda GL: GL.glRasterPos2f(0.5, 0.5)],
    # Section 2.13: outside the view volume only the valid bit changes.
    "clipped keeps position": [lambda GL: GL.glColor3f(0.25, 0.5, 0.75), lambda GL: GL.glRasterPos2f(0.5, 0.5),
                               lambda GL: GL.glColor3f(1, 0, 0), lambda GL: GL.glRasterPos2f(1.5, 0)],
    "behind the eye": [_perspective, lambda GL: GL.glRasterPos3f(0, 0, 5)],
    "colour": [lambda GL: GL.glColor4f(0.2, 0.4, 0.6, 0.8), lambda GL: GL.glRasterPos2f(0, 0)],
    "colour clamped": [lambda GL: GL.glColor4f(1.5, -0.5, 0.5, 2.0), lambda GL: GL.glRasterPos2f(0, 0)],
    "lit": [_perspective, _lit, lambda GL: GL.glRasterPos3f(0.1, 0.2, 0.3)],
    "lit colour material": [_lit, lambda GL: GL.glEnable(GL.GL_COLOR_MATERIAL),
                            lambda GL: GL.glColor3f(0.2, 0.9, 0.4), lambda GL: GL.glRasterPos2f(0, 0)],
    "window pos 2i": [lambda GL: GL.glColor3f(0.5, 0.25, 1), lambda GL: GL.glWindowPos2i(7, 9)],
    "window pos 3f depth range": [lambda GL: GL.glDepthRange(0.2, 0.6), lambda GL: GL.glWindowPos3f(-3.5, 50.25, 0.5)],
    "window pos colour clamped": [lambda GL: GL.glColor4f(1.5, -0.5, 0.5, 2.0), lambda GL: GL.glWindowPos2i(1, 2)],
    "window pos z clamped": [lambda GL: GL.glWindowPos3d(1, 2, 1.5)],
    "window pos ignores lighting": [_lit, lambda GL: GL.glWindowPos2fv((3, 4))],
    "window pos revalidates": [lambda GL: GL.glRasterPos2f(3, 0), lambda GL: GL.glWindowPos2s(1, 1)],
    "bitmap advances": [lambda GL: GL.glWindowPos2f(10.25, 3.5),
                        lambda GL: GL.glBitmap(0, 0, 0, 0, 7.5, -2.25, None)],
    "invalid bitmap does not advance": [lambda GL: GL.glRasterPos2f(2, 2),
                                        lambda GL: GL.glBitmap(0, 0, 0, 0, 7.5, -2.25, None)],
}


@pytest.mark.parametrize("name", RASTER_STEPS)
def test_raster_position_queries_match_mesa(name):
    steps = [*RASTER_STEPS[name], _queries]
    mesa = mesa_run(steps, W, H)
    ours = softgl_run(steps, W, H)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0] * len(steps)
    np.testing.assert_allclose(ours[-1].value, mesa[-1].value, rtol=2e-6, atol=2e-6)


def test_raster_position_by_hand():
    """Identity matrices, 48 x 40 viewport: (0.25, -0.5) maps to ((1.25) 24, (0.5) 20)."""
    [result] = softgl_run([lambda GL: (GL.glRasterPos2f(0.25, -0.5), _queries(GL))[1]], W, H)
    assert result.value[:6] == [30.0, 10.0, 0.5, 1.0, 1, 1.0]


def test_glget_integer_forms_match_mesa():
    steps = [lambda GL: GL.glColor3f(0.5, 0.25, 1), lambda GL: GL.glWindowPos2f(7.6, 9.2),
             lambda GL: GL.glGetIntegerv(GL.GL_CURRENT_RASTER_POSITION),
             lambda GL: GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT),
             lambda GL: GL.glGetBooleanv(GL.GL_UNPACK_LSB_FIRST),
             lambda GL: GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 17),
             lambda GL: GL.glGetIntegerv(GL.GL_UNPACK_ROW_LENGTH),
             lambda GL: GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT)]
    mesa = mesa_run(steps, W, H)
    ours = softgl_run(steps, W, H)
    for m, o in zip(mesa, ours):
        assert o.error == m.error == 0
        if m.value is not None:
            np.testing.assert_array_equal(np.asarray(o.value).ravel(), np.asarray(m.value).ravel())


ERROR_STEPS = {
    "negative width": (lambda GL: GL.glBitmap(-1, 2, 0, 0, 0, 0, None), 0x0501),
    "negative height": (lambda GL: GL.glBitmap(1, -2, 0, 0, 0, 0, None), 0x0501),
    "alignment 3": (lambda GL: GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 3), 0x0501),
    "negative row length": (lambda GL: GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, -1), 0x0501),
    "bad pname": (lambda GL: GL.glPixelStorei(GL.GL_LIGHTING, 1), 0x0500),
    "raster pos in begin/end": (lambda GL: (GL.glBegin(GL.GL_POINTS), GL.glRasterPos2f(0, 0), GL.glEnd()), 0x0502),
    "bitmap in begin/end": (lambda GL: (GL.glBegin(GL.GL_POINTS), GL.glBitmap(0, 0, 0, 0, 1, 1, None), GL.glEnd()), 0x0502),
}


@pytest.mark.parametrize("name", ERROR_STEPS)
def test_errors_match_spec_and_mesa(name):
    step, code = ERROR_STEPS[name]
    steps = [step, _queries, lambda GL: GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT)]
    mesa = mesa_run(steps, W, H)
    ours = softgl_run(steps, W, H)
    assert ours[0].error == mesa[0].error == code
    np.testing.assert_allclose(ours[1].value, mesa[1].value, rtol=2e-6)
    assert int(ours[2].value) == int(mesa[2].value) == 4


# --- unpacking (worked by hand) ------------------------------------------------------------

def test_unpack_alignment_rows_and_bit_order():
    data = np.frombuffer(bytes([0b10100000, 0xFF, 0, 0, 0b00000001, 0xFF, 0, 0]), np.uint8)
    bits = unpack_bitmap(data, 3, 2, PixelStore())          # alignment 4: rows 4 bytes apart
    np.testing.assert_array_equal(bits, [[1, 0, 1], [0, 0, 0]])
    bits = unpack_bitmap(data, 3, 2, PixelStore(alignment=1))  # rows 1 byte apart
    np.testing.assert_array_equal(bits, [[1, 0, 1], [1, 1, 1]])
    bits = unpack_bitmap(data, 3, 2, PixelStore(lsb_first=True))
    np.testing.assert_array_equal(bits, [[0, 0, 0], [1, 0, 0]])


def test_unpack_skips_and_row_length():
    # row_length 12 -> 2 bytes per row at alignment 2; skip 1 row, then 9 bits into the row.
    data = np.frombuffer(bytes([0, 0, 0x00, 0b01100000, 0xFF, 0xFF]), np.uint8)
    bits = unpack_bitmap(data, 3, 1, PixelStore(alignment=2, row_length=12, skip_rows=1, skip_pixels=9))
    np.testing.assert_array_equal(bits, [[1, 1, 0]])
    # Data shorter than the rows need reads as zero.
    np.testing.assert_array_equal(unpack_bitmap(np.zeros(1, np.uint8) + 0xFF, 4, 2, PixelStore()),
                                  [[1, 1, 1, 1], [0, 0, 0, 0]])


# --- glBitmap images -----------------------------------------------------------------------

def _setup(GL):
    GL.glClearColor(0.1, 0.2, 0.4, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def _letter_f(GL, x=4.0, y=5.0, xorig=0.0, yorig=0.0, alignment=1):
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, alignment)
    GL.glWindowPos2f(x, y)
    for _ in range(3):
        GL.glBitmap(10, 12, xorig, yorig, 11.0, 1.0, LETTER_F)


def _scene_f(GL):
    _setup(GL)
    GL.glColor3f(1.0, 0.8, 0.3)
    _letter_f(GL)


def _scene_fraction(GL):
    _setup(GL)
    GL.glColor3f(0.3, 0.7, 1.0)
    # Positions an ulp or so below integers (Mesa's 1e-4 nudge), halves, negative origins.
    for i, (x, y, xo, yo) in enumerate([(1.9999, 2.99995, 0, 0), (13.5, 2.5, 0.5, -0.5),
                                        (24.2, 3.7, -1.3, 2.6), (35.0, 20.0, 0.00005, 0.0)]):
        GL.glWindowPos2f(x, y + 14 * (i % 2))
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glBitmap(13, 5, xo, yo, 0, 0, PATTERN)


def _scene_alignment4(GL):
    _setup(GL)
    GL.glColor3f(0.9, 0.9, 0.9)
    GL.glWindowPos2i(3, 3)
    GL.glBitmap(13, 5, 0, 0, 15, 0, PATTERN[:8] + bytes(12))  # default alignment 4
    GL.glPixelStorei(GL.GL_UNPACK_LSB_FIRST, 1)
    GL.glBitmap(10, 12, 0, 0, 12, 0, LETTER_F + bytes(24))
    GL.glPixelStorei(GL.GL_UNPACK_LSB_FIRST, 0)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 16)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_PIXELS, 3)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, 2)
    GL.glBitmap(7, 8, 0, 0, 0, 0, LETTER_F)


def _scene_clipped(GL):
    _setup(GL)
    GL.glColor3f(1, 1, 0)
    GL.glViewport(10, 10, 8, 8)          # bitmaps are not clipped to the viewport
    GL.glWindowPos2i(-4, -3)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glBitmap(10, 12, 0, 0, 40, 34, LETTER_F)   # crosses the bottom-left corner
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)     # crosses the top-right corner


def _scene_raster_pos(GL):
    _setup(GL)
    _perspective(GL)
    GL.glColor3f(0.25, 1.0, 0.5)
    GL.glRasterPos3f(-0.3, 0.2, 0.1)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glBitmap(10, 12, 5, 6, 11, 0, LETTER_F)
    GL.glRasterPos3f(0.0, 0.0, 9.0)            # behind the eye: invalid, nothing drawn
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)
    GL.glRasterPos3f(0.2, -0.2, 0.0)
    _lit(GL)                                   # colour of the next raster position is lit
    GL.glRasterPos3f(0.2, -0.2, 0.0)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glBitmap(10, 12, 0, 0, 11, 0, LETTER_F)


def _scene_depth(GL):
    _setup(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glColor3f(1, 0, 0)
    GL.glWindowPos3f(4, 4, 0.5)
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)
    GL.glColor3f(0, 1, 0)
    GL.glWindowPos3f(7, 7, 0.6)                # behind: hidden where the first F is
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)
    GL.glColor3f(0, 0, 1)
    GL.glWindowPos3f(10, 2, 0.4)               # in front
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)
    # Mesa's bitmap cache draws a glBitmap later, with the depth state current then; a flush
    # before changing that state keeps the comparison about the spec's behaviour.
    GL.glFlush()
    GL.glDepthFunc(GL.GL_GREATER)
    GL.glColor3f(1, 1, 1)
    GL.glWindowPos3f(4, 20, 0.5)               # GREATER fails against the cleared 1.0
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)
    GL.glFlush()
    GL.glDepthFunc(GL.GL_LESS)
    GL.glDepthMask(GL.GL_FALSE)
    GL.glColor3f(1, 0, 1)
    GL.glWindowPos3f(24, 4, 0.1)
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)
    GL.glColor3f(0, 1, 1)
    GL.glWindowPos3f(26, 6, 0.2)               # passes: the magenta F wrote no depth
    GL.glBitmap(10, 12, 0, 0, 0, 0, LETTER_F)


def _scene_overbright(GL):
    _setup(GL)
    GL.glColor4f(1.5, -0.5, 0.3, 2.0)
    _letter_f(GL)


def _scene_color_mask(GL):
    _setup(GL)
    GL.glColorMask(GL.GL_TRUE, GL.GL_FALSE, GL.GL_TRUE, GL.GL_TRUE)
    GL.glColor3f(0.7, 0.7, 0.3)
    _letter_f(GL)


def _scene_triangle_and_text(GL):
    _setup(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.2, 0.5, 0.2)
    GL.glVertex3f(-1, -1, 0.0)
    GL.glVertex3f(1, -1, 0.0)
    GL.glVertex3f(0, 1, 0.0)
    GL.glEnd()
    GL.glColor3f(1, 1, 1)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glRasterPos3f(-0.8, -0.4, 0.2)          # behind the triangle (z_w 0.6 > 0.5)
    GL.glBitmap(10, 12, 0, 0, 11, 0, LETTER_F)
    GL.glRasterPos3f(0.0, -0.4, -0.2)          # in front
    GL.glBitmap(10, 12, 0, 0, 11, 0, LETTER_F)


def _scene_display_list(GL):
    _setup(GL)
    GL.glColor3f(0.25, 0.5, 1.0)
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)   # executed now, not compiled (section 5.4)
    GL.glBitmap(13, 5, 0, 0, 14, 1, PATTERN)      # unpacked now, with alignment 1
    GL.glColor3f(1.0, 0.5, 0.25)
    GL.glEndList()
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
    GL.glWindowPos2i(2, 3)
    GL.glCallList(lst)
    GL.glRasterPos2f(0.0, 0.0)                    # takes the colour the list left current
    GL.glCallList(lst)
    GL.glCallList(lst)


SCENES = {"letter F": _scene_f, "fractional positions": _scene_fraction,
          "unpack modes": _scene_alignment4, "window clipping": _scene_clipped,
          "raster pos": _scene_raster_pos, "depth test": _scene_depth,
          "colour mask": _scene_color_mask, "overbright colour": _scene_overbright, "with a triangle": _scene_triangle_and_text,
          "display list": _scene_display_list}


@pytest.mark.parametrize("name", SCENES)
def test_bitmap_images_match_mesa(name):
    _same_image(SCENES[name])


def test_letter_f_by_hand():
    """Three Fs from (4, 5) advancing (11, 1): the F's bottom-left 2 x 5 stem and top bar."""
    image = render_softgl(lambda GL, GLU: _scene_f(GL), W, H)[::-1]          # bottom row first
    lit = (image == [255, 204, 76]).all(axis=2)   # rint(0.3f * 255f) = rint(76.5) = 76
    for k in range(3):
        x, y = 4 + 11 * k, 5 + k
        assert lit[y:y + 5, x:x + 2].all() and not lit[y:y + 5, x + 2:x + 10].any()
        assert lit[y + 10:y + 12, x:x + 10].all()
    assert lit.sum() == 3 * (5 * 2 + 2 * 8 + 3 * 2 + 2 * 10)


def test_bitmap_depth_values_match_mesa():
    zs = [0.0, 1.0, 0.3, 0.123456789, 0.5, 0.7071, 0.99999, 1e-6, 0.25, 0.4999]

    def draw(GL):
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_ALWAYS)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        for i, z in enumerate(zs):
            GL.glWindowPos3f(i, 0, z)
            GL.glBitmap(1, 1, 0, 0, 0, 0, b"\x80")
        return GL.glReadPixels(0, 0, len(zs), 1, GL.GL_DEPTH_COMPONENT, GL.GL_UNSIGNED_INT)

    [mesa] = mesa_run([draw], 16, 4)
    mesa_depth = np.frombuffer(bytes(mesa.value), np.uint32)[:len(zs)] >> 8
    ours = [bitmap_depth(np.float32(z)) for z in zs]
    assert ours == mesa_depth.tolist()
    import softgl
    ctx = softgl.Context(16, 4)
    draw(softgl.GL)
    assert ctx.framebuffer.depth[0, :len(zs)].tolist() == ours


# --- non-finite raster positions and bitmap origins (GL 2.1 section 2.1.1) ------------------

NAN, INF = float("nan"), float("inf")
# (window x, xorig, xmove): NaN / inf / beyond-GLfloat positions, origins and moves.
NON_FINITE_BITMAPS = {
    "x inf": (1e300, 0.0, 1.0), "xorig inf": (10.0, INF, 1.0), "xorig -inf": (10.0, -INF, 1.0),
    "xorig huge": (10.0, 3e38, 1.0), "x - xorig overflows": (3e38, -3e38, 0.0),
    "xmove inf": (10.0, 0.0, INF), "xmove beyond float": (10.0, 0.0, 1e300),
    "x nan": (NAN, 0.0, 1.0), "xorig nan": (10.0, NAN, 1.0),
}


def _non_finite_bitmap(x, xorig, xmove):
    return [lambda GL: GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1), lambda GL: GL.glWindowPos2f(x, 10.0),
            lambda GL: GL.glBitmap(10, 12, xorig, 0.0, xmove, 0.0, LETTER_F)]


@pytest.mark.parametrize("name", NON_FINITE_BITMAPS)
def test_non_finite_bitmaps_keep_mesa_state(name):
    # No exception; no error; the raster position (NaN and inf included) as Mesa's.
    steps = [*_non_finite_bitmap(*NON_FINITE_BITMAPS[name]), _queries]
    mesa = mesa_run(steps, W, H)
    ours = softgl_run(steps, W, H)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0] * len(steps)
    np.testing.assert_allclose(ours[-1].value, mesa[-1].value, rtol=2e-6, atol=2e-6)


@pytest.mark.parametrize("name", NON_FINITE_BITMAPS)
def test_non_finite_bitmaps_draw_like_mesa(name):
    def scene(GL, with_bitmap=True):
        _setup(GL)
        GL.glColor3f(1.0, 0.8, 0.3)
        if with_bitmap:
            for step in _non_finite_bitmap(*NON_FINITE_BITMAPS[name]):
                step(GL)
        _letter_f(GL, x=20.0, y=20.0)        # and the next bitmap is drawn as usual

    if "nan" not in name:
        _same_image(scene)
        return
    # A NaN origin: the result is unspecified (section 2.1.1); softgl draws nothing, llvmpipe
    # one row of the bitmap at x = 0 (docs/CONFORMANCE.md).
    ours = render_softgl(lambda GL, GLU: scene(GL), W, H)
    np.testing.assert_array_equal(ours, render_mesa(lambda GL, GLU: scene(GL, with_bitmap=False), W, H))
