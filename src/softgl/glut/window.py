"""The real on-screen window behind softgl.GLUT (and ``softgl view``): Tk.

Why Tk
------
softgl renders every frame itself, on the CPU, into a numpy array; a window only
has to *show* an RGB image and report keyboard, mouse and resize events.  Tk
(``tkinter``) is part of the Python standard library, so this costs no extra
dependency, and it is enough: a frame is handed to a ``PhotoImage`` as binary
PPM bytes (``P6`` header + ``ctx.image().tobytes()``), which Tk copies to the
X server unchanged on a TrueColor visual -- the window shows exactly the pixels
of the offscreen render (checked under Xvfb by tests/viewer).  A 640x480 frame
costs about 10 ms to hand over, far less than softgl takes to render it.  GL
toolkits (pyglet, GLFW, SDL, Qt) would bring a native dependency and a GL
context we do not need; freeglut itself cannot show an image it did not render.

Event translation (freeglut 3's X11 behaviour, observed with PyOpenGL +
freeglut under Xvfb driven by xdotool, see tests/compat/test_glut_window.py)
---------------------------------------------------------------------------
* A key that yields a character (XLookupString) goes to the keyboard callback as
  1-byte ``bytes`` (Ctrl+a -> ``b'\\x01'``, Escape ``b'\\x1b'``, Delete
  ``b'\\x7f'``, Alt+a -> ``b'a'``); other keys go to the special callback as
  GLUT_KEY_* (F1..F12 = 1..12, arrows 100..103, Page Up/Down 104/105, Home 106,
  End 107, Insert 108, keypad navigation keys the same, Shift_L/R 0x70/0x71,
  Control_L/R 0x72/0x73, Alt_L/R 0x74/0x75).  Key releases go to the *Up*
  callbacks, their character computed from the state at release time (Shift+a
  released after Shift gives ``b'a'``).
* Modifiers (glutGetModifiers) are the X state *before* the event: Shift ->
  GLUT_ACTIVE_SHIFT, Control -> GLUT_ACTIVE_CTRL, Mod1 -> GLUT_ACTIVE_ALT.
* X buttons 1, 2, 3 are GLUT_LEFT/MIDDLE/RIGHT_BUTTON; the wheel (X buttons 4, 5)
  is the mouse-wheel callback (wheel 0, direction +1 / -1, press only) when one
  is registered, else mouse buttons 3 and 4 (press and release).
* Mouse coordinates are window pixels, origin top-left; pointer motion with a
  button held is the motion callback, without one the passive-motion callback.
* A resize reallocates the window's softgl framebuffer, then reshape and display
  follow; closing the window (WM_DELETE_WINDOW) calls the close callback and
  acts as GLUT_ACTION_ON_WINDOW_CLOSE says.

Only Tk widgets' *event handlers* run inside Tk; they queue events, which the
GLUT main loop delivers in freeglut's order (softgl.glut.loop), so a program's
callbacks never run re-entrantly inside Tk.
"""
from __future__ import annotations

import os
from typing import Any, Optional

import numpy as np

from .constants import (
    GLUT_ACTIVE_ALT, GLUT_ACTIVE_CTRL, GLUT_ACTIVE_SHIFT, GLUT_ENTERED, GLUT_KEY_DOWN, GLUT_KEY_END,
    GLUT_KEY_F1, GLUT_KEY_HOME, GLUT_KEY_INSERT, GLUT_KEY_LEFT, GLUT_KEY_PAGE_DOWN, GLUT_KEY_PAGE_UP,
    GLUT_KEY_RIGHT, GLUT_KEY_UP, GLUT_LEFT, GLUT_DOWN, GLUT_UP,
)
from .state import _state, _Window

__all__ = [
    "display_available", "translate_key", "translate_button", "translate_modifiers", "set_status_line", "status_line",
    "TkBackend", "TkWindow",
]

# freeglut 3 values the PyOpenGL 3.1.10 constants lack (or get wrong: its BEGIN/DELETE/NUM_LOCK are 6)
_KEY_NUM_LOCK, _KEY_BEGIN = 0x6D, 0x6E
_KEY_SHIFT_L, _KEY_SHIFT_R, _KEY_CTRL_L, _KEY_CTRL_R, _KEY_ALT_L, _KEY_ALT_R = 0x70, 0x71, 0x72, 0x73, 0x74, 0x75

