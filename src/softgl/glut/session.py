"""The GLUT session: where presented frames go, how many, on which clock, with which input.

A :class:`Session` holds what a run of a GLUT program needs beyond GLUT's windows and
callbacks: the frame limit, the GLUT clock (``GLUT_ELAPSED_TIME``, timers), the queue of
input events the main loop delivers, and the frame sink presented frames go to.  There
is one *current* session (:func:`current`); ``glutInit`` creates it from the environment
(:meth:`Session.from_environ`: ``SOFTGL_HEADLESS``, ``SOFTGL_OUT``, ``SOFTGL_FRAMES``,
``SOFTGL_FRAME_MS``, ``SOFTGL_CLOCK``, ``SOFTGL_TIMEOUT`` -- the only place softgl's GLUT
reads them, for a program run directly with ``python prog.py``) unless one was installed
first (:func:`install`), which is how ``softgl run``, ``softgl tutorial`` and the viewer
configure a run without environment variables::

    from softgl.glut import session as glut_session

    s = glut_session.install(glut_session.Session(frame_limit=3, sink=glut_session.DirectorySink(out)))
    s.on_present.append(lambda n: print("frame", n))   # a toolkit's per-frame hook
    ... glutInit(); glutCreateWindow(...); glutMainLoop() ...
    s.frames                                            # the PNGs written, in order
    glut_session.reset()                                # forget GLUT's windows and the session

Presenting (:meth:`Session.present`) is toolkit-neutral: GLUT calls it at
``glutSwapBuffers`` / ``glFlush`` with the window's image, and another toolkit (pygame,
glfw, pyglet, Qt under ``softgl run``) calls it at its own buffer swap.  Headless it

1. raises :class:`FrameLimit` (the stop signal, a ``SystemExit(0)``) when the limit was
   already presented -- the program went on drawing without returning to its loop;
2. counts the frame and gives it to the sink (:class:`DirectorySink` writes
   ``frame_0001.png`` ... ``frame_9999.png``, ``frame_10000.png`` ...;
   :class:`AnimationSink` streams into a GIF / MP4; ``None`` keeps nothing);
3. advances the virtual clock by ``frame_ms``;
4. calls every ``on_present`` callback with the frame's number -- the runner bumps its
   ``time.time()`` clock there and queues the next frame's scripted events through the
   toolkit (:meth:`queue_event` for GLUT);

and :attr:`Session.limit_reached` then tells the toolkit's loop to stop.  On screen
(``present(image, on_screen=True)``) only 2's count and 4 apply: no limit, nothing written.
"""
from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Protocol

import numpy as np

from .constants import _DEFAULT_FRAME_MS


class FrameLimit(SystemExit):
    """The stop signal: a headless run's frame limit was presented and the program presents
    one more frame without having returned to its main loop (a display callback that never
    returns, its own drawing loop, frames drawn after glutMainLoop returned); also raised by
    glutMainLoopEvent/glutCheckLoop once the limit is reached.  A SystemExit (status 0), so
    the program's ``except Exception`` handlers let it through."""

    def __init__(self) -> None:
        super().__init__(0)


class Clock:
    """The GLUT clock (``GLUT_ELAPSED_TIME``, timers) in milliseconds since glutInit:
    ``virtual`` (advanced by the session: per frame, per idle call, to the next timer) or
    ``real`` (the wall clock)."""

    def __init__(self, mode: str = "virtual") -> None:
        if mode not in ("virtual", "real"):
            raise ValueError(f"softgl: GLUT clock {mode!r}: use 'virtual' (the default) or 'real'")
        self.mode = mode
        self._t0 = time.monotonic()
        self._virtual_ms = 0.0

    def now(self) -> float:
        if self.mode == "real":
            return (time.monotonic() - self._t0) * 1000.0
        return self._virtual_ms

    def advance(self, ms: float) -> None:
        if self.mode != "real" and ms > 0:
            self._virtual_ms += ms

    def advance_to(self, t_ms: float) -> None:
        if self.mode != "real" and t_ms > self._virtual_ms:
            self._virtual_ms = t_ms


