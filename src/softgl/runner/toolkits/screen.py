"""The on-screen window of the stand-in toolkits (glfw, pyglet) when ``softgl run`` has a
display: softgl's Tk window (:class:`softgl.glut.window.TkWindow`) showing the frames, its real
input handed over as :class:`softgl.runner.events.Event` s (the form ``--events`` takes), so each
toolkit turns them into its own callbacks exactly as it turns the scripted ones."""
from __future__ import annotations

import types
from typing import Any, Callable

from . import ToolkitError

_BUTTON_NAMES = ("GLUT_LEFT_BUTTON", "GLUT_MIDDLE_BUTTON", "GLUT_RIGHT_BUTTON")


def open_window(what: str, title: str, size: tuple[int, int], deliver: Callable[[Any], None],
                resized: Callable[[tuple[int, int]], None], closed: Callable[[], None]) -> Any:
    """A window of ``size`` titled ``title``; ``deliver(event)`` for its keys, buttons and pointer
    moves, ``resized(size)`` when the user resizes it, ``closed()`` at its close button.  Its
    ``show(image)`` shows a frame, ``backend.pump()`` lets Tk handle the X events."""
    from softgl.glut import constants as glut
    from softgl.glut.window import TkBackend, TkWindow

    from ..events import Event

    backend = TkBackend.get()
    if backend is None:
        raise ToolkitError(f"{what}: no window can be opened on $DISPLAY (use --headless)")
    names = {int(getattr(glut, n)): n for n in dir(glut) if n.startswith("GLUT_KEY_")}
    buttons = {int(getattr(glut, n)): n for n in _BUTTON_NAMES}
    states = {int(glut.GLUT_DOWN): "GLUT_DOWN", int(glut.GLUT_UP): "GLUT_UP"}

    class ToolkitTkWindow(TkWindow):
        def _queue(self, kind: str, *args: Any, modifiers: int = 0) -> None:
            if kind in ("Special", "SpecialUp"):
                if int(args[0]) not in names:
                    return
                args = (names[int(args[0])], *args[1:])
            elif kind == "Mouse":
                if int(args[0]) not in buttons:
                    return
                args = (buttons[int(args[0])], states[int(args[1])], *args[2:])
            elif kind not in ("Keyboard", "KeyboardUp", "Motion", "PassiveMotion"):
                return
            deliver(Event(0, kind, tuple(args)))

        def _on_configure(self, event: Any) -> None:
            new = (int(event.width), int(event.height))
            if new != self.size and new[0] > 0 and new[1] > 0:
                self.size = new
                resized(new)

        def _on_close(self) -> None:
            closed()

    spec = types.SimpleNamespace(id=0, title=title, x=-1, y=-1, width=size[0], height=size[1], status="")
    native = ToolkitTkWindow(backend, spec)  # type: ignore[arg-type]
    backend.root.update()
    return native
