"""Fixtures of the ``softgl run`` tests: a private Xvfb (``-displayfd``) for the reference
runs on real freeglut + Mesa, and the reference harness launcher."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Iterator, Sequence

import numpy as np
import pytest

from xserver import freeglut_display

HERE = Path(__file__).resolve().parent
PROGRAMS = HERE / "programs"
REFERENCE = HERE / "_reference.py"
FREEGLUT_LOOP = HERE / "_freeglut_loop.py"
ROOT = HERE.parents[1]


@pytest.fixture(scope="session")
def xvfb_display() -> Iterator[str]:
    """DISPLAY of a private Xvfb for the session (fails under CI, skips otherwise, when
    Xvfb or freeglut is missing)."""
    with freeglut_display() as display:
        yield display


def reference_command(program: Path, out: Path, frames: int, fps: float, start: float, events: str,
                      harness: Path = REFERENCE) -> list[str]:
    """argv of one reference-harness run (``harness``: _reference.py, softgl's loop order replayed
    on freeglut's windows, or _freeglut_loop.py, freeglut's own main loop)."""
    argv = [sys.executable, str(harness), str(program), str(out), "--frames", str(frames), "--fps", repr(fps),
            "--start", repr(start)]
    if events:
        argv += ["--events", events]
    return argv


def reference_env(display: str) -> dict[str, str]:
    """The harness's environment: real GLX on ``display``, softgl importable from src/."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("SOFTGL_")}
    env.update(DISPLAY=display, PYOPENGL_PLATFORM="glx")
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT / "src"), env.get("PYTHONPATH")]))
    return env


class ReferenceRun:
    """A reference run in flight (started at once so that several run in parallel)."""

    def __init__(self, argv: Sequence[str], env: dict[str, str], out: Path) -> None:
        self.out = out
        self.proc = subprocess.Popen(list(argv), env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self._result: tuple[np.ndarray, str, str] | None = None

    def result(self, timeout: float = 120.0) -> tuple[np.ndarray, str, str]:
        """(frames (n, H, W, 3) uint8 top row first, program stdout, GL_RENDERER)."""
        if self._result is None:
            try:
                stdout, stderr = self.proc.communicate(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.communicate()
                pytest.fail("reference run on freeglut timed out")
            if self.proc.returncode != 0:
                pytest.fail(f"reference run on freeglut failed (status {self.proc.returncode}):\n{stderr[-3000:]}")
            with np.load(self.out) as data:
                self._result = (data["frames"], stdout, str(data["renderer"]))
        return self._result

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.communicate()
