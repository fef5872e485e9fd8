"""The GLUT main loop: freeglut's event order; frames go to the session
(:mod:`softgl.glut.session`: frame limit, clock, input queue, frame sink)."""
from __future__ import annotations

import heapq
import os
import time
from typing import Any, Callable

from . import session as _session
from .constants import *  # noqa: F401,F403
from .session import FrameLimit
from .state import GLUTError, _Window, _fatal, _gl, _make_current, _require_init, _state, _warn

_MAX_ITERATIONS_WITHOUT_FRAME = 100_000


def _present(win: _Window) -> None:
    """Present the window's current image as the session's next frame: inside the main
    loop, and anywhere when the session counts every frame (``softgl run``)."""
    s = _state
    session = _session.current()
    if not (s.in_loop or session.count_every_frame):
        return
    if win.native is not None:
        # windowed: show the frame; no files are written and no frame limit applies
        image = win.ctx.image()
        win.native.show(image)
        s.presented_this_iteration = True
        session.present(image, on_screen=True)
        return
    s.presented_this_iteration = True
    session.present(win.ctx.image)  # FrameLimit past the limit
    if session.limit_reached:
        s.leave = True


def _on_context_flush(wid: int, *_: Any) -> None:
    """A window context's present_hook (softgl.GL's glFlush/glFinish call it): they present
    a single-buffered window."""
    win = _state.windows.get(wid)
    if win is not None and not win.double_buffered:
        _present(win)


def _call_window(win: _Window, kind: str, *args: Any) -> bool:
    func = win.callbacks.get(kind)
    if func is None:
        return False
    _make_current(win)
    func(*args)
    return True


def _display(win: _Window) -> None:
    win.redisplay = False
    func = win.callbacks.get("Display")
    if func is None:
        # freeglut refuses to show a window without a display callback
        _fatal(f"ERROR:  No display callback registered for window {win.id}")
    _make_current(win)
    func()


def _iterate() -> bool:
    """One freeglut main-loop iteration. Returns whether anything happened."""
    s = _state
    s.presented_this_iteration = False
    worked = False
    # input events, until none is left: an event queued while one is being handled (a callback
    # that presents a frame, after which the next frame's scripted events are queued) is handled
    # in this pass too, as freeglut's fgPlatformProcessSingleEvent reads X events while XPending
    while s.events:
        wid, kind, args, modifiers = s.events.pop(0)
        win = s.windows.get(wid)
        if win is not None:
            if kind == "_resize":
                _resize(win, *args)
            elif kind == "_close":
                _close(win)
            else:
                # glutGetModifiers answers only inside an input callback (freeglut)
                s.modifiers = modifiers
                try:
                    worked = _call_window(win, kind, *args) or worked
                finally:
                    s.modifiers = None
            worked = True
        if s.leave:
            return True
    # window work: reshape, then visibility / window status (fg_main.c fgProcessWork order)
    for win in list(s.windows.values()):
        if win.id not in s.windows:
            continue
        if win.needs_reshape:
            win.needs_reshape = False
            worked = True
            if not _call_window(win, "Reshape", win.width, win.height):
                _make_current(win)
                _gl().glViewport(0, 0, win.width, win.height)  # freeglut's default reshape
        if win.needs_visibility:
            win.needs_visibility = False
            worked = _call_window(win, "WindowStatus", GLUT_FULLY_RETAINED) or worked
            worked = _call_window(win, "Visibility", GLUT_VISIBLE) or worked
        if s.leave:
            return True
    # due timers, those already registered when this pass began (a 0 ms timer
    # re-registering itself then fires on the next pass, not forever in this one)
    now = s.clock.now()
    due: list[tuple[float, int, Callable[[int], Any], int]] = []
    while s.timers and s.timers[0][0] <= now:
        due.append(heapq.heappop(s.timers))
    for i, (_, _, func, value) in enumerate(due):
        worked = True
        func(value)
        if s.leave:
            for rest in due[i + 1:]:
                heapq.heappush(s.timers, rest)
            return True
    # posted redisplays
    for win in list(s.windows.values()):
        if win.id in s.windows and win.redisplay:
            worked = True
            _display(win)
            if s.leave:
                return True
    # idle
    if s.idle is not None:
        worked = True
        s.idle()
        if not s.presented_this_iteration:
            s.clock.advance(1.0)
    return worked


def _resize(win: _Window, width: int, height: int) -> None:
    """The window was resized on screen: new framebuffer, then reshape and display."""
    if (width, height) != (win.width, win.height):
        win.ctx.resize(width, height)
        win.width, win.height = width, height
        win.needs_reshape = True
        win.redisplay = True


def _close(win: _Window) -> None:
    """The window manager asked to close the window (freeglut's WM_DELETE_WINDOW handling)."""
    _call_window(win, "Close")  # glutWMCloseFunc is the same callback in freeglut
    _call_window(win, "WMClose")
    from .windows import glutDestroyWindow

    action = _state.options.get(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_EXIT)
    if action == GLUT_ACTION_CONTINUE_EXECUTION:
        glutDestroyWindow(win.id)
    else:  # GLUT_ACTION_EXIT (freeglut exit()s: softgl returns) or GLUT_ACTION_GLUTMAINLOOP_RETURNS
        _state.leave = True


def _pending() -> bool:
    s = _state
    return bool(s.idle is not None or s.events or any(w.redisplay or w.needs_reshape for w in s.windows.values()))


def glutMainLoopEvent() -> None:
    """Run one main-loop iteration without waiting (freeglut's glutMainLoopEvent).

    Headless, frames presented by successive calls are numbered on; once SOFTGL_FRAMES
    have been presented this raises SystemExit(0), since a program running its own
    ``while True: glutMainLoopEvent()`` loop would otherwise never end.  On screen it
    processes the window system's pending events and runs one iteration."""
    _require_init("glutMainLoopEvent")
    _run(single=True)


