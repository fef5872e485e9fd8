"""softgl.GLUT on screen: the Tk window behind glutMainLoop delivers input as freeglut 3.

The expected callback logs were recorded from PyOpenGL + freeglut 3 under Xvfb with
the same xdotool input; ``test_input_callbacks_on_screen[OpenGL]`` re-checks them
against real freeglut wherever it runs.
"""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

from softgl.glut import window as W

import softgl.GLUT as G
from softgl.glut import session as glut_session

# --------------------------------------------------------------------------- translation (no display needed)


@pytest.mark.parametrize(
    "char, keysym, keysym_num, state, release, expected",
    [
        ("a", "a", 0x61, 0, False, ("Keyboard", b"a")),
        ("A", "A", 0x41, 0x1, False, ("Keyboard", b"A")),
        ("\x01", "a", 0x61, 0x4, False, ("Keyboard", b"\x01")),      # Ctrl+a
        ("a", "a", 0x61, 0x8, False, ("Keyboard", b"a")),            # Alt+a: the plain letter
        ("\x1b", "Escape", 0xFF1B, 0, False, ("Keyboard", b"\x1b")),
        ("\x7f", "Delete", 0xFFFF, 0, False, ("Keyboard", b"\x7f")),  # a keyboard key, not GLUT_KEY_DELETE
        ("", "F1", 0xFFBE, 0, False, ("Special", G.GLUT_KEY_F1)),
        ("", "F12", 0xFFC9, 0, False, ("Special", G.GLUT_KEY_F12)),
        ("", "Left", 0xFF51, 0, False, ("Special", G.GLUT_KEY_LEFT)),
        ("", "KP_Home", 0xFF95, 0, False, ("Special", G.GLUT_KEY_HOME)),
        ("", "Shift_L", 0xFFE1, 0, False, ("Special", 0x70)),          # freeglut 3's GLUT_KEY_SHIFT_L
        ("", "Control_L", 0xFFE3, 0, False, ("Special", 0x72)),
        ("", "Alt_L", 0xFFE9, 0, False, ("Special", 0x74)),
        ("", "Super_L", 0xFFEB, 0, False, None),
        # releases: Tk gives no text, the character is the one the release's state yields
        ("", "a", 0x61, 0, True, ("KeyboardUp", b"a")),
        ("", "a", 0x61, 0x4, True, ("KeyboardUp", b"\x01")),
        ("", "equal", 0x3D, 0, True, ("KeyboardUp", b"=")),           # '+' released after Shift
        ("", "Escape", 0xFF1B, 0, True, ("KeyboardUp", b"\x1b")),
        ("", "Shift_L", 0xFFE1, 0x1, True, ("SpecialUp", 0x70)),
    ],
)
def test_translate_key(char, keysym, keysym_num, state, release, expected):
    assert W.translate_key(char, keysym, keysym_num, state, release) == expected


def test_translate_modifiers_and_buttons():
    # X11 state bits: ShiftMask 1, LockMask 2, ControlMask 4, Mod1Mask 8, Button1Mask 0x100
    assert W.translate_modifiers(0x1) == G.GLUT_ACTIVE_SHIFT
    assert W.translate_modifiers(0x4 | 0x2) == G.GLUT_ACTIVE_CTRL  # Caps Lock is no GLUT modifier
    assert W.translate_modifiers(0x8 | 0x1 | 0x100) == G.GLUT_ACTIVE_ALT | G.GLUT_ACTIVE_SHIFT
    assert [W.translate_button(b) for b in (1, 2, 3, 4, 5)] == [
        G.GLUT_LEFT_BUTTON, G.GLUT_MIDDLE_BUTTON, G.GLUT_RIGHT_BUTTON, 3, 4]


