"""pygame (and pygame-ce) programs under ``softgl run``.

The real pygame runs the program's window and events; softgl replaces what touches GL:

* ``pygame.display.set_mode(size, OPENGL | DOUBLEBUF [| RESIZABLE])`` makes a softgl context
  of ``size`` current (a later call resizes it, GL state kept, as SDL keeps its context; with
  RESIZABLE pygame also sets the viewport to the new size) and
  opens an ordinary pygame window of that size (flags without OPENGL) -- SDL's dummy video
  driver headless, so no display is needed;
* ``pygame.display.flip()`` / ``update()`` present the frame: headless it is written as
  softgl's frames are (:class:`softgl.runner.toolkits.Presenter`), in a window it is blitted
  onto the window's surface;
* ``gl_set_attribute`` is recorded: depth, stencil, alpha sizes and double buffering choose
  the context's buffers; ``gl_get_attribute`` answers what the context has (no multisample
  buffer: asking for one gets a warning line, and a GL 3+ / core-profile context one error
  line -- softgl is OpenGL 2.1's fixed-function pipeline);
* headless, on the virtual clock: ``pygame.time.get_ticks`` reads the run's milliseconds,
  ``wait`` / ``delay`` return at once, ``Clock.tick`` measures virtual frame time and never
  sleeps; ``--events`` arrive through pygame's own queue (``KEYDOWN``/``KEYUP`` with pygame's
  key codes, ``MOUSEBUTTONDOWN``/``UP``, ``MOUSEMOTION`` with ``rel`` and ``buttons``) and
  ``pygame.key.get_pressed`` / ``get_mods``, ``pygame.mouse.get_pos`` / ``get_pressed`` follow
  them; once --frames frames are presented a ``QUIT`` event asks the program to end, and a
  frame presented after that ends the run.  ``pygame.event.wait()`` with nothing queued ends
  the run (nothing more can happen headless).
"""
from __future__ import annotations

import os
import types
from typing import Any, Callable, Optional, Sequence

import numpy as np

from . import Presenter, ToolkitError, stop_signal

DEFAULT_ATTRIBUTES = {"GL_DEPTH_SIZE": 16, "GL_STENCIL_SIZE": 0, "GL_ALPHA_SIZE": 0, "GL_DOUBLEBUFFER": 1,
                      "GL_MULTISAMPLEBUFFERS": 0, "GL_MULTISAMPLESAMPLES": 0}
"""SDL 2's defaults for the attributes that choose the context's buffers."""

_KEY_NAMES = {b"\x1b": "K_ESCAPE", b"\r": "K_RETURN", b"\t": "K_TAB", b"\x08": "K_BACKSPACE",
              b"\x7f": "K_DELETE", b" ": "K_SPACE"}
_SPECIAL_KEYS = {"GLUT_KEY_UP": "K_UP", "GLUT_KEY_DOWN": "K_DOWN", "GLUT_KEY_LEFT": "K_LEFT",
                 "GLUT_KEY_RIGHT": "K_RIGHT", "GLUT_KEY_PAGE_UP": "K_PAGEUP", "GLUT_KEY_PAGE_DOWN": "K_PAGEDOWN",
                 "GLUT_KEY_HOME": "K_HOME", "GLUT_KEY_END": "K_END", "GLUT_KEY_INSERT": "K_INSERT",
                 **{f"GLUT_KEY_F{i}": f"K_F{i}" for i in range(1, 13)}}
_BUTTONS = {"GLUT_LEFT_BUTTON": 1, "GLUT_MIDDLE_BUTTON": 2, "GLUT_RIGHT_BUTTON": 3}


