"""glutGet and the other state queries (device, modifiers, layers, extensions)."""
from __future__ import annotations

from typing import Any

from .constants import *  # noqa: F401,F403
from .constants import _SCREEN_SIZE, _SCREEN_SIZE_MM
from .state import _Window, _gl, _state, _warn
# --------------------------------------------------------------------------- queries


def glutGet(query: int) -> int:
    """freeglut's glutGet for the window, init, screen and time queries.

    Window queries with no current window return 0; an unknown query warns
    "glutGet(): missing enum handle N" on stderr and returns -1, as freeglut.
    """
    q = int(query)
    s = _state
    if q == GLUT_ELAPSED_TIME:
        return int(s.clock.now())
    if q == GLUT_INIT_STATE:
        return int(s.initialized)
    if q == GLUT_INIT_WINDOW_X:
        return s.init_pos[0]
    if q == GLUT_INIT_WINDOW_Y:
        return s.init_pos[1]
    if q == GLUT_INIT_WINDOW_WIDTH:
        return s.init_size[0]
    if q == GLUT_INIT_WINDOW_HEIGHT:
        return s.init_size[1]
    if q == GLUT_INIT_DISPLAY_MODE:
        return s.display_mode
    if q == GLUT_INIT_MAJOR_VERSION:
        return s.context_version[0]
    if q == GLUT_INIT_MINOR_VERSION:
        return s.context_version[1]
    if q == GLUT_INIT_FLAGS:
        return s.context_flags
    if q == GLUT_INIT_PROFILE:
        return s.context_profile
    if q in (GLUT_SCREEN_WIDTH, GLUT_SCREEN_HEIGHT):
        # on screen, the real screen's size (freeglut asks the X server); headless, freeglut's under Xvfb
        size = s.backend.screen_size() if s.backend is not None else _SCREEN_SIZE
        return size[0] if q == GLUT_SCREEN_WIDTH else size[1]
    if q == GLUT_SCREEN_WIDTH_MM:
        return _SCREEN_SIZE_MM[0]
    if q == GLUT_SCREEN_HEIGHT_MM:
        return _SCREEN_SIZE_MM[1]
    if q == GLUT_DISPLAY_MODE_POSSIBLE:
        return 1
    if q == GLUT_MENU_NUM_ITEMS:
        menu = _state.menus.get(_state.current_menu)
        return len(menu.items) if menu else 0
    if q in (GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_RENDERING_CONTEXT):
        return s.options.get(q, 0)
    if q in _WINDOW_QUERIES:
        win = s.windows.get(s.current)
        if win is None:
            return 0
        return _window_query(win, q)
    _warn(f"glutGet(): missing enum handle {q}")
    return -1


def _window_query(win: _Window, q: int) -> int:
    """glutGet's per-window answers: the buffers of the window's framebuffer (its display mode)."""
    fb = win.ctx.framebuffer
    alpha = fb.alpha_bits
    if q == GLUT_WINDOW_X:
        return win.x
    if q == GLUT_WINDOW_Y:
        return win.y
    if q == GLUT_WINDOW_WIDTH:
        return win.width
    if q == GLUT_WINDOW_HEIGHT:
        return win.height
    if q == GLUT_WINDOW_DOUBLEBUFFER:
        return int(win.double_buffered)
    if q == GLUT_WINDOW_RGBA:
        return 1
    if q in (GLUT_WINDOW_RED_SIZE, GLUT_WINDOW_GREEN_SIZE, GLUT_WINDOW_BLUE_SIZE):
        return 8
    if q == GLUT_WINDOW_ALPHA_SIZE:
        return alpha
    if q == GLUT_WINDOW_BUFFER_SIZE:
        return 24 + alpha
    if q == GLUT_WINDOW_DEPTH_SIZE:
        return fb.depth_bits
    if q == GLUT_WINDOW_STENCIL_SIZE:
        return fb.stencil_bits
    if q == GLUT_WINDOW_CURSOR:
        return win.cursor
    return 0  # accum, stereo, samples, parent, children, colormap, borders, format id


_WINDOW_QUERIES = {
    GLUT_WINDOW_X, GLUT_WINDOW_Y, GLUT_WINDOW_WIDTH, GLUT_WINDOW_HEIGHT, GLUT_WINDOW_BUFFER_SIZE,
    GLUT_WINDOW_STENCIL_SIZE, GLUT_WINDOW_DEPTH_SIZE, GLUT_WINDOW_RED_SIZE, GLUT_WINDOW_GREEN_SIZE,
    GLUT_WINDOW_BLUE_SIZE, GLUT_WINDOW_ALPHA_SIZE, GLUT_WINDOW_ACCUM_RED_SIZE, GLUT_WINDOW_ACCUM_GREEN_SIZE,
    GLUT_WINDOW_ACCUM_BLUE_SIZE, GLUT_WINDOW_ACCUM_ALPHA_SIZE, GLUT_WINDOW_DOUBLEBUFFER, GLUT_WINDOW_RGBA,
    GLUT_WINDOW_PARENT, GLUT_WINDOW_NUM_CHILDREN, GLUT_WINDOW_COLORMAP_SIZE, GLUT_WINDOW_NUM_SAMPLES,
    GLUT_WINDOW_STEREO, GLUT_WINDOW_CURSOR, GLUT_WINDOW_FORMAT_ID, GLUT_WINDOW_BORDER_WIDTH,
    GLUT_WINDOW_HEADER_HEIGHT,
}


def glutDeviceGet(query: int) -> int:
    """No input devices headless: every device query answers 0."""
    return 0


def glutGetModifiers() -> int:
    """GLUT_ACTIVE_SHIFT | GLUT_ACTIVE_CTRL | GLUT_ACTIVE_ALT held at the input event being
    delivered; outside keyboard/special/mouse callbacks freeglut warns and returns 0."""
    if _state.modifiers is None:
        _warn("glutGetModifiers() called outside an input callback")
        return 0
    return int(_state.modifiers)


def glutLayerGet(query: int) -> int:
    """No overlays: every layer query answers 0 (GLUT_NORMAL layer in use)."""
    return 0


def glutExtensionSupported(extension: Any) -> int:
    """softgl.GL advertises no extensions to GLUT programs."""
    return 0


def glutIgnoreKeyRepeat(ignore: int) -> None:
    """No keyboard headless."""


def glutSetKeyRepeat(repeatMode: int) -> None:
    """No keyboard headless."""


def glutReportErrors() -> None:
    """Print pending GL errors as freeglut does (glGetError until GL_NO_ERROR)."""
    gl = _gl()
    for _ in range(64):  # bounded: a broken glGetError must not hang us
        err = gl.glGetError()
        if not err:
            return
        _warn(f"GL error: {err:#x}")
