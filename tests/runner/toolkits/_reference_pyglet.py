"""Reference side of the pyglet comparisons: a pyglet program run unchanged on the real pyglet
(2.x, its Xlib windows and GLX contexts) and Mesa llvmpipe under Xvfb, with ``softgl run``'s
virtual clock and scripted events.

    python _reference_pyglet.py PROGRAM.py OUT.npz --frames N --fps F --start T [--events SPEC]

pyglet's own event loop cannot run on a virtual clock, so ``pyglet.app.run`` is softgl's loop
(:class:`softgl.runner.toolkits.pyglet.VirtualApp`: on_resize first, then per iteration the
frame's scripted events, the due clock functions, on_draw and flip of every window) over the
real windows, and ``pyglet.clock.schedule*`` its clock on the virtual time.  The X server's
own events never reach the program (its windows are never asked to dispatch them);
``set_size`` (which dispatches on_resize itself) waits for the real framebuffer's new size.  Every ``flip`` is read
back with glReadPixels from the back buffer right before the real swap; the events of frame N
are queued right after frame N-1 is presented (frame 1's when the first window is made).
Writes OUT.npz as :func:`toolkits._frames.save_frames` does.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "glx")
sys.path[:0] = [str(Path(__file__).resolve().parents[1]), str(Path(__file__).resolve().parents[2])]

import pyglet  # noqa: E402

pyglet.options["debug_gl"] = False  # as the programs set it before importing pyglet.gl (read at that import)
import pyglet.app  # noqa: E402
import pyglet.clock  # noqa: E402
import pyglet.window  # noqa: E402
from OpenGL import GL  # noqa: E402

from _reference import FrameLimit, arguments, run_as_main  # noqa: E402
from softgl.runner.clock import VirtualClock  # noqa: E402
from softgl.runner.toolkits.pyglet import Clock, ScriptedInput, VirtualApp  # noqa: E402
from toolkits._frames import save_frames  # noqa: E402


class Harness:
    def __init__(self, frames: int, fps: float, start: float, events: dict) -> None:
        self.limit = frames
        self.vclock = VirtualClock(start, fps)
        self.pending = events
        self.images: list[np.ndarray] = []
        self.input = ScriptedInput()
        self.windows: list = []
        self.closed: set[int] = set()
        self.renderer = ""
        t0 = self.vclock.seconds()
        self.clock = Clock(lambda: self.vclock.seconds() - t0)
        self.app = VirtualApp(self.clock, self.open_windows, lambda: len(self.images) >= self.limit)
        W = pyglet.window.Window
        self.real_init, self.real_flip, self.real_set_size, self.real_close = W.__init__, W.flip, W.set_size, W.close

    def open_windows(self) -> list:
        return [w for w in self.windows if id(w) not in self.closed]

    def queue(self, frame: int) -> None:
        events = self.pending.pop(frame, [])
        live = self.open_windows()
        if events and live:
            self.app.queue(live[0], self.input.calls(events, live[0].height))

    def install(self) -> None:
        h = self
        W = pyglet.window.Window

        def __init__(self, *args, **kwargs):
            h.real_init(self, *args, **kwargs)
            self._enable_event_queue = False  # events run when dispatched, as pyglet's own EventLoop has them
            h.windows.append(self)
            if not h.renderer:
                h.renderer = (GL.glGetString(GL.GL_RENDERER) or b"").decode()
            if len(h.windows) == 1:
                h.queue(h.vclock.frames + 1)

        def flip(self):
            if len(h.images) >= h.limit:
                raise FrameLimit()
            width, height = self.get_framebuffer_size()
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            GL.glReadBuffer(GL.GL_BACK)
            px = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
            h.images.append(np.frombuffer(px, np.uint8).reshape(height, width, 3)[::-1].copy())
            h.real_flip(self)
            h.vclock.frames += 1
            h.queue(h.vclock.frames + 1)

        def set_size(self, width, height):
            if (width, height) == tuple(self.get_size()):
                return
            h.real_set_size(self, width, height)
            deadline = time.monotonic() + 5
            while tuple(self.get_framebuffer_size()) != (width, height) and time.monotonic() < deadline:
                time.sleep(0.005)  # (pyglet's set_size dispatched on_resize itself)

        def close(self):
            h.closed.add(id(self))
            if not h.open_windows():
                h.app.exit()
            h.real_close(self)

        W.__init__, W.flip, W.set_size, W.close = __init__, flip, set_size, close
        def run(interval=1 / 60):
            pyglet.app.event_loop.is_running = True  # pyglet's default on_close closes the window only then
            try:
                self.app.run(interval)
            finally:
                pyglet.app.event_loop.is_running = False

        pyglet.app.run = run
        pyglet.app.exit = self.app.exit
        for name in ("schedule", "schedule_interval", "schedule_interval_soft", "schedule_once", "unschedule"):
            setattr(pyglet.clock, name, getattr(self.clock, name))


def main() -> int:
    a = arguments()
    h = Harness(a.frames, a.fps, a.start, a.schedule)
    h.install()
    try:
        run_as_main(a.program, h.vclock)
    except FrameLimit:
        pass
    sys.stdout.flush()
    save_frames(a.out, h.images, h.renderer)
    return 0


if __name__ == "__main__":
    sys.exit(main())
