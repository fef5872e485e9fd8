"""softgl.GLUT: freeglut's API with PyOpenGL's ``OpenGL.GLUT`` names, signatures and
constant values, running headless on :class:`softgl.Context` framebuffers.

Headless main loop
------------------
The frame limit, where frames go, the clock and the input queue belong to the current
GLUT session (:mod:`softgl.glut.session`, its public API); ``glutInit`` creates it from
the ``SOFTGL_*`` environment variables below unless one was installed first
(``softgl run``, ``softgl tutorial`` and ``softgl view`` install theirs).

``glutMainLoop()`` runs freeglut's event order without a display: per iteration
it delivers, for every window, pending reshape (the registered callback, or
freeglut's default ``glViewport(0, 0, w, h)``) and visibility/window-status
notices, then the timers that are due (in due-time order, ties in registration
order), then posted redisplays, then the idle callback -- the order real freeglut
3 shows under Xvfb (reshape, visibility, due timers, display, idle).

A frame is *presented* at ``glutSwapBuffers`` in a double-buffered window, or at
``glFlush``/``glFinish`` in a single-buffered one (through each window context's
``present_hook``, which softgl.GL's glFlush/glFinish call).  Each presented frame is written as
``$SOFTGL_OUT/frame_0001.png``, ``frame_0002.png``, ... (``SOFTGL_OUT`` defaults to
``frames/``; an empty value disables writing).  The loop returns when
``$SOFTGL_FRAMES`` frames (default 1) have been presented, on
``glutLeaveMainLoop()``, on ``sys.exit()`` / ``sys.exit(0)`` in a callback, or when nothing
is pending any more (no idle callback, no timer, no redisplay posted).  Other
exceptions -- a ``sys.exit(N)`` with another status too, so the process ends with it
as freeglut's ``exit(N)`` -- propagate out of ``glutMainLoop`` after the loop state is
cleaned up.

Clock (``GLUT_ELAPSED_TIME``, timers): ``SOFTGL_CLOCK=virtual`` (default) is a
deterministic clock in milliseconds since ``glutInit``: it advances by
``SOFTGL_FRAME_MS`` (default 1000/60) per presented frame, by 1 ms per idle
call that presents nothing, and jumps straight to the next timer when nothing
else is pending -- so frame N of a program is reproducible and a program with a
one-second timer does not take a second to render.  ``SOFTGL_CLOCK=real`` uses
the wall clock (timers wait, bounded by ``SOFTGL_TIMEOUT`` seconds, default 60).
Every loop is bounded: ``_MAX_ITERATIONS_WITHOUT_FRAME`` iterations presenting
nothing end it with a message on stderr.

On screen
---------
When a display is available at ``glutInit`` (``DISPLAY`` is set and Tk can
connect to it) and ``SOFTGL_HEADLESS`` is not ``1``, every window goes on screen
at ``glutCreateWindow``, as in freeglut -- a Tk window showing the softgl
framebuffer at its top-left corner (why Tk: :mod:`softgl.glut.window`) -- and
``glutMainLoop`` runs until ``glutLeaveMainLoop``, ``SystemExit``, a window close
(GLUT_ACTION_ON_WINDOW_CLOSE) or the last window's destruction, then takes the
windows off the screen.  Keyboard,
special-key, mouse, mouse-wheel, motion, passive-motion, entry and reshape
(window resize) events are delivered as freeglut 3 does on X11 (the details:
:mod:`softgl.glut.window`), idle and timer callbacks as headless, frames are shown
at ``glutSwapBuffers`` (double-buffered) or ``glFlush`` (single-buffered), the
clock is the wall clock unless ``SOFTGL_CLOCK`` says otherwise, and neither
``SOFTGL_FRAMES`` nor ``SOFTGL_OUT`` applies.  glutGetModifiers answers inside
input callbacks as freeglut (and warns outside them).  ``softgl tutorial`` and
``softgl.cli.run_headless`` install a headless session: they always render to files.

Layout
------
This module is the PyOpenGL-compatible namespace; the implementation lives in
:mod:`softgl.glut`: ``constants`` (values, fonts, defaults), ``state`` (windows,
menus, clock, shared helpers), ``windows`` (glutInit*, window functions),
``callbacks`` (registration, timers, menus), ``queries`` (glutGet ...),
``shapes``, ``loop`` (main loop, presentation), ``window`` (the Tk window),
``stubs`` (not implemented).  Assigning one of the private names below on this
module (e.g. a test's ``monkeypatch.setattr(GLUT, "_MAX_ITERATIONS_WITHOUT_FRAME",
...)``) also sets it in the submodule that uses it.

Differences from freeglut on purpose: ``glutMainLoop`` returns instead of calling
``exit()`` (and a callback's ``sys.exit(0)`` returns from it); functions softgl does not implement exist and raise
``NotImplementedError("softgl: glutXxx is not implemented")``.
"""

from __future__ import annotations

import sys
import types

from .glut import callbacks as _callbacks_mod
from .glut import constants as _constants_mod
from .glut import loop as _loop_mod
from .glut import queries as _queries_mod
from .glut import shapes as _shapes_mod
from .glut import state as _state_mod
from .glut import stubs as _stubs_mod
from .glut import windows as _windows_mod
from .glut.callbacks import *  # noqa: F401,F403
from .glut.constants import *  # noqa: F401,F403
from .glut.loop import *  # noqa: F401,F403
from .glut.queries import *  # noqa: F401,F403
from .glut.shapes import *  # noqa: F401,F403
from .glut.state import GLUTError  # noqa: F401
from .glut.stubs import *  # noqa: F401,F403
from .glut.text import *  # noqa: F401,F403

