"""glfw programs (the pyGLFW package, ``import glfw``) under ``softgl run``.

``import glfw`` gets softgl's stand-in module for the run, so headless no glfw library is
needed (nor the glfw package).  It has pyGLFW's names for what programs call:

* ``init`` / ``terminate``, ``window_hint`` / ``default_window_hints`` (a GL 3+ or core-profile
  request stops ``create_window`` with one line: softgl is OpenGL 2.1's fixed-function
  pipeline; ``DEPTH_BITS`` 0 gives no depth buffer, ``STENCIL_BITS``, ``ALPHA_BITS``,
  ``DOUBLEBUFFER`` choose the others; ``SAMPLES`` > 0 a warning line: no multisample buffer);
* ``create_window`` (a softgl context of the window's size), ``make_context_current``,
  ``swap_buffers`` (presents the frame), ``swap_interval``, ``destroy_window``;
* ``poll_events`` / ``wait_events`` / ``wait_events_timeout``: the ``--events`` of the next frame
  are delivered there, through the program's key (GLFW key codes: ``key:a`` is ``KEY_A`` with
  a char callback ``ord("a")``), char, mouse-button (``MOUSE_BUTTON_LEFT`` ..., a cursor-pos
  callback first when the pointer moved), cursor-pos and scroll callbacks; ``wait_events``
  with nothing to deliver ends the run (nothing more can happen headless);
* ``window_should_close`` / ``set_window_should_close`` (set once --frames frames are
  presented; a frame presented after that ends the run), ``get_time`` / ``set_time`` (the
  virtual clock: seconds since ``init``), ``get_framebuffer_size``, ``get_window_size``,
  ``set_window_size`` (the framebuffer-size and window-size callbacks follow at the next
  ``poll_events``), ``get_cursor_pos``, ``get_key``, ``get_mouse_button``, window user pointers,
  titles and attributes.

A name pyGLFW has and this module lacks raises AttributeError naming it.
"""
from __future__ import annotations

import sys
import time
import types
from typing import Any, Callable, Optional, Sequence

from . import Presenter, ToolkitError, stop_signal

TRUE, FALSE, DONT_CARE = 1, 0, -1
RELEASE, PRESS, REPEAT = 0, 1, 2
MOD_SHIFT, MOD_CONTROL, MOD_ALT, MOD_SUPER = 0x1, 0x2, 0x4, 0x8
MOUSE_BUTTON_LEFT, MOUSE_BUTTON_RIGHT, MOUSE_BUTTON_MIDDLE = 0, 1, 2

