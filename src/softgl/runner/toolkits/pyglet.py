"""pyglet programs (2.x, and 1.5's fixed-function ones) under ``softgl run``.

``import pyglet`` gets softgl's stand-in package for the run (headless no display, no GL
library and no pyglet are needed):

* ``pyglet.gl`` (and ``pyglet.gl.gl_compat``, ``pyglet.gl.glu``): softgl's GL and GLU names as
  ``softgl run`` gives them to ``OpenGL.GL`` / ``OpenGL.GLU``, the ctypes types (``GLfloat`` ...),
  ``Config``; a GL 3+ / core-profile ``Config`` without ``forward_compatible`` still gets softgl's
  2.1 context (pyglet 2 asks 3.3 by default; the legacy calls its programs make are what
  softgl has);
* ``pyglet.window.Window(width, height, caption, resizable, config=...)``: a softgl context;
  handlers by ``@window.event``, ``window.event('on_draw')``, ``push_handlers`` /
  ``set_handler`` or a subclass's methods (``on_draw``, ``on_resize`` -- its default sets the
  viewport, as pyglet 2's does --, ``on_key_press`` / ``on_key_release``, ``on_text``,
  ``on_mouse_press`` / ``release`` / ``motion`` / ``drag``, ``on_close``); ``window.flip()``
  presents the frame; ``set_size`` resizes (and dispatches ``on_resize`` at once, as pyglet does); ``close``;
* ``pyglet.app.run()`` / ``exit()``: the loop below; ``pyglet.clock.schedule`` /
  ``schedule_interval`` / ``schedule_once`` / ``unschedule`` on the virtual clock (seconds
  since ``--start``, a frame period per presented frame);
* ``pyglet.window.key`` / ``mouse``: pyglet's key symbols (X keysyms) and buttons.

The loop (:class:`VirtualApp`), one frame per iteration: ``on_resize`` of each window before
the first; then the scripted events of the frame (``key:a`` is ``on_key_press(key.A, 0)`` and
``on_text("a")``, ``special:UP`` ``on_key_press(key.UP, 0)``, ``mouse`` ``on_mouse_press`` /
``release`` with pyglet's bottom-left origin, ``motion`` ``on_mouse_drag`` while a button is held,
``passive`` ``on_mouse_motion``), the clock's due functions, and for each window ``on_draw``
then ``flip``.  Once --frames frames are presented each window gets ``on_close`` (whose
default closes it); the loop ends when no window is open.
"""
from __future__ import annotations

import ctypes
import sys
import types
from typing import Any, Callable, Optional, Sequence

from . import Presenter, stop_signal

EVENT_HANDLED, EVENT_UNHANDLED = True, None