class FrameSink(Protocol):
    """Where headless frames go: ``write(number, image)`` for frame 1, 2, ... ((H, W, 3)
    uint8, top row first); ``close()`` when the run is over."""

    def write(self, number: int, image: np.ndarray) -> None: ...

    def close(self) -> None: ...


def frame_name(number: int) -> str:
    """``frame_0001.png`` ...: zero-padded to four digits, more when the number needs them."""
    return f"frame_{number:04d}.png"


class DirectorySink:
    """Frames as ``directory/frame_0001.png`` ... (each written under a temporary name and
    renamed); :attr:`paths` lists them in order."""

    def __init__(self, directory: Path | str) -> None:
        self.directory = Path(directory)
        self.paths: list[Path] = []

    def write(self, number: int, image: np.ndarray) -> None:
        from softgl.output.images import save_image

        self.directory.mkdir(parents=True, exist_ok=True)
        path = self.directory / frame_name(number)
        save_image(image, path)
        self.paths.append(path)

    def close(self) -> None:
        pass


class AnimationSink:
    """Frames streamed into a GIF / MP4 (:class:`softgl.output.animation.AnimationWriter`,
    which replaces ``path`` only when :meth:`close` completes; :meth:`abort` keeps any
    earlier file)."""

    def __init__(self, path: Path | str, fps: float) -> None:
        from softgl.output.animation import AnimationWriter

        self.path = Path(path)
        self.writer = AnimationWriter(self.path, fps)

    def write(self, number: int, image: np.ndarray) -> None:
        self.writer.append(image)

    @property
    def count(self) -> int:
        return self.writer.count

    def close(self) -> None:
        self.writer.close()

    def abort(self) -> None:
        self.writer.abort()