# glfw3.h's values
HINTS = {
    "FOCUSED": 0x20001, "ICONIFIED": 0x20002, "RESIZABLE": 0x20003, "VISIBLE": 0x20004, "DECORATED": 0x20005,
    "AUTO_ICONIFY": 0x20006, "FLOATING": 0x20007, "MAXIMIZED": 0x20008, "CENTER_CURSOR": 0x20009,
    "TRANSPARENT_FRAMEBUFFER": 0x2000A, "HOVERED": 0x2000B, "FOCUS_ON_SHOW": 0x2000C,
    "RED_BITS": 0x21001, "GREEN_BITS": 0x21002, "BLUE_BITS": 0x21003, "ALPHA_BITS": 0x21004,
    "DEPTH_BITS": 0x21005, "STENCIL_BITS": 0x21006, "ACCUM_RED_BITS": 0x21007, "ACCUM_GREEN_BITS": 0x21008,
    "ACCUM_BLUE_BITS": 0x21009, "ACCUM_ALPHA_BITS": 0x2100A, "AUX_BUFFERS": 0x2100B, "STEREO": 0x2100C,
    "SAMPLES": 0x2100D, "SRGB_CAPABLE": 0x2100E, "REFRESH_RATE": 0x2100F, "DOUBLEBUFFER": 0x21010,
    "CLIENT_API": 0x22001, "CONTEXT_VERSION_MAJOR": 0x22002, "CONTEXT_VERSION_MINOR": 0x22003,
    "CONTEXT_REVISION": 0x22004, "CONTEXT_ROBUSTNESS": 0x22005, "OPENGL_FORWARD_COMPAT": 0x22006,
    "OPENGL_DEBUG_CONTEXT": 0x22007, "CONTEXT_DEBUG": 0x22007, "OPENGL_PROFILE": 0x22008,
    "CONTEXT_RELEASE_BEHAVIOR": 0x22009, "CONTEXT_NO_ERROR": 0x2200A, "CONTEXT_CREATION_API": 0x2200B,
    "SCALE_TO_MONITOR": 0x2200C, "COCOA_RETINA_FRAMEBUFFER": 0x23001,
}
VALUES = {
    "NO_API": 0, "OPENGL_API": 0x30001, "OPENGL_ES_API": 0x30002, "OPENGL_ANY_PROFILE": 0,
    "OPENGL_CORE_PROFILE": 0x32001, "OPENGL_COMPAT_PROFILE": 0x32002, "NATIVE_CONTEXT_API": 0x36001,
    "EGL_CONTEXT_API": 0x36002, "OSMESA_CONTEXT_API": 0x36003, "CURSOR": 0x33001, "STICKY_KEYS": 0x33002,
    "STICKY_MOUSE_BUTTONS": 0x33003, "LOCK_KEY_MODS": 0x33004, "RAW_MOUSE_MOTION": 0x33005,
    "CURSOR_NORMAL": 0x34001, "CURSOR_HIDDEN": 0x34002, "CURSOR_DISABLED": 0x34003,
}
KEYS = {
    "UNKNOWN": -1, "SPACE": 32, "APOSTROPHE": 39, "COMMA": 44, "MINUS": 45, "PERIOD": 46, "SLASH": 47,
    **{str(d): 48 + d for d in range(10)}, "SEMICOLON": 59, "EQUAL": 61,
    **{chr(c): c for c in range(ord("A"), ord("Z") + 1)}, "LEFT_BRACKET": 91, "BACKSLASH": 92,
    "RIGHT_BRACKET": 93, "GRAVE_ACCENT": 96, "ESCAPE": 256, "ENTER": 257, "TAB": 258, "BACKSPACE": 259,
    "INSERT": 260, "DELETE": 261, "RIGHT": 262, "LEFT": 263, "DOWN": 264, "UP": 265, "PAGE_UP": 266,
    "PAGE_DOWN": 267, "HOME": 268, "END": 269, "CAPS_LOCK": 280, "SCROLL_LOCK": 281, "NUM_LOCK": 282,
    "PRINT_SCREEN": 283, "PAUSE": 284, **{f"F{i}": 289 + i for i in range(1, 26)},
    "LEFT_SHIFT": 340, "LEFT_CONTROL": 341, "LEFT_ALT": 342, "LEFT_SUPER": 343, "RIGHT_SHIFT": 344,
    "RIGHT_CONTROL": 345, "RIGHT_ALT": 346, "RIGHT_SUPER": 347, "MENU": 348,
}
KEY_LAST = 348

_NAMED_KEYS = {b"\x1b": "ESCAPE", b"\r": "ENTER", b"\t": "TAB", b"\x08": "BACKSPACE", b"\x7f": "DELETE",
               b" ": "SPACE"}
_PUNCTUATION = {"'": "APOSTROPHE", ",": "COMMA", "-": "MINUS", ".": "PERIOD", "/": "SLASH", ";": "SEMICOLON",
                "=": "EQUAL", "[": "LEFT_BRACKET", "\\": "BACKSLASH", "]": "RIGHT_BRACKET", "`": "GRAVE_ACCENT"}
