"""GLUT windows get the framebuffer their display mode asks for, as on freeglut + Mesa (GLX
under Xvfb, through tests/runner/_reference.py): without GLUT_DEPTH no depth buffer (the
depth test always passes, GL 2.1 section 4.1.5), without GLUT_ALPHA no alpha, GLUT_DOUBLE
reported by GL_DOUBLEBUFFER."""
from __future__ import annotations

import contextlib
import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conformance import compare
from runner.conftest import ReferenceRun, reference_command, reference_env
from softgl.runner import RunOptions, run_program

PROGRAM = Path(__file__).resolve().parent / "programs" / "depth_modes.py"
MODES = ("", "nodepth", "nodepth alpha", "alpha", "stencil alpha")


@pytest.fixture(scope="module")
def freeglut_runs(xvfb_display: str, tmp_path_factory: pytest.TempPathFactory):
    tmp = tmp_path_factory.mktemp("depth_modes")
    runs = {}
    try:
        for modes in MODES:
            env = reference_env(xvfb_display) | {"DEPTH_MODES": modes}
            out = tmp / f"{modes.replace(' ', '_') or 'depth'}.npz"
            runs[modes] = ReferenceRun(reference_command(PROGRAM, out, 1, 30.0, 0.0, ""), env, out)
        yield runs
    finally:
        for run in runs.values():
            run.kill()


@pytest.mark.parametrize("modes", MODES)
def test_display_mode_matches_freeglut(modes: str, freeglut_runs, tmp_path: Path,
                                       monkeypatch: pytest.MonkeyPatch) -> None:
    frames, real_stdout, renderer = freeglut_runs[modes].result()
    assert "llvmpipe" in renderer, renderer
    monkeypatch.setenv("DEPTH_MODES", modes)
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        result = run_program(RunOptions(PROGRAM, frames=1, out=tmp_path, headless=True))
    assert stdout.getvalue() == real_stdout
    # what freeglut gives, worked out: alpha and depth only when asked for, double-buffered
    depth = "nodepth" not in modes
    alpha = 8 if "alpha" in modes else 0
    stencil = 8 if "stencil" in modes else 0
    lines = real_stdout.splitlines()
    assert lines[0] == f"bits [8, {alpha}, {stencil}, 1] depth {depth} alpha {alpha} stencil {stencil} depth {depth}"
    if stencil:
        assert lines[1] == "stencil b'\\xa5\\xa5'"   # the clear value masked to 8 bits
    with Image.open(result.frames[0]) as im:
        ours = np.asarray(im.convert("RGB"))
    compare.assert_images_match(ours, frames[0], f"depth_modes {modes}")
    # the far yellow line is hidden by the near red quad only with a depth buffer
    assert ((frames[0] == (255, 255, 0)).all(axis=2).sum() > 40) == (not depth)
