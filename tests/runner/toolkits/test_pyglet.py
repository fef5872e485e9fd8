"""pyglet programs under ``softgl run`` (softgl's stand-in ``pyglet``: no display, GL library or
pyglet needed) against the same programs on the real pyglet 2 (Xlib windows, GLX) and Mesa
llvmpipe under Xvfb (``_reference_pyglet.py``), with the same virtual clock and scripted
events: same stdout, same frames.  And the one-line errors."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path
from typing import Iterator

import pytest

from softgl.runner import ProgramError, RunOptions, run_program

from .conftest import (PROGRAMS, Case, assert_frames_match, cli_argv, env_without_display, killing, run_cli,
                       start_references, window_screenshot, write_program)

CASES = [
    Case("spin_lit", 4),                                             # lit cube, schedule_interval, @window.event
    # a Window subclass: keys, on_text, drag; Esc closes after frame 6: 37 pixels 1/255 off (triangle edges)
    Case("keys_mouse", 7, "2:special:LEFT,3:key:c,3:specialup:LEFT,4:mouse:left:down:40:30,4:motion:50:35,"
                          "5:motion:70:20,5:mouse:left:up:70:20,6:special:RIGHT,7:key:esc",
         expect_frames=6, max_differing=37),
    # display list, set_size + on_resize, schedule(): 1 pixel 1/255 off (frame 3)
    Case("lists_resize", 5, "2:key:r,4:key:r", max_differing=1),
]


@pytest.fixture(scope="module")
def references(xvfb_display: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict]:
    if not os.environ.get("CI"):
        pytest.importorskip("pyglet", reason="the reference side needs pyglet (pip install pyglet)")
    runs = start_references("pyglet", CASES, xvfb_display, tmp_path_factory.mktemp("pyglet"), {})
    with killing(runs):
        yield runs


@pytest.mark.parametrize("case", CASES, ids=[c.program for c in CASES])
def test_frames_match_real_pyglet(case: Case, references: dict, tmp_path: Path) -> None:
    differing = assert_frames_match("pyglet", case, references[case.program], tmp_path)
    assert differing <= case.max_differing  # pixels differing at all, over every frame (as measured)


def test_headless_needs_no_pyglet_and_no_display(tmp_path: Path) -> None:
    """A real pyglet the program could import instead (here one that refuses) is never loaded."""
    program = tmp_path / "spin_lit.py"
    program.write_text((PROGRAMS / "pyglet" / "spin_lit.py").read_text())
    (tmp_path / "pyglet").mkdir()
    (tmp_path / "pyglet" / "__init__.py").write_text("raise ImportError('the real pyglet was imported')\n")
    env = env_without_display()
    proc = subprocess.run(cli_argv("--frames", "2", str(program)), cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    # the 1/60 s interval is first due at frame 2 (t = 1/30 s); the limit's on_close ends app.run
    assert proc.stdout.splitlines()[:3] == ["resize 160 120", "update dt=0.0333 angle=3.00", "app done"]
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == ["frame_0001.png", "frame_0002.png"]



def test_forward_compatible_config_is_one_line(tmp_path: Path) -> None:
    prog = write_program(tmp_path, "import pyglet\nfrom pyglet.gl import Config\n"
                              "w = pyglet.window.Window(64, 64, config=Config(major_version=3, minor_version=3, "
                              "forward_compatible=True))\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(prog, out=tmp_path / "f"))
    assert info.value.message == ("pyglet.window.Window: a forward-compatible (core-profile) context was asked for "
                                  "(Config); softgl is OpenGL 2.1's fixed-function pipeline")


def test_missing_module_is_one_line(tmp_path: Path) -> None:
    prog = write_program(tmp_path, "import pyglet\nimport pyglet.text\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(prog, out=tmp_path / "f"))
    assert info.value.message.startswith("pyglet.text (softgl run's pyglet has pyglet's window, GL, event and clock "
                                         "modules) is not supported by softgl run")


def test_window_shows_the_headless_frame(xvfb_display: str, tmp_path: Path) -> None:
    """With a display and no --headless: a window whose pixels, grabbed from the X server, are
    the frame the headless run writes."""
    import time

    import numpy as np
    from PIL import Image


    program = str(PROGRAMS / "pyglet" / "shown.py")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SOFTGL_")}
    env.update(DISPLAY=xvfb_display)
    proc = subprocess.Popen(cli_argv(program), cwd=tmp_path, env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        assert proc.stdout.readline() == "shown\n"
        found = subprocess.run(["xdotool", "search", "--sync", "--name", "softgl-pyglet-shown"],
                               env=dict(os.environ, DISPLAY=xvfb_display), capture_output=True, text=True, timeout=30)
        headless = run_cli(["--headless", program], tmp_path, env, stdin="\n")
        assert headless.returncode == 0, headless.stderr
        with Image.open(tmp_path / "frames" / "frame_0001.png") as im:
            frame = np.asarray(im.convert("RGB"))
        # "shown" is printed by on_draw, before that frame's flip reaches the window: look again, bounded
        deadline = time.monotonic() + 10
        shot = window_screenshot(xvfb_display, found.stdout.split()[0])
        while (shot.shape != frame.shape or (shot != frame).any()) and time.monotonic() < deadline:
            time.sleep(0.1)
            shot = window_screenshot(xvfb_display, found.stdout.split()[0])
        proc.stdin.write("\n")
        proc.stdin.flush()
        assert proc.wait(timeout=60) == 0, proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == ["frame_0001.png"]  # the window wrote none
    assert shot.shape == frame.shape
    assert (shot != frame).any(axis=-1).sum() == 0