_BUTTONS = {"GLUT_LEFT_BUTTON": MOUSE_BUTTON_LEFT, "GLUT_MIDDLE_BUTTON": MOUSE_BUTTON_MIDDLE,
            "GLUT_RIGHT_BUTTON": MOUSE_BUTTON_RIGHT}
_DEFAULT_HINTS = {HINTS["DEPTH_BITS"]: 24, HINTS["STENCIL_BITS"]: 8, HINTS["ALPHA_BITS"]: 8,
                  HINTS["DOUBLEBUFFER"]: TRUE, HINTS["SAMPLES"]: 0, HINTS["CONTEXT_VERSION_MAJOR"]: 1,
                  HINTS["CONTEXT_VERSION_MINOR"]: 0, HINTS["OPENGL_PROFILE"]: 0, HINTS["RESIZABLE"]: TRUE,
                  HINTS["VISIBLE"]: TRUE, HINTS["CLIENT_API"]: VALUES["OPENGL_API"]}
"""GLFW's defaults for the hints that matter here."""


def glfw_key(kind: str, arg: Any) -> tuple[int, Optional[int], int]:
    """(GLFW key code, char callback code point or None, mods) of a scripted key event."""
    if kind in ("Special", "SpecialUp"):
        return KEYS[arg[len("GLUT_KEY_"):]], None, 0
    if arg in _NAMED_KEYS:
        name = _NAMED_KEYS[arg]
        return KEYS[name], (32 if name == "SPACE" else None), 0
    text = arg.decode("latin-1")
    if text.isalpha() and text.upper() in KEYS:
        return KEYS[text.upper()], ord(text), MOD_SHIFT if text.isupper() else 0
    if text in KEYS:
        return KEYS[text], ord(text), 0
    return KEYS[_PUNCTUATION[text]] if text in _PUNCTUATION else -1, ord(text), 0


class ScriptedInput:
    """The ``--events`` as GLFW callbacks, and the key / button / cursor state they leave
    (what ``get_key``, ``get_mouse_button``, ``get_cursor_pos`` report)."""

    def __init__(self) -> None:
        self.keys: dict[int, int] = {}
        self.buttons: dict[int, int] = {}
        self.cursor = (0.0, 0.0)

    def calls(self, scripted: Sequence[Any]) -> list[tuple[str, tuple[Any, ...]]]:
        """(callback kind, arguments after the window) for each event, in order: kinds ``key``,
        ``char``, ``mouse_button``, ``cursor_pos``."""
        out: list[tuple[str, tuple[Any, ...]]] = []
        for ev in scripted:
            if ev.kind in ("Keyboard", "KeyboardUp", "Special", "SpecialUp"):
                key, char, mods = glfw_key(ev.kind, ev.args[0])
                action = PRESS if ev.kind in ("Keyboard", "Special") else RELEASE
                if key >= 0:
                    self.keys[key] = action
                out.append(("key", (key, 0, action, mods)))
                if action == PRESS and char is not None:
                    out.append(("char", (char,)))
            elif ev.kind == "Mouse":
                button, state, x, y = ev.args
                self._move(out, x, y)
                action = PRESS if state == "GLUT_DOWN" else RELEASE
                self.buttons[_BUTTONS[button]] = action
                out.append(("mouse_button", (_BUTTONS[button], action, 0)))
            else:
                self._move(out, *ev.args)
        return out

    def _move(self, out: list[tuple[str, tuple[Any, ...]]], x: int, y: int) -> None:
        if (float(x), float(y)) != self.cursor:
            self.cursor = (float(x), float(y))
            out.append(("cursor_pos", self.cursor))


CALLBACKS = ("key", "char", "char_mods", "mouse_button", "cursor_pos", "cursor_enter", "scroll",
             "framebuffer_size", "window_size", "window_pos", "window_close", "window_refresh", "window_focus",
             "window_iconify", "window_maximize", "window_content_scale", "drop")