# The other names PyOpenGL's GLUT star import gives (programs call glutInit(sys.argv) having
# imported only that): modules, ctypes types, the few GL enums it re-exports.
from .compat import pyopengl_names as _names  # noqa: E402
from .compat.enums import CONSTANTS as _GL_CONSTANTS  # noqa: E402

_GLUT_HELPERS = [n for n in _names.HELPERS if "Error" not in n and "error" not in n]
globals().update({name: getattr(_names, name) for name in _names.TYPES + _GLUT_HELPERS})
globals().update(_names.MODULES)
globals().update({name: _GL_CONSTANTS[name] for name in (
    "GL_BYTE", "GL_CHAR", "GL_DOUBLE", "GL_FALSE", "GL_FIXED", "GL_FLOAT", "GL_HALF_FLOAT",
    "GL_HALF_NV", "GL_INT", "GL_SHORT", "GL_TRUE", "GL_UNSIGNED_BYTE", "GL_UNSIGNED_INT",
    "GL_UNSIGNED_INT64", "GL_UNSIGNED_SHORT", "GL_VOID_P", "GL_INT64") if name in _GL_CONSTANTS})
globals().update({name: getattr(_names, name) for name in ("GL_CHAR", "GL_VOID_P", "lazy")})
from .glut.windows import *  # noqa: F401,F403

# PyOpenGL's GLUT-level helpers (OpenGL.GLUT.special, OpenGL.extensions, the platform).
HAVE_FREEGLUT = True
INITIALIZED = False  # PyOpenGL's module flag as a star import copies it, before glutInit
FUNCTION_TYPE = _names.ctypes.CFUNCTYPE


def available(entry_point) -> bool:
    """PyOpenGL 4's OpenGL.extensions.available: whether softgl implements the entry point."""
    return callable(entry_point) and not getattr(entry_point, "softgl_unimplemented", False)


def CurrentContextIsValid() -> bool:  # noqa: N802 (PyOpenGL's name)
    """PyOpenGL's platform check: True when a softgl context is current."""
    from .compat.core import get_current_or_none
    return get_current_or_none() is not None


def cleanupWindowContext(window) -> bool:  # noqa: N802 (PyOpenGL 4's name)
    """PyOpenGL 4's OpenGL.GLUT.special.cleanupWindowContext: softgl keeps no per-context
    PyOpenGL data, so there is nothing to clean; True when the window exists."""
    try:
        glutSetWindow(window)  # noqa: F405 (from .glut.windows)
    except Exception:  # noqa: BLE001 (PyOpenGL: it never raises)
        return False
    return True


def fgDeinitialize() -> None:  # noqa: N802 (freeglut's name)
    """freeglut's fgDeinitialize (PyOpenGL exports it): forget every window and glutInit."""
    _state_mod._reset()

# The private names of the one-file softgl.GLUT, by owning submodule, for tests of GLUT's own
# internals (the runner, the CLI and the viewer use softgl.glut.session's public API instead).
_PRIVATE: dict[types.ModuleType, tuple[str, ...]] = {
    _constants_mod: ("_DEFAULT_DISPLAY_MODE", "_DEFAULT_FRAME_MS", "_DEFAULT_WINDOW_SIZE", "_DEPTH_BITS", "_Font",
                     "_SCREEN_SIZE", "_SCREEN_SIZE_MM"),
    _state_mod: ("_Clock", "_Menu", "_State", "_Window", "_as_bytes", "_as_str", "_current_window", "_fatal", "_gl",
                 "_make_current", "_not_implemented", "_program_name", "_require_init",
                 "_state", "_warn"),
    _windows_mod: ("_GEOMETRY", "_GLUT_OPTIONS", "_apply_geometry", "_window_op"),
    _callbacks_mod: ("_menu",),
    _queries_mod: ("_WINDOW_QUERIES", "_window_query"),
    _shapes_mod: ("_shape", "_shapes"),
    _loop_mod: ("_MAX_ITERATIONS_WITHOUT_FRAME", "_call_window", "_display", "_iterate", "_on_context_flush",
                "_pending", "_present", "_run"),
    _stubs_mod: ("_NOT_IMPLEMENTED",),
}
_OWNER: dict[str, types.ModuleType] = {name: mod for mod, names in _PRIVATE.items() for name in names}
for _name, _mod in _OWNER.items():
    globals()[_name] = getattr(_mod, _name)
del _name, _mod


class _Namespace(types.ModuleType):
    """softgl.GLUT's module type: setting a private name sets it where it is used too."""

    def __setattr__(self, name: str, value: object) -> None:
        super().__setattr__(name, value)
        owner = _OWNER.get(name)
        if owner is not None:
            setattr(owner, name, value)


sys.modules[__name__].__class__ = _Namespace

__all__ = sorted(
    [n for n in globals() if (n.startswith("glut") or n.startswith("GLUT")) and n != "GLUTError"]
    + _names.TYPES + _GLUT_HELPERS + list(_names.MODULES) + [n for n in globals() if n.startswith("GL_")]
    + ["lazy", "HAVE_FREEGLUT", "INITIALIZED", "FUNCTION_TYPE", "available", "CurrentContextIsValid",
       "cleanupWindowContext", "fgDeinitialize"]
)
