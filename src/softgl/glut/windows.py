"""glutInit, the glutInit* settings and the window functions (create, destroy,
current window, title, size, position, redisplay, swap)."""
from __future__ import annotations

import functools
import re
from typing import Any, Callable, Sequence

from . import loop, session
from .constants import *  # noqa: F401,F403
from .constants import _DEFAULT_WINDOW_SIZE, _SCREEN_SIZE
from .state import _Window, _as_bytes, _as_str, _current_window, _fatal, _gl, _make_current, _require_init, _state, _warn
# --------------------------------------------------------------------------- initialisation

# freeglut's own command-line options (fg_init.c) and whether each takes a value.
_GLUT_OPTIONS = {"-display": True, "-geometry": True, "-direct": False, "-indirect": False,
                 "-iconic": False, "-gldebug": False, "-sync": False}
_GEOMETRY = re.compile(r"^(?:(\d+)?(?:[xX](\d+))?)?(?:([+-]\d+)([+-]\d+))?$")


def _apply_geometry(spec: bytes) -> None:
    """Apply an X geometry string ``WxH+X+Y`` (each part optional) as freeglut's -geometry."""
    m = _GEOMETRY.match(spec.decode("latin-1"))
    if not m:
        return
    w, h, x, y = m.groups()
    width, height = _state.init_size
    if w:
        width = int(w)
    if h:
        height = int(h)
    _state.init_size = (width, height)
    if x is not None and y is not None:
        # X geometry: a negative offset is measured from the right/bottom screen edge
        xi, yi = int(x), int(y)
        if x.startswith("-"):
            xi = _SCREEN_SIZE[0] + xi - width
        if y.startswith("-"):
            yi = _SCREEN_SIZE[1] + yi - height
        _state.init_pos = (xi, yi)


def glutInit(*args: Any) -> Any:
    """Initialise GLUT; PyOpenGL's calling conventions and result.

    Accepts nothing, an argv list (``glutInit(sys.argv)``), the strings as separate
    arguments, or the raw ``(count, *strings)`` form. Returns the argument list
    as bytes with freeglut's own options (-display, -geometry WxH+X+Y, -direct,
    -indirect, -iconic, -gldebug, -sync) removed; ``[b'foo']`` when called without
    arguments. A second call returns its ``args`` tuple untouched, as PyOpenGL.
    """
    if _state.initialized:
        return args
    argv: Sequence[Any]
    if args:
        first, rest = args[0], args[1:]
        if isinstance(first, int):
            if first != len(rest):
                raise ValueError(
                    f"Specified count of {first} does not match length ({len(rest)}) of argument list {rest}"
                )
            argv = rest
        elif isinstance(first, (bytes, str)):
            argv = (first,) + tuple(rest)
        else:
            argv = first
    else:
        argv = []
    items = [_as_bytes(a) for a in argv]
    if not items:
        items = [b"foo"]
    run = session.current()  # the installed session, or one from the environment (python prog.py)
    run.clock = session.Clock(run.clock_mode or "virtual")  # GLUT_ELAPSED_TIME counts from glutInit
    _state.initialized = True
    _state.program_name = items[0].decode("utf-8", "replace")
    loop._attach_display()
    kept = items[:1]
    i = 1
    while i < len(items):
        opt = items[i].decode("latin-1")
        if opt in _GLUT_OPTIONS:
            if _GLUT_OPTIONS[opt]:
                if i + 1 < len(items):
                    if opt == "-geometry":
                        _apply_geometry(items[i + 1])
                    i += 2
                else:
                    _fatal(f"{opt} parameter must be followed by a value")
                continue
            i += 1
            continue
        kept.append(items[i])
        i += 1
    return kept


def glutInitDisplayMode(displayMode: int) -> None:
    """Set the display mode (GLUT_RGBA, GLUT_DOUBLE, GLUT_DEPTH, ...) for new windows."""
    _state.display_mode = int(displayMode)


def glutInitWindowSize(width: int, height: int) -> None:
    """Set the size of windows created from now on (freeglut default 300x300)."""
    _state.init_size = (int(width), int(height))


def glutInitWindowPosition(x: int, y: int) -> None:
    """Set the position of windows created from now on (-1, -1: let the system choose)."""
    _state.init_pos = (int(x), int(y))


def glutInitContextVersion(majorVersion: int, minorVersion: int) -> None:
    """Record the requested GL version (softgl always provides GL 2.1 compatibility)."""
    _state.context_version = (int(majorVersion), int(minorVersion))


def glutInitContextFlags(flags: int) -> None:
    """Record context flags (no effect headless)."""
    _state.context_flags = int(flags)


def glutInitContextProfile(profile: int) -> None:
    """Record the requested profile (no effect headless)."""
    _state.context_profile = int(profile)


def glutSetOption(option_flag: int, value: int) -> None:
    """Set a freeglut option (stored; GLUT_ACTION_ON_WINDOW_CLOSE is reported by glutGet)."""
    _state.options[int(option_flag)] = int(value)

# --------------------------------------------------------------------------- windows


