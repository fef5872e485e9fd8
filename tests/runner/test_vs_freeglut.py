"""``softgl run`` against the same programs on real PyOpenGL + freeglut + Mesa (llvmpipe,
GLX under a private Xvfb), through the reference harness ``_reference.py`` that applies
the same virtual clock and delivers the same events at the same frame boundaries, and --
for the programs without timers or frame-1 events -- through ``_freeglut_loop.py``, which
runs freeglut's own glutMainLoop and sends the events as X events right after frame N-1
is presented (so which frame an event reaches is freeglut's doing, not a replica's).

Per program: the same number of frames, the same stdout (every test program prints
its callbacks, so both sides saw the same callback sequence with the same arguments
and clock readings), and every frame within tolerance: at most 0.5% of pixels off by
more than 2/255 in a channel and the 99.9th percentile of the per-pixel max-channel
difference <= 2/255.
"""
from __future__ import annotations

import contextlib
import io
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np
import pytest
from PIL import Image

import softgl.GLU
from conformance import compare
from softgl.runner import RunOptions, parse_events, run_program

from .conftest import FREEGLUT_LOOP, PROGRAMS, ReferenceRun, reference_command, reference_env

MAX_BAD_FRACTION = 0.005
BAD_LEVEL = 2
P999_LIMIT = 2.0


@dataclass(frozen=True)
class Case:
    program: str
    frames: int
    events: str = ""
    fps: float = 30.0
    start: float = 0.0
    expect_frames: int = 0  # how many frames the program presents before it stops (0: ``frames``)
    args: tuple[str, ...] = ()  # the program's argv[1:] on softgl
    loop: bool = False  # also compared with freeglut's own main loop (see _freeglut_loop.py for which)
    reference: str = ""  # the case whose freeglut run is the reference (default: this one)

    @property
    def name(self) -> str:
        return "_".join((self.program, *self.args))


CASES = [
    Case("static_teapot", 3, expect_frames=1),                       # static: stops when nothing is pending
    Case("idle_spin", 4, fps=20.0, start=1_700_000_000.0, loop=True),  # idle + time.time()
    Case("timer_anim", 4),                                            # 40 ms timer, 33 ms frames
    Case("keyboard", 6, "2:key:s,3:special:UP,4:key:l,4:special:LEFT,5:key:esc", expect_frames=4),
    Case("mouse_drag", 5, "2:mouse:left:down:50:40,2:motion:60:45,3:motion:75:30,"
                          "4:mouse:left:up:75:30,4:motion:90:10", expect_frames=3),
    Case("single_flush", 2, expect_frames=1),             # GLUT_SINGLE + glFlush
    Case("display_lists", 3),
    Case("glut_shapes", 1),
    Case("lights_materials", 3, fps=10.0),
    Case("leave_loop", 10, expect_frames=3),                          # glutLeaveMainLoop
    Case("probe", 4, "1:key:a:1:2,2:special:F1:3:4,2:mouse:right:down:5:6,2:motion:7:8,2:passive:9:10,"
                     "3:keyup:b,3:specialup:HOME", fps=25.0, start=50.0),
    Case("quadrics", 1),                                             # needs softgl.GLU.gluSphere
    # --frames wherever the swap happens
    Case("endless_display", 3, loop=True),                           # display callback never returns
    Case("own_loop", 3, loop=True),                                  # own loop around glutMainLoopEvent
    Case("own_loop", 3, args=("check",), reference="own_loop"),       # Apple's glutCheckLoop (freeglut has none)
    Case("draw_once", 3, expect_frames=1, loop=True),                # one swap, no glutMainLoop
    # events in idle-driven programs reach the frame they reach on freeglut
    Case("idle_special", 5, "2:special:UP,3:key:c,3:special:UP,4:special:DOWN", loop=True),
    Case("arcball", 5, "2:mouse:left:down:40:32,2:motion:55:28,3:motion:60:40,4:mouse:left:up:60:40", loop=True),
    Case("idle_draws", 5, "2:special:LEFT,3:special:RIGHT"),           # glutIdleFunc(display)
    # input callbacks that draw: the next frame's events, queued meanwhile, come in the same pass
    Case("draw_in_callbacks", 9, "2:key:n,3:key:n,4:key:p,6:mouse:left:down:10:10,6:motion:40:10,7:motion:24:10",
         loop=True),
]


def _available(case: Case) -> bool:
    return case.program != "quadrics" or hasattr(softgl.GLU, "gluSphere")