KEY_SYMBOLS: dict[str, int] = {
    **{chr(c): c for c in range(ord("A"), ord("Z") + 1)}, **{f"_{d}": 48 + d for d in range(10)},
    "SPACE": 32, "EXCLAMATION": 33, "DOUBLEQUOTE": 34, "HASH": 35, "POUND": 35, "DOLLAR": 36, "PERCENT": 37,
    "AMPERSAND": 38, "APOSTROPHE": 39, "PARENLEFT": 40, "PARENRIGHT": 41, "ASTERISK": 42, "PLUS": 43,
    "COMMA": 44, "MINUS": 45, "PERIOD": 46, "SLASH": 47, "COLON": 58, "SEMICOLON": 59, "LESS": 60,
    "EQUAL": 61, "GREATER": 62, "QUESTION": 63, "AT": 64, "BRACKETLEFT": 91, "BACKSLASH": 92,
    "BRACKETRIGHT": 93, "ASCIICIRCUM": 94, "UNDERSCORE": 95, "GRAVE": 96, "QUOTELEFT": 96, "BRACELEFT": 123,
    "BAR": 124, "BRACERIGHT": 125, "ASCIITILDE": 126,
    "BACKSPACE": 0xFF08, "TAB": 0xFF09, "LINEFEED": 0xFF0A, "CLEAR": 0xFF0B, "RETURN": 0xFF0D, "ENTER": 0xFF0D,
    "PAUSE": 0xFF13, "SCROLLLOCK": 0xFF14, "SYSREQ": 0xFF15, "ESCAPE": 0xFF1B, "HOME": 0xFF50, "LEFT": 0xFF51,
    "UP": 0xFF52, "RIGHT": 0xFF53, "DOWN": 0xFF54, "PAGEUP": 0xFF55, "PAGEDOWN": 0xFF56, "END": 0xFF57,
    "BEGIN": 0xFF58, "DELETE": 0xFFFF, "SELECT": 0xFF60, "PRINT": 0xFF61, "EXECUTE": 0xFF62, "INSERT": 0xFF63,
    "UNDO": 0xFF65, "REDO": 0xFF66, "MENU": 0xFF67, "FIND": 0xFF68, "CANCEL": 0xFF69, "HELP": 0xFF6A,
    "BREAK": 0xFF6B, "NUMLOCK": 0xFF7F, **{f"F{i}": 0xFFBD + i for i in range(1, 21)},
    "LSHIFT": 0xFFE1, "RSHIFT": 0xFFE2, "LCTRL": 0xFFE3, "RCTRL": 0xFFE4, "CAPSLOCK": 0xFFE5, "LMETA": 0xFFE7,
    "RMETA": 0xFFE8, "LALT": 0xFFE9, "RALT": 0xFFEA, "LWINDOWS": 0xFFEB, "RWINDOWS": 0xFFEC,
    "LCOMMAND": 0xFFED, "RCOMMAND": 0xFFEE, "LOPTION": 0xFFEF, "ROPTION": 0xFFF0,
}
"""pyglet.window.key's symbols (X keysyms; letters are the lower-case characters: ``key.A`` 97)."""
KEY_SYMBOLS.update({name: ord(name.lower()) for name in map(chr, range(ord("A"), ord("Z") + 1))})
MODIFIERS = {"MOD_SHIFT": 1, "MOD_CTRL": 2, "MOD_ALT": 4, "MOD_CAPSLOCK": 8, "MOD_NUMLOCK": 16,
             "MOD_WINDOWS": 32, "MOD_COMMAND": 64, "MOD_OPTION": 128, "MOD_SCROLLLOCK": 256, "MOD_FUNCTION": 512,
             "MOD_ACCEL": 2}
MOUSE = {"LEFT": 1, "MIDDLE": 2, "RIGHT": 4, "MOUSE4": 8, "MOUSE5": 16}
_NAMED_KEYS = {b"\x1b": "ESCAPE", b"\r": "RETURN", b"\t": "TAB", b"\x08": "BACKSPACE", b"\x7f": "DELETE",
               b" ": "SPACE"}
_PUNCTUATION = {chr(v): k for k, v in KEY_SYMBOLS.items() if 32 < v < 127 and not k.isalpha() and len(k) > 1
                and not k.startswith("_")}
_BUTTONS = {"GLUT_LEFT_BUTTON": 1, "GLUT_MIDDLE_BUTTON": 2, "GLUT_RIGHT_BUTTON": 4}


def key_symbol(kind: str, arg: Any) -> tuple[int, Optional[str], int]:
    """(pyglet key symbol, on_text text or None, modifiers) of a scripted key event."""
    if kind in ("Special", "SpecialUp"):
        return KEY_SYMBOLS[arg[len("GLUT_KEY_"):].replace("PAGE_", "PAGE")], None, 0
    if arg in _NAMED_KEYS:
        return KEY_SYMBOLS[_NAMED_KEYS[arg]], (" " if arg == b" " else None), 0
    text = arg.decode("latin-1")
    if text.isalpha():
        return ord(text.lower()), text, MODIFIERS["MOD_SHIFT"] if text.isupper() else 0
    if text.isdigit():
        return 48 + int(text), text, 0
    return KEY_SYMBOLS.get(_PUNCTUATION.get(text, ""), ord(text)), text, 0