class ScriptedInput:
    """The ``--events`` as pygame events, and the keyboard / mouse state they leave
    (what ``pygame.key.get_pressed`` and ``pygame.mouse`` report headless)."""

    def __init__(self, pygame: types.ModuleType) -> None:
        self.pg = pygame
        self.keys: set[int] = set()
        self.pos = (0, 0)
        self.buttons = [False, False, False]

    def key_of(self, kind: str, arg: Any) -> tuple[int, str]:
        """(pygame key code, unicode) of a scripted key."""
        c = self.pg.constants
        if kind in ("Special", "SpecialUp"):
            return int(getattr(c, _SPECIAL_KEYS[arg])), ""
        text = arg.decode("latin-1")
        if arg in _KEY_NAMES:
            return int(getattr(c, _KEY_NAMES[arg])), text
        return ord(text.lower()), text  # SDL's key codes of printable keys are their lower-case characters

    def events(self, scripted: Sequence[Any]) -> list[Any]:
        """pygame events for scripted :class:`softgl.runner.events.Event` s, in order."""
        pg, c = self.pg, self.pg.constants
        out = []
        for ev in scripted:
            if ev.kind in ("Keyboard", "KeyboardUp", "Special", "SpecialUp"):
                key, text = self.key_of(ev.kind, ev.args[0])
                down = ev.kind in ("Keyboard", "Special")
                (self.keys.add if down else self.keys.discard)(key)
                attrs = {"key": key, "mod": 0, "unicode": text, "scancode": 0}
                if not down:
                    del attrs["unicode"]
                out.append(pg.event.Event(c.KEYDOWN if down else c.KEYUP, attrs))
            elif ev.kind == "Mouse":
                button, state, x, y = ev.args
                number = _BUTTONS[button]
                down = state == "GLUT_DOWN"
                self.buttons[number - 1] = down
                self.pos = (x, y)
                out.append(pg.event.Event(c.MOUSEBUTTONDOWN if down else c.MOUSEBUTTONUP,
                                          {"pos": (x, y), "button": number}))
            else:  # Motion / PassiveMotion: a move, with whatever buttons are held
                x, y = ev.args
                rel = (x - self.pos[0], y - self.pos[1])
                self.pos = (x, y)
                out.append(pg.event.Event(c.MOUSEMOTION, {"pos": (x, y), "rel": rel,
                                                          "buttons": tuple(int(b) for b in self.buttons)}))
        return out

    def post(self, scripted: Sequence[Any]) -> None:
        for event in self.events(scripted):
            self.pg.event.post(event)

    def get_pressed(self) -> "_Pressed":
        return _Pressed(self.keys)


class _Pressed:
    """``pygame.key.get_pressed()``'s answer: indexed by key code."""

    def __init__(self, keys: set[int]) -> None:
        self.keys = frozenset(keys)

    def __getitem__(self, key: int) -> bool:
        return int(key) in self.keys

    def __len__(self) -> int:
        return 512


def virtual_clock_class(ticks: Callable[[], int]) -> type:
    """A ``pygame.time.Clock`` reading ``ticks`` (virtual milliseconds): ``tick`` returns the
    milliseconds since the previous tick (since the clock was made, for the first) and never sleeps."""

    class Clock:
        """pygame.time.Clock on softgl run's virtual clock (tick never waits)."""

        def __init__(self) -> None:
            self._last = ticks()
            self._time = 0
            self._times: list[int] = []

        def tick(self, framerate: float = 0) -> int:
            now = ticks()
            self._time = now - self._last
            self._last = now
            self._times = (self._times + [self._time])[-10:]
            return self._time

        tick_busy_loop = tick

        def get_time(self) -> int:
            return self._time

        def get_rawtime(self) -> int:
            return self._time

        def get_fps(self) -> float:
            total = sum(self._times)
            return 1000.0 * len(self._times) / total if total else 0.0

    return Clock


def patch_time(pygame: types.ModuleType, ticks: Callable[[], int]) -> Callable[[], None]:
    """``pygame.time`` on virtual milliseconds ``ticks``; returns the function restoring it."""
    t = pygame.time
    saved = {name: getattr(t, name) for name in ("get_ticks", "wait", "delay", "Clock")}

    def get_ticks() -> int:
        return ticks()

    def wait(milliseconds: int) -> int:
        return int(milliseconds)

    t.get_ticks, t.wait, t.delay, t.Clock = get_ticks, wait, wait, virtual_clock_class(ticks)
    return lambda: [setattr(t, k, v) for k, v in saved.items()] and None


