"""The ``softgl`` command line: ``softgl tutorial [--step N] [--out FILE]``."""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from conformance.softgl_side import require_softgl

import softgl
from softgl import cli

# A stand-in tutorial: step N clears a 640x480 window to red level 10*N (exercises the
# CLI plumbing and the headless GLUT loop without depending on the teapot).
_PROGRAM = textwrap.dedent(
    """
    import sys
    from softgl.GL import *
    from softgl.GLUT import *

    def display():
        glClearColor({level} / 255.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()

    def main():
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
        glutInitWindowSize(640, 480)
        glutCreateWindow(b"cli test")
        glutDisplayFunc(display)
        {extra}
        glutMainLoop()

    if __name__ == "__main__":
        main()
    """
)


@pytest.fixture
def fake_tutorial(tmp_path, monkeypatch):
    root = tmp_path / "examples"
    (root / "tutorial").mkdir(parents=True)
    for step in range(1, cli.TUTORIAL_STEPS + 1):
        extra = "raise RuntimeError('no light')" if step == 3 else ""
        (root / "tutorial" / f"step{step}_fake.py").write_text(_PROGRAM.format(level=10 * step, extra=extra))
    monkeypatch.setenv("SOFTGL_EXAMPLES", str(root))
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _read(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as img:
        return np.asarray(img.convert("RGB"))


def _bad(argv, capsys) -> str:
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return err.strip().splitlines()[-1]


# --------------------------------------------------------------------------- bad input


def test_bad_step_number(capsys):
    line = _bad(["tutorial", "--step", "9"], capsys)
    assert line == "softgl tutorial: error: argument --step: invalid choice: 9 (choose from 1, 2, 3, 4, 5, 6, 7)"


def test_step_not_a_number(capsys):
    assert _bad(["tutorial", "--step", "x"], capsys) == "softgl tutorial: error: argument --step: invalid int value: 'x'"


def test_out_in_missing_directory(capsys, tmp_path):
    missing = tmp_path / "nope" / "t.png"
    line = _bad(["tutorial", "--out", str(missing)], capsys)
    assert line == f"softgl tutorial: error: argument --out: directory {str(missing.parent)!r} does not exist"


def test_out_is_a_directory(capsys, tmp_path):
    assert "is a directory" in _bad(["tutorial", "--out", str(tmp_path)], capsys)


def test_out_unknown_format(capsys, tmp_path):
    assert "cannot tell the image format" in _bad(["tutorial", "--out", str(tmp_path / "t.xyz")], capsys)


def test_no_or_unknown_command(capsys):
    assert _bad([], capsys) == "softgl: error: the following arguments are required: COMMAND"
    assert _bad(["paint"], capsys).startswith("softgl: error: argument COMMAND: invalid choice: 'paint'")


def test_python_dash_m_reports_one_line(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "softgl", "tutorial", "--step", "0"],
        capture_output=True, text=True, timeout=60, cwd=tmp_path,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.strip().splitlines()[-1].startswith("softgl tutorial: error: argument --step: invalid choice: 0")


# --------------------------------------------------------------------------- rendering (stand-in programs)


def test_default_is_final_step_to_teapot_png(fake_tutorial, capsys):
    require_softgl()
    assert cli.main(["tutorial"]) == 0
    img = _read(fake_tutorial / "teapot.png")
    assert img.shape == (480, 640, 3)
    assert (img == (70, 0, 0)).all()  # step 7's red level
    assert "wrote teapot.png" in capsys.readouterr().out


def test_step_and_out(fake_tutorial):
    require_softgl()
    out = fake_tutorial / "s2.png"
    assert cli.main(["tutorial", "--step", "2", "--out", str(out)]) == 0
    assert (_read(out) == (20, 0, 0)).all()
    # no frames directory is left behind in the working directory
    assert not (fake_tutorial / "frames").exists()


def test_other_image_formats(fake_tutorial):
    require_softgl()
    out = fake_tutorial / "s5.bmp"
    assert cli.main(["tutorial", "--step", "5", "--out", str(out)]) == 0
    assert (_read(out) == (50, 0, 0)).all()


def test_program_failure_is_one_line(fake_tutorial, capsys, monkeypatch):
    require_softgl()
    monkeypatch.delenv("SOFTGL_DEBUG", raising=False)
    assert cli.main(["tutorial", "--step", "3"]) == 1
    err = capsys.readouterr().err
    assert err.strip() == "softgl tutorial: error: RuntimeError: no light"


def test_run_headless_returns_the_frames(fake_tutorial):
    require_softgl()
    frames = cli.run_headless(cli.tutorial_program(4), frames=1)
    assert [f.name for f in frames] == ["frame_0001.png"]
    assert (_read(frames[0]) == (40, 0, 0)).all()


# --------------------------------------------------------------------------- the real tutorial


def test_real_tutorial_step1_is_a_red_teapot(tmp_path):
    """softgl tutorial --step 1 on the checkout's program: red teapot on black (worked by hand:
    unlit, glColor3f(1, 0, 0))."""
    require_softgl()
    out = tmp_path / "t1.png"
    env = {k: v for k, v in os.environ.items() if k != "SOFTGL_EXAMPLES"}
    proc = subprocess.run(
        [sys.executable, "-m", "softgl", "tutorial", "--step", "1", "--out", str(out)],
        capture_output=True, text=True, timeout=300, cwd=tmp_path, env=env,
    )
    assert proc.returncode == 0, proc.stderr
    img = _read(out)
    assert img.shape == (480, 640, 3)
    lit = img.max(axis=2) > 0
    assert 0.05 < lit.mean() < 0.5
    assert (img[lit] == (255, 0, 0)).all()


def test_version_is_the_installed_distributions(capsys):
    # One version number: the package metadata pip installed is read from softgl.__version__.
    from importlib.metadata import version

    with pytest.raises(SystemExit) as exit_:
        cli.main(["--version"])
    assert exit_.value.code == 0
    assert capsys.readouterr().out.strip() == f"softgl {version('softgl')}" == f"softgl {softgl.__version__}"


def test_package_is_typed():
    from importlib.resources import files

    assert files("softgl").joinpath("py.typed").is_file()
