"""The framebuffer's configuration (softgl.Context's depth / stencil / alpha keywords) against
OSMesa contexts created with the same one (OSMESA_RGBA or OSMESA_RGB, 24 or 0 depth bits,
8 or 0 stencil bits): the *_BITS queries, the depth test without a depth buffer (GL 2.1
section 4.1.5: it always passes), alpha read back without an alpha buffer, stencil clears,
and glReadPixels of a buffer that does not exist (section 4.3.2: GL_INVALID_OPERATION)."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from .compare import assert_images_match
from .mesa import mesa_run, render_mesa, require_mesa
from .softgl_side import render_softgl, require_softgl, softgl_run

CONFIGS = [dict(depth=d, stencil=s, alpha=a) for d, s, a in itertools.product((True, False), repeat=3)]
IDS = ["-".join(k if v else "no_" + k for k, v in c.items()) for c in CONFIGS]
BITS = ("GL_RED_BITS", "GL_GREEN_BITS", "GL_BLUE_BITS", "GL_ALPHA_BITS", "GL_DEPTH_BITS",
        "GL_STENCIL_BITS", "GL_ACCUM_RED_BITS", "GL_DOUBLEBUFFER", "GL_ACCUM_ALPHA_BITS", "GL_INDEX_BITS",
        "GL_AUX_BUFFERS", "GL_STEREO", "GL_SAMPLE_BUFFERS", "GL_SAMPLES", "GL_SUBPIXEL_BITS", "GL_RGBA_MODE")


@pytest.fixture(autouse=True)
def _both() -> None:
    require_mesa()
    require_softgl()


def _both_run(calls, **config):
    ours = softgl_run(calls, 16, 16, **config)
    mesa = mesa_run(calls, 16, 16, **config)
    return ours, mesa


@pytest.mark.parametrize("config", CONFIGS, ids=IDS)
def test_bits_match_mesa(config) -> None:
    calls = [lambda GL, n=n: int(GL.glGetIntegerv(getattr(GL, n))) for n in BITS]
    ours, mesa = _both_run(calls, **config)
    assert [r.value for r in ours] == [r.value for r in mesa]
    # What OSMesa reports, worked out once: 8-bit colour, alpha only in OSMESA_RGBA.
    assert [r.value for r in mesa][3:6] == [8 * config["alpha"], 24 * config["depth"], 8 * config["stencil"]]


def _overlapping(GL, GLU) -> None:
    """Depth test on; a near red quad drawn first, then a far blue one over half of it, then a
    green one behind everything whose depth writes would hide nothing."""
    GL.glViewport(0, 0, 40, 30)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1, 1, -1, 1, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glBegin(GL.GL_QUADS)
    GL.glColor3f(1.0, 0.0, 0.0)
    for x, y in ((-0.8, -0.7), (0.3, -0.7), (0.3, 0.6), (-0.8, 0.6)):
        GL.glVertex3f(x, y, 0.5)       # near (glOrtho: z_eye 0.5 is window z 0.25)
    GL.glEnd()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.0, 0.2, 1.0)
    GL.glVertex3f(-0.2, -0.9, -0.5)    # far
    GL.glColor3f(0.0, 1.0, 0.4)
    GL.glVertex3f(0.9, -0.5, -0.6)
    GL.glVertex3f(0.1, 0.9, -0.4)
    GL.glEnd()
    GL.glBegin(GL.GL_LINES)            # lines and points take the same depth test
    GL.glColor3f(1.0, 1.0, 0.0)
    GL.glVertex3f(-0.9, 0.0, -0.9)
    GL.glVertex3f(0.9, 0.1, -0.9)
    GL.glEnd()
    GL.glBegin(GL.GL_POINTS)
    GL.glColor3f(1.0, 0.0, 1.0)
    GL.glVertex3f(-0.5, 0.3, -0.9)
    GL.glEnd()
    GL.glRasterPos3f(-0.1, -0.2, -0.9)  # a bitmap too
    GL.glBitmap(8, 2, 0, 0, 0, 0, bytes([0xFF, 0, 0, 0] * 2))  # rows of 4 bytes (unpack alignment 4)


@pytest.mark.parametrize("stencil", (False, True))
def test_depth_test_without_depth_buffer_always_passes(stencil) -> None:
    """Every later primitive covers the earlier ones, as in Mesa's context with depthBits=0;
    with a depth buffer (the default) the far ones stay hidden, on both sides. (Mesa 22.3's
    OSMESA_RGB contexts draw primitives garbled, so the alpha-less configuration is compared
    through clears and queries only.)"""
    mesa = render_mesa(_overlapping, 40, 30, depth=False, stencil=stencil)
    ours = render_softgl(_overlapping, 40, 30, depth=False, stencil=stencil)
    assert_images_match(ours, mesa, "no depth buffer")
    assert (ours == mesa).all()
    with_depth = render_mesa(_overlapping, 40, 30)
    assert_images_match(render_softgl(_overlapping, 40, 30), with_depth, "with a depth buffer")
    assert (with_depth != mesa).any(axis=2).sum() > 50   # the scene tells the two apart


def test_glut_like_config_without_depth_ignores_depth_state() -> None:
    """glDepthFunc(GL_NEVER) and glDepthMask have no effect without a depth buffer."""
    def scene(GL, GLU):
        _overlapping(GL, GLU)
        GL.glDepthFunc(GL.GL_NEVER)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glColor3f(0.5, 0.5, 0.5)
        GL.glRectf(-0.3, -0.3, 0.0, 0.0)
    mesa = render_mesa(scene, 40, 30, depth=False)
    assert (render_softgl(scene, 40, 30, depth=False) == mesa).all()
    assert (mesa[15:18, 15:18] == 128).all()   # the grey rectangle is there (row 0 is the top)


def _read_back(GL, draw: bool):
    GL.glClearColor(0.2, 0.4, 0.6, 0.5)
    GL.glClearStencil(0x105)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    if draw:  # not with OSMESA_RGB, which draws garbled
        GL.glColor4f(0.9, 0.8, 0.7, 0.25)
        GL.glRectf(-1.0, -1.0, 0.0, 0.0)


@pytest.mark.parametrize("config", CONFIGS, ids=IDS)
def test_read_pixels_match_mesa(config) -> None:
    """Alpha without an alpha buffer reads as 1 (255 / 1.0), stencil indices as cleared (the
    clear value masked to 8 bits) and unnormalised, depth and stencil without their buffer are
    GL_INVALID_OPERATION."""
    def rd(fmt, typ, x=0):
        return lambda GL: GL.glReadPixels(x, 0, 2, 1, getattr(GL, fmt), getattr(GL, typ))
    # x = 0: the rectangle, x = 8: the cleared half
    calls = [lambda GL: _read_back(GL, config["alpha"]),
             rd("GL_RGBA", "GL_UNSIGNED_BYTE"), rd("GL_RGBA", "GL_UNSIGNED_BYTE", 8),
             rd("GL_ALPHA", "GL_FLOAT"), rd("GL_BGRA", "GL_UNSIGNED_BYTE", 8),
             lambda GL: int(GL.glGetIntegerv(GL.GL_STENCIL_CLEAR_VALUE))]
    ours, mesa = _both_run(calls, **config)
    for a, b in zip(ours, mesa):
        assert a.error == b.error
        np.testing.assert_array_equal(np.asarray(a.value), np.asarray(b.value))
    assert ours[2].value[3] == (128 if config["alpha"] else 255)
    # Reads of depth and stencil: the error, and the values where the buffer exists.
    calls = [lambda GL: _read_back(GL, config["alpha"]), rd("GL_DEPTH_COMPONENT", "GL_FLOAT"),
             rd("GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE"), rd("GL_STENCIL_INDEX", "GL_FLOAT"),
             rd("GL_STENCIL_INDEX", "GL_UNSIGNED_INT")]
    ours, mesa = _both_run(calls, **config)
    assert [r.error for r in ours] == [r.error for r in mesa]
    assert ours[1].error == (0 if config["depth"] else 0x502)
    assert ours[2].error == (0 if config["stencil"] else 0x502)
    for a, b in zip(ours[1:], mesa[1:]):
        if not a.error:
            np.testing.assert_array_equal(np.asarray(a.value), np.asarray(b.value))
    if config["stencil"]:
        assert ours[2].value == b"\x05\x05"


def test_context_rejects_bad_configuration() -> None:
    import softgl
    with pytest.raises(ValueError, match="depth must be True or False"):
        softgl.Context(4, 4, depth="no")


def test_resize_keeps_configuration() -> None:
    import softgl
    import softgl.GL as GL
    with softgl.Context(4, 4, depth=False, stencil=True, alpha=False) as ctx:
        ctx.resize(8, 6)
        assert [int(GL.glGetIntegerv(getattr(GL, n))) for n in BITS[3:6]] == [0, 0, 8]


def test_stencil_clear_value_in_its_attribute_group() -> None:
    """GL_STENCIL_CLEAR_VALUE is state of GL_STENCIL_BUFFER_BIT (table 6.22), restored by
    glPopAttrib; the next clear uses the restored value."""
    calls = [lambda GL: GL.glClearStencil(3), lambda GL: GL.glPushAttrib(GL.GL_STENCIL_BUFFER_BIT),
             lambda GL: GL.glClearStencil(7), lambda GL: GL.glPopAttrib(),
             lambda GL: int(GL.glGetIntegerv(GL.GL_STENCIL_CLEAR_VALUE)),
             lambda GL: GL.glClear(GL.GL_STENCIL_BUFFER_BIT),
             lambda GL: GL.glReadPixels(1, 1, 1, 1, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE)]
    ours, mesa = _both_run(calls, stencil=True)
    assert [(r.error, r.value) for r in ours] == [(r.error, r.value) for r in mesa]
    assert ours[4].value == 3 and ours[6].value == b"\x03"
