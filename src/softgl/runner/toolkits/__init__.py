"""Window toolkits other than GLUT under ``softgl run``: pygame, glfw, pyglet, Qt.

:func:`installed` puts a meta-path finder in front of ``sys.meta_path`` for the run.  When
the program imports a supported toolkit, the finder loads the real package (where the
toolkit itself is needed: pygame's events and windows) or softgl's stand-in (glfw headless
needs no glfw library), then hands it to the toolkit's module here
(:mod:`.pygame`, ...), which replaces the calls that make a GL context current and
present a frame.  Those talk to the run through a :class:`Presenter`:

* ``present(ctx)`` -- the program presented ``ctx``'s colour buffer (``pygame.display.flip``,
  ``glfw.swap_buffers``, ...): headless, the frame is counted, written, the virtual clock
  advanced, and the events scripted for the next frame are delivered through the toolkit's
  ``deliver`` callback; past the --frames limit it raises the runner's stop signal
  (:class:`softgl.glut.loop.FrameLimit`, a ``SystemExit(0)``);
* ``start(deliver)`` -- the toolkit's window exists: frame 1's events are delivered now, the
  later ones through ``deliver`` as frames are presented;
* ``limit_reached`` -- whether the --frames limit has been presented (the toolkit then asks
  the program to close its window, as a user would: pygame's QUIT, glfw's should-close ...).

Toolkits softgl does not take over (wxPython's GLCanvas, pyopengltk, kivy, libGL / libEGL
loaded through ctypes) stop the run with one line naming the toolkit and what softgl
supports (:class:`ToolkitError`).
"""
from __future__ import annotations

import contextlib
import ctypes
import importlib.abc
import importlib.machinery
import importlib.util
import os
import sys
import types
from typing import Any, Callable, Iterator, Optional, Protocol, Sequence

SUPPORTED = "GLUT (PyOpenGL's OpenGL.GLUT), pygame, glfw, pyglet and Qt (QOpenGLWidget, QGLWidget)"
"""What ``softgl run`` runs, as the one-line messages name it."""


class ToolkitError(RuntimeError):
    """A toolkit call softgl cannot honour (an unsupported toolkit, a core-profile context);
    the message is one line, printed as the run's error."""


class UnsupportedToolkit(ImportError, ToolkitError):
    """Importing a toolkit that creates GL contexts softgl does not take over."""

    def __init__(self, name: str, what: str) -> None:
        super().__init__(f"{what} is not supported by softgl run: it runs {SUPPORTED} programs", name=name)


UNSUPPORTED: dict[str, str] = {
    "wx.glcanvas": "wxPython's GLCanvas (wx.glcanvas)",
    "pyopengltk": "pyopengltk (Tk's OpenGLFrame)",
    "kivy": "kivy (its own OpenGL ES window)",
    "OpenGL.Tk": "PyOpenGL's Togl widget (OpenGL.Tk)",
}
"""Modules whose import stops the run, -> the toolkit as the line names it."""

GL_LIBRARIES = ("libGL.so", "libGLX", "libEGL", "libOpenGL", "libGLESv", "opengl32", "OpenGL.framework")
"""Library names a program loading them through ctypes is told about (raw GLX/EGL/WGL)."""


class Presenter(Protocol):
    """What a toolkit module asks of the run (see the module docstring)."""

    headless: bool

    def start(self, deliver: Callable[[Sequence[Any]], None]) -> None:
        """The toolkit's window exists: deliver frame 1's scripted events now, later ones as frames go."""

    def present(self, ctx: Any) -> None:
        """``ctx``'s colour buffer is the next frame (raises the stop signal past the limit)."""

    @property
    def limit_reached(self) -> bool:
        """Whether the --frames limit has been presented."""

    @property
    def events_left(self) -> bool:
        """Whether scripted events wait for frames not presented yet."""

    def elapsed_ms(self) -> int:
        """Virtual milliseconds since --start."""

    def seconds(self) -> float:
        """Virtual seconds (what time.time() reads)."""

    def warn(self, line: str) -> None:
        """One warning line on the run's stderr."""


def stop_signal() -> BaseException:
    """The runner's stop signal (GLUT's FrameLimit, a ``SystemExit(0)``): the run is over."""
    from softgl.glut.session import FrameLimit

    return FrameLimit()