def patch_input(pygame: types.ModuleType, scripted: ScriptedInput) -> Callable[[], None]:
    """``pygame.key.get_pressed`` / ``get_mods`` and ``pygame.mouse.get_pos`` / ``get_pressed``
    report the scripted input; returns the function restoring them."""
    key, mouse = pygame.key, pygame.mouse
    saved = [(key, "get_pressed", key.get_pressed), (key, "get_mods", key.get_mods),
             (mouse, "get_pos", mouse.get_pos), (mouse, "get_pressed", mouse.get_pressed)]
    key.get_pressed = scripted.get_pressed
    key.get_mods = lambda: 0
    mouse.get_pos = lambda: scripted.pos
    mouse.get_pressed = lambda num_buttons=3: tuple(scripted.buttons) + (False,) * (int(num_buttons) - 3)
    return lambda: [setattr(m, n, f) for m, n, f in saved] and None


class PygameGL:
    """The replaced ``pygame.display`` calls of one run (see the module docstring)."""

    def __init__(self, pygame: types.ModuleType, presenter: Presenter) -> None:
        self.pg = pygame
        self.presenter = presenter
        self.display = pygame.display
        self.real = {name: getattr(self.display, name)
                     for name in ("set_mode", "flip", "update", "gl_set_attribute", "gl_get_attribute")}
        self.attributes: dict[int, int] = {}
        self.ctx: Any = None
        self.surface: Any = None
        self.input = ScriptedInput(pygame)
        self.quit_posted = False
        self.warned: set[str] = set()

    def _attr(self, name: str) -> int:
        return int(self.attributes.get(int(getattr(self.pg, name)), DEFAULT_ATTRIBUTES.get(name, 0)))

    # --- pygame.display
    def gl_set_attribute(self, flag: int, value: int) -> None:
        self.attributes[int(flag)] = int(value)

    def gl_get_attribute(self, flag: int) -> int:
        pg, ctx, flag = self.pg, self.ctx, int(flag)
        if ctx is None:
            return self.attributes.get(flag, 0)
        fb = ctx.framebuffer
        answers = {
            pg.GL_DEPTH_SIZE: fb.depth_bits, pg.GL_STENCIL_SIZE: fb.stencil_bits, pg.GL_ALPHA_SIZE: fb.alpha_bits,
            pg.GL_RED_SIZE: 8, pg.GL_GREEN_SIZE: 8, pg.GL_BLUE_SIZE: 8,
            pg.GL_DOUBLEBUFFER: int(ctx.double_buffered),
            pg.GL_MULTISAMPLEBUFFERS: 0, pg.GL_MULTISAMPLESAMPLES: 0,
            pg.GL_CONTEXT_MAJOR_VERSION: 2, pg.GL_CONTEXT_MINOR_VERSION: 1,
        }
        return int(answers.get(flag, self.attributes.get(flag, 0)))

    def set_mode(self, size: Any = (0, 0), flags: int = 0, *args: Any, **kwargs: Any) -> Any:
        pg = self.pg
        if not int(flags) & pg.OPENGL:
            self.ctx = None
            return self.real["set_mode"](size, flags, *args, **kwargs)
        self._check_version()
        window_flags = int(flags) & ~(pg.OPENGL | pg.DOUBLEBUF)
        self.surface = self.real["set_mode"](size, window_flags, *args, **kwargs)
        width, height = self.surface.get_size()
        if self.ctx is None:
            import softgl

            if self._attr("GL_MULTISAMPLEBUFFERS") > 0 or self._attr("GL_MULTISAMPLESAMPLES") > 0:
                self.presenter.warn(f"pygame: a multisample buffer ({self._attr('GL_MULTISAMPLESAMPLES')} samples) "
                                    f"was asked for; softgl has none (gl_get_attribute reads 0)")
            self.ctx = softgl.Context(width, height, depth=self._attr("GL_DEPTH_SIZE") > 0,
                                      stencil=self._attr("GL_STENCIL_SIZE") > 0,
                                      alpha=self._attr("GL_ALPHA_SIZE") > 0,
                                      double_buffered=self._attr("GL_DOUBLEBUFFER") > 0)
        elif (width, height) != (self.ctx.width, self.ctx.height):
            self.ctx.resize(width, height)
            if int(flags) & pg.RESIZABLE:  # pygame sets a resizable window's viewport to its new size
                from softgl import GL

                self.ctx.make_current()
                GL.glViewport(0, 0, width, height)
        self.ctx.make_current()
        self.presenter.start(self.input.post)
        return self.surface

    def _check_version(self) -> None:
        major = self._attr("GL_CONTEXT_MAJOR_VERSION")
        minor = self._attr("GL_CONTEXT_MINOR_VERSION")
        core = self._attr("GL_CONTEXT_PROFILE_MASK") == int(self.pg.GL_CONTEXT_PROFILE_CORE)
        if major >= 3 or core:
            what = f"an OpenGL {major}.{minor}" if major >= 3 else "an OpenGL"
            raise ToolkitError(f"pygame.display.set_mode: {what}{' core-profile' if core else ''} context was asked "
                               f"for (gl_set_attribute); softgl is OpenGL 2.1's fixed-function pipeline")

    def flip(self) -> None:
        if self.ctx is None:
            return self.real["flip"]()
        self._present()

    def update(self, *rectangles: Any) -> None:
        if self.ctx is None:
            return self.real["update"](*rectangles)
        self._present()

    def _present(self) -> None:
        self.presenter.present(self.ctx)
        if not self.presenter.headless:
            image = np.ascontiguousarray(self.ctx.image())
            frame = self.pg.image.frombuffer(image.tobytes(), (image.shape[1], image.shape[0]), "RGB")
            self.surface.blit(frame, (0, 0))
            self.real["flip"]()
        elif self.presenter.limit_reached and not self.quit_posted:
            self.quit_posted = True
            self.pg.event.post(self.pg.event.Event(self.pg.QUIT, {}))

    def wait(self, timeout: int = 0) -> Any:
        """pygame.event.wait headless: the next queued event; with none, the run is over
        (or, given a timeout, NOEVENT at once)."""
        event = self.pg.event.poll()
        if event.type != self.pg.NOEVENT or timeout:
            return event
        raise stop_signal()  # nothing queued and nothing can come: the program has nothing left to do

    def release(self) -> None:
        if self.ctx is not None:
            from softgl.compat import core

            if core.get_current_or_none() is self.ctx:
                core.make_current(None)
            self.ctx = None