def test_no_window_without_display_or_with_softgl_headless(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("SOFTGL_HEADLESS", raising=False)
    assert not W.display_available()
    # SOFTGL_HEADLESS=1 on a display: the session glutInit makes from the environment is headless
    assert glut_session.Session.from_environ({"DISPLAY": ":0", "SOFTGL_HEADLESS": "1"}).headless
    assert not glut_session.Session.from_environ({"DISPLAY": ":0"}).headless


def test_get_modifiers_inside_and_outside_input_callbacks(tmp_path, monkeypatch, capsys):
    """freeglut: the modifiers of the event being delivered; outside one a warning and 0."""
    from conformance.softgl_side import require_softgl

    require_softgl()
    monkeypatch.setenv("SOFTGL_HEADLESS", "1")
    monkeypatch.setenv("SOFTGL_OUT", "")
    glut_session.reset()
    try:
        G.glutInit(["prog"])
        wid = G.glutCreateWindow(b"m")
        seen = []
        G.glutDisplayFunc(G.glutSwapBuffers)
        G.glutKeyboardFunc(lambda k, x, y: seen.append((k, G.glutGetModifiers())))
        G.glutMouseFunc(lambda b, s, x, y: (seen.append((b, s, G.glutGetModifiers())), G.glutLeaveMainLoop()))
        G.glutIdleFunc(lambda: None)
        glut_session.current().frame_limit = 100
        glut_session.current().queue_event(wid, "Keyboard", b"A", 1, 2, modifiers=G.GLUT_ACTIVE_SHIFT)
        glut_session.current().queue_event(wid, "Mouse", G.GLUT_LEFT_BUTTON, G.GLUT_DOWN, 1, 2, modifiers=G.GLUT_ACTIVE_CTRL | G.GLUT_ACTIVE_ALT)
        G.glutMainLoop()
        assert seen == [(b"A", 1), (0, 0, 6)]
        capsys.readouterr()
        assert G.glutGetModifiers() == 0
        assert capsys.readouterr().err == "freeglut (prog): glutGetModifiers() called outside an input callback\n"
    finally:
        glut_session.reset()


# --------------------------------------------------------------------------- on screen (Xvfb + xdotool)

_PROBE = textwrap.dedent(
    """
    import sys
    if sys.argv[1] == "OpenGL":
        from OpenGL.GL import *
        from OpenGL.GLUT import *
    else:
        from softgl.GL import *
        from softgl.GLUT import *

    def log(*args):
        print(*args, flush=True)

    glutInit(["probe"])
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
    glutInitWindowSize(200, 150)
    glutInitWindowPosition(0, 0)
    glutCreateWindow(b"glutprobe")
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    shown = []

    def display():
        glClearColor(0.0, 0.5, 1.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
        if not shown:
            shown.append(1)
            log("ready")

    def keyboard(k, x, y):
        log("key", repr(k), x, y, glutGetModifiers())
        if k == b"q":
            glutLeaveMainLoop()

    glutDisplayFunc(display)
    glutReshapeFunc(lambda w, h: (log("reshape", w, h), glViewport(0, 0, w, h)))
    glutKeyboardFunc(keyboard)
    glutKeyboardUpFunc(lambda k, x, y: log("keyup", repr(k), x, y, glutGetModifiers()))
    glutSpecialFunc(lambda k, x, y: log("special", k, x, y, glutGetModifiers()))
    glutSpecialUpFunc(lambda k, x, y: log("specialup", k, x, y, glutGetModifiers()))
    glutMouseFunc(lambda b, s, x, y: log("mouse", b, s, x, y, glutGetModifiers()))
    glutMotionFunc(lambda x, y: log("motion", x, y))
    glutPassiveMotionFunc(lambda x, y: log("passive", x, y))
    glutMainLoop()
    log("done")
    """
)

# xdotool input, after the window showed its first frame (pointer moved into it first)
_INPUT = [
    ["mousemove", "10", "20"], ["key", "a"], ["key", "shift+a"], ["key", "ctrl+a"], ["key", "Escape"],
    ["key", "F1"], ["key", "Left"], ["key", "Delete"],
    ["mousemove", "30", "40"], ["click", "1"], ["keydown", "shift"], ["click", "3"], ["keyup", "shift"],
    ["mousedown", "1"], ["mousemove", "50", "60"], ["mouseup", "1"], ["click", "4"], ["click", "2"],
]

# recorded from PyOpenGL 3.1.10 + freeglut 3.4 under Xvfb (no window manager) with _INPUT
_FREEGLUT_LOG = [
    "reshape 200 150",
    "ready",
    "passive 10 20",
    "key b'a' 10 20 0", "keyup b'a' 10 20 0",
    "special 112 10 20 0", "key b'A' 10 20 1", "specialup 112 10 20 1", "keyup b'a' 10 20 0",
    "special 114 10 20 0", "key b'\\x01' 10 20 2", "specialup 114 10 20 2", "keyup b'a' 10 20 0",
    "key b'\\x1b' 10 20 0", "keyup b'\\x1b' 10 20 0",
    "special 1 10 20 0", "specialup 1 10 20 0",
    "special 100 10 20 0", "specialup 100 10 20 0",
    "key b'\\x7f' 10 20 0", "keyup b'\\x7f' 10 20 0",
    "passive 30 40",
    "mouse 0 0 30 40 0", "mouse 0 1 30 40 0",
    "special 112 30 40 0", "mouse 2 0 30 40 1", "mouse 2 1 30 40 1", "specialup 112 30 40 1",
    "mouse 0 0 30 40 0", "motion 50 60", "mouse 0 1 50 60 0",
    "mouse 3 0 50 60 0", "mouse 3 1 50 60 0",
    "mouse 1 0 50 60 0", "mouse 1 1 50 60 0",
    "reshape 300 200",
    "key b'q' 50 60 0",
]


@pytest.fixture
def xsession():
    from viewer.xsession import XSession, require_x_tools

    require_x_tools()
    session = XSession()
    try:
        yield session
    finally:
        session.close()


def _probe_log(xsession, pkg: str) -> list[str]:
    path = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"softgl_glutprobe_{os.getpid()}.py")
    with open(path, "w") as f:
        f.write(_PROBE)
    try:
        prog = xsession.start([sys.executable, path, pkg])
        prog.wait_line(lambda line: line == "ready", timeout=60)
        window = xsession.wait_window("^glutprobe$")
        for step in _INPUT:
            xsession.xdotool(*step)
            xsession.xdotool("sleep", "0.05")
        xsession.xdotool("windowsize", window, "300", "200")
        prog.wait_line(lambda line: line.startswith("reshape 300"), timeout=30)
        xsession.xdotool("key", "q")
        assert prog.wait_exit(timeout=30) == 0, prog.proc.stderr.read() if prog.proc.stderr else ""
        return [line for line in prog.seen if line != "done"]
    finally:
        os.unlink(path)


