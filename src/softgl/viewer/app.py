"""``softgl view``: the interactive viewer, an ordinary GLUT program on softgl.GLUT.

It runs in a real window through softgl.GLUT's on-screen main loop (Tk, see
:mod:`softgl.glut.window` for why), re-rendering with softgl whenever a key or a
drag changes the :class:`~softgl.viewer.settings.Settings`; the status line under
the picture shows the settings and the frame rate (from the last frame's render
time, or the measured rate with ``spin``, which turns the object continuously).
Keys and mouse: :mod:`softgl.viewer.settings`.
"""
from __future__ import annotations

import sys
import time
from dataclasses import replace
from typing import Any, Callable, Optional

from .scenes import DEFAULT_MATERIAL, DEFAULT_SCENE, Scene, draw_frame, get_scene
from .settings import QUIT, Settings, apply_key, drag, status_text

SPIN_DEGREES_PER_FRAME = 1.0


class Viewer:
    """The viewer's GLUT callbacks and state for one window.

    ``on_frame(viewer)`` (optional) is called after every presented frame -- tests
    and ``--print-status`` use it."""

    def __init__(self, scene: Scene, width: int, height: int, spin: bool = False,
                 on_frame: Optional[Callable[["Viewer"], None]] = None) -> None:
        self.scene = scene
        self.settings: Settings = scene.defaults
        self.width, self.height = width, height
        self.spin = spin
        self.on_frame = on_frame
        self.frame_ms: Optional[float] = None
        self.frames = 0
        self._last_present: Optional[float] = None
        self._drag: Optional[tuple[int, int, bool]] = None  # (x, y, moves the light)
        self.window = 0

    # -- GLUT callbacks
    def display(self) -> None:
        from softgl import GL, GLU, GLUT

        t0 = time.perf_counter()
        draw_frame(GL, GLU, self.scene, self.settings, self.width, self.height, GLUT)
        GLUT.glutSwapBuffers()
        now = time.perf_counter()
        if self.spin and self._last_present is not None:
            self.frame_ms = (now - self._last_present) * 1000.0  # measured rate while animating
        else:
            self.frame_ms = (now - t0) * 1000.0
        self._last_present = now
        self.frames += 1
        self._show_status()
        if self.on_frame is not None:
            self.on_frame(self)

    def reshape(self, width: int, height: int) -> None:
        self.width, self.height = max(1, width), max(1, height)

    def keyboard(self, key: bytes, x: int, y: int) -> None:
        from softgl import GLUT

        result = apply_key(self.settings, key)
        if result == QUIT:
            GLUT.glutLeaveMainLoop()
        elif isinstance(result, Settings):
            self.settings = result
            GLUT.glutPostRedisplay()

    def mouse(self, button: int, state: int, x: int, y: int) -> None:
        from softgl import GLUT

        if state == GLUT.GLUT_DOWN and button in (GLUT.GLUT_LEFT_BUTTON, GLUT.GLUT_RIGHT_BUTTON):
            shift = bool(GLUT.glutGetModifiers() & GLUT.GLUT_ACTIVE_SHIFT)
            self._drag = (x, y, button == GLUT.GLUT_RIGHT_BUTTON or shift)
        elif state == GLUT.GLUT_UP:
            self._drag = None

    def motion(self, x: int, y: int) -> None:
        from softgl import GLUT

        if self._drag is None:
            return
        x0, y0, light = self._drag
        self.settings = drag(self.settings, x - x0, y - y0, light)
        self._drag = (x, y, light)
        GLUT.glutPostRedisplay()

    def idle(self) -> None:
        from softgl import GLUT

        rx, ry = self.settings.rotation
        self.settings = replace(self.settings, rotation=(rx, (ry + SPIN_DEGREES_PER_FRAME) % 360.0))
        GLUT.glutPostRedisplay()

    def _show_status(self) -> None:
        from softgl.glut.window import set_status_line

        set_status_line(self.status(), self.window)

    def status(self) -> str:
        """The status line for the current settings and the last frame time."""
        return status_text(self.scene.name, self.settings, self.frame_ms)

    # -- set-up
    def open(self, title: str = "softgl view") -> int:
        """Create the GLUT window and register the callbacks (glutInit must have run)."""
        from softgl import GLUT

        GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGB | GLUT.GLUT_DEPTH)
        GLUT.glutInitWindowSize(self.width, self.height)
        GLUT.glutInitWindowPosition(0, 0)
        self.window = GLUT.glutCreateWindow(title.encode())
        self.scene.setup(_gl())
        GLUT.glutDisplayFunc(self.display)
        GLUT.glutReshapeFunc(self.reshape)
        GLUT.glutKeyboardFunc(self.keyboard)
        GLUT.glutMouseFunc(self.mouse)
        GLUT.glutMotionFunc(self.motion)
        if self.spin:
            GLUT.glutIdleFunc(self.idle)
        return self.window


def _gl() -> Any:
    from softgl import GL

    return GL


class NoDisplayError(RuntimeError):
    """``softgl view`` needs a display (DISPLAY set, an X server answering, and not SOFTGL_HEADLESS=1)."""


def run(scene: str = DEFAULT_SCENE, width: int = 640, height: int = 480, material: str = DEFAULT_MATERIAL,
        spin: bool = False, print_status: bool = False, require_display: bool = True,
        session: Optional[Any] = None) -> Viewer:
    """Open the viewer window on ``scene`` and run until q / Esc or the window is closed.

    ``print_status`` prints the status line to stdout after every frame (flushed).
    ``session`` (a :class:`softgl.glut.session.Session`; default: on screen, no frame
    limit) is the GLUT session the viewer runs in; with ``require_display=False`` and a
    headless session the viewer runs headless (its frame limit, its sink, input from
    ``session.queue_event``) -- for tests.  Returns the viewer (its final settings) once
    the loop has returned."""
    from softgl import GLUT
    from softgl.glut import session as glut_session
    from softgl.glut import window

    run_session = session if session is not None else glut_session.Session(frame_limit=None, headless=False)
    if require_display and (run_session.headless or not window.display_available()):
        raise NoDisplayError("no display: set DISPLAY to a running X server (and unset SOFTGL_HEADLESS); "
                             "`softgl tutorial` renders images without one")
    chosen = get_scene(scene, material)

    def report(v: Viewer) -> None:
        print(v.status(), flush=True)

    viewer = Viewer(chosen, width, height, spin=spin, on_frame=report if print_status else None)
    glut_session.reset()
    glut_session.install(run_session)
    GLUT.glutInit([sys.argv[0] if sys.argv and sys.argv[0] else "softgl"])
    GLUT.glutSetOption(GLUT.GLUT_ACTION_ON_WINDOW_CLOSE, GLUT.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    viewer.open(f"softgl view: {chosen.name}")
    try:
        GLUT.glutMainLoop()
    finally:
        glut_session.reset()
    return viewer
