"""softgl.glut.session: the GLUT session's public API (frame limit, clock, input queue,
frame sink) as GLUT and other toolkits use it."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

import softgl.GLUT as G
from softgl.glut import session as glut_session


@pytest.fixture(autouse=True)
def fresh():
    glut_session.reset()
    yield
    glut_session.reset()


def _image(k: int) -> np.ndarray:
    img = np.zeros((2, 3, 3), np.uint8)
    img[..., 0] = 10 * k
    img[0, 0] = (1, 2, 3)  # top row first
    return img


def test_present_counts_writes_limits_advances_and_notifies(tmp_path) -> None:
    s = glut_session.Session(frame_limit=3, frame_ms=40.0, clock="virtual", sink=glut_session.DirectorySink(tmp_path))
    seen: list[int] = []
    s.on_present.append(seen.append)
    for k in (1, 2, 3):
        assert not s.limit_reached
        s.present(_image(k))
    assert s.limit_reached and seen == [1, 2, 3] and s.clock.now() == 120.0
    assert s.frames == [tmp_path / "frame_0001.png", tmp_path / "frame_0002.png", tmp_path / "frame_0003.png"]
    for k, path in enumerate(s.frames, start=1):
        with Image.open(path) as im:
            assert np.array_equal(np.asarray(im.convert("RGB")), _image(k))
    with pytest.raises(glut_session.FrameLimit) as stop:
        s.present(_image(4))  # one frame past the limit: the stop signal, nothing written
    assert stop.value.code == 0 and s.frames_presented == 3 and len(list(tmp_path.iterdir())) == 3


def test_frame_names_widen_past_four_digits() -> None:
    assert [glut_session.frame_name(n) for n in (1, 9999, 10000, 123456)] == [
        "frame_0001.png", "frame_9999.png", "frame_10000.png", "frame_123456.png"]


def test_on_screen_frames_count_without_limit_or_sink(tmp_path) -> None:
    s = glut_session.Session(frame_limit=1, sink=glut_session.DirectorySink(tmp_path))
    for _ in range(3):
        s.present(_image(1), on_screen=True)
    assert s.frames_presented == 3 and s.frames == [] and s.clock.now() == 0.0


def test_animation_sink_streams_a_gif(tmp_path) -> None:
    out = tmp_path / "a.gif"
    sink = glut_session.AnimationSink(out, fps=10)
    s = glut_session.Session(frame_limit=None, sink=sink)
    for k in (1, 2, 3, 4):
        s.present(_image(k))
    sink.close()
    with Image.open(out) as gif:
        assert gif.n_frames == 4
        gif.seek(2)
        assert gif.convert("RGB").getpixel((1, 1)) == (30, 0, 0)


def test_from_environ_reads_the_documented_variables(tmp_path) -> None:
    s = glut_session.Session.from_environ({"SOFTGL_FRAMES": "5", "SOFTGL_OUT": str(tmp_path), "SOFTGL_HEADLESS": "1",
                                           "SOFTGL_FRAME_MS": "25", "SOFTGL_CLOCK": "real", "SOFTGL_TIMEOUT": "3"})
    assert (s.frame_limit, s.frame_ms, s.clock.mode, s.headless, s.timeout_s) == (5, 25.0, "real", True, 3.0)
    assert isinstance(s.sink, glut_session.DirectorySink) and s.sink.directory == tmp_path
    default = glut_session.Session.from_environ({})
    assert (default.frame_limit, default.headless, default.clock_mode) == (1, False, None)
    assert glut_session.Session.from_environ({"SOFTGL_OUT": ""}).sink is None
    with pytest.raises(ValueError, match="SOFTGL_FRAMES='0' must be >= 1"):
        glut_session.Session.from_environ({"SOFTGL_FRAMES": "0"})


def test_glut_uses_the_installed_session_not_the_environment(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("SOFTGL_FRAMES", "7")
    monkeypatch.setenv("SOFTGL_OUT", str(tmp_path / "env"))
    s = glut_session.install(glut_session.Session(frame_limit=2, sink=glut_session.DirectorySink(tmp_path / "mine")))
    G.glutInit(["prog"])
    G.glutInitWindowSize(4, 4)
    wid = G.glutCreateWindow(b"w")
    keys: list[bytes] = []
    G.glutDisplayFunc(G.glutSwapBuffers)
    G.glutIdleFunc(G.glutPostRedisplay)
    G.glutKeyboardFunc(lambda k, x, y: keys.append(k))
    s.queue_event(wid, "Keyboard", b"k", 1, 2)
    G.glutMainLoop()
    assert glut_session.current() is s and s.windows_created == 1 and keys == [b"k"]
    assert [p.name for p in s.frames] == ["frame_0001.png", "frame_0002.png"]
    assert not (tmp_path / "env").exists()
    assert G.glutGet(G.GLUT_ELAPSED_TIME) == int(2 * 1000 / 60)  # the session's clock, one frame period a frame