def glutCreateWindow(title: Any) -> int:
    """Create a top-level window: a current softgl.Context of the initial window size.

    Returns the window id (1, 2, ... in creation order, never reused, as freeglut).
    """
    _require_init("glutCreateWindow")
    import softgl

    width, height = _state.init_size
    if width <= 0 or height <= 0:
        width, height = _DEFAULT_WINDOW_SIZE
    mode = _state.display_mode
    # The framebuffer has exactly the buffers the display mode asks for, as freeglut's visual
    # on Mesa: no GLUT_DEPTH, no depth buffer (the depth test then always passes).
    ctx = softgl.Context(width, height, depth=bool(mode & GLUT_DEPTH), stencil=bool(mode & GLUT_STENCIL),
                         alpha=bool(mode & GLUT_ALPHA), double_buffered=bool(mode & GLUT_DOUBLE))
    wid = _state.next_window_id
    _state.next_window_id += 1
    session.current().windows_created += 1
    win = _Window(wid, _as_str(title), (width, height), _state.init_pos, _state.display_mode, ctx)
    # softgl.Context calls its present_hook from glFlush/glFinish
    ctx.present_hook = functools.partial(loop._on_context_flush, wid)
    _state.windows[wid] = win
    _state.current = wid
    if _state.backend is not None:  # on screen: freeglut maps the window now
        win.native = _state.backend.open_window(win)
    return wid


def glutDestroyWindow(window: int) -> None:
    """Destroy a window. Afterwards no window is current (PyOpenGL's wrapper makes the
    window current before destroying it, so that is what PyOpenGL programs see)."""
    _require_init("glutDestroyWindow")
    win = _state.windows.pop(int(window), None)
    if win is None:
        _warn(f"glutDestroyWindow(): window ID {int(window)} not found!")
        return
    if win.native is not None:
        win.native.destroy()
        win.native = None
    _state.current = 0


def glutGetWindow() -> int:
    """The current window's id, 0 if none."""
    return _state.current if _state.current in _state.windows else 0


def glutSetWindow(window: int) -> None:
    """Make a window (and its softgl.Context) current."""
    _require_init("glutSetWindow")
    win = _state.windows.get(int(window))
    if win is None:
        _warn(f"glutSetWindow(): window ID {int(window)} not found!")
        return
    _make_current(win)


def glutSetWindowTitle(title: Any) -> None:
    """Set the current window's title (no title bar headless; kept on the window)."""
    win = _current_window("glutSetWindowTitle")
    win.title = _as_str(title)
    if win.native is not None:
        win.native.set_title(win.title)


def glutSetIconTitle(title: Any) -> None:
    """Set the current window's icon title (no effect headless)."""
    _current_window("glutSetIconTitle").icon_title = _as_str(title)


def glutReshapeWindow(width: int, height: int) -> None:
    """Resize the current window: reallocates its framebuffer and queues a reshape."""
    win = _current_window("glutReshapeWindow")
    width, height = int(width), int(height)
    if (width, height) != (win.width, win.height):
        win.ctx.resize(width, height)
        win.width, win.height = width, height
        if win.native is not None:
            win.native.resize(width, height)
    win.needs_reshape = True
    win.redisplay = True


def glutPositionWindow(x: int, y: int) -> None:
    """Move the current window (only glutGet(GLUT_WINDOW_X/Y) sees it headless)."""
    win = _current_window("glutPositionWindow")
    win.x, win.y = int(x), int(y)
    if win.native is not None:
        win.native.move(win.x, win.y)


def _window_op(name: str, action: str, what: str) -> Callable[[], None]:
    def fn() -> None:
        win = _current_window(name)
        if win.native is not None:
            getattr(win.native, action)()

    fn.__name__ = fn.__qualname__ = name
    fn.__doc__ = f"On screen: {what}. No effect on a headless window (it must exist, as in freeglut)."
    return fn


glutShowWindow = _window_op("glutShowWindow", "map", "show (map) the current window")
glutHideWindow = _window_op("glutHideWindow", "hide", "hide (withdraw) the current window")
glutIconifyWindow = _window_op("glutIconifyWindow", "iconify", "iconify the current window")
glutPushWindow = _window_op("glutPushWindow", "lower", "lower the current window below its siblings")
glutPopWindow = _window_op("glutPopWindow", "raise_", "raise the current window above its siblings")
glutFullScreen = _window_op("glutFullScreen", "full_screen", "make the current window full screen")
glutFullScreenToggle = _window_op("glutFullScreenToggle", "toggle_full_screen", "toggle the current window's full-screen state")


def glutSetCursor(cursor: int) -> None:
    """Set the current window's cursor (reported by glutGet(GLUT_WINDOW_CURSOR))."""
    _current_window("glutSetCursor").cursor = int(cursor)


def glutWarpPointer(x: int, y: int) -> None:
    """Move the pointer to window pixel (x, y) on screen (origin top-left); no pointer headless."""
    win = _current_window("glutWarpPointer")
    if win.native is not None:
        win.native.warp_pointer(int(x), int(y))


def glutSetWindowData(data: Any) -> None:
    """Attach user data to the current window."""
    _current_window("glutSetWindowData").data = data


def glutGetWindowData() -> Any:
    """User data attached to the current window (None if unset)."""
    return _current_window("glutGetWindowData").data


def glutPostRedisplay() -> None:
    """Mark the current window for redisplay at the next main-loop iteration."""
    _current_window("glutPostRedisplay").redisplay = True


def glutPostWindowRedisplay(window: int) -> None:
    """Mark the given window for redisplay."""
    _require_init("glutPostWindowRedisplay")
    win = _state.windows.get(int(window))
    if win is None:
        _fatal(f"Function <glutPostWindowRedisplay> called with invalid window ID {int(window)}.")
    win.redisplay = True  # type: ignore[union-attr]


def glutSwapBuffers() -> None:
    """Finish the frame: glFlush, and in a double-buffered window present it.

    (freeglut's glutSwapBuffers flushes first and does nothing more in a
    single-buffered window, where the flush itself presents.)
    """
    win = _current_window("glutSwapBuffers")
    _gl().glFlush()
    if win.double_buffered:
        loop._present(win)
