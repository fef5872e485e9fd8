"""``softgl run PROGRAM.py [ARGS...]``: run an unchanged PyOpenGL program on softgl.

``import OpenGL`` and its ``GL``/``GLU``/``GLUT``/``error``/``constants``/``arrays``/
``_bytes`` modules resolve to softgl for the run (:mod:`softgl.runner`).  With a display
and none of the file-output options the program gets a real window; otherwise (or
with ``--headless``) its presented frames are written to ``--out`` under a virtual
clock (``--fps``, ``--start``) with scripted input (``--events``).
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

from softgl.cli import Handler, command
from softgl.runner import EventSpecError, ProgramError, RunOptions, parse_events, run_program
from softgl.runner.run import ANIMATION_SUFFIXES, IMAGE_SUFFIXES, TIMEOUT_STATUS, display_available

MAX_FRAMES = 100_000
DEFAULT_FPS = 30.0


def _frames(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid frame count {text!r} (a positive integer)") from None
    if not 1 <= n <= MAX_FRAMES:
        raise argparse.ArgumentTypeError(f"frame count {n} out of range 1..{MAX_FRAMES}")
    return n


def _fps(text: str) -> float:
    try:
        f = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid fps {text!r} (a positive number)") from None
    if not (math.isfinite(f) and 0.1 <= f <= 1000.0):
        raise argparse.ArgumentTypeError(f"fps {text} out of range 0.1..1000")
    return f


def _start(text: str) -> float:
    try:
        t = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid start time {text!r} (seconds, e.g. 0 or 1700000000)") from None
    if not math.isfinite(t) or t < 0:
        raise argparse.ArgumentTypeError(f"start time {text} must be a finite number >= 0")
    return t


def _timeout(text: str) -> float:
    try:
        t = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid timeout {text!r} (seconds, e.g. 30)") from None
    if not (math.isfinite(t) and t > 0):
        raise argparse.ArgumentTypeError(f"timeout {text} must be a finite number of seconds > 0")
    return t


def _events(text: str):
    try:
        return parse_events(text)
    except EventSpecError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


@command("run", help="run an unchanged PyOpenGL program (import OpenGL.GL, GLU, GLUT) on softgl")
def _run_args(p: argparse.ArgumentParser) -> Handler:
    # options go before PROGRAM.py: everything after it is the program's own argv
    p.add_argument("program", metavar="PROGRAM.py", help="the PyOpenGL program to run")
    p.add_argument("program_args", nargs=argparse.REMAINDER, metavar="ARGS",
                   help="arguments for the program (its sys.argv[1:])")
    p.add_argument("--headless", action="store_true",
                   help="write frames to --out instead of opening a window, even with a display")
    p.add_argument("--frames", type=_frames, default=None, metavar="N",
                   help="stop after N presented frames (default: 1, or the last --events frame)")
    p.add_argument("--out", default=None, metavar="DIR|FILE.gif|FILE.mp4",
                   help="where frames go: DIR/frame_0001.png ... (default: frames/; the frame_NNNN.png "
                        "files already in DIR are deleted first, other files are kept) or an animation file")
    p.add_argument("--fps", type=_fps, default=None, metavar="F",
                   help="virtual clock: each presented frame advances time by 1/F s (default: 30)")
    p.add_argument("--start", type=_start, default=None, metavar="T",
                   help="virtual clock: time.time() and friends start at T seconds (default: 0)")
    p.add_argument("--events", type=_events, default={}, metavar="SPEC",
                   help="input before numbered frames, e.g. 2:key:f,3:special:UP,"
                        "4:mouse:left:down:120:80,5:motion:130:90 (also keyup, specialup, passive)")
    p.add_argument("--timeout", type=_timeout, default=None, metavar="SECONDS",
                   help=f"stop a run that takes longer than SECONDS of wall-clock time (exit status "
                        f"{TIMEOUT_STATUS})")
    p.add_argument("--lenient", action="store_true",
                   help="skip calls softgl does not implement (one warning each) instead of stopping")
    return _run


def _run(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    program = Path(args.program)
    if not program.is_file():
        parser.error(f"argument PROGRAM.py: {str(program)!r} is not a file")
    out = Path(args.out) if args.out is not None else None
    if out is not None:
        if out.suffix.lower() in ANIMATION_SUFFIXES:
            if out.is_dir():
                parser.error(f"argument --out: {str(out)!r} is a directory")
            if not out.parent.is_dir():
                parser.error(f"argument --out: directory {str(out.parent)!r} does not exist")
            from softgl.output.animation import MissingExtraError, require_extras

            try:
                require_extras(out)
            except MissingExtraError as exc:
                parser.error(f"argument --out: {exc}")
        elif out.suffix.lower() in IMAGE_SUFFIXES:
            parser.error(f"argument --out: {str(out)!r} names an image file; give a directory (for "
                         f"DIR/frame_0001.png ...) or FILE.gif / FILE.mp4")
        elif out.exists() and not out.is_dir():
            parser.error(f"argument --out: {str(out)!r} is a file; give a directory or FILE.gif / FILE.mp4")
    explicit_file_options = (args.out is not None or args.frames is not None or bool(args.events)
                             or args.fps is not None or args.start is not None)
    # a window only when asked for nothing that needs files or the virtual clock
    headless = (args.headless or explicit_file_options or os.environ.get("SOFTGL_HEADLESS", "") not in ("", "0")
                or not display_available())
    opts = RunOptions(program=program, args=list(args.program_args), headless=headless, frames=args.frames,
                      out=out, fps=args.fps or DEFAULT_FPS, start=args.start or 0.0, events=args.events, lenient=args.lenient,
                      timeout=args.timeout)
    try:
        result = run_program(opts)
    except ProgramError as exc:
        for line in exc.context:
            print(line, file=sys.stderr)
        print(f"{parser.prog}: error: {exc.message}", file=sys.stderr)
        return exc.status if exc.status else 1
    if headless and result.no_frame is not None:
        print(f"{parser.prog}: error: {result.no_frame}", file=sys.stderr)
        return 1
    if result.animation is not None:
        print(f"wrote {result.animation} ({result.presented} frames at {opts.fps:g} fps)")
    elif headless and result.frames:
        print(f"wrote {len(result.frames)} frame(s) to {result.frames[0].parent}/")
    return 0