@pytest.mark.parametrize("pkg", ["softgl", "OpenGL"])
def test_input_callbacks_on_screen(xsession, pkg):
    """A GLUT program in a real window gets xdotool's keys, clicks, drags, wheel and a resize
    with freeglut's arguments: bytes keys, GLUT_KEY_* specials, window-pixel coordinates
    from the top-left corner, GLUT_DOWN/GLUT_UP, glutGetModifiers."""
    if pkg == "OpenGL":
        from conformance._requires import unavailable

        try:
            import OpenGL.GLUT  # noqa: F401
        except Exception as exc:  # pragma: no cover
            unavailable(f"PyOpenGL's GLUT is unavailable: {exc}")
    got = _probe_log(xsession, pkg)
    assert got == _FREEGLUT_LOG


def test_window_shows_the_frame_and_resizes_the_framebuffer(xsession, tmp_path):
    """The window's pixels are the softgl framebuffer's; a resize (by the window system or
    glutReshapeWindow) gives a new framebuffer of the window's size, reshape, then a display
    drawn at the new size."""
    program = tmp_path / "frame.py"
    program.write_text(textwrap.dedent(
        """
        from softgl.GL import *
        from softgl.GLUT import *
        glutInit(["frame"])
        glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
        glutInitWindowSize(64, 32)
        glutInitWindowPosition(0, 0)
        glutCreateWindow(b"frameprobe")
        def display():
            w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
            glClearColor(1.0, 0.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            glOrtho(0, w, 0, h, -1, 1)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glColor3f(0.0, 1.0, 0.0)           # bottom-left quarter: GL's origin is bottom-left
            glBegin(GL_QUADS)
            glVertex2f(0, 0); glVertex2f(w // 2, 0); glVertex2f(w // 2, h // 2); glVertex2f(0, h // 2)
            glEnd()
            glFlush()                          # single-buffered: glFlush presents
            print("shown", w, h, flush=True)
        glutDisplayFunc(display)
        glutReshapeFunc(lambda w, h: glViewport(0, 0, w, h))
        def keyboard(k, x, y):
            if k == b"r":
                glutReshapeWindow(40, 20)
            elif k == b"w":
                glutWarpPointer(7, 9)
            else:
                glutLeaveMainLoop()
        glutKeyboardFunc(keyboard)
        glutPassiveMotionFunc(lambda x, y: print("passive", x, y, flush=True))
        print("screen", glutGet(GLUT_SCREEN_WIDTH), glutGet(GLUT_SCREEN_HEIGHT), flush=True)
        glutMainLoop()
        """
    ))
    prog = xsession.start([sys.executable, str(program)])
    prog.wait_line(lambda line: line == "shown 64 32", timeout=60)
    window = xsession.wait_window("^frameprobe$")
    import numpy as np

    def expect(w, h):
        want = np.zeros((h, w, 3), np.uint8)
        want[..., 0] = 255
        want[h - h // 2:, : w // 2] = (0, 255, 0)  # window rows go top-down
        import time

        deadline = time.monotonic() + 10
        while True:
            shot = xsession.screenshot((0, 0, w, h))
            if np.array_equal(shot, want) or time.monotonic() > deadline:
                break
            time.sleep(0.1)
        assert np.array_equal(shot, want)

    expect(64, 32)
    xsession.xdotool("windowsize", window, "90", "50")
    prog.wait_line(lambda line: line == "shown 90 50", timeout=30)
    expect(90, 50)
    xsession.xdotool("mousemove", "5", "5")
    xsession.xdotool("key", "r")  # glutReshapeWindow(40, 20) resizes the real window
    prog.wait_line(lambda line: line == "shown 40 20", timeout=30)
    expect(40, 20)
    geometry = xsession.xdotool("getwindowgeometry", window)
    assert "Geometry: 40x20" in geometry and "Position: 0,0" in geometry, geometry
    xsession.xdotool("key", "w")  # glutWarpPointer(7, 9): the pointer moves, passive motion reports it
    assert prog.wait_line(lambda line: line == "passive 7 9", timeout=30)
    assert "screen 1024 768" in prog.seen  # glutGet(GLUT_SCREEN_WIDTH/HEIGHT): the X screen's size
    xsession.xdotool("key", "x")
    assert prog.wait_exit(timeout=30) == 0


_CLOCK_PROGRAM = textwrap.dedent(
    """
    import sys, time
    from softgl.GL import *
    from softgl.GLUT import *
    glutInit(["clock"])
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
    glutInitWindowSize(32, 32)
    glutInitWindowPosition(0, 0)
    glutCreateWindow(b"clockprobe")
    glutDisplayFunc(glutSwapBuffers)
    state = {"idle": 0, "t0": time.monotonic(), "done": False}
    def idle():
        state["idle"] += 1
    def timer(value):
        print("timer", value, glutGet(GLUT_ELAPSED_TIME) >= 200, time.monotonic() - state["t0"] >= 0.2,
              state["idle"] > 0, flush=True)
        if sys.argv[1] == "loop":
            glutLeaveMainLoop()
        state["done"] = True
    glutIdleFunc(idle)
    glutTimerFunc(200, timer, 7)
    if sys.argv[1] == "loop":
        glutMainLoop()
    else:
        for _ in range(100000):   # the program's own loop
            glutMainLoopEvent()
            if state["done"]:
                break
    print("windowed", glutGet(GLUT_WINDOW_WIDTH), flush=True)
    """
)


@pytest.mark.parametrize("how", ["loop", "events"])
def test_timers_and_idle_on_screen_use_the_wall_clock(xsession, tmp_path, how):
    program = tmp_path / "clock.py"
    program.write_text(_CLOCK_PROGRAM)
    prog = xsession.start([sys.executable, str(program), how])
    assert prog.wait_line(lambda line: line.startswith("timer"), timeout=60) == "timer 7 True True True"
    assert prog.wait_exit(timeout=30) == 0
    assert prog.seen[-1] == "windowed 32"


@pytest.mark.parametrize("display", ["session", ":9999"])
def test_headless_when_asked_or_when_the_display_does_not_answer(xsession, tmp_path, display):
    """SOFTGL_HEADLESS=1 on a live display, or a DISPLAY nobody answers: frames go to files as before."""
    program = tmp_path / "frames.py"
    program.write_text(textwrap.dedent(
        """
        from softgl.GL import *
        from softgl.GLUT import *
        glutInit(["frames"])
        glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
        glutInitWindowSize(16, 8)
        glutCreateWindow(b"headlessprobe")
        glutDisplayFunc(glutSwapBuffers)
        glutIdleFunc(glutPostRedisplay)
        glutMainLoop()
        print("returned", flush=True)
        """
    ))
    out = tmp_path / "frames"
    env = {"SOFTGL_OUT": str(out), "SOFTGL_FRAMES": "2"}
    if display == "session":
        env["SOFTGL_HEADLESS"] = "1"
    else:
        env["DISPLAY"] = display
    prog = xsession.start([sys.executable, str(program)], env=env)
    assert prog.wait_exit(timeout=60) == 0
    assert prog.seen == ["returned"]
    assert sorted(p.name for p in out.iterdir()) == ["frame_0001.png", "frame_0002.png"]
    assert subprocess.run(["xdotool", "search", "--name", "headlessprobe"], env=xsession.env,
                          capture_output=True, text=True, timeout=20).stdout == ""


@pytest.mark.parametrize("action, windows_left", [
    (G.GLUT_ACTION_GLUTMAINLOOP_RETURNS, [1, 2]), (G.GLUT_ACTION_EXIT, [1, 2]),
    (G.GLUT_ACTION_CONTINUE_EXECUTION, [2]),
])
def test_window_close_request_as_freeglut(monkeypatch, action, windows_left):
    """WM_DELETE_WINDOW (what the Tk window queues as "_close"): the close callback, then
    GLUT_ACTION_ON_WINDOW_CLOSE: leave the loop (EXIT: freeglut exit()s, softgl returns) or
    destroy just that window and go on."""
    from conformance.softgl_side import require_softgl

    require_softgl()
    monkeypatch.setenv("SOFTGL_HEADLESS", "1")
    monkeypatch.setenv("SOFTGL_OUT", "")
    monkeypatch.setenv("SOFTGL_FRAMES", "1000")
    glut_session.reset()
    try:
        G.glutInit(["prog"])
        G.glutSetOption(G.GLUT_ACTION_ON_WINDOW_CLOSE, action)
        log = []
        for _ in range(2):
            G.glutCreateWindow(b"w")
            G.glutDisplayFunc(G.glutSwapBuffers)
            G.glutCloseFunc(lambda: log.append(("close", G.glutGetWindow())))
        ticks = []

        def idle():
            ticks.append(1)
            if len(ticks) == 5:
                G.glutLeaveMainLoop()

        G.glutIdleFunc(idle)
        glut_session.current().queue_event(1, "_close")
        G.glutMainLoop()
        assert log == [("close", 1)]
        assert sorted(G._state.windows) == windows_left
        assert len(ticks) == (5 if action == G.GLUT_ACTION_CONTINUE_EXECUTION else 0)
    finally:
        glut_session.reset()
