"""softgl.GLUT's module-level state: windows, menus, the clock, and the helpers
every other part of :mod:`softgl.glut` shares (freeglut's warning/error formats).

There is exactly one :data:`_state` object for the life of the process:
:func:`_reset` re-initialises it in place, so modules that imported it keep
seeing the live state.
"""
from __future__ import annotations

import itertools
import sys
from pathlib import Path
from typing import Any, Callable, Optional

from .constants import *  # noqa: F401,F403
from .constants import _DEFAULT_DISPLAY_MODE, _DEFAULT_WINDOW_SIZE, Callback
from . import session as _session
from .session import Clock


class _Window:
    """One headless GLUT window: a softgl.Context plus freeglut's per-window state."""

    def __init__(self, wid: int, title: str, size: tuple[int, int], pos: tuple[int, int], mode: int, ctx: Any):
        self.id = wid
        self.title = title
        self.icon_title = title
        self.width, self.height = size
        self.x, self.y = pos
        self.mode = mode
        self.ctx = ctx
        self.callbacks: dict[str, Callable[..., Any]] = {}
        # A new window is mapped, i.e. freeglut owes it a reshape, a visibility notice and a display.
        self.needs_reshape = True
        self.needs_visibility = True
        self.redisplay = True
        self.cursor = GLUT_CURSOR_INHERIT
        self.data: Any = None
        self.native: Any = None  # the on-screen window (softgl.glut.window.TkWindow) when windowed
        self.status = ""  # softgl's status line under the image (softgl.glut.window.set_status_line)

    @property
    def double_buffered(self) -> bool:
        return bool(self.mode & GLUT_DOUBLE)


class _Menu:
    def __init__(self, mid: int, func: Callable[[int], Any]) -> None:
        self.id = mid
        self.func = func
        self.items: list[tuple[str, int, bool]] = []  # (label, value or submenu id, is_submenu)
        self.data: Any = None



_Clock = Clock  # the GLUT clock lives in the session (softgl.glut.session)


class _State:
    """All module-level GLUT state, so tests can start afresh with :func:`_reset`."""

    def __init__(self) -> None:
        self.initialized = False
        self.program_name = ""  # argv[0] as given to glutInit
        self.display_mode = _DEFAULT_DISPLAY_MODE
        self.init_size = _DEFAULT_WINDOW_SIZE
        self.init_pos = (-1, -1)
        self.windows: dict[int, _Window] = {}
        self.next_window_id = 1
        self.current = 0
        self.idle: Callback = None
        self.menu_state: Callback = None
        self.menu_status: Callback = None
        self.timers: list[tuple[float, int, Callable[[int], Any], int]] = []
        self.timer_seq = itertools.count()
        # glutGetModifiers' answer: the modifiers of the input event being delivered, None outside one
        self.modifiers: Optional[int] = None
        self.backend: Any = None  # softgl.glut.window.TkBackend while the loop runs in a real window
        self.options: dict[int, int] = {GLUT_ACTION_ON_WINDOW_CLOSE: GLUT_ACTION_EXIT, GLUT_RENDERING_CONTEXT: GLUT_CREATE_NEW_CONTEXT}
        self.context_version = (1, 0)
        self.context_flags = 0
        self.context_profile = 0
        # main-loop state
        self.in_loop = False
        self.leave = False
        self.presented_this_iteration = False
        self.event_session = False  # frames are being counted across glutMainLoopEvent calls
        # menus (bookkeeping only)
        self.menus: dict[int, _Menu] = {}
        self.menu_ids = itertools.count(1)
        self.current_menu = 0

    # The run's clock, input queue and frames are the session's (softgl.glut.session).
    @property
    def clock(self) -> Clock:
        return _session.current().clock

    @property
    def events(self) -> list[tuple[int, str, tuple[Any, ...], int]]:
        return _session.current().events


_state = _State()


def _reset() -> None:
    """Forget every window, callback, timer, glutInit and the session (public:
    :func:`softgl.glut.session.reset`).

    Re-initialises :data:`_state` in place (other modules hold references to it)."""
    for win in list(_state.windows.values()):
        if win.native is not None:
            win.native.destroy()
    _state.__dict__.clear()
    _state.__init__()  # type: ignore[misc]
    _session._current = None  # the next glutInit (or session.current()) makes a new one


def _make_current(win: _Window) -> None:
    _state.current = win.id
    make_current = getattr(win.ctx, "make_current", None)
    if callable(make_current):
        make_current()


def _program_name() -> str:
    # freeglut prints the argv[0] given to glutInit verbatim ("foo" for PyOpenGL's glutInit())
    if _state.initialized and _state.program_name:
        return _state.program_name
    return Path(sys.argv[0]).name if sys.argv and sys.argv[0] else "softgl"


def _warn(message: str) -> None:
    # freeglut's fgWarning format
    sys.stderr.write(f"freeglut ({_program_name()}): {message}\n")


class GLUTError(RuntimeError):
    """A condition freeglut reports with fgError (and then exit()s on)."""


def _fatal(message: str) -> None:
    raise GLUTError(f"freeglut ({_program_name()}): {message}")


def _require_init(name: str) -> None:
    if not _state.initialized:
        _fatal(f"Function <{name}> called without first calling 'glutInit'.")


def _current_window(name: str) -> _Window:
    _require_init(name)
    win = _state.windows.get(_state.current)
    if win is None:
        _fatal(f"Function <{name}> called with no current window defined.")
    return win  # type: ignore[return-value]


def _gl() -> Any:
    from softgl import GL

    return GL


def _as_bytes(value: Any) -> bytes:
    if isinstance(value, bytes):
        return value
    return str(value).encode("utf-8")


def _as_str(value: Any) -> str:
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return str(value)


def _not_implemented(name: str) -> Callable[..., Any]:
    def stub(*args: Any, **kwargs: Any) -> Any:
        raise NotImplementedError(f"softgl: {name} is not implemented")

    stub.__name__ = name
    stub.__qualname__ = name
    stub.__doc__ = f"Not implemented by softgl's headless GLUT: raises NotImplementedError."
    return stub
