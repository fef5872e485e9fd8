"""Reference side of the ``softgl run`` comparisons on freeglut's OWN main loop: the program
runs unchanged on PyOpenGL + freeglut + Mesa (GLX under Xvfb; needs ``DISPLAY``), its
glutMainLoop is freeglut's, and the scripted events are real X events.

    python _freeglut_loop.py PROGRAM.py OUT.npz --frames N --fps F --start T [--events SPEC]

_reference.py replays softgl's loop order around freeglut's windows; this harness does not
touch the loop, so it shows where freeglut itself delivers an event relative to the frames.
Frame N is the N-th presented image (glutSwapBuffers in a double-buffered window, read
from the back buffer before the swap; glFlush/glFinish/glutSwapBuffers in a
single-buffered one, read from the front buffer).  Right after frame N-1 is presented --
before the swap call returns to the program -- the events of frame N are sent to the
window with XSendEvent and XSync'd on freeglut's own connection, so they are in Xlib's
queue when freeglut next reads it (the start of its next glutMainLoopEvent).  Events of
frame 1 are sent when glutMainLoop is called.  ``time`` and GLUT_ELAPSED_TIME read the
virtual clock (a frame period per presented frame); freeglut's own timers run on the wall
clock, so programs with timers are compared through _reference.py only.

The run ends when the callback that presented frame N returns (or at one more frame
presented before that), when a callback raises SystemExit (PyOpenGL would only print
it), or when the process has used no CPU for IDLE_END seconds (freeglut is then waiting in
select() for input that will not come).  Writes OUT.npz as _reference.py does.

Only programs whose frames do not depend on when freeglut's window-mapping events arrive
are compared this way: freeglut redraws on every Expose, and on a loaded machine the first
Expose may come an iteration after the first display, which gives an event-driven program
an extra frame (an idle callback that posts a redisplay every pass, a display callback
that never returns, a program drawing in its own loop or only once are not affected).
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
import threading
import time

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "glx")

from OpenGL import GL, GLUT, GLX  # noqa: E402

from _reference import arguments, run_as_main  # noqa: E402  (this directory is sys.path[0])
from softgl.runner.clock import VirtualClock  # noqa: E402
from softgl.runner.events import Event  # noqa: E402

IDLE_END = 10.0  # a safety net: the programs compared this way end by their frame count
IDLE_CPU = 0.02  # CPU seconds the process may use in IDLE_END seconds and still count as waiting
_real_sleep, _real_monotonic = time.sleep, time.monotonic
_KINDS = ("Display", "Reshape", "Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse", "Motion",
          "PassiveMotion", "Visibility", "WindowStatus", "Entry", "Idle")

_X = ctypes.CDLL(ctypes.util.find_library("X11"))
_X.XSendEvent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long, ctypes.c_void_p]
_X.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
_X.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
_X.XKeysymToKeycode.restype = ctypes.c_ubyte
_X.XStringToKeysym.argtypes = [ctypes.c_char_p]
_X.XStringToKeysym.restype = ctypes.c_ulong
_X.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
_X.XDefaultRootWindow.restype = ctypes.c_ulong


class _XInputEvent(ctypes.Structure):
    """XKeyEvent; XButtonEvent and XMotionEvent share its layout (button / is_hint in ``detail``)."""

    _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong), ("send_event", ctypes.c_int),
                ("display", ctypes.c_void_p), ("window", ctypes.c_ulong), ("root", ctypes.c_ulong),
                ("subwindow", ctypes.c_ulong), ("time", ctypes.c_ulong), ("x", ctypes.c_int), ("y", ctypes.c_int),
                ("x_root", ctypes.c_int), ("y_root", ctypes.c_int), ("state", ctypes.c_uint),
                ("detail", ctypes.c_uint), ("same_screen", ctypes.c_int), ("_pad", ctypes.c_long * 16)]


_KEY_PRESS, _KEY_RELEASE, _BUTTON_PRESS, _BUTTON_RELEASE, _MOTION = 2, 3, 4, 5, 6
_KEY_PRESS_MASK, _KEY_RELEASE_MASK, _BUTTON_PRESS_MASK, _BUTTON_RELEASE_MASK = 1, 2, 4, 8
_POINTER_MOTION_MASK, _BUTTON_MOTION_MASK, _SHIFT_MASK = 1 << 6, 1 << 13, 1
_KEYSYMS = {b" ": "space", b"\x1b": "Escape", b"\r": "Return", b"\t": "Tab", b"\x08": "BackSpace",
            b"\x7f": "Delete", b",": "comma", b":": "colon"}
_SPECIAL_KEYSYMS = {"PAGE_UP": "Prior", "PAGE_DOWN": "Next", "UP": "Up", "DOWN": "Down", "LEFT": "Left",
                    "RIGHT": "Right", "HOME": "Home", "END": "End", "INSERT": "Insert"}
_BUTTONS = {"GLUT_LEFT_BUTTON": 1, "GLUT_MIDDLE_BUTTON": 2, "GLUT_RIGHT_BUTTON": 3}


def _display() -> ctypes.c_void_p:
    """freeglut's X connection (the current GLX context's)."""
    return ctypes.c_void_p(ctypes.cast(GLX.glXGetCurrentDisplay(), ctypes.c_void_p).value)


class XInput:
    """Sends scripted events to the current window as X input events (on freeglut's connection)."""

    def __init__(self) -> None:
        self.buttons = 0  # Button1Mask ... of the buttons held down
        self.time = 1000

    def send(self, ev: Event) -> None:
        dpy = _display()
        window = int(GLX.glXGetCurrentDrawable())
        e = _XInputEvent(display=dpy, window=window, root=_X.XDefaultRootWindow(dpy), same_screen=1)
        self.time += 10
        e.time = self.time
        a = ev.args
        if ev.kind in ("Keyboard", "KeyboardUp", "Special", "SpecialUp"):
            if ev.kind.startswith("Special"):
                name = a[0][len("GLUT_KEY_"):]
                keysym = _SPECIAL_KEYSYMS.get(name, name)
            else:
                keysym = _KEYSYMS.get(a[0], a[0].decode())
                if a[0].isupper() or a[0] in b'!@#$%^&*()_+{}|"<>?~':
                    e.state = _SHIFT_MASK
            e.detail = _X.XKeysymToKeycode(dpy, _X.XStringToKeysym(keysym.encode()))
            down = ev.kind in ("Keyboard", "Special")
            e.type, mask = (_KEY_PRESS, _KEY_PRESS_MASK) if down else (_KEY_RELEASE, _KEY_RELEASE_MASK)
            e.x, e.y = a[1], a[2]
        elif ev.kind == "Mouse":
            button = _BUTTONS[a[0]]
            e.detail, e.x, e.y, e.state = button, a[2], a[3], self.buttons  # state: before the event (X)
            if a[1] == "GLUT_DOWN":
                e.type, mask = _BUTTON_PRESS, _BUTTON_PRESS_MASK
                self.buttons |= 1 << (7 + button)
            else:
                e.type, mask = _BUTTON_RELEASE, _BUTTON_RELEASE_MASK
                self.buttons &= ~(1 << (7 + button))
        else:  # Motion (a drag: a button held) or PassiveMotion
            e.type, mask = _MOTION, _POINTER_MOTION_MASK | _BUTTON_MOTION_MASK
            e.x, e.y = a
            e.state = (self.buttons or 1 << 8) if ev.kind == "Motion" else 0
        e.x_root, e.y_root = e.x, e.y
        _X.XSendEvent(dpy, window, 1, mask, ctypes.byref(e))
        _X.XSync(dpy, 0)  # the event is in Xlib's queue before freeglut looks again


class Recorder:
    def __init__(self, out: str, frames: int, clock: VirtualClock, schedule: dict[int, list[Event]]) -> None:
        self.out, self.limit, self.clock, self.schedule = out, frames, clock, schedule
        self.images: list[np.ndarray] = []
        self.renderer = ""
        self.input = XInput()
        self.lock = threading.RLock()
        self.last = _real_monotonic()
        self.real_swap, self.real_flush, self.real_finish, self.real_get, self.real_loop = (
            GLUT.glutSwapBuffers, GL.glFlush, GL.glFinish, GLUT.glutGet, GLUT.glutMainLoop)

    def send(self, frame: int) -> None:
        for ev in self.schedule.pop(frame, []):
            self.input.send(ev)

    def present(self, buffer: int) -> None:
        with self.lock:
            if len(self.images) >= self.limit:
                self.finish()  # one more without returning to the loop (softgl's FrameLimit)
            w, h = self.real_get(GLUT.GLUT_WINDOW_WIDTH), self.real_get(GLUT.GLUT_WINDOW_HEIGHT)
            align, previous = GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT), GL.glGetIntegerv(GL.GL_READ_BUFFER)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            GL.glReadBuffer(buffer)
            px = GL.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
            GL.glReadBuffer(int(previous))
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, int(align))
            self.images.append(np.frombuffer(px, np.uint8).reshape(h, w, 3)[::-1].copy())
            self.renderer = self.renderer or GL.glGetString(GL.GL_RENDERER).decode()
            self.clock.frames += 1
            self.last = _real_monotonic()
            self.send(self.clock.frames + 1)

    def finish(self) -> None:
        with self.lock:
            sys.stdout.flush()
            frames = np.stack(self.images) if self.images else np.zeros((0, 1, 1, 3), np.uint8)
            np.savez(self.out, frames=frames, renderer=np.array(self.renderer))
            os._exit(0)

    def watchdog(self) -> None:
        # freeglut waiting in select() for input that will not come uses no CPU; a busy (or just
        # slow, on a loaded machine) program does
        cpu = time.clock_gettime(time.CLOCK_PROCESS_CPUTIME_ID)
        since = _real_monotonic()
        while True:
            _real_sleep(0.1)
            now_cpu, now = time.clock_gettime(time.CLOCK_PROCESS_CPUTIME_ID), _real_monotonic()
            if now_cpu - cpu > IDLE_CPU or not self.images:  # (a loaded X server may be slow to map)
                cpu, since = now_cpu, now
            elif now - since > IDLE_END:
                self.finish()

    # ------------------------------------------------------------------ the wrapped entry points
    def _double(self) -> bool:
        return bool(self.real_get(GLUT.GLUT_WINDOW_DOUBLEBUFFER))

    def glutSwapBuffers(self) -> None:
        if self._double():
            self.present(GL.GL_BACK)
            self.real_swap()
        else:
            self.real_swap()  # freeglut flushes a single-buffered window
            self.present(GL.GL_FRONT)

    def glFlush(self) -> None:
        self.real_flush()
        if self.real_get(GLUT.GLUT_WINDOW_ID) and not self._double():
            self.present(GL.GL_FRONT)

    def glFinish(self) -> None:
        self.real_finish()
        if self.real_get(GLUT.GLUT_WINDOW_ID) and not self._double():
            self.present(GL.GL_FRONT)

    def glutGet(self, query):
        if int(query) == GLUT.GLUT_ELAPSED_TIME:
            return self.clock.elapsed_ms()
        return self.real_get(query)

    def glutMainLoop(self) -> None:
        threading.Thread(target=self.watchdog, daemon=True).start()
        # the windows' map, configure and expose events into Xlib's queue now, so that freeglut's
        # first iteration sees them together (one first display, not a second one per late Expose)
        _X.XSync(_display(), 0)
        self.send(1)
        self.last = _real_monotonic()
        self.real_loop()

    def registration(self, kind: str):
        real = getattr(GLUT, f"glut{kind}Func")

        def register(callback, *rest):
            if not callback:
                return real(callback, *rest)

            def call(*args):
                try:
                    callback(*args)
                except SystemExit:  # the program ends (PyOpenGL would print the exception and go on)
                    self.finish()
                if len(self.images) >= self.limit:
                    self.finish()  # frame N presented and the callback returned: the run is over

            return real(call, *rest)

        return register

    def install(self) -> None:
        GLUT.glutMainLoop = self.glutMainLoop
        for kind in _KINDS:
            setattr(GLUT, f"glut{kind}Func", self.registration(kind))
        GLUT.glutSwapBuffers, GLUT.glutGet = self.glutSwapBuffers, self.glutGet
        GL.glFlush, GL.glFinish = self.glFlush, self.glFinish


def main() -> int:
    a = arguments()
    clock = VirtualClock(a.start, a.fps)
    rec = Recorder(a.out, a.frames, clock, a.schedule)
    rec.install()
    run_as_main(a.program, clock)
    rec.finish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
