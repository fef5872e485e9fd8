"""softgl.output.animation (frames, GIF, MP4, progress bar) and ``softgl animate``."""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

import softgl.commands  # noqa: F401  registers the gallery/animate subcommands
from softgl import cli
from softgl.gallery.animations import SCENES
from softgl.output.animation import ProgressBar, render_frame, render_frames, write_animation, write_gif, write_mp4

W, H = 64, 48


def _ramp_frames(n: int, w: int = W, h: int = H) -> list[np.ndarray]:
    """n clearly different frames: a white bar moving across a dark background."""
    frames = []
    for k in range(n):
        f = np.full((h, w, 3), 20, np.uint8)
        x = k * (w // n)
        f[:, x:x + max(2, w // n)] = 250
        frames.append(f)
    return frames


def _read_gif(path: Path) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(path, index=None, plugin="pillow", mode="RGB"))


# --------------------------------------------------------------------------- writers


def test_gif_has_every_frame_and_the_size(tmp_path):
    frames = _ramp_frames(5)
    path = write_gif(frames, tmp_path / "a.gif", fps=10)
    got = _read_gif(path)
    assert got.shape == (5, H, W, 3)
    # Two-colour frames survive the GIF palette exactly.
    assert (got == np.stack(frames)).all()


def test_gif_frame_delay_from_fps(tmp_path):
    from PIL import Image

    path = write_gif(_ramp_frames(3), tmp_path / "a.gif", fps=10)
    with Image.open(path) as im:
        assert im.info["duration"] == 100  # ms: 1000 / 10
        assert im.info.get("loop") == 0


def test_mp4_frame_count_and_size(tmp_path):
    import imageio_ffmpeg

    path = write_mp4(_ramp_frames(6), tmp_path / "a.mp4", fps=12)
    n, secs = imageio_ffmpeg.count_frames_and_secs(str(path))
    assert n == 6
    assert secs == pytest.approx(0.5, abs=0.01)
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    assert tuple(meta["size"]) == (W, H)
    first = np.frombuffer(next(reader), np.uint8).reshape(H, W, 3)
    reader.close()
    # Lossy, but the bright bar stays where it was.
    assert first[:, :4].mean() > 180 and first[:, 20:].mean() < 60


def test_mp4_odd_size_is_padded_to_even(tmp_path):
    import imageio_ffmpeg

    path = write_mp4(_ramp_frames(2, 33, 21), tmp_path / "odd.mp4", fps=5)
    reader = imageio_ffmpeg.read_frames(str(path))
    assert tuple(next(reader)["size"]) == (34, 22)
    reader.close()


def test_write_animation_rejects_unknown_format(tmp_path):
    with pytest.raises(ValueError, match=r"\.avi"):
        write_animation(_ramp_frames(2), tmp_path / "a.avi", fps=5)


# --------------------------------------------------------------------------- progress


def test_progress_bar_on_a_pipe_writes_one_final_line():
    s = io.StringIO()
    bar = ProgressBar(4, label="frames", stream=s, width=8)
    for _ in range(4):
        bar.update()
    bar.close()
    text = s.getvalue()
    assert "\r" not in text and text.count("\n") == 1
    assert text.startswith("frames [########] 4/4")


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_bar_on_a_terminal_redraws_in_place():
    s = _Tty()
    bar = ProgressBar(2, label="frames", stream=s, width=4)
    bar.update()
    assert s.getvalue().split("\r")[-1].startswith("frames [##..] 1/2")
    bar.update()
    bar.close()
    assert s.getvalue().endswith("\n")
    assert s.getvalue().count("\r") >= 3


# --------------------------------------------------------------------------- frames


def test_frames_change_over_time_and_loop():
    scene = SCENES["tutorial"].draw
    a = render_frame(scene, 0, 8, W, H)
    b = render_frame(scene, 2, 8, W, H)
    assert a.shape == (H, W, 3)
    assert (a != b).any()  # the orange light has moved
    # t = k / N: frame 8 of 8 would be a full turn, the same picture as frame 0.
    assert (render_frame(scene, 8, 8, W, H) == a).all()


def test_jobs_2_gives_the_same_frames_as_jobs_1():
    scene = SCENES["teapot"].draw
    one = render_frames(scene, 4, W, H, jobs=1)
    two = render_frames(scene, 4, W, H, jobs=2)
    assert len(one) == len(two) == 4
    for k, (x, y) in enumerate(zip(one, two)):
        assert (x == y).all(), f"frame {k} differs between jobs=1 and jobs=2"
    assert len({f.tobytes() for f in one}) == 4


def test_tutorial_scene_matches_mesa():
    from conformance.compare import assert_images_match
    from conformance.mesa import render_mesa, require_mesa

    from gallery._mesa_glut import glut_for

    require_mesa()
    scene = SCENES["tutorial"].draw
    mesa = render_mesa(lambda GL, GLU: scene(GL, GLU, glut_for(GL), 0.125), 160, 120)
    ours = render_frame(scene, 1, 8, 160, 120)
    assert_images_match(ours, mesa, "animate_tutorial_t0.125")


# --------------------------------------------------------------------------- command


def _bad(argv, capsys) -> str:
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return err.strip().splitlines()[-1]


def test_animate_writes_gif_with_frame_count_and_size(tmp_path, capsys):
    out = tmp_path / "t.gif"
    assert cli.main(["animate", "--out", str(out), "--frames", "5", "--size", f"{W}x{H}"]) == 0
    captured = capsys.readouterr()
    assert "5/5" in captured.err  # the progress bar, on stderr
    assert str(out) in captured.out
    assert _read_gif(out).shape == (5, H, W, 3)


def test_animate_jobs_2_file_identical_to_jobs_1(tmp_path):
    a, b = tmp_path / "j1.gif", tmp_path / "j2.gif"
    common = ["shininess", "--frames", "4", "--size", "40x30"]
    assert cli.main(["animate", *common, "--out", str(a), "--jobs", "1"]) == 0
    assert cli.main(["animate", *common, "--out", str(b), "--jobs", "2"]) == 0
    assert a.read_bytes() == b.read_bytes()


def test_animate_writes_mp4(tmp_path):
    import imageio_ffmpeg

    out = tmp_path / "t.mp4"
    assert cli.main(["animate", "teapot", "--out", str(out), "--frames", "3", "--fps", "15", "--size", "48x32"]) == 0
    assert imageio_ffmpeg.count_frames_and_secs(str(out))[0] == 3


@pytest.mark.parametrize(
    "argv, message",
    [
        (["animate", "--out", "x.avi"], "argument --out: cannot tell the animation format of 'x.avi' (use .gif or .mp4)"),
        (["animate", "--out", "x.gif", "--size", "320"], "argument --size: invalid size '320' (expected WxH, e.g. 320x240)"),
        (["animate", "--out", "x.gif", "--size", "0x10"], "argument --size: size 0x10 out of range (each side 1..4096)"),
        (["animate", "--out", "x.gif", "--frames", "0"], "argument --frames: frame count 0 out of range 1..100000"),
        (["animate", "--out", "x.gif", "--fps", "fast"], "argument --fps: invalid fps 'fast' (a positive number)"),
        (["animate", "--out", "x.gif", "--jobs", "-1"], "argument --jobs: job count -1 out of range 1..256"),
        (["animate", "--out", "/no/such/dir/x.gif"], "argument --out: directory '/no/such/dir' does not exist"),
    ],
)
def test_animate_bad_arguments_one_line_error(argv, message, capsys):
    assert _bad(argv, capsys) == f"softgl animate: error: {message}"


def test_animate_unknown_scene(capsys):
    line = _bad(["animate", "nosuch", "--out", "x.gif"], capsys)
    assert line.startswith("softgl animate: error: argument SCENE: invalid choice: 'nosuch'")


def test_animate_needs_out(capsys):
    assert _bad(["animate"], capsys) == "softgl animate: error: the following arguments are required: --out"


def test_animate_defaults():
    parser = cli.build_parser()
    args = parser.parse_args(["animate", "--out", "a.gif"])
    assert (args.scene, args.frames, args.fps, args.size, args.jobs) == ("tutorial", 60, 30.0, (320, 240), 1)


@pytest.mark.parametrize("scene_name, step", [("tutorial", 6), ("tutorial-blue", 7)])
def test_tutorial_scenes_at_t0_are_the_tutorial_programs_frame_1(scene_name, step):
    # The program runs headless through softgl.GLUT (frame 1: angle 0, 640x480); the scene
    # function must draw exactly the same picture.
    import shutil

    from PIL import Image

    frames = cli.run_headless(cli.tutorial_program(step), frames=1)
    try:
        with Image.open(frames[0]) as im:
            program = np.asarray(im.convert("RGB"))
    finally:
        shutil.rmtree(frames[0].parent, ignore_errors=True)
    ours = render_frame(SCENES[scene_name].draw, 0, 60, 640, 480)
    assert (ours == program).all()


# --------------------------------------------------------------------------- no data loss


def _partials(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if ".partial" in p.name)


@pytest.mark.parametrize("name", ["keep.gif", "keep.mp4"])
def test_interrupted_write_keeps_the_old_file(tmp_path, name):
    target = tmp_path / name
    target.write_bytes(b"the old animation")

    def frames_then_ctrl_c():
        yield from _ramp_frames(3)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        write_animation(frames_then_ctrl_c(), target, fps=10)
    assert target.read_bytes() == b"the old animation"
    assert _partials(tmp_path) == []


@pytest.mark.parametrize("name", ["a.gif", "a.mp4"])
def test_frames_are_streamed_not_kept(tmp_path, name):
    # The writer holds no RGB frame once it has taken the next one (a GIF keeps 8-bit palette
    # images, an MP4 sends each frame to ffmpeg), so memory does not grow with 3 bytes a pixel.
    import gc
    import weakref

    alive = []

    def frames():
        for k in range(4):
            frame = _ramp_frames(4)[k].copy()  # made one at a time, as a renderer does
            alive.append(weakref.ref(frame))
            yield frame
            del frame

    def still_alive():
        gc.collect()
        return sum(ref() is not None for ref in alive[:-1])

    seen = []
    for _ in write_animation_steps(frames(), tmp_path / name, seen, still_alive):
        pass
    assert seen == [0, 0, 0, 0]
    assert (tmp_path / name).stat().st_size > 0


def write_animation_steps(frames, path, seen, still_alive):
    from softgl.output.animation import AnimationWriter

    with AnimationWriter(path, fps=10) as writer:
        for frame in frames:
            writer.append(frame)
            del frame
            seen.append(still_alive())
            yield


def test_write_to_an_unwritable_place_is_an_error(tmp_path, capsys):
    # /proc takes no new files, even from root: exit status 1 and one line naming the target.
    status = cli.main(["animate", "--out", "/proc/softgl-test.mp4", "--frames", "2", "--size", "16x12"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 1
    assert len(err) == 1 and "cannot write /proc/softgl-test.mp4" in err[0]
    assert "wrote" not in capsys.readouterr().out


def test_mp4_without_imageio_ffmpeg_names_the_extra(tmp_path):
    import subprocess
    import sys

    program = ("import sys; sys.modules['imageio_ffmpeg'] = None\n"
               "from softgl import cli; import softgl.commands\n"
               f"sys.exit(cli.main(['animate', '--out', {str(tmp_path / 'a.mp4')!r}, '--frames', '2']))")
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.strip().splitlines()[-1] == ("softgl animate: error: argument --out: MP4 output needs "
                                                    "imageio-ffmpeg: pip install 'softgl[mp4]'")
    assert not (tmp_path / "a.mp4").exists() and _partials(tmp_path) == []


def test_run_mp4_without_imageio_ffmpeg_names_the_extra_before_running(tmp_path):
    import subprocess
    import sys

    marker = tmp_path / "ran"
    prog = tmp_path / "prog.py"
    prog.write_text(f"open({str(marker)!r}, 'w').close()\n")
    program = ("import sys; sys.modules['imageio_ffmpeg'] = None\n"
               "from softgl import cli; import softgl.commands\n"
               f"sys.exit(cli.main(['run', '--out', {str(tmp_path / 'a.mp4')!r}, {str(prog)!r}]))")
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.strip().splitlines()[-1] == ("softgl run: error: argument --out: MP4 output needs "
                                                    "imageio-ffmpeg: pip install 'softgl[mp4]'")
    assert "Traceback" not in done.stderr
    assert not marker.exists() and not (tmp_path / "a.mp4").exists()


def test_ctrl_c_with_jobs_exits_130_and_leaves_no_process(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    target = tmp_path / "keep.gif"
    target.write_bytes(b"the old animation")
    mark = f"softgl-ctrl-c-{os.getpid()}"
    proc = subprocess.Popen([sys.executable, "-m", "softgl", "animate", "--jobs", "2", "--frames", "3000",
                             "--size", "64x48", "--out", str(target)], start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env={**os.environ, "SOFTGL_MARK": mark})
    deadline = time.monotonic() + 120
    while not _partials(tmp_path) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
    time.sleep(3)  # the workers are rendering now
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole process group
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        pytest.fail("softgl animate --jobs 2 did not stop within 60 s of Ctrl-C")
    assert proc.returncode == 130
    assert err.decode().strip().splitlines()[-1] == "softgl animate: interrupted"
    assert "Traceback" not in err.decode() and "leaked" not in err.decode()
    time.sleep(0.5)
    orphans = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                orphans += [pid] if f"SOFTGL_MARK={mark}".encode() in f.read() else []
        except OSError:
            pass
    assert orphans == []
    assert target.read_bytes() == b"the old animation" and _partials(tmp_path) == []


def test_more_jobs_than_cores_is_capped_with_a_note(tmp_path, capsys):
    import os

    cores = os.cpu_count() or 1
    status = cli.main(["animate", "--out", str(tmp_path / "a.gif"), "--frames", "2", "--size", "16x12",
                       "--jobs", str(cores + 3)])
    assert status == 0
    assert f"using {cores}" in capsys.readouterr().err