class Window:
    """A glfw window: its softgl context, size, callbacks and flags."""

    def __init__(self, width: int, height: int, title: str, ctx: Any, hints: dict[int, int]) -> None:
        self.size = (width, height)
        self.title = title
        self.ctx = ctx
        self.hints = dict(hints)
        self.callbacks: dict[str, Any] = {}
        self.should_close = False
        self.user_pointer: Any = None
        self.pending: list[tuple[str, tuple[Any, ...]]] = []  # callbacks for the next poll_events
        self.input_modes: dict[int, int] = {}
        self.pos = (0, 0)
        self.native: Any = None  # the on-screen window (not headless)

    def __bool__(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"<softgl glfw window {self.title!r} {self.size[0]}x{self.size[1]}>"


def build_module(presenter: Presenter) -> types.ModuleType:
    """The ``glfw`` stand-in for one run (see the module docstring)."""
    mod = types.ModuleType("glfw", __doc__)
    state: dict[str, Any] = {"hints": dict(_DEFAULT_HINTS), "current": None, "windows": [], "time0": 0.0,
                             "error_callback": None, "initialized": False}
    scripted = ScriptedInput()

    def now() -> float:
        return presenter.seconds()

    def init() -> bool:
        if not state["initialized"]:
            state["initialized"] = True
            state["time0"] = now()
        return True

    def terminate() -> None:
        for win in list(state["windows"]):
            destroy_window(win)
        state["initialized"] = False

    def window_hint(hint: int, value: int) -> None:
        state["hints"][int(hint)] = int(value)

    def default_window_hints() -> None:
        state["hints"] = dict(_DEFAULT_HINTS)

    def window_hint_string(hint: int, value: Any) -> None:
        pass

    def create_window(width: int, height: int, title: Any, monitor: Any = None, share: Any = None) -> Window:
        import softgl

        hints = state["hints"]
        major, minor = hints.get(HINTS["CONTEXT_VERSION_MAJOR"], 1), hints.get(HINTS["CONTEXT_VERSION_MINOR"], 0)
        core = hints.get(HINTS["OPENGL_PROFILE"]) == VALUES["OPENGL_CORE_PROFILE"]
        if major >= 3 or core or hints.get(HINTS["OPENGL_FORWARD_COMPAT"]):
            what = f"an OpenGL {major}.{minor}" if major >= 3 else "an OpenGL"
            raise ToolkitError(f"glfw.create_window: {what}{' core-profile' if core else ''} context was asked for "
                               f"(window_hint); softgl is OpenGL 2.1's fixed-function pipeline")
        if hints.get(HINTS["SAMPLES"], 0) > 0:
            presenter.warn(f"glfw: a multisample buffer ({hints[HINTS['SAMPLES']]} samples) was asked for; softgl "
                           f"has none (GL_SAMPLE_BUFFERS reads 0)")
        ctx = softgl.Context(int(width), int(height), depth=hints.get(HINTS["DEPTH_BITS"], 24) != 0,
                             stencil=hints.get(HINTS["STENCIL_BITS"], 8) not in (0,),
                             alpha=hints.get(HINTS["ALPHA_BITS"], 8) not in (0,),
                             double_buffered=bool(hints.get(HINTS["DOUBLEBUFFER"], TRUE)))
        from softgl.compat import core as gl_core

        previous = gl_core.get_current_or_none()
        gl_core.make_current(previous)  # glfwCreateWindow leaves the current context alone
        title_text = title.decode("utf-8", "replace") if isinstance(title, bytes) else str(title)
        win = Window(int(width), int(height), title_text, ctx, hints)
        state["windows"].append(win)
        if not presenter.headless:
            win.native = on_screen(win, scripted)
        presenter.start(lambda events: _queue(events))
        return win

    def _queue(events: Sequence[Any]) -> None:
        target = state["current"] or (state["windows"][0] if state["windows"] else None)
        if target is not None:
            target.pending.extend(scripted.calls(events))

    def destroy_window(window: Window) -> None:
        from softgl.compat import core as gl_core

        if window in state["windows"]:
            state["windows"].remove(window)
        if window.native is not None:
            window.native.destroy()
            window.native = None
        if state["current"] is window:
            state["current"] = None
            gl_core.make_current(None)

    def make_context_current(window: Optional[Window]) -> None:
        from softgl.compat import core as gl_core

        state["current"] = window
        gl_core.make_current(window.ctx if window is not None else None)

    def get_current_context() -> Optional[Window]:
        return state["current"]

    def swap_buffers(window: Window) -> None:
        presenter.present(window.ctx)
        if window.native is not None:
            window.native.show(window.ctx.image())
        if presenter.limit_reached:
            window.should_close = True

    def _pump() -> None:
        for win in state["windows"]:
            if win.native is not None:
                win.native.backend.pump()
                return

    def swap_interval(interval: int) -> None:
        pass

    def _dispatch() -> bool:
        delivered = False
        for win in list(state["windows"]):
            while win.pending:
                kind, args = win.pending.pop(0)
                delivered = True
                callback = win.callbacks.get(kind)
                if callback is not None:
                    callback(win, *args)
        return delivered

    def poll_events() -> None:
        _pump()
        _dispatch()

    def wait_events() -> None:
        if presenter.headless:
            if not _dispatch():
                raise stop_signal()  # nothing queued and nothing can come: the program has nothing left to do
            return
        while state["windows"] and not _dispatch():
            _pump()
            time.sleep(0.005)

    def wait_events_timeout(timeout: float) -> None:
        if presenter.headless:
            _dispatch()
            return
        deadline = time.monotonic() + float(timeout)
        while state["windows"] and not _dispatch() and time.monotonic() < deadline:
            _pump()
            time.sleep(0.005)

    def post_empty_event() -> None:
        pass

    def window_should_close(window: Window) -> int:
        return int(window.should_close)

    def set_window_should_close(window: Window, value: int) -> None:
        window.should_close = bool(value)

    def get_time() -> float:
        return now() - state["time0"]

    def set_time(t: float) -> None:
        state["time0"] = now() - float(t)

    def get_framebuffer_size(window: Window) -> tuple[int, int]:
        return window.size

    get_window_size = get_framebuffer_size

    def set_window_size(window: Window, width: int, height: int) -> None:
        size = (int(width), int(height))
        if size == window.size:
            return
        window.size = size
        window.ctx.resize(*size)
        window.pending += [("window_size", size), ("framebuffer_size", size)]

    def get_cursor_pos(window: Window) -> tuple[float, float]:
        return scripted.cursor

    def set_cursor_pos(window: Window, x: float, y: float) -> None:
        scripted.cursor = (float(x), float(y))

    def get_key(window: Window, key: int) -> int:
        return scripted.keys.get(int(key), RELEASE)

    def get_mouse_button(window: Window, button: int) -> int:
        return scripted.buttons.get(int(button), RELEASE)

    def get_window_attrib(window: Window, attrib: int) -> int:
        attrib = int(attrib)
        if attrib == HINTS["CONTEXT_VERSION_MAJOR"]:
            return 2
        if attrib == HINTS["CONTEXT_VERSION_MINOR"]:
            return 1
        if attrib == HINTS["FOCUSED"]:
            return TRUE
        return int(window.hints.get(attrib, 0))

    def set_window_title(window: Window, title: Any) -> None:
        window.title = title.decode("utf-8", "replace") if isinstance(title, bytes) else str(title)

    def set_window_user_pointer(window: Window, pointer: Any) -> None:
        window.user_pointer = pointer

    def get_window_user_pointer(window: Window) -> Any:
        return window.user_pointer

    def set_input_mode(window: Window, mode: int, value: int) -> None:
        window.input_modes[int(mode)] = int(value)

    def get_input_mode(window: Window, mode: int) -> int:
        return window.input_modes.get(int(mode), 0)

    def get_window_pos(window: Window) -> tuple[int, int]:
        return window.pos

    def set_window_pos(window: Window, x: int, y: int) -> None:
        window.pos = (int(x), int(y))

    def get_window_content_scale(window: Window) -> tuple[float, float]:
        return (1.0, 1.0)

    def get_version() -> tuple[int, int, int]:
        return (3, 4, 0)

    def get_version_string() -> bytes:
        return b"3.4.0 softgl (no window system)"

    def get_key_name(key: int, scancode: int) -> Optional[str]:
        for name, code in KEYS.items():
            if code == int(key) and len(name) == 1:
                return name.lower()
        return None

    def get_primary_monitor() -> None:
        return None

    def set_error_callback(callback: Any) -> Any:
        previous, state["error_callback"] = state["error_callback"], callback
        return previous

    def _setter(kind: str) -> Callable[..., Any]:
        def set_callback(window: Window, callback: Any) -> Any:
            previous = window.callbacks.get(kind)
            if callback is None:
                window.callbacks.pop(kind, None)
            else:
                window.callbacks[kind] = callback
            return previous

        set_callback.__name__ = f"set_{kind}_callback"
        return set_callback

    def _noop(name: str) -> Callable[..., None]:
        def call(*args: Any) -> None:
            return None

        call.__name__ = name
        return call

    ns: dict[str, Any] = {k: v for k, v in locals().items() if callable(v) and not k.startswith("_")}
    for name in ("now", "scripted"):
        ns.pop(name, None)
    for kind in CALLBACKS:
        ns[f"set_{kind}_callback"] = _setter(kind)
    for name in ("show_window", "hide_window", "focus_window", "iconify_window", "restore_window",
                 "maximize_window", "request_window_attention", "set_window_icon", "set_window_size_limits",
                 "set_window_aspect_ratio", "set_window_opacity"):
        ns[name] = _noop(name)
    ns.update(HINTS)
    ns.update(VALUES)
    ns.update({f"KEY_{k}": v for k, v in KEYS.items()})
    ns.update(TRUE=TRUE, FALSE=FALSE, DONT_CARE=DONT_CARE, RELEASE=RELEASE, PRESS=PRESS, REPEAT=REPEAT,
              MOD_SHIFT=MOD_SHIFT, MOD_CONTROL=MOD_CONTROL, MOD_ALT=MOD_ALT, MOD_SUPER=MOD_SUPER,
              MOUSE_BUTTON_LEFT=MOUSE_BUTTON_LEFT, MOUSE_BUTTON_RIGHT=MOUSE_BUTTON_RIGHT,
              MOUSE_BUTTON_MIDDLE=MOUSE_BUTTON_MIDDLE, KEY_LAST=KEY_LAST, Window=Window,
              **{f"MOUSE_BUTTON_{i + 1}": i for i in range(8)}, MOUSE_BUTTON_LAST=7,
              __version__="2.11.0 (softgl stand-in)", _softgl_window_class=Window)
    mod.__dict__.update(ns)

    def __getattr__(name: str) -> Any:
        raise AttributeError(f"glfw.{name} is not implemented by softgl run's glfw")

    mod.__getattr__ = __getattr__  # type: ignore[attr-defined]
    return mod


def on_screen(win: Window, scripted: ScriptedInput) -> Any:
    """A window showing ``win``'s frames, its input turned into ``win``'s GLFW callbacks."""
    from .screen import open_window

    def resized(size: tuple[int, int]) -> None:
        win.size = size
        win.ctx.resize(*size)
        win.pending.extend([("window_size", size), ("framebuffer_size", size)])

    def closed() -> None:
        win.should_close = True
        win.pending.append(("window_close", ()))

    return open_window("glfw.create_window", win.title, win.size,
                       lambda event: win.pending.extend(scripted.calls([event])), resized, closed)
