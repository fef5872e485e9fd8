"""pygame programs under ``softgl run`` against the same programs on the real pygame (an
OPENGL window, SDL's X11 driver) and Mesa llvmpipe under Xvfb (``_reference_pygame.py``), with
the same virtual clock and scripted events: same stdout, same frames.  And headless without a
display, the one-line errors, the windowed mode."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path
from typing import Iterator

import numpy as np
import pytest
from PIL import Image

from softgl.runner import ProgramError, RunOptions, run_program

from .conftest import (PROGRAMS, Case, assert_frames_match, cli_argv, env_without_display, killing, run_cli,
                       start_references, window_screenshot, write_program)

pygame = pytest.importorskip("pygame") if not os.environ.get("CI") else __import__("pygame")

CASES = [
    Case("spin_cube", 4),                                                   # lit, get_ticks, Clock.tick
    Case("keys_mouse", 8, "2:special:LEFT,3:specialup:LEFT,3:key:f,4:mouse:left:down:40:30,4:motion:50:35,"
                          "5:motion:70:20,5:mouse:left:up:70:20,6:key:c,6:special:UP,7:specialup:UP,8:key:esc",
         expect_frames=7),
    # display list + vertex arrays, time.time(): 2 pixels 1/255 off (frames 1 and 3, the colour-interpolated fan)
    Case("lists_arrays", 4, fps=10.0, start=1_000_000_000.0, max_differing=2),
    # set_mode again with a new size: 5 pixels 1/255 off (frames 2, 3, 5, the specular highlight)
    Case("resize", 5, "2:key:r,4:key:r", max_differing=5),
]


@pytest.fixture(scope="module")
def references(xvfb_display: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict]:
    runs = start_references("pygame", CASES, xvfb_display, tmp_path_factory.mktemp("pygame"),
                            {"SDL_AUDIODRIVER": "dummy", "PYGAME_HIDE_SUPPORT_PROMPT": "1"})
    with killing(runs):
        yield runs


@pytest.mark.parametrize("case", CASES, ids=[c.program for c in CASES])
def test_frames_match_real_pygame(case: Case, references: dict, tmp_path: Path) -> None:
    differing = assert_frames_match("pygame", case, references[case.program], tmp_path)
    assert differing <= case.max_differing  # pixels differing at all, over every frame (as measured)


def test_headless_needs_no_display(tmp_path: Path) -> None:
    env = env_without_display()
    proc = run_cli(["--frames", "2", str(PROGRAMS / "pygame" / "spin_cube.py")], tmp_path, env)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == ["frame_0001.png", "frame_0002.png"]
    assert "frame at 33 ms; tick 33" in proc.stdout



def test_core_profile_is_one_line(tmp_path: Path) -> None:
    prog = write_program(tmp_path, "import pygame\npygame.init()\n"
                              "pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MAJOR_VERSION, 3)\n"
                              "pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MINOR_VERSION, 3)\n"
                              "pygame.display.gl_set_attribute(pygame.GL_CONTEXT_PROFILE_MASK, "
                              "pygame.GL_CONTEXT_PROFILE_CORE)\n"
                              "pygame.display.set_mode((64, 64), pygame.OPENGL | pygame.DOUBLEBUF)\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(prog, out=tmp_path / "f"))
    assert info.value.message == ("pygame.display.set_mode: an OpenGL 3.3 core-profile context was asked for "
                                  "(gl_set_attribute); softgl is OpenGL 2.1's fixed-function pipeline")


def test_attributes_choose_the_buffers(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    prog = write_program(tmp_path, "import pygame\nfrom OpenGL.GL import *\npygame.init()\n"
                              "pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 0)\n"
                              "pygame.display.gl_set_attribute(pygame.GL_STENCIL_SIZE, 8)\n"
                              "pygame.display.gl_set_attribute(pygame.GL_MULTISAMPLESAMPLES, 4)\n"
                              "pygame.display.set_mode((32, 16), pygame.OPENGL | pygame.DOUBLEBUF)\n"
                              "g = pygame.display.gl_get_attribute\n"
                              "print(g(pygame.GL_DEPTH_SIZE), g(pygame.GL_STENCIL_SIZE), g(pygame.GL_MULTISAMPLESAMPLES),"
                              " g(pygame.GL_DOUBLEBUFFER), glGetIntegerv(GL_DEPTH_BITS), glGetIntegerv(GL_STENCIL_BITS))\n"
                              "glClearColor(1, 0, 0, 1)\nglClear(GL_COLOR_BUFFER_BIT)\npygame.display.flip()\n")
    import io

    err = io.StringIO()
    result = run_program(RunOptions(prog, out=tmp_path / "f"), stderr=err)
    assert capsys.readouterr().out.splitlines()[-1] == "0 8 0 1 0 8"
    assert err.getvalue() == ("softgl run: warning: pygame: a multisample buffer (4 samples) was asked for; "
                              "softgl has none (gl_get_attribute reads 0)\n")
    with Image.open(result.frames[0]) as im:
        assert im.size == (32, 16) and im.getpixel((0, 0))[:3] == (255, 0, 0)


def test_event_wait_with_nothing_queued_ends_the_run(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    prog = write_program(tmp_path, "import pygame\nfrom OpenGL.GL import *\npygame.init()\n"
                              "pygame.display.set_mode((8, 8), pygame.OPENGL | pygame.DOUBLEBUF)\n"
                              "pygame.event.get()\n"
                              "while True:\n    glClear(GL_COLOR_BUFFER_BIT)\n    pygame.display.flip()\n"
                              "    e = pygame.event.wait()\n    print('got', pygame.event.event_name(e.type))\n")
    result = run_program(RunOptions(prog, frames=5, out=tmp_path / "f"))
    assert result.presented == 1 and capsys.readouterr().out == ""


@pytest.mark.parametrize("module, line", [
    ("wx.glcanvas", "wxPython's GLCanvas (wx.glcanvas) is not supported by softgl run"),
    ("pyopengltk", "pyopengltk (Tk's OpenGLFrame) is not supported by softgl run"),
    ("kivy.app", "kivy (its own OpenGL ES window) is not supported by softgl run"),
])
def test_unsupported_toolkits_get_one_line(module: str, line: str, tmp_path: Path) -> None:
    (tmp_path / "wx").mkdir()  # wxPython installed: its GLCanvas is what the line is about
    (tmp_path / "wx" / "__init__.py").write_text("")
    prog = write_program(tmp_path, f"import {module}\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(prog, out=tmp_path / "f"))
    assert info.value.message == (f"{line}: it runs GLUT (PyOpenGL's OpenGL.GLUT), pygame, glfw, pyglet and Qt "
                                  f"(QOpenGLWidget, QGLWidget) programs")


def test_raw_glx_through_ctypes_gets_one_line(tmp_path: Path) -> None:
    prog = write_program(tmp_path, "import ctypes\nlib = ctypes.CDLL('libGL.so.1')\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(prog, out=tmp_path / "f"))
    assert info.value.message.startswith("libGL.so.1 loaded through ctypes (raw GLX/EGL/WGL) is not supported by "
                                         "softgl run")



def test_window_shows_the_headless_frame(xvfb_display: str, tmp_path: Path) -> None:
    """With a display and no --headless: an ordinary pygame window whose pixels, grabbed from
    the X server, are the frame the headless run writes."""
    if shutil.which("xdotool") is None:
        pytest.fail("xdotool is not installed (Debian package xdotool)") if os.environ.get("CI") else \
            pytest.skip("xdotool is not installed (Debian package xdotool)")
    program = str(PROGRAMS / "pygame" / "shown.py")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SOFTGL_")}
    env.update(DISPLAY=xvfb_display, SDL_AUDIODRIVER="dummy", PYGAME_HIDE_SUPPORT_PROMPT="1")
    proc = subprocess.Popen(cli_argv(program), cwd=tmp_path, env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        said, window = proc.stdout.readline().split()
        assert said == "shown"
        shot = window_screenshot(xvfb_display, window)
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
    with Image.open(tmp_path / "frames" / "frame_0001.png") as im:
        frame = np.asarray(im.convert("RGB"))
    assert shot.shape == frame.shape
    assert (shot != frame).any(axis=-1).sum() == 0