class ScriptedInput:
    """The ``--events`` as pyglet window events (bottom-left origin), and the pointer / button state."""

    def __init__(self) -> None:
        self.pos = (0, 0)  # top-left origin, as the events give it
        self.buttons = 0

    def calls(self, scripted: Sequence[Any], height: int) -> list[tuple[str, tuple[Any, ...]]]:
        out: list[tuple[str, tuple[Any, ...]]] = []
        for ev in scripted:
            if ev.kind in ("Keyboard", "KeyboardUp", "Special", "SpecialUp"):
                symbol, text, mods = key_symbol(ev.kind, ev.args[0])
                if ev.kind in ("Keyboard", "Special"):
                    out.append(("on_key_press", (symbol, mods)))
                    if text is not None:
                        out.append(("on_text", (text,)))
                else:
                    out.append(("on_key_release", (symbol, mods)))
            elif ev.kind == "Mouse":
                button, state, x, y = ev.args
                self.pos = (x, y)
                bit = _BUTTONS[button]
                if state == "GLUT_DOWN":
                    self.buttons |= bit
                    out.append(("on_mouse_press", (x, height - y, bit, 0)))
                else:
                    self.buttons &= ~bit
                    out.append(("on_mouse_release", (x, height - y, bit, 0)))
            else:
                x, y = ev.args
                dx, dy = x - self.pos[0], -(y - self.pos[1])
                self.pos = (x, y)
                if self.buttons:
                    out.append(("on_mouse_drag", (x, height - y, dx, dy, self.buttons, 0)))
                else:
                    out.append(("on_mouse_motion", (x, height - y, dx, dy)))
        return out


class Clock:
    """pyglet.clock's scheduling on a time function (seconds): ``tick`` calls what is due."""

    def __init__(self, now: Callable[[], float]) -> None:
        self.now = now
        self.items: list[dict[str, Any]] = []
        self.last_tick = now()

    def _add(self, func: Callable[..., Any], interval: Optional[float], once: bool, args: Any, kwargs: Any) -> None:
        t = self.now()
        self.items.append({"func": func, "interval": interval, "once": once, "last": t,
                           "next": t + (interval or 0.0), "args": args, "kwargs": kwargs})

    def schedule(self, func: Callable[..., Any], *args: Any, **kwargs: Any) -> None:
        self._add(func, None, False, args, kwargs)

    def schedule_interval(self, func: Callable[..., Any], interval: float, *args: Any, **kwargs: Any) -> None:
        self._add(func, float(interval), False, args, kwargs)

    schedule_interval_soft = schedule_interval

    def schedule_once(self, func: Callable[..., Any], delay: float, *args: Any, **kwargs: Any) -> None:
        self._add(func, float(delay), True, args, kwargs)

    def unschedule(self, func: Callable[..., Any]) -> None:
        self.items = [i for i in self.items if i["func"] != func]

    def tick(self, poll: bool = False) -> float:
        """Call the due functions (each at most once: pyglet drops missed intervals); returns dt."""
        t = self.now()
        dt, self.last_tick = t - self.last_tick, t
        for item in list(self.items):
            if item not in self.items:
                continue
            if item["interval"] is not None and item["next"] > t:
                continue
            elapsed = t - item["last"]
            item["last"] = t
            if item["once"]:
                self.items.remove(item)
            elif item["interval"] is not None:
                item["next"] += item["interval"]
                if item["next"] <= t:
                    item["next"] = t + item["interval"]
            item["func"](elapsed, *item["args"], **item["kwargs"])
        return dt

    call_scheduled_functions = tick

    def time(self) -> float:
        return self.now()


class VirtualApp:
    """``pyglet.app.run`` on the virtual clock (see the module docstring).  ``windows()`` lists
    the open windows; ``queued`` holds (window, event name, args) for the next iteration."""

    def __init__(self, clock: Clock, windows: Callable[[], list], limit_reached: Callable[[], bool],
                 pump: Optional[Callable[[Optional[float]], None]] = None) -> None:
        self.pump = pump  # on screen: handle the window system's events and wait a frame
        self.clock = clock
        self.windows = windows
        self.limit_reached = limit_reached
        self.queued: list[tuple[Any, str, tuple[Any, ...]]] = []
        self.has_exit = False
        self.resized: set[int] = set()

    def queue(self, window: Any, calls: Sequence[tuple[str, tuple[Any, ...]]]) -> None:
        self.queued.extend((window, name, args) for name, args in calls)

    def run(self, interval: Optional[float] = 1 / 60) -> None:
        self.has_exit = False
        while not self.has_exit and self.windows():
            if self.pump is not None:
                self.pump(interval)
            for win in self.windows():
                if id(win) not in self.resized:
                    self.resized.add(id(win))
                    win.switch_to()
                    win.dispatch_event("on_resize", win.width, win.height)
            while self.queued and not self.has_exit:
                win, name, args = self.queued.pop(0)
                if win in self.windows():
                    win.switch_to()
                    win.dispatch_event(name, *args)
            if self.has_exit or not self.windows():
                break
            self.clock.tick()
            for win in self.windows():
                win.switch_to()
                win.dispatch_event("on_draw")
                win.flip()
            if self.limit_reached():
                for win in self.windows():
                    win.dispatch_event("on_close")

    def exit(self) -> None:
        self.has_exit = True


