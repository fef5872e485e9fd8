"""The ``softgl`` command line (``softgl ...`` or ``python -m softgl ...``).

Subcommands are registered with :func:`command`; each gets an argparse
sub-parser and a handler ``handler(args, parser) -> int`` (the exit status).
Adding one (``gallery``, ``animate``, ``view``, ``run``, ...) is::

    @command("gallery", help="render every shape")
    def _gallery_args(p: argparse.ArgumentParser) -> Handler:
        p.add_argument(...)
        return _run_gallery

Bad input is reported argparse-style -- ``softgl tutorial: error: ...`` on one
line, exit status 2 -- and a failure while rendering as one line with exit
status 1 (set ``SOFTGL_DEBUG=1`` for the traceback).
"""
from __future__ import annotations

import argparse
import os
import runpy
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Callable, Optional, Sequence

Handler = Callable[[argparse.Namespace, argparse.ArgumentParser], int]
"""A subcommand's action: returns the process exit status."""

_COMMANDS: dict[str, tuple[str, Callable[[argparse.ArgumentParser], Handler]]] = {}

TUTORIAL_STEPS = 7
"""Steps of the lecture's tutorial (examples/tutorial/step{N}_*.py)."""


def command(name: str, help: str) -> Callable[[Callable[[argparse.ArgumentParser], Handler]], Callable[[argparse.ArgumentParser], Handler]]:
    """Register a subcommand: the decorated function adds its arguments to the
    sub-parser it is given and returns the handler."""

    def register(setup: Callable[[argparse.ArgumentParser], Handler]) -> Callable[[argparse.ArgumentParser], Handler]:
        _COMMANDS[name] = (help, setup)
        return setup

    return register


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with every registered subcommand."""
    parser = argparse.ArgumentParser(
        prog="softgl",
        description="softgl: the OpenGL fixed-function lighting pipeline in Python (headless).",
    )
    from . import __version__
    parser.add_argument("--version", action="version", version=f"softgl {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, (help_text, setup) in _COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.set_defaults(_handler=setup(p), _parser=p)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the command line; returns the exit status (argparse exits with 2 on bad input)."""
    parser = build_parser()
    args = parser.parse_args(list(argv) if argv is not None else None)
    try:
        return int(args._handler(args, args._parser))
    except KeyboardInterrupt:
        print(f"{args._parser.prog}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # one line, not a traceback, unless asked for
        if os.environ.get("SOFTGL_DEBUG"):
            raise
        print(f"{args._parser.prog}: error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1


# --------------------------------------------------------------------------- tutorial


def tutorial_dir() -> Path:
    """Where the tutorial programs live: ``$SOFTGL_EXAMPLES/tutorial`` or the package's
    ``softgl/tutorial`` (examples/tutorial in a checkout links there)."""
    root = os.environ.get("SOFTGL_EXAMPLES")
    if root:
        return Path(root) / "tutorial"
    return Path(__file__).resolve().parent / "tutorial"


def tutorial_program(step: int) -> Path:
    """The program of tutorial step ``step`` (1..TUTORIAL_STEPS)."""
    matches = sorted(tutorial_dir().glob(f"step{step}_*.py"))
    if not matches:
        raise FileNotFoundError(f"no program for tutorial step {step} in {tutorial_dir()}")
    return matches[0]


def run_headless(program: Path, frames: int = 1) -> list[Path]:
    """Run a GLUT program file headless as ``__main__`` until ``frames`` frames are
    presented; returns the frame PNGs written (in a fresh temporary directory that
    the caller owns)."""
    from softgl.glut import session

    out_dir = Path(tempfile.mkdtemp(prefix="softgl-frames-"))
    # headless on a desktop too: the program renders to files instead of opening a window
    run = session.Session(frame_limit=frames, clock="virtual", sink=session.DirectorySink(out_dir), headless=True)
    session.reset()
    session.install(run)
    saved_argv = sys.argv
    sys.argv = [str(program)]
    try:
        try:
            runpy.run_path(str(program), run_name="__main__")
        except SystemExit as exc:
            if exc.code not in (None, 0):
                raise RuntimeError(f"{program.name} exited with status {exc.code}") from None
        return run.frames  # the frames written, in order
    finally:
        sys.argv = saved_argv
        session.reset()


def _save_as(frame: Path, out: Path) -> None:
    from PIL import Image

    from .output.images import save_image

    with Image.open(frame) as img:
        save_image(img.convert("RGB"), out)


@command("tutorial", help="render a step of the lecture's lighting tutorial (640x480) to an image")
def _tutorial_args(p: argparse.ArgumentParser) -> Handler:
    p.add_argument(
        "--step", type=int, choices=range(1, TUTORIAL_STEPS + 1), default=TUTORIAL_STEPS, metavar="N",
        help=f"tutorial step 1..{TUTORIAL_STEPS} (default: {TUTORIAL_STEPS}, the final one)",
    )
    p.add_argument("--out", default="teapot.png", metavar="FILE", help="image file to write (default: teapot.png)")
    return _run_tutorial


def _run_tutorial(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    out = Path(args.out)
    if out.is_dir():
        parser.error(f"argument --out: {str(out)!r} is a directory")
    if not out.parent.is_dir():
        parser.error(f"argument --out: directory {str(out.parent)!r} does not exist")
    if out.suffix.lower() not in (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".ppm", ".gif", ".webp"):
        parser.error(f"argument --out: cannot tell the image format of {str(out)!r} (use e.g. .png)")
    try:
        program = tutorial_program(args.step)
    except FileNotFoundError as exc:
        parser.error(str(exc))
    frames = run_headless(program, frames=1)
    if not frames:
        raise RuntimeError(f"{program.name} presented no frame")
    try:
        _save_as(frames[0], out)
    finally:
        shutil.rmtree(frames[0].parent, ignore_errors=True)
    print(f"wrote {out} (tutorial step {args.step})")
    return 0


# --------------------------------------------------------------------------- view


def _window_size(text: str) -> tuple[int, int]:
    """argparse type for ``WxH`` (each 16..4096 pixels)."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT, e.g. 640x480") from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise argparse.ArgumentTypeError(f"{text!r}: width and height must be 16..4096 pixels")
    return w, h


@command("view", help="show a scene in an interactive window (keys: f/g/p shading, h/r specular, "
                      "1-8 lights, +/- shininess, q quit; drag to turn, right-drag to move the light)")
def _view_args(p: argparse.ArgumentParser) -> Handler:
    from softgl.viewer import DEFAULT_SCENE, scene_names

    names = scene_names()
    p.add_argument("scene", nargs="?", default=DEFAULT_SCENE, choices=names, metavar="SCENE",
                   help=f"one of {', '.join(names)} (default: {DEFAULT_SCENE}, the tutorial's final step)")
    p.add_argument("--size", type=_window_size, default=(640, 480), metavar="WxH",
                   help="window size in pixels (default: 640x480)")
    p.add_argument("--material", default="gold", metavar="NAME",
                   help="Red Book material of the 'materials' scene (default: gold)")
    p.add_argument("--spin", action="store_true", help="turn the object continuously")
    p.add_argument("--print-status", action="store_true", help="print the status line after every frame")
    return _run_view


def _run_view(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    from softgl import viewer

    try:
        viewer.get_scene(args.scene, args.material)
    except KeyError as exc:
        parser.error(str(exc.args[0]))
    from softgl.glut import session

    width, height = args.size
    # SOFTGL_HEADLESS=1 (read here, by the command line): no window, so no viewer
    headless = os.environ.get("SOFTGL_HEADLESS", "") not in ("", "0")
    try:
        viewer.run(args.scene, width, height, material=args.material, spin=args.spin,
                   print_status=args.print_status, session=session.Session(frame_limit=None, headless=headless))
    except viewer.NoDisplayError as exc:
        print(f"{parser.prog}: error: {exc}", file=sys.stderr)
        return 1
    return 0


# The subcommands defined in their own modules (they import `command` from here).
import softgl.commands  # noqa: E402,F401

if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
