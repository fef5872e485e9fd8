"""glfw programs under ``softgl run`` (softgl's stand-in ``glfw``: no glfw library) against the
same programs on the real pyGLFW + libglfw (X11) and Mesa llvmpipe under Xvfb
(``_reference_glfw.py``), with the same virtual clock and scripted events: same stdout, same
frames.  And: no glfw library or display needed headless, the one-line errors."""
from __future__ import annotations

import io
import os
import subprocess
from pathlib import Path
from typing import Iterator

import pytest

from softgl.runner import ProgramError, RunOptions, run_program

from .conftest import (PROGRAMS, Case, assert_frames_match, cli_argv, env_without_display, killing, run_cli,
                       start_references, window_screenshot, write_program)

CASES = [
    Case("spin_lit", 4),                                                     # lit, get_time, poll_events
    Case("keys_mouse", 8, "2:special:LEFT,3:key:c,3:specialup:LEFT,4:mouse:left:down:40:30,4:motion:50:35,"
                          "5:motion:70:20,5:mouse:left:up:70:20,6:special:UP,7:specialup:UP,8:key:esc"),
    # display list + interleaved arrays / glDrawElements: 1 pixel 1/255 off (frame 2)
    Case("lists_arrays", 4, fps=10.0, start=5.0, max_differing=1),
    # set_window_size + framebuffer-size callback, wait_events (nothing left after frame 4 ends the run):
    # 189 pixels 1/255 off along the fan's diagonal edges in the wider glOrtho frames
    Case("resize", 6, "2:key:r,3:key:a,4:key:r,6:key:q", expect_frames=4, max_differing=189),
]


@pytest.fixture(scope="module")
def references(xvfb_display: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict]:
    if not os.environ.get("CI"):
        pytest.importorskip("glfw", reason="the reference side needs pyGLFW (pip install glfw)")
    runs = start_references("glfw", CASES, xvfb_display, tmp_path_factory.mktemp("glfw"), {})
    with killing(runs):
        yield runs


@pytest.mark.parametrize("case", CASES, ids=[c.program for c in CASES])
def test_frames_match_real_glfw(case: Case, references: dict, tmp_path: Path) -> None:
    differing = assert_frames_match("glfw", case, references[case.program], tmp_path)
    assert differing <= case.max_differing  # pixels differing at all, over every frame (as measured)


def test_headless_needs_no_glfw_library_and_no_display(tmp_path: Path) -> None:
    """A real glfw the program could import instead (here one that refuses) is never loaded."""
    program = tmp_path / "spin_lit.py"
    program.write_text((PROGRAMS / "glfw" / "spin_lit.py").read_text())
    (tmp_path / "glfw").mkdir()
    (tmp_path / "glfw" / "__init__.py").write_text("raise ImportError('the real glfw was imported')\n")
    env = env_without_display()
    proc = subprocess.run(cli_argv("--frames", "2", str(program)), cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[:4] == ["framebuffer 160 120", "t=0.0000", "t=0.0333", "terminated"]
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == ["frame_0001.png", "frame_0002.png"]



def test_core_profile_is_one_line(tmp_path: Path) -> None:
    prog = write_program(tmp_path, "import glfw\nglfw.init()\nglfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)\n"
                              "glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)\n"
                              "glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)\n"
                              "w = glfw.create_window(64, 64, 'core', None, None)\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(prog, out=tmp_path / "f"))
    assert info.value.message == ("glfw.create_window: an OpenGL 3.3 core-profile context was asked for "
                                  "(window_hint); softgl is OpenGL 2.1's fixed-function pipeline")


def test_hints_choose_the_buffers(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    prog = write_program(tmp_path, "import glfw\nfrom OpenGL.GL import *\nglfw.init()\n"
                              "glfw.window_hint(glfw.DEPTH_BITS, 0)\nglfw.window_hint(glfw.SAMPLES, 4)\n"
                              "w = glfw.create_window(20, 10, 'hints', None, None)\nglfw.make_context_current(w)\n"
                              "print(glGetIntegerv(GL_DEPTH_BITS), glGetIntegerv(GL_STENCIL_BITS), "
                              "glGetIntegerv(GL_DOUBLEBUFFER))\n"
                              "glClear(GL_COLOR_BUFFER_BIT)\nglfw.swap_buffers(w)\n")
    err = io.StringIO()
    result = run_program(RunOptions(prog, out=tmp_path / "f"), stderr=err)
    assert capsys.readouterr().out.splitlines()[-1] == "0 8 1"
    assert err.getvalue() == ("softgl run: warning: glfw: a multisample buffer (4 samples) was asked for; softgl "
                              "has none (GL_SAMPLE_BUFFERS reads 0)\n")
    assert result.presented == 1


def test_missing_name_is_one_line(tmp_path: Path) -> None:
    prog = write_program(tmp_path, "import glfw\nglfw.init()\nglfw.get_gamepad_state(0)\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(prog, out=tmp_path / "f"))
    assert info.value.message == "AttributeError: glfw.get_gamepad_state is not implemented by softgl run's glfw"


def test_window_shows_the_headless_frame(xvfb_display: str, tmp_path: Path) -> None:
    """With a display and no --headless: a window whose pixels, grabbed from the X server, are
    the frame the headless run writes."""

    program = str(PROGRAMS / "glfw" / "shown.py")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SOFTGL_")}
    env.update(DISPLAY=xvfb_display)
    proc = subprocess.Popen(cli_argv(program), cwd=tmp_path, env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        assert proc.stdout.readline() == "shown\n"
        found = subprocess.run(["xdotool", "search", "--sync", "--name", "softgl-glfw-shown"],
                               env=dict(os.environ, DISPLAY=xvfb_display), capture_output=True, text=True, timeout=30)
        shot = window_screenshot(xvfb_display, found.stdout.split()[0])
        proc.stdin.write("\n")
        proc.stdin.flush()
        assert proc.wait(timeout=60) == 0, proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert not (tmp_path / "frames").exists()  # a window, no files
    headless = run_cli(["--headless", program], tmp_path, env, stdin="\n")
    assert headless.returncode == 0, headless.stderr
    from PIL import Image
    import numpy as np

    with Image.open(tmp_path / "frames" / "frame_0001.png") as im:
        frame = np.asarray(im.convert("RGB"))
    assert shot.shape == frame.shape
    assert (shot != frame).any(axis=-1).sum() == 0
