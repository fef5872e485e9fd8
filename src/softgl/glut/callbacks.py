"""Callback registration (PyOpenGL's GLUTCallback objects), timers, queued input
events, and menus (bookkeeping only: no menu is ever shown)."""
from __future__ import annotations

import heapq
from typing import Any, Callable, Sequence

from .constants import *  # noqa: F401,F403
from .constants import Callback
from .state import _Menu, _as_str, _current_window, _fatal, _require_init, _state
# --------------------------------------------------------------------------- callbacks


class GLUTCallback:
    """A callback-registration function, as PyOpenGL's ``GLUTCallback`` objects:
    ``glutDisplayFunc(function)``; ``None`` unregisters."""

    # freeglut keeps these per application rather than per window
    _GLOBAL = {"Idle", "MenuState", "MenuStatus"}

    def __init__(self, typeName: str, parameterNames: Sequence[str]) -> None:
        self.typeName = typeName
        self.parameterNames = tuple(parameterNames)
        self.__name__ = f"glut{typeName}Func"
        self.__doc__ = (
            f"Specify handler for GLUT {typeName!r} events\n"
            f"    def handler({', '.join(self.parameterNames)}):\n        return None"
        )

    def __call__(self, function: Callback, *args: Any) -> Callback:
        name = self.__name__
        func = function if function else None
        if self.typeName == "Idle":
            _require_init(name)
            _state.idle = func
        elif self.typeName == "MenuState":
            _require_init(name)
            _state.menu_state = func
        elif self.typeName == "MenuStatus":
            _require_init(name)
            _state.menu_status = func
        else:
            win = _current_window(name)
            if self.typeName == "Display" and func is None:
                _fatal("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+")
            if func is None:
                win.callbacks.pop(self.typeName, None)
            else:
                win.callbacks[self.typeName] = func
        return func

    def __repr__(self) -> str:
        return f"<softgl GLUTCallback {self.__name__}>"


class GLUTTimerCallback(GLUTCallback):
    """``glutTimerFunc(milliseconds, function, value)``: call ``function(value)`` once,
    ``milliseconds`` from now (on the GLUT clock)."""

    def __call__(self, milliseconds: int, function: Callable[[int], Any], value: int) -> Callable[[int], Any]:  # type: ignore[override]
        _require_init("glutTimerFunc")
        if not callable(function):
            raise TypeError("glutTimerFunc: function must be callable")
        due = _state.clock.now() + max(0, int(milliseconds))
        heapq.heappush(_state.timers, (due, next(_state.timer_seq), function, int(value)))
        return function


glutButtonBoxFunc = GLUTCallback("ButtonBox", ("button", "state"))
glutCloseFunc = GLUTCallback("Close", ())
glutDialsFunc = GLUTCallback("Dials", ("dial", "value"))
glutDisplayFunc = GLUTCallback("Display", ())
glutEntryFunc = GLUTCallback("Entry", ("state",))
glutIdleFunc = GLUTCallback("Idle", ())
glutJoystickFunc = GLUTCallback("Joystick", ("buttonMask", "x", "y", "z"))
glutKeyboardFunc = GLUTCallback("Keyboard", ("key", "x", "y"))
glutKeyboardUpFunc = GLUTCallback("KeyboardUp", ("key", "x", "y"))
glutMenuDestroyFunc = GLUTCallback("MenuDestroy", ())
glutMenuStateFunc = GLUTCallback("MenuState", ("status",))
glutMenuStatusFunc = GLUTCallback("MenuStatus", ("status", "x", "y"))
glutMotionFunc = GLUTCallback("Motion", ("x", "y"))
glutMouseFunc = GLUTCallback("Mouse", ("button", "state", "x", "y"))
glutMouseWheelFunc = GLUTCallback("MouseWheel", ("wheel", "direction", "x", "y"))
glutOverlayDisplayFunc = GLUTCallback("OverlayDisplay", ())
glutPassiveMotionFunc = GLUTCallback("PassiveMotion", ("x", "y"))
glutReshapeFunc = GLUTCallback("Reshape", ("width", "height"))
glutSpaceballButtonFunc = GLUTCallback("SpaceballButton", ("button", "state"))
glutSpaceballMotionFunc = GLUTCallback("SpaceballMotion", ("x", "y", "z"))
glutSpaceballRotateFunc = GLUTCallback("SpaceballRotate", ("x", "y", "z"))
glutSpecialFunc = GLUTCallback("Special", ("key", "x", "y"))
glutSpecialUpFunc = GLUTCallback("SpecialUp", ("key", "x", "y"))
glutTabletButtonFunc = GLUTCallback("TabletButton", ("button", "state", "x", "y"))
glutTabletMotionFunc = GLUTCallback("TabletMotion", ("x", "y"))
glutVisibilityFunc = GLUTCallback("Visibility", ("state",))
glutWMCloseFunc = GLUTCallback("WMClose", ())
glutWindowStatusFunc = GLUTCallback("WindowStatus", ("state",))
glutTimerFunc = GLUTTimerCallback("Timer", ("value",))