def glutCheckLoop() -> None:
    """Apple GLUT's glutCheckLoop (PyOpenGL's OpenGL.GLUT.osx): one main-loop iteration
    without waiting, as :func:`glutMainLoopEvent`."""
    _require_init("glutCheckLoop")
    _run(single=True)


def glutLeaveMainLoop() -> None:
    """Make glutMainLoop return once the running callback returns."""
    _state.leave = True


def glutMainLoop() -> None:
    """Run the main loop (see softgl.GLUT's docstring): on screen when a display is
    available, until glutLeaveMainLoop/SystemExit/a window close; headless otherwise,
    until SOFTGL_FRAMES frames have been presented, glutLeaveMainLoop/SystemExit, or
    nothing is pending.  A callback that goes on presenting frames after the last one
    without returning (a display callback that never returns) is stopped there by
    :class:`FrameLimit`, a SystemExit(0) that leaves glutMainLoop too."""
    _require_init("glutMainLoop")
    if not _state.windows:
        _fatal("ERROR:  glutMainLoop called with no windows created.")
    _run(single=False)


def _run(single: bool) -> None:
    s = _state
    if s.in_loop:
        raise GLUTError("softgl: glutMainLoop/glutMainLoopEvent called from inside a GLUT callback")
    session = _session.current()
    timeout_s = session.timeout_s
    if not (session.count_every_frame or (single and s.event_session)):
        # a glutMainLoop run, or the first of a series of glutMainLoopEvent calls, starts counting frames
        session.restart()
    s.event_session = single
    s.leave = False
    s.in_loop = True
    if _open_windows():
        try:
            _run_windowed(single)
        finally:
            s.in_loop = False
            s.leave = False
            if not single:
                _close_windows()
        return
    wall_start = time.monotonic()
    idle_iterations = 0
    try:
        while not s.leave:
            if not s.windows:
                break  # freeglut leaves the loop when the last window is gone
            frames_before = session.frames_presented
            _iterate()
            if single or s.leave:
                break
            idle_iterations = 0 if session.frames_presented != frames_before else idle_iterations + 1
            if idle_iterations >= _MAX_ITERATIONS_WITHOUT_FRAME:
                _warn(f"softgl: {idle_iterations} main-loop iterations presented no frame; leaving glutMainLoop")
                break
            if time.monotonic() - wall_start > timeout_s:
                _warn(f"softgl: glutMainLoop ran longer than its timeout ({timeout_s:g} s); leaving it")
                break
            if not _pending():
                if not s.timers:
                    break  # nothing can ever happen again
                next_due = s.timers[0][0]
                if s.clock.mode == "real":
                    wait_ms = next_due - s.clock.now()
                    if wait_ms > 0:
                        remaining = timeout_s - (time.monotonic() - wall_start)
                        if wait_ms / 1000.0 > remaining:
                            _warn(f"softgl: next timer is due after the timeout ({timeout_s:g} s); leaving glutMainLoop")
                            break
                        time.sleep(wait_ms / 1000.0)
                else:
                    s.clock.advance_to(next_due)
    except FrameLimit:
        raise
    except SystemExit as exc:
        if exc.code not in (None, 0):
            raise  # sys.exit(3) in a callback: the process's status is 3, as freeglut's exit(3)
        # sys.exit() / sys.exit(0) ends the headless run cleanly: glutMainLoop returns
    finally:
        s.in_loop = False
        s.leave = False
    if single and session.limit_reached:
        # a program driving its own loop with glutMainLoopEvent cannot be left any other way
        raise FrameLimit()


def _attach_display() -> None:
    """At glutInit: with a display (and a session that is not headless) windows go on
    screen, as freeglut opens its X windows at glutCreateWindow; the GLUT clock is then
    the wall clock unless the session names one."""
    s = _state
    session = _session.current()
    if session.headless or not os.environ.get("DISPLAY"):
        return  # decided before importing tkinter: headless runs never load it
    from . import window

    if not window.display_available():
        return
    s.backend = window.TkBackend.get()
    if session.clock_mode is None:
        session.clock.mode = "real"  # a window shows wall-clock time: timers really wait


def _open_windows() -> bool:
    """Whether the loop runs on screen; puts any window not yet shown on screen."""
    s = _state
    if s.backend is None:
        return False
    for win in s.windows.values():
        if win.native is None:
            win.native = s.backend.open_window(win)
    return True


def _close_windows() -> None:
    """glutMainLoop is over: take the windows off the screen (freeglut's fgDeinitialize)."""
    s = _state
    for win in s.windows.values():
        if win.native is not None:
            win.native.destroy()
            win.native = None
    if s.backend is not None:
        s.backend.pump()
    s.backend = None


def _run_windowed(single: bool) -> None:
    """The main loop on screen: pump Tk's X events (they queue GLUT events), then one
    freeglut iteration; sleep briefly when nothing is pending.  Runs until
    glutLeaveMainLoop, SystemExit from a callback, a window close, or the last
    window is destroyed -- no frame limit, nothing written to the session's sink."""
    s = _state
    try:
        while not s.leave and s.windows:
            s.backend.pump()
            _iterate()
            if single or s.leave:
                break
            if not _pending():
                wait_s = 0.005
                if s.timers:
                    wait_s = min(wait_s, max(0.0, (s.timers[0][0] - s.clock.now()) / 1000.0))
                time.sleep(wait_s)
    except SystemExit as exc:
        if exc.code not in (None, 0):
            raise  # as headless: a non-zero status is the program's
