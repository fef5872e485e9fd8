"""``softgl animate [SCENE] --out FILE.gif|FILE.mp4 [--frames N] [--fps F] [--size WxH] [--jobs N]``:
render an animation scene (softgl.gallery.animations) headless into a GIF or MP4."""
from __future__ import annotations

import argparse
import math
import re
from pathlib import Path

from softgl.cli import Handler, command

DEFAULT_FRAMES = 60
DEFAULT_FPS = 30.0
DEFAULT_SIZE = (320, 240)
MAX_SIDE = 4096
MAX_FRAMES = 100_000


def parse_size(text: str) -> tuple[int, int]:
    """``"320x240"`` -> (320, 240); argparse type (1..MAX_SIDE per side)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise argparse.ArgumentTypeError(f"invalid size {text!r} (expected WxH, e.g. 320x240)")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= MAX_SIDE and 1 <= h <= MAX_SIDE):
        raise argparse.ArgumentTypeError(f"size {w}x{h} out of range (each side 1..{MAX_SIDE})")
    return w, h


def _positive_int(name: str, limit: int):
    def parse(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"invalid {name} {text!r} (a positive integer)") from None
        if not 1 <= n <= limit:
            raise argparse.ArgumentTypeError(f"{name} {n} out of range 1..{limit}")
        return n

    return parse


def _fps(text: str) -> float:
    try:
        f = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid fps {text!r} (a positive number)") from None
    if not (math.isfinite(f) and 0.1 <= f <= 240.0):
        raise argparse.ArgumentTypeError(f"fps {text} out of range 0.1..240")
    return f


@command("animate", help="render an animation (default: the tutorial's light turning around the teapot) to a GIF or MP4")
def _animate_args(p: argparse.ArgumentParser) -> Handler:
    from softgl.gallery.animations import DEFAULT_SCENE, SCENES

    p.add_argument("scene", nargs="?", default=DEFAULT_SCENE, choices=list(SCENES), metavar="SCENE",
                   help="; ".join(f"{s.name}: {s.help}" for s in SCENES.values()) + f" (default: {DEFAULT_SCENE})")
    p.add_argument("--out", required=True, metavar="FILE", help="animation file to write: FILE.gif or FILE.mp4")
    p.add_argument("--frames", type=_positive_int("frame count", MAX_FRAMES), default=DEFAULT_FRAMES, metavar="N",
                   help=f"number of frames, one full cycle (default {DEFAULT_FRAMES})")
    p.add_argument("--fps", type=_fps, default=DEFAULT_FPS, metavar="F",
                   help=f"frames per second (default {DEFAULT_FPS:g})")
    p.add_argument("--size", type=parse_size, default=DEFAULT_SIZE, metavar="WxH",
                   help=f"frame size in pixels (default {DEFAULT_SIZE[0]}x{DEFAULT_SIZE[1]})")
    p.add_argument("--jobs", type=_positive_int("job count", 256), default=1, metavar="N",
                   help="render frames in N processes (default 1; frames are identical whatever N)")
    return _run_animate


def _run_animate(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    import os
    import sys

    from softgl.gallery.animations import SCENES
    from softgl.output.animation import FORMATS, MissingExtraError, ProgressBar, counted, iter_frames, write_animation

    out = Path(args.out)
    if out.suffix.lower() not in FORMATS:
        parser.error(f"argument --out: cannot tell the animation format of {str(out)!r} (use .gif or .mp4)")
    if out.is_dir():
        parser.error(f"argument --out: {str(out)!r} is a directory")
    if not out.parent.is_dir():
        parser.error(f"argument --out: directory {str(out.parent)!r} does not exist")
    width, height = args.size
    scene = SCENES[args.scene]
    jobs = args.jobs
    cores = os.cpu_count() or 1
    if jobs > cores:
        # Each worker holds its own numba and LLVM (about 150 MB); more workers than cores
        # only multiply that.
        print(f"softgl animate: --jobs {jobs} is more than this machine's {cores} cores; using {cores}",
              file=sys.stderr)
        jobs = cores
    bar = ProgressBar(args.frames, label=f"{scene.name}: frames")
    frames = counted(iter_frames(scene.draw, args.frames, width, height, jobs=jobs), bar)
    try:
        write_animation(frames, out, args.fps)
    except MissingExtraError as exc:
        parser.error(f"argument --out: {exc}")
    finally:
        frames.close()  # the progress line ends now, before an interruption's message
    print(f"wrote {out} ({args.frames} frames, {width}x{height}, {args.fps:g} fps, scene {scene.name})")
    return 0