@pytest.fixture(scope="module")
def references(xvfb_display: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, ReferenceRun]]:
    """Every case's reference run, all started at once (they run in parallel)."""
    tmp = tmp_path_factory.mktemp("freeglut")
    env = reference_env(xvfb_display)
    runs = {}
    try:
        for case in CASES:
            if _available(case) and not case.reference:
                out = tmp / f"{case.name}.npz"
                argv = reference_command(PROGRAMS / f"{case.program}.py", out, case.frames, case.fps, case.start,
                                         case.events)
                runs[case.name] = ReferenceRun(argv, env, out)
            if _available(case) and case.loop:
                out = tmp / f"{case.name}.loop.npz"
                argv = reference_command(PROGRAMS / f"{case.program}.py", out, case.frames, case.fps, case.start,
                                         case.events, harness=FREEGLUT_LOOP)
                runs[f"{case.name}.loop"] = ReferenceRun(argv, env, out)
        yield runs
    finally:
        for run in runs.values():
            run.kill()


def _softgl(case: Case, out: Path) -> tuple[list[np.ndarray], str]:
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        result = run_program(RunOptions(PROGRAMS / f"{case.program}.py", args=list(case.args), frames=case.frames,
                                        out=out, fps=case.fps, start=case.start,
                                        events=parse_events(case.events) if case.events else {}))
    images = []
    for path in result.frames:
        with Image.open(path) as im:
            images.append(np.asarray(im.convert("RGB")))
    return images, stdout.getvalue()


def _assert_matches(case: Case, reference: ReferenceRun, tmp_path: Path) -> None:
    real_frames, real_stdout, renderer = reference.result()
    assert "llvmpipe" in renderer or "softpipe" in renderer, renderer
    ours, our_stdout = _softgl(case, tmp_path)
    assert our_stdout == real_stdout
    assert len(ours) == len(real_frames) == (case.expect_frames or case.frames)
    for k, (mine, real) in enumerate(zip(ours, real_frames), start=1):
        assert len(np.unique(real.reshape(-1, 3), axis=0)) > 1, f"frame {k} of freeglut is one flat colour"
        assert mine.shape == real.shape, f"frame {k}: {mine.shape} vs {real.shape}"
        bad, p999, (r, c), diff = compare.image_stats(mine, real)
        if bad > MAX_BAD_FRACTION or p999 > P999_LIMIT:
            path = compare._write_failure(mine, real, diff, f"run_{case.name}_frame{k}")
            pytest.fail(f"{case.name} frame {k}: {bad * 100:.3f}% of pixels off by > {BAD_LEVEL}/255, "
                        f"99.9th percentile {p999:.2f}/255; worst pixel row {r} col {c}: ours "
                        f"{tuple(mine[r, c])} vs freeglut {tuple(real[r, c])}; images in {path.parent}")


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_frames_match_freeglut(case: Case, references: dict[str, ReferenceRun], tmp_path: Path) -> None:
    if not _available(case):
        pytest.skip("softgl.GLU has no gluSphere yet (GLU quadrics)")
    _assert_matches(case, references[case.reference or case.name], tmp_path)


LOOP_CASES = [c for c in CASES if c.loop]


@pytest.mark.parametrize("case", LOOP_CASES, ids=[c.name for c in LOOP_CASES])
def test_frames_match_freeglut_main_loop(case: Case, references: dict[str, ReferenceRun], tmp_path: Path) -> None:
    """The same run against freeglut's own glutMainLoop with the events as X events: each event
    reaches the frame freeglut itself gives it (idle-, event-driven programs, an arcball
    pressed and dragged in one frame, a display callback that never returns, its own loop)."""
    if not _available(case):
        pytest.skip("softgl.GLU has no gluSphere yet (GLU quadrics)")
    _assert_matches(case, references[f"{case.name}.loop"], tmp_path)


def test_animation_frames_differ(references: dict[str, ReferenceRun]) -> None:
    """The animated programs really animate on the reference side (so matching frame N
    means matching the clock, not a still image)."""
    for name in ("idle_spin", "timer_anim", "display_lists", "lights_materials", "keyboard", "mouse_drag",
                 "endless_display", "own_loop"):
        frames = references[name].result()[0]
        assert all((frames[i] != frames[i + 1]).any() for i in range(len(frames) - 1)), name


def test_window_with_a_display_unless_headless(xvfb_display: str, tmp_path: Path) -> None:
    """With a display the program gets a real (softgl Tk) window and no files are written;
    --headless writes the frames instead, on the same display."""
    import os
    import subprocess
    import sys

    pytest.importorskip("tkinter")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SOFTGL_")}
    env["DISPLAY"] = xvfb_display
    code = "import sys, softgl.commands.run; from softgl.cli import main; sys.exit(main())"
    program = str(PROGRAMS / "leave_loop.py")
    windowed = subprocess.run([sys.executable, "-c", code, "run", program], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=120)
    assert windowed.returncode == 0, windowed.stderr
    assert windowed.stdout.splitlines()[-1] == "after main loop; GLError is an Error: True"
    assert not (tmp_path / "frames").exists()
    headless = subprocess.run([sys.executable, "-c", code, "run", "--headless", program], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=120)
    assert headless.returncode == 0, headless.stderr
    assert [p.name for p in (tmp_path / "frames").iterdir()] == ["frame_0001.png"]  # default --frames 1
