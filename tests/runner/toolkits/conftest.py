"""Helpers of the toolkit comparisons: each toolkit's program run by ``softgl run`` (in this
process, headless) and by its reference harness (the real toolkit on Mesa llvmpipe under a
private Xvfb, a subprocess), frame by frame with the GLUT programs' tolerance."""
from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np
import pytest
from PIL import Image

from conformance import compare
from softgl.runner import RunOptions, parse_events, run_program

from ..conftest import ReferenceRun, reference_command, reference_env
from ._frames import split_frames
from ..test_vs_freeglut import BAD_LEVEL, MAX_BAD_FRACTION, P999_LIMIT

HERE = Path(__file__).resolve().parent
PROGRAMS = HERE / "programs"


class ToolkitReferenceRun(ReferenceRun):
    """A reference harness run whose frames may differ in size (:mod:`._frames`)."""

    def result(self, timeout: float = 120.0) -> tuple[list[np.ndarray], str, str]:  # type: ignore[override]
        flat, stdout, renderer = super().result(timeout)
        if not isinstance(flat, list):
            with np.load(self.out) as data:
                self._result = (split_frames(flat, data["shapes"]), stdout, renderer)  # type: ignore[assignment]
        return self._result  # type: ignore[return-value]


@dataclass(frozen=True)
class Case:
    program: str
    frames: int
    events: str = ""
    fps: float = 30.0
    start: float = 0.0
    expect_frames: int = 0  # frames the program presents before it stops (0: ``frames``)
    max_differing: int = 0  # pixels differing at all over every frame, as measured (0 for most)


def start_references(toolkit: str, cases: list[Case], display: str, tmp: Path,
                     extra_env: dict[str, str]) -> dict[str, ReferenceRun]:
    """Every case's reference run, started at once (they run in parallel)."""
    env = dict(reference_env(display), **extra_env)
    harness = HERE / f"_reference_{toolkit}.py"
    runs = {}
    for case in cases:
        out = tmp / f"{case.program}.npz"
        argv = reference_command(PROGRAMS / toolkit / f"{case.program}.py", out, case.frames, case.fps, case.start,
                                 case.events, harness=harness)
        runs[case.program] = ToolkitReferenceRun(argv, env, out)
    return runs


@contextlib.contextmanager
def killing(runs: dict[str, ReferenceRun]) -> Iterator[dict[str, ReferenceRun]]:
    try:
        yield runs
    finally:
        for run in runs.values():
            run.kill()


def softgl_frames(toolkit: str, case: Case, out: Path) -> tuple[list[np.ndarray], str]:
    """The frames and stdout of ``softgl run`` (headless) on the case's program."""
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        result = run_program(RunOptions(PROGRAMS / toolkit / f"{case.program}.py", frames=case.frames, out=out,
                                        fps=case.fps, start=case.start,
                                        events=parse_events(case.events) if case.events else {}))
    images = []
    for path in result.frames:
        with Image.open(path) as im:
            images.append(np.asarray(im.convert("RGB")))
    return images, stdout.getvalue()


def softgl_frames_cli(toolkit: str, case: Case, out: Path) -> tuple[list[np.ndarray], str]:
    """As :func:`softgl_frames`, through ``softgl run`` in its own process without a display (a
    toolkit whose application object outlives a run, as Qt's does, gets a process per run as
    on the command line); the CLI's closing "wrote ..." line is not the program's."""
    env = env_without_display()
    argv = cli_argv("--frames", str(case.frames), "--fps", repr(case.fps), "--start", repr(case.start),
                    "--out", str(out))
    if case.events:
        argv += ["--events", case.events]
    proc = subprocess.run([*argv, str(PROGRAMS / toolkit / f"{case.program}.py")], env=env, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines(keepends=True)
    assert lines and lines[-1].startswith("wrote "), proc.stdout
    images = []
    for path in sorted(out.glob("frame_*.png")):
        with Image.open(path) as im:
            images.append(np.asarray(im.convert("RGB")))
    return images, "".join(lines[:-1])


def assert_frames_match(toolkit: str, case: Case, reference: ReferenceRun, tmp_path: Path,
                        in_process: bool = True) -> int:
    """Same stdout, frame count and frames (within the GLUT comparison's tolerance) as the
    reference run; returns the total number of differing pixels."""
    real_frames, real_stdout, renderer = reference.result()
    assert "llvmpipe" in renderer or "softpipe" in renderer, renderer
    ours, our_stdout = (softgl_frames if in_process else softgl_frames_cli)(toolkit, case, tmp_path)
    assert our_stdout == real_stdout
    assert len(ours) == len(real_frames) == (case.expect_frames or case.frames)
    differing = 0
    for k, (mine, real) in enumerate(zip(ours, real_frames), start=1):
        assert len(np.unique(real.reshape(-1, 3), axis=0)) > 1, f"frame {k} of the reference is one flat colour"
        assert mine.shape == real.shape, f"frame {k}: {mine.shape} vs {real.shape}"
        differing += int((mine != real).any(axis=-1).sum())
        bad, p999, (r, c), diff = compare.image_stats(mine, real)
        if bad > MAX_BAD_FRACTION or p999 > P999_LIMIT:
            path = compare._write_failure(mine, real, diff, f"{toolkit}_{case.program}_frame{k}")
            pytest.fail(f"{case.program} frame {k}: {bad * 100:.3f}% of pixels off by > {BAD_LEVEL}/255, "
                        f"99.9th percentile {p999:.2f}/255; worst pixel row {r} col {c}: ours "
                        f"{tuple(mine[r, c])} vs reference {tuple(real[r, c])}; images in {path.parent}")
    return differing


# --------------------------------------------------------------------------- shared by the test modules

CLI = "import sys, softgl.commands.run; from softgl.cli import main; sys.exit(main())"
"""``softgl run`` as a child process runs it: ``[sys.executable, "-c", CLI, "run", ...]``."""


def cli_argv(*args: str) -> list[str]:
    return [sys.executable, "-c", CLI, "run", *args]


def run_cli(args: list[str], cwd: Path, env: dict[str, str], stdin: str = "") -> subprocess.CompletedProcess:
    """``softgl run ARGS`` in a child process, its output captured."""
    return subprocess.run(cli_argv(*args), cwd=cwd, env=env, capture_output=True, text=True, timeout=300,
                          input=stdin)


def env_without_display(*also: str) -> dict[str, str]:
    """This process's environment with no display (and none of softgl's variables, nor ``also``)."""
    drop = {"DISPLAY", "WAYLAND_DISPLAY", *also}
    return {k: v for k, v in os.environ.items() if k not in drop and not k.startswith("SOFTGL_")}


def write_program(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "prog.py"
    path.write_text(body)
    return path


def window_screenshot(display: str, window: str) -> np.ndarray:
    """The on-screen pixels of X window ``window`` (xdotool's geometry, PIL's X grab)."""
    found = subprocess.run(["xdotool", "getwindowgeometry", "--shell", window],
                           env=dict(os.environ, DISPLAY=display), capture_output=True, text=True, timeout=30)
    geometry = dict(line.split("=", 1) for line in found.stdout.split() if "=" in line)
    x, y, w, h = (int(geometry[k]) for k in ("X", "Y", "WIDTH", "HEIGHT"))
    from PIL import ImageGrab

    return np.asarray(ImageGrab.grab(bbox=(x, y, x + w, y + h), xdisplay=display).convert("RGB"))
