"""The viewer as a GLUT program, driven headless through softgl.GLUT's event queue, and
the ``softgl view`` command line."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from conformance.softgl_side import require_softgl

import softgl.GLUT as G
from softgl.glut import session as glut_session
from softgl.viewer import Settings, Viewer, get_scene, render_offscreen

W, H = 80, 60


@pytest.fixture
def headless(tmp_path, monkeypatch):
    monkeypatch.setenv("SOFTGL_HEADLESS", "1")
    monkeypatch.setenv("SOFTGL_OUT", str(tmp_path / "frames"))
    monkeypatch.setenv("SOFTGL_FRAMES", "10")
    glut_session.reset()
    yield tmp_path / "frames"
    glut_session.reset()


def _frames(out):
    from PIL import Image

    return [np.asarray(Image.open(p).convert("RGB")) for p in sorted(out.glob("frame_*.png"))]


def test_keys_and_drags_reach_the_picture_and_the_status_line(headless):
    require_softgl()
    G.glutInit(["view"])
    viewer = Viewer(get_scene("sphere"), W, H)
    wid = viewer.open()
    # shift + left drag moves the light; a plain left drag turns the object; keys as bytes
    for event in [
        ("Keyboard", b"p", 5, 5), ("Keyboard", b"r", 5, 5), ("Keyboard", b"+", 5, 5), ("Keyboard", b"2", 5, 5),
        ("Mouse", G.GLUT_LEFT_BUTTON, G.GLUT_DOWN, 40, 30), ("Motion", 50, 30), ("Motion", 60, 40),
        ("Mouse", G.GLUT_LEFT_BUTTON, G.GLUT_UP, 60, 40),
    ]:
        glut_session.current().queue_event(wid, *event)
    glut_session.current().queue_event(wid, "Mouse", G.GLUT_LEFT_BUTTON, G.GLUT_DOWN, 10, 10, modifiers=G.GLUT_ACTIVE_SHIFT)
    glut_session.current().queue_event(wid, "Motion", 30, 14)
    glut_session.current().queue_event(wid, "Mouse", G.GLUT_LEFT_BUTTON, G.GLUT_UP, 30, 14, modifiers=G.GLUT_ACTIVE_SHIFT)
    G.glutMainLoop()
    want = Settings(shade_model="phong", specular_model="reflection", lights=(True, True) + (False,) * 6,
                    shininess=64.0, rotation=(5.0, 10.0), light=(10.0, 2.0))
    assert viewer.settings == want
    frames = _frames(headless)
    assert len(frames) == 1  # every event came before the first display; nothing posted since
    assert np.array_equal(frames[0], render_offscreen("sphere", want, W, H))
    from softgl.glut.window import status_line

    status = status_line(wid)
    assert status.startswith("sphere | Phong | reflection | lights 1 2 | shininess 64 | object 5,10 | light 10,2 | ")
    assert status.endswith(" ms)") and " fps (" in status


def test_quit_key_leaves_the_loop(headless):
    require_softgl()
    G.glutInit(["view"])
    viewer = Viewer(get_scene("torus"), W, H, spin=True)  # spinning: never idle on its own
    wid = viewer.open()
    glut_session.current().queue_event(wid, "Keyboard", b"q", 0, 0)
    glut_session.current().queue_event(wid, "Keyboard", b"f", 0, 0)  # not delivered: the loop is left at q
    G.glutMainLoop()
    assert viewer.settings.shade_model == "smooth" and viewer.frames == 0


def test_spin_turns_the_object_each_frame(headless, monkeypatch):
    require_softgl()
    monkeypatch.setenv("SOFTGL_FRAMES", "3")
    G.glutInit(["view"])
    viewer = Viewer(get_scene("torus"), W, H, spin=True)
    viewer.open()
    G.glutMainLoop()
    # frame k shows the object turned k - 1 degrees; the loop ends as frame 3 is presented
    assert viewer.frames == 3 and viewer.settings.rotation == (-60.0, 2.0)
    assert np.array_equal(_frames(headless)[2], render_offscreen("torus", Settings(
        lights=viewer.settings.lights, shininess=32.0, rotation=(-60.0, 2.0)), W, H))


def test_cli_view_without_a_display_says_so():
    env = {"PATH": "/usr/bin:/bin", "SOFTGL_HEADLESS": "1"}
    proc = subprocess.run([sys.executable, "-m", "softgl", "view", "sphere"], capture_output=True, text=True,
                          timeout=120, env=env)
    assert proc.returncode == 1
    assert proc.stderr.startswith("softgl view: error: no display")


def test_cli_view_rejects_bad_arguments():
    for argv in (["view", "cube"], ["view", "--size", "12"], ["view", "materials", "--material", "unobtainium"]):
        proc = subprocess.run([sys.executable, "-m", "softgl", *argv], capture_output=True, text=True, timeout=120,
                              env={"PATH": "/usr/bin:/bin", "SOFTGL_HEADLESS": "1"})
        assert proc.returncode == 2, argv
        assert proc.stderr.splitlines()[-1].startswith("softgl view: error: "), proc.stderr
