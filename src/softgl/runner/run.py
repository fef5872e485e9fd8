"""Running an unchanged PyOpenGL program on softgl (``softgl run PROGRAM.py``).

:func:`run_program` executes the program file as ``__main__`` with the ``OpenGL``
stand-ins of :mod:`softgl.runner.shim` installed, the virtual clock of
:mod:`softgl.runner.clock` patched into ``time`` (headless runs), and the
``--events`` of :mod:`softgl.runner.events` queued at frame boundaries:

The run is configured through a GLUT session (:class:`softgl.glut.session.Session`:
frame limit, virtual clock, frame sink -- a directory or a streamed GIF/MP4 -- and
input queue) installed before the program starts; no environment variable is set.

* events numbered N are queued (``Session.queue_event``) as soon as frame N-1
  has been presented -- by the session's ``on_present`` callback, inside the
  glutSwapBuffers/glFlush/glFinish that presented it -- so the GLUT loop delivers them at the start of its next
  iteration, before the reshape/timers/display/idle work that draws frame N, or,
  when an input callback presented frame N-1, in the same pass over the input (as
  freeglut reads the X events sent meanwhile; frame-1 events are queued when
  glutMainLoop starts);
* the clock's frame count k is bumped at the same point, so the display callback
  of frame N reads ``start + (N-1)/fps``; GLUT's own timer clock advances one
  frame period (``Session.frame_ms = 1000/fps``) per presented frame.

Everything the run changes -- ``sys.modules``' OpenGL entries, ``sys.argv``,
``sys.path[0]``, the ``time`` module, GLUT's state and session,
``softgl.ERROR_CHECKING`` -- is restored when it returns.
"""
from __future__ import annotations

import contextlib
import os
import re
import runpy
import signal
import sys
import threading
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Optional, TextIO

import softgl

from . import shim
from .clock import VirtualClock, patched_time
from .events import Event
from .submodules import UnimplementedModule
from softgl.output.images import OutputError
from . import toolkits

ANIMATION_SUFFIXES = (".gif", ".mp4")
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".tif", ".tiff", ".webp")
"""--out names ending so are refused: softgl run writes a directory of frames or an animation."""
TIMEOUT_STATUS = 124
"""Exit status of a run stopped by --timeout (as coreutils' ``timeout``)."""
FRAME_NAME = re.compile(r"frame_[0-9]{4,}\.png")
"""The names GLUT gives presented frames (frame_0001.png ... frame_9999.png, frame_10000.png ...)."""
_SOFTGL_DIR = Path(softgl.__file__).resolve().parent


class ProgramError(Exception):
    """The program failed; ``lines`` is what to print (the program's own traceback lines
    first, the one-line error last)."""

    def __init__(self, message: str, context: Optional[list[str]] = None, status: int = 1) -> None:
        super().__init__(message)
        self.message = message
        self.context = list(context or [])
        self.status = status


class UnimplementedCall(ProgramError):
    """The program called a function softgl does not implement (and --lenient was not given)."""

    def __init__(self, name: str, context: list[str]) -> None:
        super().__init__(f"{name} is not implemented by softgl (--lenient skips calls softgl does not "
                         f"implement)", context)
        self.name = name


@dataclass
class RunOptions:
    """What ``softgl run`` was asked to do (see :mod:`softgl.commands.run` for the options)."""

    program: Path
    args: list[str] = field(default_factory=list)
    headless: bool = True
    frames: Optional[int] = None
    out: Optional[Path] = None
    fps: float = 30.0
    start: float = 0.0
    events: dict[int, list[Event]] = field(default_factory=dict)
    lenient: bool = False
    timeout: Optional[float] = None


@dataclass
class RunResult:
    """What a run produced: the frame PNGs (``out_dir/frame_0001.png`` ...), the animation
    file if one was asked for, the names --lenient skipped, events never delivered, and
    when nothing was presented, one line saying why."""

    frames: list[Path]
    animation: Optional[Path]
    presented: int
    skipped: list[str]
    undelivered: list[int]
    no_frame: Optional[str] = None


