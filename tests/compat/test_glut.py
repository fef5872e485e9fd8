"""softgl.GLUT: PyOpenGL's OpenGL.GLUT names/values/signatures, freeglut's behaviour
(checked against real freeglut 3 under Xvfb where it matters), the headless main loop.
"""
from __future__ import annotations

import inspect
import os
import shutil
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from conformance._requires import unavailable
from conformance.softgl_side import require_softgl

import softgl.GLUT as G
from softgl.glut import session as glut_session


@pytest.fixture(autouse=True)
def fresh_glut(tmp_path, monkeypatch):
    """Every test starts with GLUT uninitialised, headless, frames going to tmp_path/frames."""
    monkeypatch.setenv("SOFTGL_OUT", str(tmp_path / "frames"))
    monkeypatch.setenv("SOFTGL_HEADLESS", "1")  # headless even where a display is available
    monkeypatch.delenv("SOFTGL_FRAMES", raising=False)
    monkeypatch.delenv("SOFTGL_CLOCK", raising=False)
    monkeypatch.delenv("SOFTGL_FRAME_MS", raising=False)
    glut_session.reset()
    yield
    glut_session.reset()


def _pyopengl_glut() -> dict:
    ns: dict = {}
    exec("from OpenGL.GLUT import *", ns)
    return ns


def _window(w=64, h=48, mode=None):
    require_softgl()
    G.glutInit()
    G.glutInitDisplayMode(G.GLUT_DOUBLE | G.GLUT_RGB | G.GLUT_DEPTH if mode is None else mode)
    G.glutInitWindowSize(w, h)
    return G.glutCreateWindow(b"test")


# --------------------------------------------------------------------------- PyOpenGL parity


def test_star_import_names_match_pyopengl():
    ours: dict = {}
    exec("from softgl.GLUT import *", ours)
    theirs = _pyopengl_glut()
    pick = lambda ns: {n for n in ns if n.startswith(("glut", "GLUT"))}  # noqa: E731
    # 'GLUT' is PyOpenGL's ctypes handle on libglut.so: no meaning without the C library
    assert pick(theirs) - pick(ours) == {"GLUT"}
    assert pick(ours) - pick(theirs) == set()


def test_constant_values_match_pyopengl():
    theirs = _pyopengl_glut()
    checked = 0
    for name, value in theirs.items():
        if name.startswith("GLUT_") and isinstance(value, int) and not isinstance(value, bool):
            assert getattr(G, name) == int(value), name
            checked += 1
    assert checked == 201


def test_signatures_match_pyopengl():
    import OpenGL.GLUT as P

    for name in G.__all__:
        ours = getattr(G, name)
        theirs = getattr(P, name, None)
        names = getattr(theirs, "argNames", None)
        if not inspect.isfunction(ours) or name in G._NOT_IMPLEMENTED or names is None:
            continue
        params = list(inspect.signature(ours).parameters)
        if params == ["args"]:  # generated shape wrappers check their own arity
            continue
        assert params == list(names), name


def test_not_implemented_stubs_raise():
    with pytest.raises(NotImplementedError, match=r"^softgl: glutEstablishOverlay is not implemented$"):
        G.glutEstablishOverlay()


# --------------------------------------------------------------------------- init and windows (freeglut 3 under Xvfb)


def test_glutInit_returns_args_as_pyopengl():
    assert G.glutInit() == [b"foo"]
    # a second call hands its arguments back untouched
    assert G.glutInit(["x"]) == (["x"],)


def test_glutInit_removes_freeglut_options_and_applies_geometry():
    argv = ["prog", "-foo", "-geometry", "200x100+5+6", "bar", "-iconic", "-display", ":9"]
    assert G.glutInit(argv) == [b"prog", b"-foo", b"bar"]
    assert [G.glutGet(q) for q in (G.GLUT_INIT_WINDOW_X, G.GLUT_INIT_WINDOW_Y, G.GLUT_INIT_WINDOW_WIDTH, G.GLUT_INIT_WINDOW_HEIGHT)] == [5, 6, 200, 100]


