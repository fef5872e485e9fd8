"""``softgl run``: options, the clock and events as a program sees them, --lenient, errors."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import softgl.commands.run  # noqa: F401  (registers the subcommand until cli.py imports it)
from softgl.cli import main

PROGRAMS = Path(__file__).resolve().parent / "programs"
SRC = Path(__file__).resolve().parents[2] / "src"


def _png(path: Path) -> np.ndarray:
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def test_probe_sees_virtual_clock_and_events_before_numbered_frames(tmp_path, capsys) -> None:
    events = ("1:key:a:1:2,3:special:F1:3:4,3:mouse:right:down:5:6,3:motion:7:8,3:passive:9:10,"
              "3:keyup:b,4:specialup:HOME,4:key:q")
    rc = main(["run", "--headless", "--frames", "4", "--fps", "4", "--start", "100", "--events", events,
               "--out", str(tmp_path), str(PROGRAMS / "probe.py")])
    out = capsys.readouterr().out
    assert rc == 0
    # worked by hand: frame N is drawn at 100 + (N-1)/4 s; events of frame N come first in
    # the loop iteration that draws it (frame 1: before the first reshape -- softgl.GLUT's
    # loop delivers queued input first in an iteration); 'q' exits before frame 4.
    # GLUT_KEY_F1 = 1, GLUT_RIGHT_BUTTON = 2, GLUT_DOWN = 0, GLUT_KEY_HOME = 106.
    assert out.splitlines() == [
        "keyboard b'a' 1 2",
        "reshape 40 30",
        "display 1 time=100.000000 perf=0.000000 mono=100.000000 elapsed=0",
        "display 2 time=100.250000 perf=0.250000 mono=100.250000 elapsed=250",
        "special 1 3 4",
        "mouse 2 0 5 6",
        "motion 7 8",
        "passive 9 10",
        "keyboard_up b'b' 0 0",
        "display 3 time=100.500000 perf=0.500000 mono=100.500000 elapsed=500",
        "special_up 106 0 0",
        "keyboard b'q' 0 0",
        "done after 3 frames",
        f"wrote 3 frame(s) to {tmp_path}/",
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frame_0001.png", "frame_0002.png", "frame_0003.png"]
    # the rectangle's colour is glColor3f((N % 4) / 4, 0.5, 1 - (N % 3) / 3): frame 2 -> (128, 128, 85)
    img = _png(tmp_path / "frame_0002.png")
    assert img.shape == (30, 40, 3)
    assert tuple(int(v) for v in img[15, 20]) == (128, 128, 85) and tuple(int(v) for v in img[0, 0]) == (0, 0, 0)


def test_time_is_restored_after_the_run(tmp_path) -> None:
    import time

    functions = (time.time, time.perf_counter, time.monotonic, time.sleep)
    assert main(["run", "--headless", "--out", str(tmp_path), str(PROGRAMS / "probe.py")]) == 0
    assert (time.time, time.perf_counter, time.monotonic, time.sleep) == functions


def test_stops_early_when_nothing_is_pending(tmp_path, capsys) -> None:
    (tmp_path / "frame_0009.png").write_bytes(b"stale")
    assert main(["run", "--headless", "--frames", "5", "--out", str(tmp_path), str(PROGRAMS / "static_teapot.py")]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frame_0001.png"]  # and the stale frame removed
    assert capsys.readouterr().out.splitlines()[:2] == ["reshape 96 72", "display"]


def test_glut_leave_main_loop_returns_to_the_program(tmp_path, capsys) -> None:
    assert main(["run", "--headless", "--frames", "10", "--out", str(tmp_path), str(PROGRAMS / "leave_loop.py")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[:4] == ["timer 1", "timer 2", "timer 3", "after main loop; GLError is an Error: True"]
    assert len(list(tmp_path.glob("frame_*.png"))) == 3


def test_unimplemented_call_stops_with_one_line_error(tmp_path, capsys) -> None:
    rc = main(["run", "--headless", "--out", str(tmp_path), str(PROGRAMS / "unimplemented.py")])
    err = capsys.readouterr().err.splitlines()
    assert rc == 1
    program = str(PROGRAMS / "unimplemented.py")
    assert err == [
        f'  File "{program}", line 10, in display',
        "    glClearAccum(0.0, 0.0, 0.0, 0.0)",
        "softgl run: error: glClearAccum is not implemented by softgl (--lenient skips calls softgl does not "
        "implement)",
    ]


def test_lenient_skips_with_one_warning_per_call_name(tmp_path, capsys) -> None:
    rc = main(["run", "--headless", "--lenient", "--frames", "3", "--out", str(tmp_path),
               str(PROGRAMS / "unimplemented.py")])
    err = capsys.readouterr().err.splitlines()
    assert rc == 0
    assert err == [
        "softgl run: warning: glClearAccum is not implemented by softgl; skipping its calls (--lenient)",
        "softgl run: warning: glAccum is not implemented by softgl; skipping its calls (--lenient)",
    ]
    frames = sorted(tmp_path.glob("frame_*.png"))
    assert len(frames) == 3
    img = _png(frames[-1])  # glRectf(-0.5, -0.5, 0.5, 0.5) in white on black, 32x32 window
    assert tuple(img[16, 16]) == (255, 255, 255) and tuple(img[2, 2]) == (0, 0, 0)
    assert int(np.count_nonzero(img[..., 0] == 255)) == 16 * 16


def test_lenient_does_not_hide_the_programs_own_errors(tmp_path) -> None:
    from softgl.runner import ProgramError, RunOptions, run_program

    program = tmp_path / "own_error.py"
    program.write_text("def f():\n    raise NotImplementedError('my own')\nf()\n")
    with pytest.raises(ProgramError) as info:
        run_program(RunOptions(program, out=tmp_path / "f", lenient=True))
    assert info.value.message == "NotImplementedError: my own"


def test_gif_output(tmp_path, capsys) -> None:
    out = tmp_path / "probe.gif"
    assert main(["run", "--frames", "3", "--fps", "10", "--out", str(out), str(PROGRAMS / "probe.py")]) == 0
    assert f"wrote {out} (3 frames at 10 fps)" in capsys.readouterr().out
    with Image.open(out) as gif:
        assert gif.size == (40, 30) and gif.n_frames == 3
        gif.seek(1)
        r, g, b = gif.convert("RGB").getpixel((20, 15))
    assert abs(r - 128) <= 8 and abs(g - 128) <= 8 and abs(b - 85) <= 8  # frame 2's colour
    assert list(tmp_path.iterdir()) == [out]  # the temporary frames are gone


def test_nonzero_exit_status_is_passed_on(tmp_path, capsys) -> None:
    program = tmp_path / "exits.py"
    program.write_text("import sys\nfrom OpenGL.GLUT import *\nsys.exit(3)\n")
    assert main(["run", "--headless", "--out", str(tmp_path / "f"), str(program)]) == 3
    assert capsys.readouterr().err.strip() == "softgl run: error: exits.py exited with status 3"


@pytest.mark.parametrize("argv,fragment", [
    (["--frames", "0"], "argument --frames: frame count 0 out of range"),
    (["--frames", "x"], "argument --frames: invalid frame count 'x'"),
    (["--fps", "0"], "argument --fps: fps 0 out of range"),
    (["--fps", "nan"], "argument --fps: fps nan out of range"),
    (["--start", "-1"], "argument --start: start time -1 must be"),
    (["--events", "2:key"], "argument --events: event '2:key': expected key:KEY"),
    (["--events", "1:mouse:left:down:1:2,3:warp:1"], "unknown kind 'warp'"),
])
def test_bad_options_are_one_line_argparse_errors(argv, fragment, capsys) -> None:
    with pytest.raises(SystemExit) as info:
        main(["run", *argv, str(PROGRAMS / "static_teapot.py")])
    assert info.value.code == 2
    err = capsys.readouterr().err.splitlines()
    errors = [line for line in err if "error:" in line]
    assert len(errors) == 1 and errors[0].startswith("softgl run: error: ") and fragment in errors[0]


def test_bad_program_or_out_are_argparse_errors(tmp_path, capsys) -> None:
    with pytest.raises(SystemExit):
        main(["run", str(tmp_path / "missing.py")])
    assert "softgl run: error: argument PROGRAM.py:" in capsys.readouterr().err
    afile = tmp_path / "afile"
    afile.write_text("")
    with pytest.raises(SystemExit):
        main(["run", "--out", str(afile), str(PROGRAMS / "static_teapot.py")])
    assert "argument --out: " in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["run", "--out", str(tmp_path / "nodir" / "x.gif"), str(PROGRAMS / "static_teapot.py")])
    assert "does not exist" in capsys.readouterr().err


def test_without_a_display_runs_headless_into_frames_dir(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.chdir(tmp_path)
    assert main(["run", str(PROGRAMS / "single_flush.py")]) == 0
    img = _png(tmp_path / "frames" / "frame_0001.png")
    assert tuple(img[32, 32]) == (250, 220, 40)  # the flat yellow quad (glColor3ub) in the middle


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith("SOFTGL_") and k != "DISPLAY"}
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(SRC), env.get("PYTHONPATH")]))
    code = "import sys, softgl.commands.run; from softgl.cli import main; sys.exit(main())"
    return subprocess.run([sys.executable, "-c", code, "run", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=120)


def test_command_line_in_a_subprocess(tmp_path) -> None:
    ok = _cli("--headless", "--out", "out", str(PROGRAMS / "glut_shapes.py"), cwd=tmp_path)
    assert ok.returncode == 0, ok.stderr
    assert (tmp_path / "out" / "frame_0001.png").is_file()
    bad = _cli("--headless", "--out", "out", str(PROGRAMS / "unimplemented.py"), cwd=tmp_path)
    assert bad.returncode == 1
    assert "Traceback" not in bad.stderr
    assert bad.stderr.splitlines()[-1].startswith("softgl run: error: glClearAccum is not implemented by softgl")


def test_mp4_output(tmp_path) -> None:
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / "spin.mp4"
    assert main(["run", "--frames", "5", "--out", str(out), str(PROGRAMS / "idle_spin.py")]) == 0
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert tuple(meta["size"]) == (96, 80) and sum(1 for _ in reader) == 5


OWN_LOOP = '''
import sys, time
from OpenGL.GL import *
from OpenGL.GLUT import *
n = 0
def display():
    global n
    n += 1
    print("frame", n, "t=%.3f" % time.time())
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
def key(k, x, y):
    print("key", k)
glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(20, 20)
glutCreateWindow(b"own loop")
glutDisplayFunc(display)
glutKeyboardFunc(key)
while True:  # a program driving freeglut itself
    glutPostRedisplay()
    glutMainLoopEvent()
'''


def test_program_driving_glut_main_loop_event(tmp_path, capsys) -> None:
    program = tmp_path / "own_loop.py"
    program.write_text(OWN_LOOP)
    assert main(["run", "--frames", "3", "--fps", "10", "--events", "2:key:x", "--out", str(tmp_path / "f"),
                 str(program)]) == 0
    assert capsys.readouterr().out.splitlines()[:4] == ["frame 1 t=0.000", "key b'x'", "frame 2 t=0.100",
                                                        "frame 3 t=0.200"]
    assert len(list((tmp_path / "f").glob("frame_*.png"))) == 3


@pytest.mark.parametrize("source,why", [
    ((PROGRAMS / "no_swap.py").read_text(), "its callbacks never called glutSwapBuffers (double-buffered window) "
                                            "or glFlush/glFinish (single-buffered)"),
    ("from OpenGL.GL import *\nprint('no window')\n", "it created no GLUT window (glutCreateWindow)"),
    ("import sys\nfrom OpenGL.GLUT import *\nglutInit(sys.argv)\nglutCreateWindow(b'w')\n",
     "it never called glutMainLoop, glutSwapBuffers, or glFlush/glFinish in a single-buffered window"),
])
def test_a_run_that_presents_no_frame_fails_with_one_line(tmp_path, capsys, source, why) -> None:
    program = tmp_path / "prog.py"
    program.write_text(source)
    assert main(["run", "--headless", "--frames", "3", "--out", str(tmp_path / "f"), str(program)]) == 1
    assert capsys.readouterr().err.splitlines() == [f"softgl run: error: prog.py presented no frame: {why}"]
    assert list((tmp_path / "f").iterdir()) == []


def test_frames_limit_stops_a_display_callback_that_never_returns(tmp_path, capsys) -> None:
    # without the limit inside glutSwapBuffers this program never returns to glutMainLoop
    assert main(["run", "--frames", "3", "--out", str(tmp_path), str(PROGRAMS / "endless_display.py")]) == 0
    assert capsys.readouterr().out.splitlines() == ["swapped t=0.0000", "swapped t=0.0333", "swapped t=0.0667",
                                                    f"wrote 3 frame(s) to {tmp_path}/"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frame_0001.png", "frame_0002.png", "frame_0003.png"]


ALTERNATING = '''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
n = 0
def display():
    global n
    n += 1
    glClearColor(n % 2, 0, 0, 1)  # red, black, red ...: no two consecutive frames alike
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(2, 2)
glutCreateWindow(b"alternating")
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
'''


def test_more_than_9999_frames_are_all_written_and_named_in_order(tmp_path, capsys) -> None:
    program = tmp_path / "alternating.py"
    program.write_text(ALTERNATING)
    out = tmp_path / "f"
    assert main(["run", "--frames", "10003", "--out", str(out), str(program)]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == f"wrote 10003 frame(s) to {out}/"
    names = sorted(p.name for p in out.iterdir())
    assert len(names) == 10003 and names[0] == "frame_0001.png" and names[-1] == "frame_9999.png"
    assert {"frame_10000.png", "frame_10003.png"} <= set(names)
    # frame N is red when N is odd: frame 10000 black, 10003 red
    assert tuple(_png(out / "frame_10000.png")[0, 0]) == (0, 0, 0)
    assert tuple(_png(out / "frame_10003.png")[0, 0]) == (255, 0, 0)


def test_gif_of_more_than_9999_frames_holds_them_all(tmp_path, capsys) -> None:
    program = tmp_path / "alternating.py"
    program.write_text(ALTERNATING)
    out = tmp_path / "a.gif"
    assert main(["run", "--frames", "10003", "--out", str(out), str(program)]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == f"wrote {out} (10003 frames at 30 fps)"
    with Image.open(out) as gif:
        assert gif.n_frames == 10003
        gif.seek(10002)
        assert gif.convert("RGB").getpixel((0, 0)) == (255, 0, 0)  # frame 10003, odd: red


def test_out_dir_deletes_only_earlier_frames(tmp_path) -> None:
    for name in ("frame_0002.png", "frame_12345.png"):
        (tmp_path / name).write_bytes(b"stale")
    for name in ("notes.txt", "frame_01.png", "frame_0001.jpg"):
        (tmp_path / name).write_text("mine")
    assert main(["run", "--out", str(tmp_path), str(PROGRAMS / "static_teapot.py")]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frame_0001.jpg", "frame_0001.png", "frame_01.png",
                                                          "notes.txt"]


def test_out_with_an_image_suffix_is_a_one_line_error(tmp_path, capsys) -> None:
    with pytest.raises(SystemExit) as info:
        main(["run", "--out", str(tmp_path / "x.png"), str(PROGRAMS / "static_teapot.py")])
    assert info.value.code == 2
    assert capsys.readouterr().err.splitlines()[-1] == (
        f"softgl run: error: argument --out: {str(tmp_path / 'x.png')!r} names an image file; give a directory "
        f"(for DIR/frame_0001.png ...) or FILE.gif / FILE.mp4")
    assert list(tmp_path.iterdir()) == []


def test_animation_to_an_unwritable_place_is_one_line(tmp_path, capfd) -> None:
    # /proc takes no new files, whoever runs the test
    rc = main(["run", "--out", "/proc/softgl-test.gif", str(PROGRAMS / "static_teapot.py")])
    assert rc == 1
    err = capfd.readouterr().err.splitlines()
    assert err == ["softgl run: error: cannot write /proc/softgl-test.gif: No such file or directory"]


GL_ERROR = '''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMaterialf(GL_FRONT, GL_SHININESS, 500.0)
    glutSwapBuffers()
glutInit(sys.argv)
glutCreateWindow(b"gl error")
glutDisplayFunc(display)
glutMainLoop()
'''


def test_gl_error_is_one_line_naming_the_error_the_call_and_the_line(tmp_path, capsys) -> None:
    program = tmp_path / "glerror.py"
    program.write_text(GL_ERROR)
    assert main(["run", "--out", str(tmp_path / "f"), str(program)]) == 1
    err = capsys.readouterr().err.splitlines()
    # section 2.14.2: a shininess outside [0, 128] is GL_INVALID_VALUE
    assert len(err) == 1 and err[0].startswith("softgl run: error: GLError GL_INVALID_VALUE (")
    assert err[0].endswith(" from glMaterialf at glerror.py:7 (glMaterialf(GL_FRONT, GL_SHININESS, 500.0))")


CALLBACK_EXIT = '''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
    sys.exit(3)
glutInit(sys.argv)
glutCreateWindow(b"exits")
glutDisplayFunc(display)
glutMainLoop()
print("after the loop")
'''


def test_exit_status_from_a_glut_callback_is_passed_on(tmp_path, capsys) -> None:
    program = tmp_path / "exits.py"
    program.write_text(CALLBACK_EXIT)
    assert main(["run", "--out", str(tmp_path / "f"), str(program)]) == 3
    captured = capsys.readouterr()
    assert captured.err.splitlines() == ["softgl run: error: exits.py exited with status 3"]
    assert "after the loop" not in captured.out  # freeglut's exit(3) ends the process there


@pytest.mark.parametrize("source", [
    "import sys\nfrom OpenGL.GLUT import *\nglutInit(sys.argv)\nwhile True:\n    pass\n",
    (PROGRAMS / "endless_display.py").read_text().replace("glutSwapBuffers()", "glFlush()").replace(
        "print(\"swapped t=%.4f\" % t)", "pass"),
])
def test_timeout_stops_the_run_with_one_line(tmp_path, capsys, source) -> None:
    program = tmp_path / "forever.py"
    program.write_text(source)
    assert main(["run", "--timeout", "0.5", "--out", str(tmp_path / "f"), str(program)]) == 124
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("softgl run: error: forever.py ran longer than --timeout 0.5 s")


@pytest.mark.parametrize("out", ["f", "a.gif", "a.mp4"])
def test_no_frame_is_the_same_status_whatever_the_output(tmp_path, capsys, out) -> None:
    assert main(["run", "--out", str(tmp_path / out), str(PROGRAMS / "no_swap.py")]) == 1
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("softgl run: error: no_swap.py presented no frame: ")
    assert not (tmp_path / out).is_file()


ENVIRON = '''
import os, sys
from OpenGL.GL import *
from OpenGL.GLUT import *
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
    print(sorted(k for k in os.environ if k.startswith("SOFTGL_") and k != "SOFTGL_COMPILE_NOTICE"))
glutInit(sys.argv)
glutCreateWindow(b"environ")
glutDisplayFunc(display)
glutMainLoop()
'''


def test_the_run_is_configured_without_environment_variables(tmp_path, capsys, monkeypatch) -> None:
    # a stray SOFTGL_FRAMES / SOFTGL_OUT in the shell changes nothing: the run installs its own GLUT session
    monkeypatch.setenv("SOFTGL_FRAMES", "7")
    monkeypatch.setenv("SOFTGL_OUT", str(tmp_path / "env"))
    program = tmp_path / "environ.py"
    program.write_text(ENVIRON)
    assert main(["run", "--out", str(tmp_path / "f"), str(program)]) == 0
    assert capsys.readouterr().out.splitlines()[0] == "['SOFTGL_FRAMES', 'SOFTGL_OUT']"  # the shell's, untouched
    assert sorted(p.name for p in (tmp_path / "f").iterdir()) == ["frame_0001.png"]
    assert not (tmp_path / "env").exists()