class RunPresenter:
    """:class:`Presenter` over ``softgl run``'s session (its clock, scripted events and stderr)
    and GLUT's frame sink (frame limit, output directory, written frames), so a toolkit's
    frames are numbered, written and limited as GLUT's are."""

    def __init__(self, session: Any, headless: bool) -> None:
        self.session = session
        self.headless = headless
        self._deliver: Optional[Callable[[Sequence[Any]], None]] = None

    def start(self, deliver: Callable[[Sequence[Any]], None]) -> None:
        first = self._deliver is None
        self._deliver = deliver
        if first:
            self._hand_over(self.session.clock.frames + 1)

    def present(self, ctx: Any) -> None:
        from softgl.glut import session

        glut = session.current()  # GLUT's session object: its limit, sink and clock
        glut.present(ctx.image, on_screen=not self.headless)
        number = glut.frames_presented
        if self.headless:
            clock = self.session.clock
            clock.frames = max(clock.frames, number)  # time.time() of the next frame
            self._hand_over(number + 1)

    @property
    def limit_reached(self) -> bool:
        if not self.headless:
            return False
        from softgl.glut import session

        return bool(session.current().limit_reached)

    @property
    def events_left(self) -> bool:
        return self.headless and bool(self.session.pending)

    def elapsed_ms(self) -> int:
        return int(self.session.clock.elapsed_ms())

    def seconds(self) -> float:
        if not self.headless:  # on screen the program sees the wall clock
            import time

            return time.perf_counter()
        return float(self.session.clock.seconds())

    def warn(self, line: str) -> None:
        self.session.stderr.write(f"softgl run: warning: {line}\n")

    def _hand_over(self, frame: int) -> None:
        if self._deliver is None or not self.headless:
            return
        events = self.session.pending.pop(frame, [])
        if events:
            self._deliver(events)


# --------------------------------------------------------------------------- the import hook

Patcher = Callable[[types.ModuleType, Presenter], Callable[[], None]]


def _pygame(module: types.ModuleType, presenter: Presenter) -> Callable[[], None]:
    from . import pygame as tk

    return tk.take_over(module, presenter)


def _qt(module: types.ModuleType, presenter: Presenter) -> Callable[[], None]:
    from . import qt as tk

    saved = os.environ.get("QT_QPA_PLATFORM")
    if presenter.headless:
        os.environ["QT_QPA_PLATFORM"] = "offscreen"  # no display needed (read when QApplication is made)
    undo = tk.take_over(module, presenter)

    def restore() -> None:
        undo()
        if saved is None:
            os.environ.pop("QT_QPA_PLATFORM", None)
        else:
            os.environ["QT_QPA_PLATFORM"] = saved

    return restore


TOOLKITS: dict[str, Patcher] = {"pygame": _pygame, "PyQt5.QtWidgets": _qt, "PyQt5.QtOpenGL": _qt,
                                "PyQt6.QtOpenGLWidgets": _qt, "PySide6.QtOpenGLWidgets": _qt}
"""Top-level package -> the function that takes it over (returns the function undoing it)."""


def _glfw(presenter: Presenter) -> types.ModuleType:
    from . import glfw as tk

    return tk.build_module(presenter)


def _pyglet(presenter: Presenter) -> types.ModuleType:
    from . import pyglet as tk

    modules = tk.build_modules(presenter)
    sys.modules.update({k: v for k, v in modules.items() if k != "pyglet"})
    return modules["pyglet"]


STANDINS: dict[str, Callable[[Presenter], types.ModuleType]] = {"glfw": _glfw, "pyglet": _pyglet}
"""Top-level package -> the function making softgl's stand-in for it (the real one is not needed)."""


class _StandinLoader(importlib.abc.Loader):
    def __init__(self, make: Callable[[], types.ModuleType]) -> None:
        self.make = make

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        return self.make()

    def exec_module(self, module: types.ModuleType) -> None:
        pass


class _Loader(importlib.abc.Loader):
    def __init__(self, real: importlib.abc.Loader, after: Callable[[types.ModuleType], None]) -> None:
        self.real = real
        self.after = after

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> Optional[types.ModuleType]:
        return self.real.create_module(spec)

    def exec_module(self, module: types.ModuleType) -> None:
        self.real.exec_module(module)
        self.after(module)