_SPECIAL_KEYSYMS: dict[str, int] = {
    **{f"F{i}": GLUT_KEY_F1 + i - 1 for i in range(1, 13)},
    "Left": GLUT_KEY_LEFT, "Up": GLUT_KEY_UP, "Right": GLUT_KEY_RIGHT, "Down": GLUT_KEY_DOWN,
    "Prior": GLUT_KEY_PAGE_UP, "Next": GLUT_KEY_PAGE_DOWN, "Home": GLUT_KEY_HOME, "End": GLUT_KEY_END,
    "Insert": GLUT_KEY_INSERT, "Num_Lock": _KEY_NUM_LOCK, "Begin": _KEY_BEGIN,
    "KP_Left": GLUT_KEY_LEFT, "KP_Up": GLUT_KEY_UP, "KP_Right": GLUT_KEY_RIGHT, "KP_Down": GLUT_KEY_DOWN,
    "KP_Prior": GLUT_KEY_PAGE_UP, "KP_Next": GLUT_KEY_PAGE_DOWN, "KP_Home": GLUT_KEY_HOME, "KP_End": GLUT_KEY_END,
    "KP_Insert": GLUT_KEY_INSERT, "KP_Begin": _KEY_BEGIN,
    "Shift_L": _KEY_SHIFT_L, "Shift_R": _KEY_SHIFT_R, "Control_L": _KEY_CTRL_L, "Control_R": _KEY_CTRL_R,
    "Alt_L": _KEY_ALT_L, "Alt_R": _KEY_ALT_R,
}
# keysyms whose XLookupString text is a control character
_CONTROL_KEYSYMS = {"Escape": "\x1b", "Return": "\r", "KP_Enter": "\r", "BackSpace": "\x08", "Tab": "\t",
                    "Delete": "\x7f", "KP_Delete": "\x7f", "space": " ", "KP_Space": " ", "KP_Tab": "\t"}

# X11 event state bits (X.h) as Tk reports them in event.state
_X_SHIFT, _X_CONTROL, _X_MOD1 = 0x1, 0x4, 0x8
_X_BUTTONS = 0x100 | 0x200 | 0x400 | 0x800 | 0x1000


def translate_modifiers(x_state: int) -> int:
    """X event state -> GLUT_ACTIVE_* bits (freeglut: Shift, Control, Mod1 = Alt)."""
    mods = 0
    if x_state & _X_SHIFT:
        mods |= GLUT_ACTIVE_SHIFT
    if x_state & _X_CONTROL:
        mods |= GLUT_ACTIVE_CTRL
    if x_state & _X_MOD1:
        mods |= GLUT_ACTIVE_ALT
    return mods


def _release_text(keysym: str, keysym_num: int, x_state: int) -> str:
    """The character XLookupString gives for a key *release* (Tk leaves %A empty there)."""
    if keysym in _CONTROL_KEYSYMS:
        return _CONTROL_KEYSYMS[keysym]
    if keysym.startswith("KP_") and len(keysym) == 4 and keysym[3].isdigit():
        return keysym[3]
    if 0x20 <= keysym_num <= 0xFF:  # Latin-1 keysyms are their code points
        ch = chr(keysym_num)
        if x_state & _X_CONTROL and (ch.isalpha() or ch in "@[\\]^_"):
            return chr(ord(ch.upper()) & 0x1F)  # Xlib's control mapping
        return ch
    return ""


def translate_key(char: str, keysym: str, keysym_num: int = 0, x_state: int = 0,
                  release: bool = False) -> Optional[tuple[str, Any]]:
    """A Tk key event -> ``("Keyboard", b"x")`` / ``("Special", GLUT_KEY_*)``, or None if
    freeglut reports nothing for it.  ``("KeyboardUp", ...)`` / ``("SpecialUp", ...)`` for
    a release.  ``char`` is Tk's %A (the XLookupString text of a press)."""
    text = _release_text(keysym, keysym_num, x_state) if release else char
    if len(text) == 1 and ord(text) < 256:
        return ("KeyboardUp" if release else "Keyboard", text.encode("latin-1"))
    special = _SPECIAL_KEYSYMS.get(keysym)
    if special is not None:
        return ("SpecialUp" if release else "Special", special)
    return None


