"""PyOpenGL's Python-level convenience functions (OpenGL/GL/exceptional.py, images.py,
pointers.py, the VERSION modules) on softgl, against the same calls through PyOpenGL on Mesa:
the state they leave, read back with glGet, and the pixels they draw."""
from __future__ import annotations

import numpy as np
import pytest

from tests.conformance.compare import assert_images_match
from tests.conformance.mesa import mesa_run, render_mesa, require_mesa
from tests.conformance.softgl_side import render_softgl, softgl_run

STEPS = {
    "glMaterial sequence": lambda GL: (GL.glMaterial(GL.GL_FRONT, GL.GL_DIFFUSE, (0.1, 0.2, 0.3, 0.4)),
                                       GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE))[1],
    "glMaterial scalar": lambda GL: (GL.glMaterial(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 17.0),
                                     GL.glGetMaterialfv(GL.GL_BACK, GL.GL_SHININESS))[1],
    "glMaterial numpy": lambda GL: (GL.glMaterial(GL.GL_BACK, GL.GL_EMISSION, np.array([0.5, 0.25, 0.0, 1.0])),
                                    GL.glGetMaterialfv(GL.GL_BACK, GL.GL_EMISSION))[1],
    "glMaterial out of range": lambda GL: GL.glMaterial(GL.GL_FRONT, GL.GL_SHININESS, 200.0),
    "glLight alias": lambda GL: (GL.glLight(GL.GL_LIGHT2, GL.GL_DIFFUSE, (0.5, 0.25, 0.125, 1.0)),
                                 GL.glGetLightfv(GL.GL_LIGHT2, GL.GL_DIFFUSE))[1],
    "glColor 3 numbers": lambda GL: (GL.glColor(0.1, 0.2, 0.3), GL.glGetFloatv(GL.GL_CURRENT_COLOR))[1],
    "glColor 4 numbers": lambda GL: (GL.glColor(0.4, 0.3, 0.2, 0.1), GL.glGetFloatv(GL.GL_CURRENT_COLOR))[1],
    "glColor 3 sequence": lambda GL: (GL.glColor((0.7, 0.6, 0.5)), GL.glGetFloatv(GL.GL_CURRENT_COLOR))[1],
    "glColor 4 array": lambda GL: (GL.glColor(np.array([0.9, 0.1, 0.2, 0.3])),
                                   GL.glGetFloatv(GL.GL_CURRENT_COLOR))[1],
    "glRasterPos sequence": lambda GL: (GL.glRasterPos((0.25, -0.5)),
                                        GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION))[1],
    "glRasterPos numbers": lambda GL: (GL.glRasterPos(0.25, 0.5, 0.5),
                                       GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION))[1],
    "glGetString type": lambda GL: type(GL.glGetString(GL.GL_VENDOR)).__name__,
    "glTexCoordPointerf": lambda GL: (GL.glTexCoordPointerf(np.zeros((4, 2), np.float32)),
                                      GL.glGetIntegerv(GL.GL_VERTEX_ARRAY_SIZE))[1],
    "glColorPointerui": lambda GL: (GL.glColorPointerui(np.zeros((4, 4), np.uint32)),
                                    GL.glGetIntegerv(GL.GL_COLOR_ARRAY_TYPE), GL.glGetIntegerv(GL.GL_COLOR_ARRAY_SIZE))[1:],
    "glColorPointerus": lambda GL: (GL.glColorPointerus(np.zeros((4, 3), np.uint16)),
                                    GL.glGetIntegerv(GL.GL_COLOR_ARRAY_TYPE), GL.glGetIntegerv(GL.GL_COLOR_ARRAY_SIZE))[1:],
    # PyOpenGL passes glVertexPointerb's bytes as GL_INT.
    "glVertexPointerb": lambda GL: (GL.glVertexPointerb(np.ones((4, 3), np.int8)), GL.glGetIntegerv(GL.GL_VERTEX_ARRAY_SIZE),
                                    GL.glGetIntegerv(GL.GL_VERTEX_ARRAY_TYPE)),
    "glTexCoordPointerb (no byte texture coordinates)": lambda GL: GL.glTexCoordPointerb(np.zeros((4, 2), np.int8)),
    "glTexCoordPointers": lambda GL: (GL.glTexCoordPointers(np.zeros((4, 3), np.int16)),
                                      GL.glGetIntegerv(GL.GL_TEXTURE_COORD_ARRAY_SIZE),
                                      GL.glGetIntegerv(GL.GL_TEXTURE_COORD_ARRAY_TYPE))[1:],
    "glVertexPointerd": lambda GL: (GL.glVertexPointerd(np.zeros((4, 2))), GL.glGetIntegerv(GL.GL_VERTEX_ARRAY_SIZE),
                                    GL.glGetIntegerv(GL.GL_VERTEX_ARRAY_TYPE))[1:],
}


