"""Qt programs (PyQt5, PyQt6, PySide6) under ``softgl run``.

The real Qt runs the program's application, widgets, timers and event loop (headless on the
``offscreen`` platform, so no display is needed); its ``QOpenGLWidget`` (and PyQt5's
``QGLWidget``) is replaced for the run by a plain ``QWidget`` subclass with a softgl context of
the widget's size, so a program's subclass gets, as from Qt:

* ``initializeGL()`` once, before the first ``resizeGL`` / ``paintGL``, with the context current;
* ``resizeGL(w, h)`` on every resize (the context resized, GL state kept);
* ``paintGL()`` on each paint (``update()`` / ``repaint()`` / ``updateGL()``), after
  ``glViewport(0, 0, w, h)`` as QOpenGLWidget sets it (QGLWidget leaves it);
* ``makeCurrent`` / ``doneCurrent``, ``defaultFramebufferObject()`` (0), ``grabFramebuffer()``
  / ``grabFrameBuffer()`` (a QImage of the frame).

The frame is presented right after each ``paintGL`` (counted, written, the virtual clock
advanced) and the widget shows it.  ``--events`` are posted to the GL widget's event queue
(``QKeyEvent`` with Qt's key codes and text, ``QMouseEvent`` press / release / move in widget
coordinates): frame 1's at ``initializeGL``, frame N's right after frame N-1's ``paintGL``.  Once
--frames frames are presented the application quits (``QApplication.exec`` returns 0) and later
paints draw nothing; so it does when no scripted events are left and no frame came for
:data:`IDLE_MS` (an event-driven program waiting for input).  Qt's own timers keep the wall clock.
"""
from __future__ import annotations

import types
from typing import Any, Callable, Optional, Sequence

from . import Presenter

BINDINGS = {"PyQt5.QtWidgets": ("PyQt5", "QOpenGLWidget"), "PyQt5.QtOpenGL": ("PyQt5", "QGLWidget"),
            "PyQt6.QtOpenGLWidgets": ("PyQt6", "QOpenGLWidget"),
            "PySide6.QtOpenGLWidgets": ("PySide6", "QOpenGLWidget")}
"""Module -> (binding, the GL widget class it holds)."""

_SPECIAL = {"GLUT_KEY_UP": "Key_Up", "GLUT_KEY_DOWN": "Key_Down", "GLUT_KEY_LEFT": "Key_Left",
            "GLUT_KEY_RIGHT": "Key_Right", "GLUT_KEY_PAGE_UP": "Key_PageUp", "GLUT_KEY_PAGE_DOWN": "Key_PageDown",
            "GLUT_KEY_HOME": "Key_Home", "GLUT_KEY_END": "Key_End", "GLUT_KEY_INSERT": "Key_Insert",
            **{f"GLUT_KEY_F{i}": f"Key_F{i}" for i in range(1, 13)}}
_NAMED = {b"\x1b": ("Key_Escape", "\x1b"), b"\r": ("Key_Return", "\r"), b"\t": ("Key_Tab", "\t"),
          b"\x08": ("Key_Backspace", "\x08"), b"\x7f": ("Key_Delete", "\x7f"), b" ": ("Key_Space", " ")}
_BUTTONS = {"GLUT_LEFT_BUTTON": "LeftButton", "GLUT_MIDDLE_BUTTON": "MiddleButton", "GLUT_RIGHT_BUTTON": "RightButton"}


def _enum(owner: Any, scope: str, name: str) -> Any:
    """Qt enum member ``name`` (PyQt5: ``Qt.Key_A``; PyQt6 / PySide6: ``Qt.Key.Key_A``)."""
    scoped = getattr(owner, scope, None)
    if scoped is not None and hasattr(scoped, name):
        return getattr(scoped, name)
    return getattr(owner, name)


class ScriptedInput:
    """The ``--events`` as Qt events for one binding."""

    def __init__(self, binding: str) -> None:
        mods = __import__(f"{binding}.QtCore", fromlist=["Qt"]), __import__(f"{binding}.QtGui", fromlist=["QKeyEvent"])
        self.core, self.gui = mods
        self.buttons = 0
        self.pos = (0, 0)

    def events(self, scripted: Sequence[Any]) -> list[Any]:
        Qt, QEvent = self.core.Qt, self.core.QEvent
        no_mod = _enum(Qt, "KeyboardModifier", "NoModifier")
        out = []
        for ev in scripted:
            if ev.kind in ("Keyboard", "KeyboardUp", "Special", "SpecialUp"):
                arg = ev.args[0]
                if ev.kind.startswith("Special"):
                    key, text = _enum(Qt, "Key", _SPECIAL[arg]), ""
                elif arg in _NAMED:
                    name, text = _NAMED[arg]
                    key = _enum(Qt, "Key", name)
                else:
                    text = arg.decode("latin-1")
                    key = int(ord(text.upper()))  # Qt's key codes of printable keys: the upper-case character
                kind = _enum(QEvent, "Type", "KeyPress" if ev.kind in ("Keyboard", "Special") else "KeyRelease")
                mods = _enum(Qt, "KeyboardModifier", "ShiftModifier") if text.isupper() else no_mod
                out.append(self.gui.QKeyEvent(kind, key, mods, text))
                continue
            if ev.kind == "Mouse":
                button, state, x, y = ev.args
                b = _enum(Qt, "MouseButton", _BUTTONS[button])
                down = state == "GLUT_DOWN"
                self.buttons = (self.buttons | int(_int(b))) if down else (self.buttons & ~int(_int(b)))
                kind = _enum(QEvent, "Type", "MouseButtonPress" if down else "MouseButtonRelease")
            else:
                x, y = ev.args
                b = _enum(Qt, "MouseButton", "NoButton")
                kind = _enum(QEvent, "Type", "MouseMove")
            self.pos = (x, y)
            held = _enum(Qt, "MouseButton", "NoButton")
            for name in ("LeftButton", "RightButton", "MiddleButton"):
                member = _enum(Qt, "MouseButton", name)
                if self.buttons & int(_int(member)):
                    held = held | member
            point = self.core.QPointF(float(x), float(y))
            out.append(self.gui.QMouseEvent(kind, point, point, b, held, no_mod))
        return out