class EventDispatcher:
    """pyglet's handler stack: ``event`` / ``push_handlers`` / ``set_handler``; a handler
    returning True stops the event; the class's own method of the event's name runs last."""

    def __init__(self) -> None:
        self._handlers: list[dict[str, Callable[..., Any]]] = [{}]

    def event(self, *args: Any) -> Any:
        if len(args) == 1 and callable(args[0]):
            self._handlers[0][args[0].__name__] = args[0]
            return args[0]
        name = args[0]

        def decorator(func: Callable[..., Any]) -> Callable[..., Any]:
            self._handlers[0][name] = func
            return func

        return decorator

    def set_handler(self, name: str, handler: Callable[..., Any]) -> None:
        self._handlers[0][name] = handler

    def set_handlers(self, *args: Any, **kwargs: Any) -> None:
        for obj in args:
            for name in dir(obj):
                if name.startswith("on_"):
                    self._handlers[0][name] = getattr(obj, name)
        self._handlers[0].update(kwargs)

    def push_handlers(self, *args: Any, **kwargs: Any) -> None:
        self._handlers.insert(0, {})
        self.set_handlers(*args, **kwargs)

    def pop_handlers(self) -> None:
        if len(self._handlers) > 1:
            self._handlers.pop(0)

    def remove_handler(self, name: str, handler: Callable[..., Any]) -> None:
        for frame in self._handlers:
            if frame.get(name) is handler:
                del frame[name]

    def dispatch_event(self, name: str, *args: Any) -> Any:
        for frame in list(self._handlers):
            handler = frame.get(name)
            if handler is not None and handler(*args):
                return EVENT_HANDLED
        method = getattr(type(self), name, None)
        if method is not None:
            return method(self, *args)
        return EVENT_UNHANDLED