def _same(a, b) -> bool:
    if isinstance(a, tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, (bytes, str)) or a is None:
        return a == b
    if isinstance(a, np.ndarray) and a.dtype != np.asarray(b).dtype:
        return False
    return np.allclose(np.asarray(a, np.float64), np.asarray(b, np.float64), atol=1e-7)


@pytest.mark.parametrize("name", list(STEPS))
def test_convenience_form_leaves_mesa_state(name):
    require_mesa()
    setup = [lambda GL: GL.glViewport(0, 0, 64, 64)]
    mesa = mesa_run(setup + [STEPS[name]])[-1]
    ours = softgl_run(setup + [STEPS[name]])[-1]
    assert ours.error == mesa.error, f"{name}: glGetError softgl {ours.error:#x}, Mesa {mesa.error:#x}"
    assert _same(ours.value, mesa.value), f"{name}: softgl {ours.value!r}, Mesa {mesa.value!r}"


def _vertex_forms(GL, GLU):
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor(1.0, 0.5, 0.25)
    GL.glVertex(-0.9, -0.9)
    GL.glVertex((0.9, -0.8, 0.0))
    GL.glVertex(0.0, 0.9, 0.0, 1.0)
    GL.glColor((0.2, 0.4, 0.9, 1.0))
    GL.glVertex([-0.9, 0.2])
    GL.glVertex(np.array([-0.2, 0.9, 0.0]))
    GL.glVertex((-1.8, 1.8, 0.0, 2.0))
    GL.glEnd()


def test_glvertex_forms_draw_like_mesa():
    require_mesa()
    assert_images_match(render_softgl(_vertex_forms, 48, 40), render_mesa(_vertex_forms, 48, 40),
                        "glvertex_forms")


def _read_back(GL, suffix: str):
    GL.glClearColor(0.25, 0.5, 0.75, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    return getattr(GL, f"glReadPixels{suffix}")(0, 0, 3, 2, GL.GL_RGBA)


@pytest.mark.parametrize("suffix", ["b", "d", "f", "i", "s", "ub", "ui", "us"])
def test_typed_glreadpixels_like_pyopengl(suffix):
    require_mesa()
    mesa = mesa_run([lambda GL: _read_back(GL, suffix)])[0]
    ours = softgl_run([lambda GL: _read_back(GL, suffix)])[0]
    assert ours.error == mesa.error     # GL_DOUBLE is no glReadPixels type (table 3.5)
    if mesa.error:
        return
    mesa, ours = mesa.value, ours.value
    assert type(ours) is type(mesa)
    if isinstance(mesa, bytes):
        assert ours == mesa
    else:
        assert ours.shape == mesa.shape and ours.dtype == mesa.dtype
        assert np.allclose(ours, mesa, rtol=1e-6, atol=2.0 if ours.dtype.kind in "iu" and ours.dtype.itemsize == 4 else 0)


def _version(GL) -> tuple[int, int]:
    text = GL.glGetString(GL.GL_VERSION).split()[0].split(b".")
    return int(text[0]), int(text[1])


VERSIONS = ["10", "11", "12", "13", "14", "15", "20", "21", "30", "31", "32", "33", "40", "41", "42",
            "43", "44", "45", "46"]


def test_glinit_version_queries_follow_pyopengls_rule():
    """PyOpenGL's glInitGlXYVERSION() is True iff GL_VERSION is at least X.Y (checked on Mesa);
    softgl answers by the same rule for the 2.1 it reports."""
    require_mesa()

    def answers(GL):
        return _version(GL), tuple(bool(getattr(GL, f"glInitGl{v}VERSION")()) for v in VERSIONS)

    for run in (mesa_run, softgl_run):
        version, got = run([answers])[0].value
        assert got == tuple(version >= (int(v[0]), int(v[1])) for v in VERSIONS), (run.__name__, version, got)
    assert softgl_run([answers])[0].value[0] == (2, 1)


def _call_lists(form):
    """Lists 1..6 each translate by 2^i along x: the modelview's x translation after
    glCallLists tells which lists ran, how often."""
    def step(GL):
        base = GL.glGenLists(6)
        for i in range(6):
            GL.glNewList(base + i, GL.GL_COMPILE)
            GL.glTranslatef(float(2 ** i), 0.0, 0.0)
            GL.glEndList()
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glListBase(base - 1)
        form(GL)
        return GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX)[3][0], base
    return step