class Session:
    """The hooks the OpenGL stand-ins call (:class:`softgl.runner.shim.Hooks`): counts
    presented frames into the clock and queues each frame's events."""

    def __init__(self, clock: VirtualClock, events: dict[int, list[Event]], lenient: bool,
                 stderr: TextIO) -> None:
        self.clock = clock
        self.pending = {k: list(v) for k, v in events.items()}
        self.lenient = lenient
        self.stderr = stderr
        self.skipped_names: list[str] = []
        self.entered_loop = False

    def presented(self) -> None:
        """Frames presented since the last call: each bumps the clock and queues the next
        frame's events (the GLUT session's ``on_present`` callback)."""
        from softgl.glut import session

        while self.clock.frames < session.current().frames_presented:
            self.clock.frames += 1
            self._queue(self.clock.frames + 1)

    # --- shim.Hooks
    def elapsed_ms(self) -> int:
        return self.clock.elapsed_ms()

    def main_loop(self, real: Callable[[], None]) -> None:
        self.entered_loop = True
        self._queue(self.clock.frames + 1)
        real()

    main_loop_event = main_loop

    def skipped(self, name: str) -> None:
        if name not in self.skipped_names:
            self.skipped_names.append(name)
            self.stderr.write(f"softgl run: warning: {name} is not implemented by softgl; skipping its calls "
                              f"(--lenient)\n")

    def _queue(self, frame: int) -> None:
        from softgl import GLUT
        from softgl.glut import session

        if not session.current().windows_created:
            return  # not a GLUT program: its toolkit delivers the events (softgl.runner.toolkits)
        events = self.pending.pop(frame, [])
        if not events:
            return
        wid = GLUT.glutGetWindow() or 1  # the current window; the first when none is current
        for ev in events:
            session.current().queue_event(wid, ev.kind, *ev.callback_args(GLUT))


# --------------------------------------------------------------------------- errors


def _outside_softgl(fs: traceback.FrameSummary) -> bool:
    path = Path(fs.filename)
    if fs.filename.startswith("<frozen ") or path.name == "runpy.py":
        return False
    try:
        path.resolve().relative_to(_SOFTGL_DIR)
    except ValueError:
        return True
    return False


def program_traceback(exc: BaseException) -> list[str]:
    """The traceback of ``exc`` without softgl's (and runpy's) frames: lines as
    ``traceback.format_list`` gives them, outermost first."""
    frames = [fs for fs in traceback.extract_tb(exc.__traceback__) if _outside_softgl(fs)]
    return [line.rstrip("\n") for chunk in traceback.format_list(frames) for line in chunk.splitlines()]


def _program_line(exc: BaseException) -> list[str]:
    """The program's line that raised ``exc`` (as traceback prints it: file and line, then the source)."""
    frames = [fs for fs in traceback.extract_tb(exc.__traceback__) if _outside_softgl(fs)]
    if not frames:
        return []
    return [ln.rstrip("\n") for ln in traceback.format_list(frames[-1:])[0].splitlines()]


def _program_error(exc: BaseException) -> ProgramError:
    name = shim.unimplemented_name(exc)
    if name is not None:
        return UnimplementedCall(name, _program_line(exc))
    if isinstance(exc, (UnimplementedModule, toolkits.ToolkitError)):
        return ProgramError(str(exc), _program_line(exc))
    from softgl.glut.state import GLUTError

    if isinstance(exc, GLUTError):  # freeglut's fgError: its message, then exit(1)
        return ProgramError(str(exc))
    from softgl.compat.errors import GLError

    if isinstance(exc, GLError):
        return ProgramError(_gl_error_line(exc))
    lines = ["Traceback (most recent call last):", *program_traceback(exc)]
    text = "".join(traceback.format_exception_only(type(exc), exc)).strip().splitlines()
    return ProgramError(text[-1] if text else type(exc).__name__, lines + text[:-1])


