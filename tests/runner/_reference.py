"""Reference side of the ``softgl run`` comparisons: run a PyOpenGL program unchanged
on the real PyOpenGL + freeglut + Mesa (GLX under Xvfb; needs ``DISPLAY`` and
``PYOPENGL_PLATFORM=glx``), with the virtual clock and events of ``softgl run``.

    python _reference.py PROGRAM.py OUT.npz --frames N --fps F --start T [--events SPEC]

freeglut's own main loop cannot run on a virtual clock, so this harness replaces it:
the program's GLUT callback registrations (glutDisplayFunc & co, glutIdleFunc,
glutTimerFunc), glutPostRedisplay, glutMainLoop/glutLeaveMainLoop and
glutGet(GLUT_ELAPSED_TIME) are wrapped, and glutMainLoop runs the iteration order of
softgl.GLUT's headless loop (queued input, reshape, window status / visibility, due
timers, redisplays, idle; its docstring has the freeglut evidence) on the same clock
(a frame period per presented frame, 1 ms per idle pass presenting nothing, a jump to
the next timer when nothing else is pending).  Windows are real
freeglut windows (mapped before the loop starts); every frame presented --
glutSwapBuffers in a double-buffered window, glFlush/glFinish (and glutSwapBuffers,
which flushes) in a single-buffered one -- is read back with glReadPixels (back
buffer before the swap, front buffer after the flush).  Events of frame N are queued
right after frame N-1 is presented; ``time`` reads the same virtual clock.

Writes OUT.npz: ``frames`` (n, H, W, 3) uint8 top row first, ``renderer``.
Program stdout passes through (the tests compare it with the softgl run's).
"""
from __future__ import annotations

import argparse
import heapq
import itertools
import os
import runpy
import sys
import time

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "glx")

from OpenGL import GL, GLUT  # noqa: E402

from softgl.runner.clock import VirtualClock, patched_time  # noqa: E402
from softgl.runner.events import parse_events  # noqa: E402

_real_sleep = time.sleep
_KINDS = ("Display", "Reshape", "Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse", "Motion",
          "PassiveMotion", "Visibility", "WindowStatus", "Entry", "MouseWheel", "Close", "WMClose")


class FrameLimit(SystemExit):
    """--frames reached and the program presents more without returning to the loop (as softgl's)."""

    def __init__(self) -> None:
        super().__init__(0)


class Win:
    def __init__(self, wid: int, mode: int, width: int, height: int) -> None:
        self.id, self.mode, self.width, self.height = wid, mode, width, height
        self.callbacks: dict = {}
        self.needs_reshape = self.needs_visibility = self.redisplay = True

    @property
    def double(self) -> bool:
        return bool(self.mode & GLUT.GLUT_DOUBLE)