def test_glutInit_raw_count_form():
    with pytest.raises(ValueError):
        G.glutInit(3, "a", "b")
    glut_session.reset()
    assert G.glutInit(2, "a", b"b") == [b"a", b"b"]


def test_defaults_before_any_window():
    G.glutInit()
    # values read from freeglut 3 under Xvfb
    assert G.glutGet(G.GLUT_INIT_WINDOW_WIDTH) == 300 and G.glutGet(G.GLUT_INIT_WINDOW_HEIGHT) == 300
    assert G.glutGet(G.GLUT_INIT_WINDOW_X) == -1 and G.glutGet(G.GLUT_INIT_WINDOW_Y) == -1
    assert G.glutGet(G.GLUT_INIT_DISPLAY_MODE) == 16  # GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH
    assert G.glutGet(G.GLUT_INIT_STATE) == 1
    assert G.glutGet(G.GLUT_ELAPSED_TIME) == 0
    assert G.glutGetWindow() == 0
    assert G.glutGet(G.GLUT_WINDOW_WIDTH) == 0 and G.glutGet(G.GLUT_WINDOW_DOUBLEBUFFER) == 0
    assert G.glutGet(G.GLUT_DISPLAY_MODE_POSSIBLE) == 1
    assert G.glutGet(12345) == -1


def test_create_window_default_size_and_queries():
    require_softgl()
    import softgl.GL as GL

    G.glutInit()
    G.glutInitDisplayMode(G.GLUT_DOUBLE | G.GLUT_RGBA | G.GLUT_DEPTH)
    assert G.glutCreateWindow("t") == 1
    assert G.glutGetWindow() == 1
    assert (G.glutGet(G.GLUT_WINDOW_WIDTH), G.glutGet(G.GLUT_WINDOW_HEIGHT)) == (300, 300)
    assert G.glutGet(G.GLUT_WINDOW_DOUBLEBUFFER) == 1
    assert G.glutGet(G.GLUT_WINDOW_RGBA) == 1 and G.glutGet(G.GLUT_WINDOW_RED_SIZE) == 8
    assert G.glutGet(G.GLUT_WINDOW_ALPHA_SIZE) == 0  # no GLUT_ALPHA requested
    assert G.glutGet(G.GLUT_WINDOW_CURSOR) == G.GLUT_CURSOR_INHERIT
    win = G._state.windows[1]
    assert (win.ctx.width, win.ctx.height) == (300, 300)
    # the new context is current: GL sees its default viewport
    assert list(np.asarray(GL.glGetIntegerv(GL.GL_VIEWPORT)).ravel()) == [0, 0, 300, 300]
    assert G.glutCreateWindow(b"t2") == 2 and G.glutGetWindow() == 2
    G.glutSetWindow(1)
    assert G.glutGetWindow() == 1
    G.glutDestroyWindow(2)
    assert G.glutGetWindow() == 0  # as PyOpenGL's glutDestroyWindow wrapper leaves it
    assert G.glutCreateWindow(b"t3") == 3  # ids are never reused


def test_fatal_errors_as_freeglut():
    with pytest.raises(G.GLUTError, match="without first calling 'glutInit'"):
        G.glutCreateWindow(b"x")
    G.glutInit()
    with pytest.raises(G.GLUTError, match="no current window"):
        G.glutPostRedisplay()
    with pytest.raises(G.GLUTError, match="no windows"):
        G.glutMainLoop()


# --------------------------------------------------------------------------- main loop


