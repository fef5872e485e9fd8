"""PyQt5 QOpenGLWidget programs under ``softgl run`` (real Qt on the offscreen platform, the GL
widget drawn by softgl) against the same programs on real Qt (xcb, a real QOpenGLWidget) and
Mesa llvmpipe under Xvfb (``_reference_qt.py``), with the same virtual clock and scripted
events: same stdout, same frames.  And headless without a display."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path
from typing import Iterator

import pytest

from .conftest import (PROGRAMS, Case, assert_frames_match, cli_argv, env_without_display, killing, run_cli,
                       start_references, window_screenshot)

if not os.environ.get("CI"):
    pytest.importorskip("PyQt5.QtWidgets", reason="the Qt programs need PyQt5 (pip install PyQt5)")

CASES = [
    Case("spin_lit", 4),                                                    # QTimer -> update, time.time()
    # event-driven: keys, text, drag; nothing left after frame 6 ends the run
    Case("keys_mouse", 7, "2:key:c,3:special:LEFT,4:mouse:left:down:40:30,4:motion:50:35,5:motion:70:20,"
                          "5:mouse:left:up:70:20,6:special:RIGHT", expect_frames=6),
    Case("lists", 5),                                                       # display list from initializeGL
]


@pytest.fixture(scope="module")
def references(xvfb_display: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict]:
    runs = start_references("qt", CASES, xvfb_display, tmp_path_factory.mktemp("qt"), {})
    with killing(runs):
        yield runs


@pytest.mark.parametrize("case", CASES, ids=[c.program for c in CASES])
def test_frames_match_real_qt(case: Case, references: dict, tmp_path: Path) -> None:
    differing = assert_frames_match("qt", case, references[case.program], tmp_path, in_process=False)
    assert differing <= case.max_differing  # pixels differing at all, over every frame (as measured)


def test_headless_needs_no_display(tmp_path: Path) -> None:
    env = env_without_display("QT_QPA_PLATFORM")
    proc = subprocess.run(cli_argv("--frames", "2", str(PROGRAMS / "qt" / "spin_lit.py")),
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[:5] == ["initializeGL", "resizeGL 160 120", "paintGL t=0.0000",
                                            "paintGL t=0.0333", "exec returned 0"]
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == ["frame_0001.png", "frame_0002.png"]


def test_window_shows_the_headless_frame(xvfb_display: str, tmp_path: Path) -> None:
    """With a display and no --headless: the Qt widget shows the frame; its pixels, grabbed
    from the X server, are the frame the headless run writes."""
    import time

    import numpy as np
    from PIL import Image


    program = str(PROGRAMS / "qt" / "shown.py")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SOFTGL_") and k != "QT_QPA_PLATFORM"}
    env.update(DISPLAY=xvfb_display)
    proc = subprocess.Popen(cli_argv(program), cwd=tmp_path, env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        said, window = proc.stdout.readline().split()
        assert said == "shown"
        headless = run_cli(["--headless", program], tmp_path, env, stdin="\n")
        assert headless.returncode == 0, headless.stderr
        with Image.open(tmp_path / "frames" / "frame_0001.png") as im:
            frame = np.asarray(im.convert("RGB"))
        # the frame reaches the screen when Qt flushes the widget's backing store after the window is
        # mapped: look again for a bounded time
        deadline = time.monotonic() + 10
        shot = window_screenshot(xvfb_display, window)
        while (shot.shape != frame.shape or (shot != frame).any()) and time.monotonic() < deadline:
            time.sleep(0.1)
            shot = window_screenshot(xvfb_display, window)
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