class Harness:
    def __init__(self, frames: int, fps: float, start: float, events: dict) -> None:
        self.limit = frames
        self.clock = VirtualClock(start, fps)
        self.pending = events
        self.glut_ms = 0.0  # softgl's GLUT timer clock: frame period per frame, 1 ms per idle-only pass
        self.windows: dict[int, Win] = {}
        self.mode = GLUT.GLUT_RGBA | GLUT.GLUT_SINGLE
        self.timers: list = []
        self.seq = itertools.count()
        self.events: list = []
        self.idle = None
        self.leave = False
        self.presented_now = False
        self.images: list[np.ndarray] = []
        self.real = {name: getattr(GLUT, name) for name in dir(GLUT) if name.startswith("glut")}
        self.real_flush, self.real_finish = GL.glFlush, GL.glFinish

    # --------------------------------------------------------------- presentation
    def read(self, buffer: int) -> None:
        if len(self.images) >= self.limit:
            raise FrameLimit()  # one frame more without returning to the loop: the run is over
        win = self.windows[self.real["glutGetWindow"]()]
        align = GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT)
        previous = GL.glGetIntegerv(GL.GL_READ_BUFFER)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        GL.glReadBuffer(buffer)
        px = GL.glReadPixels(0, 0, win.width, win.height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        GL.glReadBuffer(int(previous))
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, int(align))
        self.images.append(np.frombuffer(px, np.uint8).reshape(win.height, win.width, 3)[::-1].copy())
        self.clock.frames += 1
        self.glut_ms += self.clock.frame_ms
        self.presented_now = True
        self.queue(self.clock.frames + 1)
        if len(self.images) >= self.limit:
            self.leave = True

    def current(self) -> Win | None:
        return self.windows.get(self.real["glutGetWindow"]())

    def glFlush(self) -> None:
        self.real_flush()
        win = self.current()
        if win is not None and not win.double:
            self.read(GL.GL_FRONT)

    def glFinish(self) -> None:
        self.real_finish()
        win = self.current()
        if win is not None and not win.double:
            self.read(GL.GL_FRONT)

    def glutSwapBuffers(self) -> None:
        win = self.current()
        if win is not None and win.double:
            self.read(GL.GL_BACK)
            self.real["glutSwapBuffers"]()
        else:
            self.glFlush()  # freeglut's glutSwapBuffers flushes a single-buffered window

    # --------------------------------------------------------------- registration
    def register(self, kind: str):
        def func(callback):
            if kind == "Idle":
                self.idle = callback or None
                return
            win = self.current()
            if callback:
                win.callbacks[kind] = callback
            else:
                win.callbacks.pop(kind, None)
        return func

    def glutTimerFunc(self, ms, callback, value) -> None:
        heapq.heappush(self.timers, (self.glut_ms + max(0, int(ms)), next(self.seq), callback, int(value)))

    def glutInitDisplayMode(self, mode) -> None:
        self.mode = int(mode)
        self.real["glutInitDisplayMode"](mode)

    def glutCreateWindow(self, title) -> int:
        wid = self.real["glutCreateWindow"](title)
        w, h = self.real["glutGet"](GLUT.GLUT_WINDOW_WIDTH), self.real["glutGet"](GLUT.GLUT_WINDOW_HEIGHT)
        self.windows[wid] = Win(wid, self.mode, w, h)
        self.real["glutDisplayFunc"](self._exposed)  # freeglut needs one; the program's is called by us
        self.real["glutReshapeFunc"](lambda w, h: None)  # and must not touch the viewport behind our back
        # map it now: freeglut draws nothing of ours, it only has to get the window on screen
        self.exposed = False
        deadline = time.monotonic() + 5.0
        while not self.exposed and time.monotonic() < deadline:
            self.real["glutMainLoopEvent"]()
            _real_sleep(0.005)
        self.real["glutSetWindow"](wid)
        return wid

    exposed = False

    def _exposed(self) -> None:
        self.exposed = True

    def glutPostRedisplay(self) -> None:
        self.current().redisplay = True

    def glutPostWindowRedisplay(self, wid) -> None:
        self.windows[int(wid)].redisplay = True

    def glutGet(self, query):
        if int(query) == GLUT.GLUT_ELAPSED_TIME:
            return self.clock.elapsed_ms()
        return self.real["glutGet"](query)

    def glutLeaveMainLoop(self) -> None:
        self.leave = True

    def queue(self, frame: int) -> None:
        wid = self.real["glutGetWindow"]() or min(self.windows)
        for ev in self.pending.pop(frame, []):
            self.events.append((wid, ev.kind, ev.callback_args(GLUT)))

    # --------------------------------------------------------------- the loop
    def call(self, win: Win, kind: str, *args) -> bool:
        func = win.callbacks.get(kind)
        if func is None:
            return False
        self.real["glutSetWindow"](win.id)
        func(*args)
        return True

    def iterate(self) -> None:
        self.presented_now = False
        while self.events:  # including those queued meanwhile (freeglut reads X events while XPending)
            wid, kind, args = self.events.pop(0)
            self.call(self.windows[wid], kind, *args)
            if self.leave:
                return
        for win in list(self.windows.values()):
            if win.needs_reshape:
                win.needs_reshape = False
                if not self.call(win, "Reshape", win.width, win.height):
                    self.real["glutSetWindow"](win.id)
                    GL.glViewport(0, 0, win.width, win.height)
            if win.needs_visibility:
                win.needs_visibility = False
                self.call(win, "WindowStatus", GLUT.GLUT_FULLY_RETAINED)
                self.call(win, "Visibility", GLUT.GLUT_VISIBLE)
            if self.leave:
                return
        due = []
        while self.timers and self.timers[0][0] <= self.glut_ms:
            due.append(heapq.heappop(self.timers))
        for i, (_, _, func, value) in enumerate(due):
            func(value)
            if self.leave:
                for rest in due[i + 1:]:
                    heapq.heappush(self.timers, rest)
                return
        for win in list(self.windows.values()):
            if win.redisplay:
                win.redisplay = False
                self.call(win, "Display")
                if self.leave:
                    return
        if self.idle is not None:
            self.idle()
            if not self.presented_now:
                self.glut_ms += 1.0

    def pending_work(self) -> bool:
        return bool(self.idle or self.events or any(w.redisplay or w.needs_reshape for w in self.windows.values()))

    def glutMainLoop(self) -> None:
        self.queue(self.clock.frames + 1)
        self.leave = False
        try:
            while not self.leave and self.windows:
                self.iterate()
                if self.leave:
                    break
                if not self.pending_work():
                    if not self.timers:
                        break
                    self.glut_ms = max(self.glut_ms, self.timers[0][0])
        except FrameLimit:
            raise
        except SystemExit:
            pass

    def glutMainLoopEvent(self) -> None:
        self.queue(self.clock.frames + 1)
        self.iterate()
        if len(self.images) >= self.limit:
            raise FrameLimit()  # a program's own loop has no other end

    def install(self) -> None:
        for kind in (*_KINDS, "Idle"):
            setattr(GLUT, f"glut{kind}Func", self.register(kind))
        for name in ("glutTimerFunc", "glutInitDisplayMode", "glutCreateWindow", "glutPostRedisplay",
                     "glutPostWindowRedisplay", "glutGet", "glutLeaveMainLoop", "glutMainLoop", "glutMainLoopEvent",
                     "glutSwapBuffers"):
            setattr(GLUT, name, getattr(self, name))
        GL.glFlush, GL.glFinish = self.glFlush, self.glFinish