CALL_LISTS_FORMS = {
    "python list": lambda GL: GL.glCallLists([1, 3, 3]),
    "bytes": lambda GL: GL.glCallLists(b"\x02\x05"),
    "numpy uint32": lambda GL: GL.glCallLists(np.array([6, 1], np.uint32)),
    "C form unsigned byte": lambda GL: GL.glCallLists(2, GL.GL_UNSIGNED_BYTE, b"\x04\x04\x01"),
    "C form int array": lambda GL: GL.glCallLists(3, GL.GL_INT, np.array([1, 2, 5], np.int32)),
}


@pytest.mark.parametrize("form", list(CALL_LISTS_FORMS))
def test_glcalllists_forms_like_pyopengl(form):
    require_mesa()
    mesa = mesa_run([_call_lists(CALL_LISTS_FORMS[form])])[0]
    ours = softgl_run([_call_lists(CALL_LISTS_FORMS[form])])[0]
    assert ours.error == mesa.error == 0
    assert ours.value[0] == mesa.value[0]


def _pointer_of(setup, pname):
    """Whether glGetPointerv gives the address of the array the setup handed to GL (0: none)."""
    def step(GL):
        array = setup(GL)
        value = GL.glGetPointerv(getattr(GL, pname))
        expected = array.ctypes.data if array is not None else 0
        return type(value).__name__, int(value) == expected
    return step


POINTERS = {
    "vertex array": (lambda GL: (a := np.arange(6, dtype=np.float32).reshape(2, 3), GL.glVertexPointerf(a))[0],
                     "GL_VERTEX_ARRAY_POINTER"),
    "colour array": (lambda GL: (a := np.arange(8, dtype=np.uint8), GL.glColorPointer(4, GL.GL_UNSIGNED_BYTE, 0, a))[0],
                     "GL_COLOR_ARRAY_POINTER"),
    "normal array": (lambda GL: (a := np.ones((2, 3)), GL.glNormalPointerd(a))[0], "GL_NORMAL_ARRAY_POINTER"),
    "unset texture coordinates": (lambda GL: None, "GL_TEXTURE_COORD_ARRAY_POINTER"),
    "unset edge flags": (lambda GL: None, "GL_EDGE_FLAG_ARRAY_POINTER"),
    "feedback buffer": (lambda GL: GL.glFeedbackBuffer(6, GL.GL_2D), "GL_FEEDBACK_BUFFER_POINTER"),
}


@pytest.mark.parametrize("case", list(POINTERS))
def test_glgetpointerv_like_pyopengl(case):
    require_mesa()
    setup, pname = POINTERS[case]
    mesa = mesa_run([_pointer_of(setup, pname)])[0]
    ours = softgl_run([_pointer_of(setup, pname)])[0]
    assert ours.error == mesa.error == 0
    assert mesa.value[1] and ours.value == mesa.value


def _lit_with_convenience_forms(GL, GLU):
    """The issue's lighting program: glMaterial / glLight / glColor in PyOpenGL's short forms."""
    from tests.conformance.scenes import camera, draw_sphere

    camera(GL, GLU, 80, 60)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glLight(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    GL.glLight(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterial(GL.GL_FRONT, GL.GL_AMBIENT, (0.1, 0.05, 0.05, 1.0))
    GL.glMaterial(GL.GL_FRONT, GL.GL_DIFFUSE, [0.8, 0.3, 0.2, 1.0])
    GL.glMaterial(GL.GL_FRONT, GL.GL_SPECULAR, np.array([0.6, 0.6, 0.6, 1.0]))
    GL.glMaterial(GL.GL_FRONT, GL.GL_SHININESS, 24.0)
    draw_sphere(GL, 1.1, 18, 12)


def test_lighting_program_with_glmaterial_renders_like_mesa():
    require_mesa()
    assert_images_match(render_softgl(_lit_with_convenience_forms, 80, 60),
                        render_mesa(_lit_with_convenience_forms, 80, 60), "glmaterial_program")