def _gl_error_line(exc: BaseException) -> str:
    """A GLError as one line: the error, the call, the program's line that made it."""
    from softgl.compat.enums import NAME_OF_VALUE

    err = getattr(exc, "err", None)
    name = NAME_OF_VALUE.get(err, f"GL error {err}") if isinstance(err, int) else "GL error"
    desc = getattr(exc, "description", None)
    desc = desc.decode("ascii", "replace") if isinstance(desc, bytes) else desc
    reason = getattr(exc, "reason", "") or desc
    call = getattr(exc.baseOperation, "__name__", exc.baseOperation) if getattr(exc, "baseOperation", None) else "a GL call"
    frames = [fs for fs in traceback.extract_tb(exc.__traceback__) if _outside_softgl(fs)]
    where = f" at {Path(frames[-1].filename).name}:{frames[-1].lineno}" if frames else ""
    source = f" ({frames[-1].line.strip()})" if frames and frames[-1].line else ""
    return f"GLError {name}{f' ({reason})' if reason else ''} from {call}{where}{source}"


class RunTimeout(BaseException):
    """--timeout expired (a BaseException, so the program's ``except Exception`` lets it through)."""


@contextlib.contextmanager
def _time_limit(seconds: Optional[float]) -> Iterator[None]:
    """Raise :class:`RunTimeout` in the main thread after ``seconds`` of wall-clock time."""
    if not seconds:
        yield
        return
    if threading.current_thread() is not threading.main_thread():
        raise ProgramError("--timeout works only when softgl run is called from the main thread")

    def expired(signum: int, frame: Any) -> None:
        raise RunTimeout()

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


# --------------------------------------------------------------------------- the run


@contextlib.contextmanager
def _program_argv(program: Path, args: list[str]) -> Iterator[None]:
    saved_argv, saved_path = sys.argv, list(sys.path)
    sys.argv = [str(program), *args]
    sys.path.insert(0, str(program.resolve().parent))  # as `python PROGRAM.py` does
    try:
        yield
    finally:
        sys.argv = saved_argv
        sys.path[:] = saved_path


def display_available() -> bool:
    """Whether a program run without --headless would open a window (DISPLAY set and Tk connects)."""
    if not os.environ.get("DISPLAY"):
        return False
    try:
        from softgl.glut import window
    except Exception:  # pragma: no cover - tkinter missing
        return False
    return bool(window.display_available())