def translate_button(x_button: int) -> int:
    """X button number (1 left, 2 middle, 3 right, 4/5 wheel, ...) -> GLUT button (X - 1)."""
    return int(x_button) - 1


def display_available() -> bool:
    """Whether windows can go on screen: a display is set and Tk can connect to it (a
    session that is not headless then opens them)."""
    if not os.environ.get("DISPLAY"):
        return False
    return TkBackend.get() is not None


def set_status_line(text: str, window: int = 0) -> None:
    """softgl extension: show ``text`` in a status line under the window's image
    (``window`` 0: the current window).  Headless it is only kept (``_Window.status``)."""
    win = _state.windows.get(int(window) or _state.current)
    if win is None:
        return
    win.status = str(text)
    if win.native is not None:
        win.native.set_status(win.status)


def status_line(window: int = 0) -> str:
    """The window's status line as :func:`set_status_line` last set it ("" if never; ``window``
    0: the current window)."""
    win = _state.windows.get(int(window) or _state.current)
    return win.status if win is not None else ""


class TkWindow:
    """The on-screen form of one GLUT window: a Toplevel showing the image of its
    softgl.Context at (0, 0) of the window, and an optional status line below it."""

    def __init__(self, backend: "TkBackend", win: _Window) -> None:
        import tkinter as tk

        self.backend = backend
        self.wid = win.id
        self.top = tk.Toplevel(backend.root)
        self.top.title(win.title)
        # the size is the image area's request (plus the status line, if any); only the position is set
        self.position = f"+{win.x}+{win.y}" if win.x >= 0 and win.y >= 0 else ""
        self.area = tk.Frame(self.top, width=win.width, height=win.height, borderwidth=0, highlightthickness=0,
                             background="black")
        self.area.pack(side="top", fill="both", expand=True)
        self.area.pack_propagate(False)
        self.photo = tk.PhotoImage(master=backend.root, width=win.width, height=win.height)
        self.label = tk.Label(self.area, image=self.photo, borderwidth=0, highlightthickness=0, padx=0, pady=0,
                              anchor="nw", background="black")
        self.label.place(x=0, y=0)
        self.status_label: Any = None
        self.size = (win.width, win.height)
        if self.position:
            self.top.geometry(self.position)
        if win.status:
            self.set_status(win.status)
        self.top.protocol("WM_DELETE_WINDOW", self._on_close)
        for widget in (self.area, self.label):
            widget.bind("<ButtonPress>", lambda e: self._on_button(e, True))
            widget.bind("<ButtonRelease>", lambda e: self._on_button(e, False))
            widget.bind("<Motion>", self._on_motion)
            widget.bind("<Enter>", lambda e: self._queue("Entry", GLUT_ENTERED))
            widget.bind("<Leave>", lambda e: self._queue("Entry", GLUT_LEFT))
        self.area.bind("<Configure>", self._on_configure)
        self.top.bind("<KeyPress>", lambda e: self._on_key(e, False))
        self.top.bind("<KeyRelease>", lambda e: self._on_key(e, True))

    # -- output
    def show(self, image: np.ndarray) -> None:
        """Show an (H, W, 3) uint8 image, top row first, at the window's top-left corner."""
        h, w = image.shape[:2]
        ppm = b"P6 %d %d 255\n" % (w, h) + np.ascontiguousarray(image, dtype=np.uint8).tobytes()
        self.photo.configure(data=ppm, format="PPM", width=w, height=h)
        self.top.update_idletasks()

    def set_status(self, text: str) -> None:
        import tkinter as tk

        if self.status_label is None:
            # wrapped to the image width, so the text never widens the window (and so the framebuffer)
            self.status_label = tk.Label(self.top, text=text, anchor="w", justify="left", font="TkFixedFont",
                                         borderwidth=0, padx=0, pady=2, wraplength=self.size[0])
            self.status_label.pack(side="bottom", fill="x", before=self.area)
        else:
            self.status_label.configure(text=text, wraplength=self.size[0])

    def set_title(self, title: str) -> None:
        self.top.title(title)

    def resize(self, width: int, height: int) -> None:
        self.area.configure(width=width, height=height)
        self.top.geometry("")  # drop a size the user or window manager set: back to the requested one
        if self.position:
            self.top.geometry(self.position)

    def move(self, x: int, y: int) -> None:
        self.position = f"+{x}+{y}"
        self.top.geometry(self.position)

    def map(self) -> None:
        self.top.deiconify()

    def hide(self) -> None:
        self.top.withdraw()

    def iconify(self) -> None:
        self.top.iconify()

    def lower(self) -> None:
        self.top.lower()

    def raise_(self) -> None:
        self.top.lift()

    def full_screen(self) -> None:
        self.top.attributes("-fullscreen", True)

    def toggle_full_screen(self) -> None:
        self.top.attributes("-fullscreen", not bool(self.top.attributes("-fullscreen")))

    def warp_pointer(self, x: int, y: int) -> None:
        self.area.event_generate("<Motion>", warp=True, x=x, y=y)

    def destroy(self) -> None:
        try:
            self.top.destroy()
        except Exception:  # already gone with the Tk root
            pass

    # -- input (Tk handlers: they only queue)
    def _queue(self, kind: str, *args: Any, modifiers: int = 0) -> None:
        _state.events.append((self.wid, kind, tuple(args), modifiers))

    def _on_key(self, event: Any, release: bool) -> None:
        got = translate_key(event.char or "", event.keysym or "", int(event.keysym_num or 0), int(event.state), release)
        if got is None:
            return
        kind, key = got
        x, y = self._xy(event)  # X key events carry the pointer position
        self._queue(kind, key, x, y, modifiers=translate_modifiers(int(event.state)))

    def _xy(self, event: Any) -> tuple[int, int]:
        # events on the image label and on the area around it: both in window pixels
        return (event.x_root - self.area.winfo_rootx(), event.y_root - self.area.winfo_rooty())

    def _on_button(self, event: Any, down: bool) -> None:
        x, y = self._xy(event)
        mods = translate_modifiers(int(event.state))
        button = translate_button(event.num)
        win = _state.windows.get(self.wid)
        if button in (3, 4) and win is not None and "MouseWheel" in win.callbacks:
            if down:  # freeglut: one wheel call per click, on the press
                self._queue("MouseWheel", 0, 1 if button == 3 else -1, x, y, modifiers=mods)
            return
        self._queue("Mouse", button, GLUT_DOWN if down else GLUT_UP, x, y, modifiers=mods)

    def _on_motion(self, event: Any) -> None:
        x, y = self._xy(event)
        self._queue("Motion" if int(event.state) & _X_BUTTONS else "PassiveMotion", x, y)

    def _on_configure(self, event: Any) -> None:
        size = (int(event.width), int(event.height))
        if size != self.size and size[0] > 0 and size[1] > 0:
            self.size = size
            _state.events.append((self.wid, "_resize", size, 0))

    def _on_close(self) -> None:
        _state.events.append((self.wid, "_close", (), 0))


class TkBackend:
    """The process's Tk root (withdrawn; every GLUT window is a Toplevel of it)."""

    _instance: Optional["TkBackend"] = None
    _failed_display: Optional[str] = None

    def __init__(self, root: Any) -> None:
        self.root = root

    @classmethod
    def get(cls) -> Optional["TkBackend"]:
        """The shared backend, connecting to $DISPLAY on first use; None if that fails."""
        display = os.environ.get("DISPLAY", "")
        if cls._instance is not None:
            return cls._instance
        if cls._failed_display == display:
            return None
        try:
            import tkinter as tk

            root = tk.Tk()
            root.withdraw()
        except Exception:  # no tkinter, or no X server answering on $DISPLAY
            cls._failed_display = display
            return None
        cls._instance = cls(root)
        return cls._instance

    def open_window(self, win: _Window) -> TkWindow:
        native = TkWindow(self, win)
        self.root.update()
        try:
            native.top.focus_force()
        except Exception:
            pass
        return native

    def pump(self) -> None:
        """Let Tk process pending X events (which queue GLUT events) and redraw."""
        self.root.update()

    def screen_size(self) -> tuple[int, int]:
        return int(self.root.winfo_screenwidth()), int(self.root.winfo_screenheight())
