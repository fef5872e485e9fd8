"""softgl.compat.core: the current context is per thread, as in GL and PyOpenGL."""
from __future__ import annotations

import threading

import numpy as np
import pytest

import softgl
from softgl.GL import (GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST, GL_LIGHT0, GL_LIGHTING,
                       NoContextError, glClear, glClearColor, glEnable, glFinish, glGetFloatv, GL_COLOR_CLEAR_VALUE)
from softgl.GLUT import glutSolidSphere, glutSolidTeapot


def _scene(name: str):
    clear = {"teapot": (0.2, 0.0, 0.0), "sphere": (0.0, 0.0, 0.3)}[name]
    glClearColor(*clear, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    if name == "teapot":
        glutSolidTeapot(0.5)
    else:
        glutSolidSphere(0.6, 24, 24)
    glFinish()


def _render_alone(name: str) -> np.ndarray:
    with softgl.Context(160, 120) as ctx:
        _scene(name)
        return ctx.image()


def test_two_threads_render_different_scenes_at_once():
    expected = {name: _render_alone(name) for name in ("teapot", "sphere")}
    assert not np.array_equal(expected["teapot"], expected["sphere"])
    got: dict[str, list[np.ndarray]] = {"teapot": [], "sphere": []}
    errors: list[BaseException] = []
    start = threading.Barrier(2)

    def worker(name: str) -> None:
        try:
            with softgl.Context(160, 120) as ctx:
                start.wait()
                for _ in range(20):  # interleave many draws with the other thread's
                    _scene(name)
                    got[name].append(ctx.image())
        except BaseException as exc:  # noqa: BLE001 (reported by the main thread)
            errors.append(exc)

    threads = [threading.Thread(target=worker, args=(name,)) for name in got]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    for name, images in got.items():
        assert len(images) == 20
        for image in images:
            np.testing.assert_array_equal(image, expected[name])


def test_a_context_current_in_one_thread_is_not_current_in_another():
    seen: list[object] = []
    with softgl.Context(4, 4):
        glClearColor(0.25, 0.5, 0.75, 1.0)

        def other_thread() -> None:
            try:
                glGetFloatv(GL_COLOR_CLEAR_VALUE)
                seen.append("no error")
            except NoContextError as exc:
                seen.append(exc)

        t = threading.Thread(target=other_thread)
        t.start()
        t.join()
        assert isinstance(seen[0], NoContextError)
        np.testing.assert_allclose(glGetFloatv(GL_COLOR_CLEAR_VALUE), (0.25, 0.5, 0.75, 1.0))


def test_no_context_is_one_clear_line():
    seen: list[BaseException] = []

    def no_context() -> None:
        try:
            glClear(GL_COLOR_BUFFER_BIT)
        except NoContextError as exc:
            seen.append(exc)

    with softgl.Context(4, 4):  # current in the main thread only
        t = threading.Thread(target=no_context)
        t.start()
        t.join()
    assert len(seen) == 1 and "no current softgl context" in str(seen[0]) and "\n" not in str(seen[0])