def take_over(pygame: types.ModuleType, presenter: Presenter) -> Callable[[], None]:
    """Replace pygame's GL calls for the run (see the module docstring); returns the undo."""
    gl = PygameGL(pygame, presenter)
    display, event = pygame.display, pygame.event
    saved: list[tuple[Any, str, Any]] = [(display, n, f) for n, f in gl.real.items()]
    display.set_mode, display.flip, display.update = gl.set_mode, gl.flip, gl.update
    display.gl_set_attribute, display.gl_get_attribute = gl.gl_set_attribute, gl.gl_get_attribute
    undo: list[Callable[[], None]] = []
    env_saved: dict[str, Optional[str]] = {}
    if presenter.headless:
        for k in ("SDL_VIDEODRIVER", "SDL_AUDIODRIVER"):
            env_saved[k] = os.environ.get(k)
            os.environ[k] = "dummy"
        saved.append((event, "wait", event.wait))
        event.wait = gl.wait
        undo.append(patch_time(pygame, presenter.elapsed_ms))
        undo.append(patch_input(pygame, gl.input))

    def restore() -> None:
        for fn in reversed(undo):
            fn()
        for obj, name, fn in saved:
            setattr(obj, name, fn)
        gl.release()
        if presenter.headless:
            pygame.quit()  # the run's window goes, as at the program's exit
        for k, v in env_saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v

    return restore