class Session:
    """One run's frame limit, clock, input queue and frame sink (see the module docstring).

    ``frame_limit`` None: no limit.  ``clock`` ``"virtual"``/``"real"``, or None: real when
    the windows go on screen, virtual headless.  ``headless`` True never opens a window;
    False opens one when a display answers.  ``timeout_s`` bounds the wall-clock time the
    headless main loop waits for a real-clock timer.  ``count_every_frame``: frames
    presented outside glutMainLoop count too and successive glutMainLoop runs number on
    (``softgl run``); otherwise each glutMainLoop run starts again at frame 1.
    """

    def __init__(self, *, frame_limit: Optional[int] = 1, frame_ms: float = _DEFAULT_FRAME_MS,
                 clock: Optional[str] = None, sink: Optional[FrameSink] = None, headless: bool = True,
                 timeout_s: float = 60.0, count_every_frame: bool = False) -> None:
        if frame_limit is not None and frame_limit < 1:
            raise ValueError(f"frame_limit {frame_limit} must be >= 1 (or None)")
        self.frame_limit = frame_limit
        self.frame_ms = float(frame_ms)
        self.clock_mode = clock
        self.clock = Clock(clock or "virtual")
        self.sink = sink
        self.headless = headless
        self.timeout_s = float(timeout_s)
        self.count_every_frame = count_every_frame
        self.frames_presented = 0
        self.windows_created = 0  # by glutCreateWindow / glutCreateSubWindow in this session
        self.on_present: list[Callable[[int], None]] = []
        # queued input: (window id, callback type name, callback arguments, GLUT_ACTIVE_* modifiers)
        self.events: list[tuple[int, str, tuple[Any, ...], int]] = []

    @classmethod
    def from_environ(cls, environ: Mapping[str, str] = os.environ) -> "Session":
        """The session of a program run directly (``python prog.py``): SOFTGL_HEADLESS=1 (no
        window even with a display), SOFTGL_OUT (frame directory, default ``frames``; empty:
        write nothing), SOFTGL_FRAMES (limit, default 1), SOFTGL_FRAME_MS (virtual ms per
        frame, default 1000/60), SOFTGL_CLOCK (virtual | real), SOFTGL_TIMEOUT (s, default 60)."""
        out = environ.get("SOFTGL_OUT", "frames")
        return cls(frame_limit=_env_int(environ, "SOFTGL_FRAMES", 1, 1),
                   frame_ms=_env_float(environ, "SOFTGL_FRAME_MS", _DEFAULT_FRAME_MS),
                   clock=environ.get("SOFTGL_CLOCK") or None,
                   sink=DirectorySink(out) if out else None,
                   headless=environ.get("SOFTGL_HEADLESS", "") not in ("", "0"),
                   timeout_s=_env_float(environ, "SOFTGL_TIMEOUT", 60.0))

    # --- presenting
    def present(self, image: Any, *, on_screen: bool = False) -> None:
        """The program presented ``image`` (an (H, W, 3) array, or a callable returning one,
        called only when the frame is kept) as its next frame (see the module docstring)."""
        if on_screen:
            self.frames_presented += 1
            self._notify()
            return
        if self.limit_reached:
            raise FrameLimit()
        self.frames_presented += 1
        if self.sink is not None:
            self.sink.write(self.frames_presented, image() if callable(image) else image)
        self.clock.advance(self.frame_ms)
        self._notify()

    def _notify(self) -> None:
        for callback in list(self.on_present):
            callback(self.frames_presented)

    @property
    def limit_reached(self) -> bool:
        """Whether the frame limit has been presented (the toolkit's loop should stop)."""
        return self.frame_limit is not None and self.frames_presented >= self.frame_limit

    @property
    def frames(self) -> list[Path]:
        """The frame files written so far, in order (a :class:`DirectorySink`'s)."""
        return list(getattr(self.sink, "paths", []))

    def restart(self) -> None:
        """Number frames from 1 again (a new glutMainLoop run when not ``count_every_frame``)."""
        self.frames_presented = 0
        paths = getattr(self.sink, "paths", None)
        if paths is not None:
            paths.clear()

    # --- input
    def queue_event(self, window: int, kind: str, *args: Any, modifiers: int = 0) -> None:
        """Queue input for the main loop: ``kind`` is the callback's name as the glut*Func
        registering it has it (``Keyboard``, ``Special``, ``Mouse``, ``Motion``, ...), ``args``
        its arguments, ``modifiers`` glutGetModifiers' answer while it runs."""
        self.events.append((int(window), kind, tuple(args), int(modifiers)))


_current: Optional[Session] = None


def current() -> Session:
    """The current session (created from the environment when none was installed)."""
    global _current
    if _current is None:
        _current = Session.from_environ()
    return _current


def installed() -> Optional[Session]:
    """The current session, or None when none was installed or created yet."""
    return _current


def install(session: Session) -> Session:
    """Make ``session`` the current one (before glutInit, so that glutInit uses it)."""
    global _current
    _current = session
    return session


def reset() -> None:
    """Forget every GLUT window, callback, timer, glutInit and the session (a fresh start for
    the next program)."""
    from .state import _reset

    _reset()


def _env_int(environ: Mapping[str, str], name: str, default: int, minimum: int) -> int:
    raw = environ.get(name)
    if raw is None or raw.strip() == "":
        return default
    try:
        value = int(raw)
    except ValueError:
        raise ValueError(f"softgl: environment variable {name}={raw!r} is not an integer") from None
    if value < minimum:
        raise ValueError(f"softgl: environment variable {name}={raw!r} must be >= {minimum}")
    return value


def _env_float(environ: Mapping[str, str], name: str, default: float) -> float:
    raw = environ.get(name)
    if raw is None or raw.strip() == "":
        return default
    try:
        value = float(raw)
    except ValueError:
        raise ValueError(f"softgl: environment variable {name}={raw!r} is not a number") from None
    if not value >= 0:
        raise ValueError(f"softgl: environment variable {name}={raw!r} must be >= 0")
    return value