def _int(value: Any) -> int:
    return int(getattr(value, "value", value))


IDLE_MS = 500
"""Wall-clock milliseconds without a new frame after which a headless run with no scripted
events left is over (an event-driven program waiting for input that cannot come)."""


class IdleStop:
    """Quits the application when no frame was presented for :data:`IDLE_MS` and no scripted
    events are left (:meth:`watch` after each frame)."""

    def __init__(self, binding: str, events_left: Callable[[], bool]) -> None:
        self.core = __import__(f"{binding}.QtCore", fromlist=["QTimer"])
        self.widgets = __import__(f"{binding}.QtWidgets", fromlist=["QApplication"])
        self.events_left = events_left
        self.frames = 0

    def watch(self) -> None:
        self.frames += 1
        seen = self.frames
        self.core.QTimer.singleShot(IDLE_MS, lambda: self._check(seen))

    def _check(self, seen: int) -> None:
        app = self.widgets.QApplication.instance()
        if seen == self.frames and not self.events_left() and app is not None:
            app.quit()


def make_widget_class(binding: str, name: str, presenter: Presenter) -> type:
    """The softgl-backed stand-in for ``binding``'s GL widget class ``name``."""
    widgets = __import__(f"{binding}.QtWidgets", fromlist=["QWidget"])
    gui = __import__(f"{binding}.QtGui", fromlist=["QPainter"])
    core = __import__(f"{binding}.QtCore", fromlist=["QCoreApplication"])
    sets_viewport = name == "QOpenGLWidget"
    scripted = ScriptedInput(binding)
    fmt = getattr(gui.QImage, "Format", gui.QImage)
    idle = IdleStop(binding, lambda: presenter.events_left)

    class SoftGLWidget(widgets.QWidget):
        """QOpenGLWidget / QGLWidget drawn by softgl (see the module docstring)."""

        def __init__(self, *args: Any, **kwargs: Any) -> None:
            super().__init__(*args, **kwargs)
            self._softgl_ctx: Any = None
            self._softgl_initialized = False
            self._softgl_image: Optional[Any] = None

        # --- the GL side
        def _softgl_context(self) -> Any:
            import softgl

            w, h = max(1, self.width()), max(1, self.height())
            if self._softgl_ctx is None:
                self._softgl_ctx = softgl.Context(w, h, depth=True, stencil=True, double_buffered=True)
            elif (self._softgl_ctx.width, self._softgl_ctx.height) != (w, h):
                self._softgl_ctx.resize(w, h)
            return self._softgl_ctx

        def _softgl_init(self) -> None:
            if not self._softgl_initialized:
                self._softgl_initialized = True
                self.makeCurrent()
                self.initializeGL()
                presenter.start(self._softgl_post)

        def _softgl_post(self, events: Sequence[Any]) -> None:
            for event in scripted.events(events):
                core.QCoreApplication.postEvent(self, event)

        def makeCurrent(self) -> None:
            self._softgl_context().make_current()

        def doneCurrent(self) -> None:
            pass

        def defaultFramebufferObject(self) -> int:
            return 0

        def isValid(self) -> bool:
            return True

        def initializeGL(self) -> None:
            pass

        def resizeGL(self, w: int, h: int) -> None:
            pass

        def paintGL(self) -> None:
            pass

        def updateGL(self) -> None:
            self.update()

        def grabFramebuffer(self) -> Any:
            image = self._softgl_context().image()
            h, w = image.shape[:2]
            data = image.tobytes()
            return gui.QImage(data, w, h, 3 * w, fmt.Format_RGB888).copy()

        grabFrameBuffer = grabFramebuffer

        # --- Qt's side
        def resizeEvent(self, event: Any) -> None:
            super().resizeEvent(event)
            self._softgl_init()
            self.makeCurrent()
            self.resizeGL(self.width(), self.height())

        def paintEvent(self, event: Any) -> None:
            if presenter.limit_reached:
                return  # the run is over: the application was asked to quit
            self._softgl_init()
            self.makeCurrent()
            if sets_viewport:
                from softgl import GL

                GL.glViewport(0, 0, self.width(), self.height())
            self.paintGL()
            ctx = self._softgl_context()
            presenter.present(ctx)
            if presenter.limit_reached:
                app = widgets.QApplication.instance()
                if app is not None:
                    app.quit()
            elif presenter.headless:
                idle.watch()
            if not presenter.headless:
                self._softgl_image = self.grabFramebuffer()
                painter = gui.QPainter(self)
                painter.drawImage(0, 0, self._softgl_image)
                painter.end()

    SoftGLWidget.__name__ = SoftGLWidget.__qualname__ = name
    return SoftGLWidget


def take_over(module: types.ModuleType, presenter: Presenter) -> Callable[[], None]:
    """Replace ``module``'s GL widget class for the run; returns the undo."""
    binding, name = BINDINGS[module.__name__]
    real = getattr(module, name, None)
    if real is None:
        return lambda: None
    setattr(module, name, make_widget_class(binding, name, presenter))
    return lambda: setattr(module, name, real)
