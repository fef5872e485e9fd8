"""Reference side of the glfw comparisons: a glfw program run unchanged on the real pyGLFW +
libglfw (X11) and PyOpenGL on Mesa (GLX under Xvfb), with ``softgl run``'s virtual clock and
scripted events.

    python _reference_glfw.py PROGRAM.py OUT.npz --frames N --fps F --start T [--events SPEC]

Every ``glfw.swap_buffers`` is read back with glReadPixels from the back buffer right before
the real swap.  As under ``softgl run``: ``glfw.get_time`` reads the virtual clock (seconds
since ``init``, a frame period per presented frame); the program's callbacks are not given to
libglfw (the X server's own events, such as the pointer entering, would reach them at times no
virtual clock can reproduce) but called by this harness: the scripted events of frame 1 when
the window is made, those of frame N right after frame N-1 is presented, delivered at the next
``poll_events`` / ``wait_events``; ``set_window_size`` resizes the real window, waits until the
framebuffer has the new size and delivers the window-size and framebuffer-size callbacks there
too; ``get_key`` / ``get_mouse_button`` / ``get_cursor_pos`` follow the scripted input; once N
frames are presented the window should close, a frame after that ends the run, and so does
``wait_events`` with nothing to deliver.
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

import glfw  # noqa: E402
from OpenGL import GL  # noqa: E402

from _reference import FrameLimit, arguments, run_as_main  # noqa: E402
from softgl.runner.clock import VirtualClock  # noqa: E402
from softgl.runner.toolkits.glfw import CALLBACKS, ScriptedInput  # noqa: E402
from toolkits._frames import save_frames  # noqa: E402

_real_sleep = time.sleep


class Harness:
    def __init__(self, frames: int, fps: float, start: float, events: dict) -> None:
        self.limit = frames
        self.clock = VirtualClock(start, fps)
        self.pending_events = events
        self.images: list[np.ndarray] = []
        self.input = ScriptedInput()
        self.callbacks: dict = {}  # window address -> {kind: callback}
        self.queued: dict = {}     # window address -> [(kind, args)]
        self.should_close: dict = {}
        self.windows: list = []
        self.current = None
        self.time0 = 0.0
        self.renderer = ""
        self.real = {name: getattr(glfw, name) for name in dir(glfw) if not name.startswith("_")}

    @staticmethod
    def key(window) -> int:
        import ctypes

        return ctypes.cast(window, ctypes.c_void_p).value

    def queue(self, frame: int) -> None:
        events = self.pending_events.pop(frame, [])
        target = self.current or (self.windows[0] if self.windows else None)
        if events and target is not None:
            self.queued[self.key(target)].extend(self.input.calls(events))

    # --------------------------------------------------------------- wrapped calls
    def init(self) -> bool:
        ok = self.real["init"]()
        self.time0 = self.clock.seconds()
        return ok

    def create_window(self, width, height, title, monitor, share):
        window = self.real["create_window"](width, height, title, monitor, share)
        if window:
            k = self.key(window)
            self.callbacks[k], self.queued[k], self.should_close[k] = {}, [], False
            self.windows.append(window)
            deadline = time.monotonic() + 5
            while self.real["get_window_attrib"](window, glfw.VISIBLE) != 1 and time.monotonic() < deadline:
                self.real["poll_events"]()
            if len(self.windows) == 1:
                self.queue(self.clock.frames + 1)
        return window

    def make_context_current(self, window) -> None:
        self.current = window
        self.real["make_context_current"](window)
        if window and not self.renderer:
            self.renderer = (GL.glGetString(GL.GL_RENDERER) or b"").decode()

    def swap_buffers(self, window) -> None:
        if len(self.images) >= self.limit:
            raise FrameLimit()
        width, height = self.real["get_framebuffer_size"](window)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        GL.glReadBuffer(GL.GL_BACK)
        px = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        self.images.append(np.frombuffer(px, np.uint8).reshape(height, width, 3)[::-1].copy())
        self.real["swap_buffers"](window)
        self.clock.frames += 1
        self.queue(self.clock.frames + 1)
        if len(self.images) >= self.limit:
            self.should_close[self.key(window)] = True

    def dispatch(self) -> bool:
        delivered = False
        for window in list(self.windows):
            q = self.queued[self.key(window)]
            while q:
                kind, args = q.pop(0)
                delivered = True
                callback = self.callbacks[self.key(window)].get(kind)
                if callback is not None:
                    callback(window, *args)
        return delivered

    def poll_events(self) -> None:
        self.real["poll_events"]()
        self.dispatch()

    def wait_events(self) -> None:
        self.real["poll_events"]()
        if not self.dispatch():
            raise FrameLimit()

    def wait_events_timeout(self, timeout) -> None:
        self.poll_events()

    def window_should_close(self, window) -> int:
        return int(self.should_close[self.key(window)])

    def set_window_should_close(self, window, value) -> None:
        self.should_close[self.key(window)] = bool(value)

    def get_time(self) -> float:
        return self.clock.seconds() - self.time0

    def set_time(self, t) -> None:
        self.time0 = self.clock.seconds() - float(t)

    def set_window_size(self, window, width, height) -> None:
        if tuple(self.real["get_window_size"](window)) == (width, height):
            return
        self.real["set_window_size"](window, width, height)
        deadline = time.monotonic() + 5
        while tuple(self.real["get_framebuffer_size"](window)) != (width, height) and time.monotonic() < deadline:
            self.real["poll_events"]()
            _real_sleep(0.005)
        self.queued[self.key(window)] += [("window_size", (width, height)), ("framebuffer_size", (width, height))]

    def get_key(self, window, key) -> int:
        return self.input.keys.get(int(key), glfw.RELEASE)

    def get_mouse_button(self, window, button) -> int:
        return self.input.buttons.get(int(button), glfw.RELEASE)

    def get_cursor_pos(self, window):
        return self.input.cursor

    def setter(self, kind: str):
        def set_callback(window, callback):
            table = self.callbacks[self.key(window)]
            previous = table.get(kind)
            if callback is None:
                table.pop(kind, None)
            else:
                table[kind] = callback
            return previous
        return set_callback

    def install(self) -> None:
        for name in ("init", "create_window", "make_context_current", "swap_buffers", "poll_events", "wait_events",
                     "wait_events_timeout", "window_should_close", "set_window_should_close", "get_time", "set_time",
                     "set_window_size", "get_key", "get_mouse_button", "get_cursor_pos"):
            setattr(glfw, name, getattr(self, name))
        for kind in CALLBACKS:
            setattr(glfw, f"set_{kind}_callback", self.setter(kind))


def main() -> int:
    a = arguments()
    h = Harness(a.frames, a.fps, a.start, a.schedule)
    h.install()
    try:
        run_as_main(a.program, h.clock)
    except FrameLimit:
        pass
    sys.stdout.flush()
    save_frames(a.out, h.images, h.renderer)
    return 0


if __name__ == "__main__":
    sys.exit(main())