def build_modules(presenter: Presenter) -> dict[str, types.ModuleType]:
    """The ``pyglet`` stand-in package and its submodules for one run."""
    gl_mod, glu_mod = sys.modules.get("OpenGL.GL"), sys.modules.get("OpenGL.GLU")
    if gl_mod is None or glu_mod is None:
        from softgl import GL as gl_mod, GLU as glu_mod  # type: ignore[no-redef]
    names = {k: v for k, v in vars(gl_mod).items() if not k.startswith("__")}
    names.update({k: v for k, v in vars(glu_mod).items() if k.startswith(("glu", "GLU"))})
    for t in ("GLfloat", "GLdouble", "GLint", "GLuint", "GLubyte", "GLbyte", "GLshort", "GLushort", "GLenum",
              "GLboolean", "GLsizei", "GLclampf", "GLclampd", "GLbitfield"):
        names.setdefault(t, getattr(ctypes, {"GLfloat": "c_float", "GLdouble": "c_double", "GLclampf": "c_float",
                                             "GLclampd": "c_double", "GLint": "c_int", "GLsizei": "c_int",
                                             "GLuint": "c_uint", "GLenum": "c_uint", "GLbitfield": "c_uint",
                                             "GLubyte": "c_ubyte", "GLboolean": "c_ubyte", "GLbyte": "c_byte",
                                             "GLshort": "c_short", "GLushort": "c_ushort"}[t]))
    windows: list[Window] = []
    scripted = ScriptedInput()
    start = presenter.seconds()
    clock = Clock(lambda: presenter.seconds() - start)

    def pump(interval: Optional[float]) -> None:
        """On screen: let Tk handle the X events, and pace the loop to ``interval`` of wall clock."""
        import time

        live = [w for w in windows if w.native is not None]
        if live:
            live[0].native.backend.pump()
            time.sleep(interval or 0.005)

    app = VirtualApp(clock, lambda: [w for w in windows if not w._closed], lambda: presenter.limit_reached,
                     pump=None if presenter.headless else pump)

    class Config:
        """pyglet.gl.Config: the buffers asked for (double buffer, depth, stencil, alpha sizes)."""

        def __init__(self, **kwargs: Any) -> None:
            self.double_buffer = kwargs.pop("double_buffer", True)
            self.depth_size = kwargs.pop("depth_size", 24)
            self.stencil_size = kwargs.pop("stencil_size", 0)
            self.alpha_size = kwargs.pop("alpha_size", 8)
            self.major_version = kwargs.pop("major_version", None)
            self.minor_version = kwargs.pop("minor_version", None)
            self.forward_compatible = kwargs.pop("forward_compatible", False)
            self.sample_buffers = kwargs.pop("sample_buffers", 0)
            self.samples = kwargs.pop("samples", 0)
            self.__dict__.update(kwargs)

    def _deliver(events: Sequence[Any]) -> None:
        live = [w for w in windows if not w._closed]
        if live:
            app.queue(live[0], scripted.calls(events, live[0].height))

    class Window(EventDispatcher):
        """pyglet.window.Window on a softgl context (see the module docstring)."""

        def __init__(self, width: int = 960, height: int = 540, caption: Optional[str] = None,
                     resizable: bool = False, style: Any = None, fullscreen: bool = False, visible: bool = True,
                     vsync: bool = True, file_drops: bool = False, display: Any = None, screen: Any = None,
                     config: Any = None, context: Any = None, mode: Any = None) -> None:
            import softgl

            super().__init__()
            cfg = config or Config()
            if getattr(cfg, "forward_compatible", False):
                from . import ToolkitError

                raise ToolkitError("pyglet.window.Window: a forward-compatible (core-profile) context was asked for "
                                   "(Config); softgl is OpenGL 2.1's fixed-function pipeline")
            if getattr(cfg, "samples", 0) or getattr(cfg, "sample_buffers", 0):
                presenter.warn("pyglet: a multisample buffer was asked for; softgl has none")
            self.config = cfg
            self._width, self._height = int(width), int(height)
            self.caption = caption or (sys.argv[0].rsplit("/", 1)[-1] if sys.argv else "pyglet")
            self.resizable = resizable
            self.visible = visible
            self._closed = False
            self.has_exit = False
            self.ctx = softgl.Context(self._width, self._height, depth=bool(getattr(cfg, "depth_size", 24)),
                                      stencil=bool(getattr(cfg, "stencil_size", 0)),
                                      alpha=bool(getattr(cfg, "alpha_size", 8)),
                                      double_buffered=bool(getattr(cfg, "double_buffer", True)))
            self.context = self
            self.native: Any = None
            windows.append(self)
            if not presenter.headless:
                from .screen import open_window

                self.native = open_window("pyglet.window.Window", self.caption, (self._width, self._height),
                                          lambda event: app.queue(self, scripted.calls([event], self._height)),
                                          self._on_screen_resize, lambda: app.queue(self, [("on_close", ())]))
            presenter.start(_deliver)

        def _on_screen_resize(self, size: tuple[int, int]) -> None:
            self._width, self._height = size
            self.ctx.resize(*size)
            app.queue(self, [("on_resize", size)])

        width = property(lambda self: self._width)
        height = property(lambda self: self._height)

        def get_size(self) -> tuple[int, int]:
            return (self._width, self._height)

        def get_framebuffer_size(self) -> tuple[int, int]:
            return (self._width, self._height)

        def get_pixel_ratio(self) -> float:
            return 1.0

        def set_size(self, width: int, height: int) -> None:
            if (int(width), int(height)) == (self._width, self._height):
                return
            self._width, self._height = int(width), int(height)
            self.ctx.resize(self._width, self._height)
            self.dispatch_event("on_resize", self._width, self._height)  # at once, as pyglet's set_size

        def set_caption(self, caption: str) -> None:
            self.caption = caption

        def set_visible(self, visible: bool = True) -> None:
            self.visible = visible

        def set_vsync(self, vsync: bool) -> None:
            pass

        def set_minimum_size(self, width: int, height: int) -> None:
            pass

        set_maximum_size = set_minimum_size

        def switch_to(self) -> None:
            self.ctx.make_current()

        def flip(self) -> None:
            presenter.present(self.ctx)
            if self.native is not None:
                self.native.show(self.ctx.image())

        def clear(self) -> None:
            self.switch_to()
            names["glClear"](names["GL_COLOR_BUFFER_BIT"] | names["GL_DEPTH_BUFFER_BIT"])

        def dispatch_events(self) -> None:
            pass

        def close(self) -> None:
            self._closed = True
            self.has_exit = True
            if self.native is not None:
                self.native.destroy()
                self.native = None
            if not app.windows():
                app.exit()

        def on_resize(self, width: int, height: int) -> None:
            names["glViewport"](0, 0, width, height)

        def on_close(self) -> None:
            self.close()

        def __getattr__(self, name: str) -> Any:
            raise AttributeError(f"pyglet.window.Window.{name} is not implemented by softgl run's pyglet")

    def run(interval: Optional[float] = 1 / 60) -> None:
        app.run(interval)

    def _module(name: str, ns: dict[str, Any], package: bool = False) -> types.ModuleType:
        mod = types.ModuleType(name, f"softgl run's stand-in for {name}")
        mod.__dict__.update(ns)
        if package:
            mod.__path__ = []  # type: ignore[attr-defined]

        def __getattr__(attr: str) -> Any:
            raise AttributeError(f"{name}.{attr} is not implemented by softgl run's pyglet")

        mod.__getattr__ = __getattr__  # type: ignore[attr-defined]
        return mod

    key_ns: dict[str, Any] = {**KEY_SYMBOLS, **MODIFIERS,
                              "symbol_string": lambda s: next((k for k, v in KEY_SYMBOLS.items() if v == s), str(s)),
                              "modifiers_string": lambda m: "|".join(k for k, v in MODIFIERS.items() if m & v)}
    key_mod = _module("pyglet.window.key", key_ns)
    mouse_mod = _module("pyglet.window.mouse", dict(MOUSE))
    gl_ns = dict(names, Config=Config, current_context=None)
    gl = _module("pyglet.gl", gl_ns, package=True)
    gl_compat = _module("pyglet.gl.gl_compat", dict(names))
    glu = _module("pyglet.gl.glu", {k: v for k, v in names.items() if k.startswith(("glu", "GLU"))})
    for m in (gl, gl_compat):
        m.__all__ = [k for k in names if not k.startswith("_")]  # type: ignore[attr-defined]
    gl.__all__.append("Config")  # type: ignore[attr-defined]
    gl.gl_compat, gl.glu = gl_compat, glu  # type: ignore[attr-defined]
    window_mod = _module("pyglet.window", {"Window": Window, "key": key_mod, "mouse": mouse_mod,
                                           "EVENT_HANDLED": EVENT_HANDLED, "EVENT_UNHANDLED": EVENT_UNHANDLED},
                         package=True)
    app_mod = _module("pyglet.app", {"run": run, "exit": app.exit, "event_loop": app,
                                     "windows": property(lambda: app.windows())})
    clock_mod = _module("pyglet.clock", {"schedule": clock.schedule, "schedule_interval": clock.schedule_interval,
                                         "schedule_interval_soft": clock.schedule_interval_soft,
                                         "schedule_once": clock.schedule_once, "unschedule": clock.unschedule,
                                         "tick": clock.tick, "get_default": lambda: clock, "Clock": Clock})
    event_mod = _module("pyglet.event", {"EventDispatcher": EventDispatcher, "EVENT_HANDLED": EVENT_HANDLED,
                                         "EVENT_UNHANDLED": EVENT_UNHANDLED})
    package = _module("pyglet", {"version": "2.1.19 (softgl stand-in)", "__version__": "2.1.19",
                                 "options": {"shadow_window": False, "debug_gl": False},
                                 "gl": gl, "window": window_mod, "app": app_mod, "clock": clock_mod,
                                 "event": event_mod}, package=True)
    return {"pyglet": package, "pyglet.gl": gl, "pyglet.gl.gl_compat": gl_compat, "pyglet.gl.glu": glu,
            "pyglet.window": window_mod, "pyglet.window.key": key_mod, "pyglet.window.mouse": mouse_mod,
            "pyglet.app": app_mod, "pyglet.clock": clock_mod, "pyglet.event": event_mod}


__all__ = ["VirtualApp", "Clock", "ScriptedInput", "build_modules", "stop_signal"]