def test_callback_order_reshape_visibility_timers_display_idle():
    _window(64, 48)
    log = []
    G.glutDisplayFunc(lambda: (log.append("display"), G.glutSwapBuffers()))
    G.glutReshapeFunc(lambda w, h: log.append(("reshape", w, h)))
    G.glutVisibilityFunc(lambda s: log.append(("visibility", s)))

    def timer(v):
        log.append(("timer", v))
        if v == 3:
            G.glutLeaveMainLoop()

    def idle():
        log.append("idle")
        G.glutPostRedisplay()
        G.glutIdleFunc(None)

    G.glutTimerFunc(50, timer, 3)
    G.glutTimerFunc(0, timer, 1)
    G.glutTimerFunc(0, timer, 2)
    G.glutIdleFunc(idle)
    glut_session.current().frame_limit = 10
    G.glutMainLoop()
    # the order freeglut 3 produces for this program under Xvfb (see test_order_matches_freeglut)
    assert log == [("reshape", 64, 48), ("visibility", G.GLUT_VISIBLE), ("timer", 1), ("timer", 2), "display", "idle", "display", ("timer", 3)]


def test_default_reshape_sets_viewport():
    _window(40, 30)
    import softgl.GL as GL

    GL.glViewport(1, 2, 3, 4)
    G.glutDisplayFunc(lambda: G.glutSwapBuffers())
    G.glutMainLoop()
    assert list(np.asarray(GL.glGetIntegerv(GL.GL_VIEWPORT)).ravel()) == [0, 0, 40, 30]