# --------------------------------------------------------------------------- menus (bookkeeping only)


class GLUTMenuCallback:
    """Menu creation/destruction, as PyOpenGL's ``GLUTMenuCallback`` (no menus are shown headless)."""

    @classmethod
    def glutCreateMenu(cls, func: Callable[[int], Any]) -> int:
        """Create a menu whose entries call ``func(value)``; it becomes current. Returns its id."""
        _require_init("glutCreateMenu")
        mid = next(_state.menu_ids)
        _state.menus[mid] = _Menu(mid, func)
        _state.current_menu = mid
        return mid

    @classmethod
    def glutDestroyMenu(cls, menu: int) -> None:
        """Destroy a menu."""
        _state.menus.pop(int(menu), None)
        if _state.current_menu == int(menu):
            _state.current_menu = 0


glutCreateMenu = GLUTMenuCallback.glutCreateMenu
glutDestroyMenu = GLUTMenuCallback.glutDestroyMenu


def _menu(name: str) -> _Menu:
    _require_init(name)
    menu = _state.menus.get(_state.current_menu)
    if menu is None:
        _fatal(f"Function <{name}> called with no current menu defined.")
    return menu  # type: ignore[return-value]


def glutGetMenu() -> int:
    """The current menu's id, 0 if none."""
    return _state.current_menu if _state.current_menu in _state.menus else 0


def glutSetMenu(menu: int) -> None:
    """Make a menu current."""
    if int(menu) in _state.menus:
        _state.current_menu = int(menu)


def glutAddMenuEntry(label: Any, value: int) -> None:
    """Append an entry to the current menu."""
    _menu("glutAddMenuEntry").items.append((_as_str(label), int(value), False))


def glutAddSubMenu(label: Any, subMenu: int) -> None:
    """Append a sub-menu to the current menu."""
    _menu("glutAddSubMenu").items.append((_as_str(label), int(subMenu), True))


def glutChangeToMenuEntry(item: int, label: Any, value: int) -> None:
    """Replace item ``item`` (1-based) of the current menu by an entry."""
    m = _menu("glutChangeToMenuEntry")
    if 1 <= int(item) <= len(m.items):
        m.items[int(item) - 1] = (_as_str(label), int(value), False)


def glutChangeToSubMenu(item: int, label: Any, value: int) -> None:
    """Replace item ``item`` (1-based) of the current menu by a sub-menu."""
    m = _menu("glutChangeToSubMenu")
    if 1 <= int(item) <= len(m.items):
        m.items[int(item) - 1] = (_as_str(label), int(value), True)


def glutRemoveMenuItem(item: int) -> None:
    """Remove item ``item`` (1-based) from the current menu."""
    m = _menu("glutRemoveMenuItem")
    if 1 <= int(item) <= len(m.items):
        del m.items[int(item) - 1]


def glutAttachMenu(button: int) -> None:
    """Attach the current menu to a mouse button of the current window (bookkeeping)."""
    _current_window("glutAttachMenu").callbacks[f"_menu{int(button)}"] = _menu("glutAttachMenu").func


def glutDetachMenu(button: int) -> None:
    """Detach the menu from a mouse button of the current window."""
    _current_window("glutDetachMenu").callbacks.pop(f"_menu{int(button)}", None)


def glutSetMenuData(data: Any) -> None:
    """Attach user data to the current menu."""
    _menu("glutSetMenuData").data = data


def glutGetMenuData() -> Any:
    """User data attached to the current menu."""
    return _menu("glutGetMenuData").data