def arguments() -> argparse.Namespace:
    """The harnesses' command line: PROGRAM.py OUT.npz --frames N [--fps F --start T --events SPEC]."""
    p = argparse.ArgumentParser()
    p.add_argument("program")
    p.add_argument("out")
    p.add_argument("--frames", type=int, required=True)
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--start", type=float, default=0.0)
    p.add_argument("--events", default="")
    a = p.parse_args()
    a.schedule = parse_events(a.events) if a.events else {}
    return a


def run_as_main(program: str, clock: VirtualClock) -> None:
    """Run ``program`` as ``python PROGRAM.py`` would, ``time`` reading ``clock``; a zero exit is an end."""
    sys.argv = [program]
    sys.path.insert(0, os.path.dirname(os.path.abspath(program)))
    with patched_time(clock):
        try:
            runpy.run_path(program, run_name="__main__")
        except SystemExit as exc:
            if exc.code not in (None, 0):
                raise


def main() -> int:
    a = arguments()
    h = Harness(a.frames, a.fps, a.start, a.schedule)
    h.install()
    run_as_main(a.program, h.clock)
    sys.stdout.flush()
    renderer = GL.glGetString(GL.GL_RENDERER) if h.windows else b""
    np.savez(a.out, frames=np.stack(h.images) if h.images else np.zeros((0, 1, 1, 3), np.uint8),
             renderer=np.array(renderer.decode() if renderer else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