def _colour_frames(n_frames, mode):
    """Run a program whose frame k is cleared to grey level 10*k; return the frame files."""
    _window(8, 6, mode)
    import softgl.GL as GL

    count = [0]

    def display():
        count[0] += 1
        GL.glClearColor(count[0] * 10 / 255.0, 0.0, 0.0, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        if mode & G.GLUT_DOUBLE:
            G.glutSwapBuffers()
        else:
            GL.glFlush()

    G.glutDisplayFunc(display)
    G.glutIdleFunc(G.glutPostRedisplay)
    glut_session.current().frame_limit = n_frames
    G.glutMainLoop()
    return count[0], glut_session.current().frames


@pytest.mark.parametrize("mode", [G.GLUT_DOUBLE | G.GLUT_RGB, G.GLUT_SINGLE | G.GLUT_RGB])
def test_frames_are_counted_named_and_saved(mode, tmp_path):
    from PIL import Image

    displays, frames = _colour_frames(3, mode)
    assert displays == 3
    out = tmp_path / "frames"
    assert sorted(p.name for p in out.iterdir()) == ["frame_0001.png", "frame_0002.png", "frame_0003.png"]
    assert frames == [out / "frame_0001.png", out / "frame_0002.png", out / "frame_0003.png"]
    for k, path in enumerate(frames, start=1):
        img = np.asarray(Image.open(path).convert("RGB"))
        assert img.shape == (6, 8, 3)
        assert (img[..., 0] == 10 * k).all() and (img[..., 1:] == 0).all()


def test_single_buffered_swap_presents_once():
    _window(8, 6, G.GLUT_SINGLE | G.GLUT_RGB)
    G.glutDisplayFunc(G.glutSwapBuffers)  # glFlush inside: one frame, not two
    G.glutIdleFunc(G.glutPostRedisplay)
    glut_session.current().frame_limit = 2
    G.glutMainLoop()
    assert [p.name for p in glut_session.current().frames] == ["frame_0001.png", "frame_0002.png"]


def test_stops_when_nothing_is_pending():
    _window()
    calls = []
    G.glutDisplayFunc(lambda: (calls.append(1), G.glutSwapBuffers()))
    glut_session.current().frame_limit = 5
    t0 = time.monotonic()
    G.glutMainLoop()
    assert calls == [1] and len(glut_session.current().frames) == 1
    assert time.monotonic() - t0 < 5


def test_system_exit_leaves_the_loop_cleanly():
    _window()

    def display():
        G.glutSwapBuffers()
        sys.exit(0)

    G.glutDisplayFunc(display)
    G.glutIdleFunc(G.glutPostRedisplay)
    glut_session.current().frame_limit = 5
    G.glutMainLoop()  # returns, does not raise
    assert len(glut_session.current().frames) == 1
    G.glutDisplayFunc(G.glutSwapBuffers)
    G.glutIdleFunc(None)
    G.glutPostRedisplay()
    G.glutMainLoop()  # the loop was left: a new one runs (not "called from inside a GLUT callback")


def test_nonzero_system_exit_in_a_callback_ends_the_program_with_its_status():
    # freeglut's callbacks run in the process: exit(3) there is the process's status 3
    _window()
    after = []

    def display():
        G.glutSwapBuffers()
        sys.exit(3)

    G.glutDisplayFunc(display)
    G.glutIdleFunc(lambda: after.append(1))
    with pytest.raises(SystemExit) as info:
        G.glutMainLoop()
    assert info.value.code == 3 and after == []
    G.glutPostRedisplay()
    G.glutDisplayFunc(G.glutSwapBuffers)
    G.glutIdleFunc(None)
    G.glutMainLoop()  # the loop state was cleaned up


def test_keyboard_event_delivered_with_bytes_key():
    wid = _window()
    keys = []
    G.glutDisplayFunc(G.glutSwapBuffers)
    G.glutKeyboardFunc(lambda k, x, y: (keys.append((k, x, y)), G.glutLeaveMainLoop()))
    G.glutIdleFunc(lambda: None)
    glut_session.current().frame_limit = 100
    glut_session.current().queue_event(wid, "Keyboard", b"q", 3, 4)
    G.glutMainLoop()
    assert keys == [(b"q", 3, 4)]


def test_exceptions_propagate_and_reset_the_loop():
    _window()

    def display():
        raise ZeroDivisionError("boom")

    G.glutDisplayFunc(display)
    with pytest.raises(ZeroDivisionError):
        G.glutMainLoop()
    G.glutDisplayFunc(G.glutSwapBuffers)
    G.glutPostRedisplay()
    G.glutMainLoop()  # left: not "called from inside a GLUT callback"
    assert len(glut_session.current().frames) == 1


def test_idle_that_never_presents_is_bounded(monkeypatch):
    _window()
    monkeypatch.setattr(G, "_MAX_ITERATIONS_WITHOUT_FRAME", 500)
    n = [0]
    G.glutDisplayFunc(G.glutSwapBuffers)

    def idle():
        n[0] += 1

    G.glutIdleFunc(idle)
    glut_session.current().frame_limit = 2
    G.glutMainLoop()
    assert n[0] == 1 + 500  # once in the iteration that presented frame 1, then 500 presenting nothing


def test_timers_fire_in_time_order_with_values_virtual_clock():
    _window()
    fired = []
    G.glutDisplayFunc(G.glutSwapBuffers)
    for ms, v in [(300, 30), (100, 10), (200, 20), (100, 11), (1000, 99)]:
        G.glutTimerFunc(ms, lambda v: fired.append((v, G.glutGet(G.GLUT_ELAPSED_TIME))), v)
    glut_session.current().frame_limit = 100  # only one frame is ever posted: the loop ends when the timers run out
    t0 = time.monotonic()
    G.glutMainLoop()
    # ties keep registration order; the virtual clock jumps to each due time without sleeping
    assert fired == [(10, 100), (11, 100), (20, 200), (30, 300), (99, 1000)]
    assert time.monotonic() - t0 < 0.5


def test_elapsed_time_monotonic_and_frame_paced_virtual():
    _window()
    stamps = []

    def display():
        stamps.append(G.glutGet(G.GLUT_ELAPSED_TIME))
        G.glutSwapBuffers()

    G.glutDisplayFunc(display)
    G.glutIdleFunc(G.glutPostRedisplay)
    glut_session.current().frame_limit = 4
    G.glutMainLoop()
    # SOFTGL_FRAME_MS defaults to 1000/60 ms per presented frame
    assert stamps == [0, 16, 33, 50]


def test_elapsed_time_monotonic_real_clock(monkeypatch):
    monkeypatch.setenv("SOFTGL_CLOCK", "real")
    _window()
    stamps = []
    G.glutDisplayFunc(G.glutSwapBuffers)

    def timer(v):
        stamps.append((v, G.glutGet(G.GLUT_ELAPSED_TIME), time.monotonic()))
        if v < 3:
            G.glutTimerFunc(20, timer, v + 1)

    glut_session.current().frame_limit = 100
    t0 = time.monotonic()
    G.glutTimerFunc(20, timer, 1)
    G.glutMainLoop()
    assert [v for v, _, _ in stamps] == [1, 2, 3]
    ms = [t for _, t, _ in stamps]
    assert ms == sorted(ms) and ms[0] >= 20 and ms[2] >= 60
    assert stamps[2][2] - t0 >= 0.06  # the real clock really waits


def test_shapes_delegate_to_glut_shapes(monkeypatch):
    from softgl.geometry import glut_shapes

    import softgl.GL as GL

    seen = []
    monkeypatch.setattr(glut_shapes, "solid_teapot", lambda gl, size: seen.append(("teapot", gl, size)))
    monkeypatch.setattr(glut_shapes, "wire_torus", lambda gl, *a: seen.append(("torus", gl, a)))
    G.glutSolidTeapot(1.5)
    G.glutWireTorus(0.5, 1.0, 8, 16)
    assert seen == [("teapot", GL, 1.5), ("torus", GL, (0.5, 1.0, 8, 16))]
    with pytest.raises(TypeError):
        G.glutSolidSphere(1.0)


# --------------------------------------------------------------------------- vs real freeglut

_ORDER_PROGRAM = textwrap.dedent(
    """
    import sys
    from {pkg}.GLUT import *
    log = []
    glutInit(["prog"])
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(64, 48)
    glutCreateWindow(b"order")
    def display():
        log.append("display")
        glutSwapBuffers()
    def reshape(w, h):
        log.append("reshape %d %d" % (w, h))
    def visibility(s):
        log.append("visibility %d" % s)
    def timer(v):
        log.append("timer %d" % v)
        if v == 3:
            glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)
            glutLeaveMainLoop()
    def idle():
        log.append("idle")
        glutPostRedisplay()
        glutIdleFunc(None)
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutVisibilityFunc(visibility)
    glutTimerFunc(50, timer, 3)
    glutTimerFunc(0, timer, 1)
    glutTimerFunc(0, timer, 2)
    glutIdleFunc(idle)
    glutMainLoop()
    print("LOG", "|".join(log))
    """
)


def test_order_matches_freeglut():
    """The same program on PyOpenGL + freeglut (under Xvfb) and on softgl logs the same callbacks."""
    require_softgl()
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        unavailable("xvfb-run is not installed")
    env = dict(os.environ)
    env.pop("PYOPENGL_PLATFORM", None)  # freeglut needs GLX
    proc = subprocess.run(
        [xvfb, "-a", sys.executable, "-c", _ORDER_PROGRAM.format(pkg="OpenGL")],
        capture_output=True, text=True, timeout=60, env=env,
    )
    lines = [l for l in proc.stdout.splitlines() if l.startswith("LOG ")]
    if proc.returncode != 0 or not lines:
        unavailable(f"freeglut under Xvfb did not run: {proc.stderr.strip()[-300:]}")
    freeglut_log = lines[0][4:].split("|")

    import contextlib
    import io

    glut_session.current().frame_limit = 10
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        exec(_ORDER_PROGRAM.format(pkg="softgl"), {"__name__": "order_program"})
    softgl_log = [l for l in buf.getvalue().splitlines() if l.startswith("LOG ")][0][4:].split("|")
    assert softgl_log == freeglut_log


def test_main_loop_event_numbers_frames_on_and_ends_the_program():
    _window()
    G.glutDisplayFunc(G.glutSwapBuffers)
    G.glutIdleFunc(G.glutPostRedisplay)
    glut_session.current().frame_limit = 3
    calls = 0
    with pytest.raises(SystemExit) as exc:
        for calls in range(1, 100):  # the program's own endless loop
            G.glutMainLoopEvent()
    assert exc.value.code == 0 and calls == 3
    assert [p.name for p in glut_session.current().frames] == ["frame_0001.png", "frame_0002.png", "frame_0003.png"]
