"""Reference side of the Qt comparisons: a PyQt5 program run unchanged on the real Qt (xcb,
a real QOpenGLWidget) and Mesa llvmpipe (GLX under Xvfb), with ``softgl run``'s virtual clock
and scripted events.

    python _reference_qt.py PROGRAM.py OUT.npz --frames N --fps F --start T [--events SPEC]

Each ``paintGL`` of the program's QOpenGLWidget subclass is followed by glReadPixels of the
widget's framebuffer (still bound), the virtual clock advancing a frame period; as under
``softgl run`` the scripted events are posted to the widget (frame 1's after
``initializeGL``, frame N's after frame N-1's ``paintGL``), the application quits once N frames
are presented (later paints draw nothing) or when no events are left and no frame came for
a while (:class:`softgl.runner.toolkits.qt.IdleStop`).
Writes OUT.npz as :func:`toolkits._frames.save_frames` does.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

os.environ.setdefault("PYOPENGL_PLATFORM", "glx")
sys.path[:0] = [str(Path(__file__).resolve().parents[1]), str(Path(__file__).resolve().parents[2])]

from PyQt5 import QtCore, QtWidgets  # noqa: E402
from OpenGL import GL  # noqa: E402

from _reference import arguments, run_as_main  # noqa: E402
from softgl.runner.clock import VirtualClock  # noqa: E402
from softgl.runner.toolkits.qt import IdleStop, ScriptedInput  # noqa: E402
from toolkits._frames import save_frames  # noqa: E402


def main() -> int:
    a = arguments()
    clock = VirtualClock(a.start, a.fps)
    pending = a.schedule
    images: list[np.ndarray] = []
    scripted = ScriptedInput("PyQt5")
    idle = IdleStop("PyQt5", lambda: bool(pending))
    renderer = [""]
    Real = QtWidgets.QOpenGLWidget

    def post(widget, frame: int) -> None:
        for event in scripted.events(pending.pop(frame, [])):
            QtCore.QCoreApplication.postEvent(widget, event)

    def wrap(cls) -> None:
        if cls.__dict__.get("_harness_wrapped"):
            return
        cls._harness_wrapped = True
        init, paint = cls.initializeGL, cls.paintGL

        def initializeGL(self):
            init(self)
            if not renderer[0]:
                renderer[0] = (GL.glGetString(GL.GL_RENDERER) or b"").decode()
            post(self, clock.frames + 1)

        def paintGL(self):
            if len(images) >= a.frames:
                return
            paint(self)
            w, h = self.width(), self.height()
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            px = GL.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
            images.append(np.frombuffer(px, np.uint8).reshape(h, w, 3)[::-1].copy())
            clock.frames += 1
            post(self, clock.frames + 1)
            if len(images) >= a.frames:
                QtWidgets.QApplication.instance().quit()
            else:
                idle.watch()

        cls.initializeGL, cls.paintGL = initializeGL, paintGL

    class Capturing(Real):
        def __init__(self, *args, **kwargs):
            wrap(type(self))
            super().__init__(*args, **kwargs)

    QtWidgets.QOpenGLWidget = Capturing
    run_as_main(a.program, clock)
    sys.stdout.flush()
    save_frames(a.out, images, renderer[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