def run_program(opts: RunOptions, stderr: Optional[TextIO] = None) -> RunResult:
    """Run ``opts.program`` on softgl (see the module docstring).

    Headless (``opts.headless``) the frames go to ``opts.out`` -- a directory
    (``frame_0001.png``, ... ``frame_9999.png``, ``frame_10000.png`` ...; the
    ``frame_NNNN.png`` files already there are deleted first, other files are left
    alone) or an ``.gif``/``.mp4`` file -- and the run ends after ``opts.frames``
    frames (default: 1, or the last ``--events`` frame), at glutLeaveMainLoop /
    SystemExit, or when the program has nothing left to do.  Raises
    :class:`ProgramError` (the program failed, exited with a non-zero status,
    presented no frame into an animation, ran past ``opts.timeout`` seconds, or the
    animation could not be written) or :class:`UnimplementedCall`.
    """
    from softgl.glut import session as glut_session

    err = stderr if stderr is not None else sys.stderr
    program = Path(opts.program)
    frames = opts.frames or max([1, *opts.events])
    clock = VirtualClock(opts.start, opts.fps)
    session = Session(clock, opts.events, opts.lenient, err)
    animation: Optional[Path] = None
    sink: Optional[glut_session.FrameSink] = None
    if opts.headless:
        out = Path(opts.out) if opts.out is not None else Path("frames")
        if out.suffix.lower() in ANIMATION_SUFFIXES:
            animation = out
            try:
                sink = glut_session.AnimationSink(out, opts.fps)  # frames streamed, the file replaced when done
            except OSError as exc:
                raise ProgramError(str(exc)) from None
        else:
            out.mkdir(parents=True, exist_ok=True)
            for stale in out.iterdir():
                if FRAME_NAME.fullmatch(stale.name):
                    stale.unlink()
            sink = glut_session.DirectorySink(out)
        glut = glut_session.Session(frame_limit=frames, frame_ms=clock.frame_ms, clock="virtual", sink=sink,
                                    headless=True, count_every_frame=True)  # swaps outside glutMainLoop count
    else:  # a window: no frame limit, nothing written, the wall clock
        glut = glut_session.Session(frame_limit=None, headless=False)
    glut.on_present.append(lambda frame: session.presented())
    failure: Optional[ProgramError] = None
    presented = 0
    made_window = False
    written: list[Path] = []
    try:
        glut_session.reset()
        glut_session.install(glut)
        with contextlib.ExitStack() as stack:
            stack.enter_context(_program_argv(program, opts.args))
            stack.enter_context(shim.installed(shim.build_modules(session)))
            stack.enter_context(toolkits.installed(session, opts.headless))  # pygame, glfw, pyglet, Qt
            if opts.headless:
                stack.enter_context(patched_time(clock))
            try:
                with _time_limit(opts.timeout):
                    runpy.run_path(str(program), run_name="__main__")
            except SystemExit as exc:
                if exc.code not in (None, 0):
                    if isinstance(exc.code, int):
                        failure = ProgramError(f"{program.name} exited with status {exc.code}", status=exc.code)
                    else:
                        failure = ProgramError(str(exc.code))
            except RunTimeout:
                failure = ProgramError(f"{program.name} ran longer than --timeout {opts.timeout:g} s "
                                       f"({clock.frames} frame(s) presented)", status=TIMEOUT_STATUS)
            except Exception as exc:  # the program's (or an unimplemented call's) failure
                failure = _program_error(exc)
            presented = clock.frames
            made_window = glut.windows_created > 0
            written = glut.frames  # the frames written, in order: no glob of the names
    finally:
        glut_session.reset()
    try:
        undelivered = sorted(k for k in session.pending if k <= frames)
        if undelivered and failure is None:
            err.write(f"softgl run: warning: events for frame(s) {', '.join(map(str, undelivered))} were not "
                      f"delivered: the program presented {presented} frame(s) and then had nothing left to do\n")
        if failure is not None:
            raise failure
        no_frame = f"{program.name} presented no frame: {_why_no_frame(made_window, session)}" if not presented else None
        if isinstance(sink, glut_session.AnimationSink):
            if not sink.count:
                raise ProgramError(f"{no_frame or program.name + ' presented no frame'}; nothing to write to {animation}")
            try:
                sink.close()
            except OSError as exc:  # OutputError's one line, or the encoder's own failed write
                raise ProgramError(str(exc) if isinstance(exc, OutputError) else
                                   f"cannot write {animation}: {exc.strerror or exc}") from None
            sink = None
        return RunResult(written, animation, presented, list(session.skipped_names), undelivered, no_frame)
    finally:
        if isinstance(sink, glut_session.AnimationSink):
            sink.abort()  # the run failed: no animation, an earlier file at the target kept


def _why_no_frame(made_window: bool, session: Session) -> str:
    if not made_window:
        return "it created no GLUT window (glutCreateWindow)"
    if not session.entered_loop:
        return "it never called glutMainLoop, glutSwapBuffers, or glFlush/glFinish in a single-buffered window"
    return ("its callbacks never called glutSwapBuffers (double-buffered window) or glFlush/glFinish "
            "(single-buffered)")