class _Finder(importlib.abc.MetaPathFinder):
    """Takes over the supported toolkits as they are imported, refuses the unsupported ones."""

    def __init__(self, registry: "Registry") -> None:
        self.registry = registry

    def find_spec(self, fullname: str, path: Any, target: Any = None) -> Optional[importlib.machinery.ModuleSpec]:
        if fullname in UNSUPPORTED or fullname.split(".", 1)[0] == "kivy":
            raise UnsupportedToolkit(fullname, UNSUPPORTED.get(fullname, UNSUPPORTED["kivy"]))
        top = fullname.split(".", 1)[0]
        if top in STANDINS and fullname not in STANDINS:
            raise UnsupportedToolkit(fullname, f"{fullname} (softgl run's {top} has {top}'s window, GL, event and "
                                               f"clock modules)")
        if fullname in STANDINS:
            presenter = self.registry.presenter
            return importlib.machinery.ModuleSpec(fullname, _StandinLoader(lambda: STANDINS[fullname](presenter)))
        if fullname not in TOOLKITS:
            return None
        spec = _real_spec(fullname, path, self)
        if spec is None or spec.loader is None:
            return None
        spec.loader = _Loader(spec.loader, self.registry.take_over)
        return spec


def _real_spec(fullname: str, path: Any, skip: importlib.abc.MetaPathFinder) -> Optional[importlib.machinery.ModuleSpec]:
    for finder in sys.meta_path:
        if finder is skip or not hasattr(finder, "find_spec"):
            continue
        spec = finder.find_spec(fullname, path)
        if spec is not None:
            return spec
    return None


class Registry:
    """The toolkits taken over during one run (undone by :meth:`close`)."""

    def __init__(self, presenter: Presenter) -> None:
        self.presenter = presenter
        self.undo: list[Callable[[], None]] = []
        self.taken: set[str] = set()

    def take_over(self, module: types.ModuleType) -> None:
        name = module.__name__
        if name in self.taken:
            return
        self.taken.add(name)
        self.undo.append(TOOLKITS[name](module, self.presenter))

    def close(self) -> None:
        while self.undo:
            self.undo.pop()()


def _from_program() -> bool:
    """Whether the ctypes load being made comes from the program (not softgl or a library)."""
    frame = sys._getframe(2)
    while frame is not None:
        name = frame.f_globals.get("__name__", "")
        if name == "__main__":
            return True
        frame = frame.f_back
    return False


@contextlib.contextmanager
def _refusing_gl_libraries() -> Iterator[None]:
    """The program's own ``ctypes.CDLL("libGL.so.1")`` (raw GLX/EGL) gets one line."""
    real_init = ctypes.CDLL.__init__

    def init(self: ctypes.CDLL, name: Any, *args: Any, **kwargs: Any) -> None:
        text = os.path.basename(str(name or ""))
        if any(text.startswith(lib) for lib in GL_LIBRARIES) and _from_program():
            raise ToolkitError(f"{text} loaded through ctypes (raw GLX/EGL/WGL) is not supported by softgl run: "
                               f"it runs {SUPPORTED} programs")
        real_init(self, name, *args, **kwargs)

    ctypes.CDLL.__init__ = init  # type: ignore[method-assign]
    try:
        yield
    finally:
        ctypes.CDLL.__init__ = real_init  # type: ignore[method-assign]


@contextlib.contextmanager
def installed(session: Any, headless: bool) -> Iterator[Registry]:
    """For the duration of the block, the toolkits the program imports are taken over
    (those already imported at once) and the unsupported ones refused; all undone after."""
    registry = Registry(RunPresenter(session, headless))
    finder = _Finder(registry)
    replaced = {k: v for k, v in sys.modules.items() if k.split(".", 1)[0] in STANDINS}
    for k in replaced:
        del sys.modules[k]  # a real glfw imported before the run is not the program's
    sys.meta_path.insert(0, finder)
    try:
        for name in TOOLKITS:
            if name in sys.modules:
                registry.take_over(sys.modules[name])
        with _refusing_gl_libraries():
            yield registry
    finally:
        with contextlib.suppress(ValueError):
            sys.meta_path.remove(finder)
        registry.close()
        for k in [k for k in sys.modules if k.split(".", 1)[0] in STANDINS]:
            del sys.modules[k]
        sys.modules.update(replaced)
