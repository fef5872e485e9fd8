"""Reference side of the pygame comparisons: a pygame program run unchanged on the real pygame
(SDL's X11 driver, an OPENGL window) and PyOpenGL on Mesa (GLX under Xvfb), with ``softgl
run``'s virtual clock and scripted events.

    python _reference_pygame.py PROGRAM.py OUT.npz --frames N --fps F --start T [--events SPEC]

Every ``pygame.display.flip()`` (or ``update()``) of the OPENGL window is read back with
glReadPixels from the back buffer right before the real swap.  As under ``softgl run``:
``pygame.time`` reads the virtual clock (a frame period per presented frame), the events of
frame 1 are posted to pygame's queue when the window is made, those of frame N right after
frame N-1 is presented, ``pygame.key`` / ``pygame.mouse`` state follows them, a QUIT is posted
once N frames are presented and a frame presented after that ends the run, and
``pygame.event.wait()`` with nothing queued ends it.
Writes OUT.npz as :func:`toolkits._frames.save_frames` does (frames may differ in size).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "glx")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
sys.path[:0] = [str(Path(__file__).resolve().parents[1]), str(Path(__file__).resolve().parents[2])]

import pygame  # noqa: E402
from OpenGL import GL  # noqa: E402

from _reference import FrameLimit, arguments, run_as_main  # noqa: E402
from toolkits._frames import save_frames  # noqa: E402
from softgl.runner.clock import VirtualClock  # noqa: E402
from softgl.runner.toolkits.pygame import ScriptedInput, patch_input, patch_time  # noqa: E402


class Harness:
    def __init__(self, frames: int, fps: float, start: float, events: dict) -> None:
        self.limit = frames
        self.clock = VirtualClock(start, fps)
        self.pending = events
        self.images: list[np.ndarray] = []
        self.input = ScriptedInput(pygame)
        self.started = False
        d = pygame.display
        self.real_set_mode, self.real_flip, self.real_update = d.set_mode, d.flip, d.update
        self.real_poll = pygame.event.poll

    def post(self, frame: int) -> None:
        self.input.post(self.pending.pop(frame, []))

    def set_mode(self, size=(0, 0), flags=0, *args, **kwargs):
        surface = self.real_set_mode(size, flags, *args, **kwargs)
        if not self.started:
            self.started = True
            self.post(self.clock.frames + 1)
        return surface

    def present(self) -> None:
        if len(self.images) >= self.limit:
            raise FrameLimit()
        width, height = pygame.display.get_window_size()  # an OPENGL window's surface keeps its first size
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        GL.glReadBuffer(GL.GL_BACK)
        px = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        self.images.append(np.frombuffer(px, np.uint8).reshape(height, width, 3)[::-1].copy())
        self.real_flip()
        self.clock.frames += 1
        self.post(self.clock.frames + 1)
        if len(self.images) >= self.limit:
            pygame.event.post(pygame.event.Event(pygame.QUIT, {}))

    def flip(self) -> None:
        self.present()

    def update(self, *rects) -> None:
        self.present()

    def wait(self, timeout: int = 0):
        event = self.real_poll()
        if event.type != pygame.NOEVENT or timeout:
            return event
        raise FrameLimit()

    def install(self) -> None:
        d = pygame.display
        d.set_mode, d.flip, d.update = self.set_mode, self.flip, self.update
        pygame.event.wait = self.wait
        patch_time(pygame, self.clock.elapsed_ms)
        patch_input(pygame, self.input)


def main() -> int:
    a = arguments()
    h = Harness(a.frames, a.fps, a.start, a.schedule)
    h.install()
    renderer = ""
    real_quit = pygame.quit

    def quit_() -> None:  # the renderer, read while the context is still there
        nonlocal renderer
        if pygame.display.get_surface() is not None and not renderer:
            renderer = (GL.glGetString(GL.GL_RENDERER) or b"").decode()
        real_quit()

    pygame.quit = quit_
    try:
        run_as_main(a.program, h.clock)
    except FrameLimit:
        pass
    if not renderer and pygame.display.get_surface() is not None:
        renderer = (GL.glGetString(GL.GL_RENDERER) or b"").decode()
    sys.stdout.flush()
    save_frames(a.out, h.images, renderer)
    return 0


if __name__ == "__main__":
    sys.exit(main())
