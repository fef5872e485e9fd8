"""Smoke test of the benchmark suite (benchmarks/): every code path of ``make bench`` runs
once on tiny scenes, so it cannot rot -- no timing assertions. Plus the facts the
benchmark's scenes and its Mesa-side Phong shader rest on, checked against freeglut's
mesh (as reproduced by softgl.geometry, itself tested against freeglut) and against
Mesa's own fixed-function lighting.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks import scenes  # noqa: E402


def _need_mesa() -> None:
    try:
        from benchmarks.mesa_side import MesaContext

        MesaContext(4, 4).destroy()
    except Exception as exc:  # pragma: no cover - depends on the machine
        if os.environ.get("CI"):
            pytest.fail(f"OSMesa required under CI: {exc!r}", pytrace=False)
        pytest.skip(f"OSMesa unavailable: {exc!r}")


def test_teapot_indices_are_freeglut_order():
    # Where the 16-bit indices do not wrap, ours are exactly glutSolidTeapot's.
    from softgl.geometry.glut_shapes import teapot_mesh

    for n in (3, 11):
        np.testing.assert_array_equal(scenes.teapot_indices(n), teapot_mesh(2.0, n)[0].indices)
    assert scenes.teapot(11).indices.dtype == np.uint16
    assert len(scenes.teapot(31).indices) == 3 * 57_600


def test_sphere_is_closed_outward_and_counted():
    m = scenes.sphere(6)
    tri = m.indices.reshape(-1, 3).astype(np.int64)
    assert len(tri) == 4 * 6 ** 2 == scenes.Case(6, mesh="sphere").triangles
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-6)
    assert np.allclose(m.positions, m.normals * scenes.SPHERE_RADIUS, atol=1e-5)
    p = m.positions[tri].astype(np.float64)
    face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    area = np.linalg.norm(face, axis=1)
    live = area > 1e-6
    assert live.sum() == len(tri) - 2 * 12       # one degenerate triangle per pole quad
    # CCW seen from outside: the face normal points away from the centre.
    assert (np.einsum("ij,ij->i", face[live], p[live].mean(axis=1)) > 0).all()


def test_phong_shader_equals_mesa_fixed_function_on_points():
    """A GL_POINTS fragment gets its vertex's eye position and normal unchanged, so the
    per-fragment shader and Mesa's per-vertex lighting see identical inputs: the colours must
    agree to rounding. Exercises positional + directional lights, attenuation, a spot light,
    local viewer, specular with shininess, emission and scene ambient."""
    _need_mesa()
    from OpenGL import GL

    from benchmarks import phong_shader
    from benchmarks.mesa_side import MesaContext

    W = H = 16
    rng = np.random.default_rng(7)
    xy = np.stack(np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5), axis=-1).reshape(-1, 2)
    n = rng.normal(size=(len(xy), 3))
    n[:, 2] = np.abs(n[:, 2]) + 0.2                     # mostly towards the viewer, some grazing
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    z = rng.uniform(-3.0, -1.5, len(xy))

    def draw(use_shader: bool) -> np.ndarray:
        c = MesaContext(W, H)
        try:
            GL.glViewport(0, 0, W, H)
            GL.glMatrixMode(GL.GL_PROJECTION)
            GL.glLoadIdentity()
            GL.glOrtho(0, W, 0, H, 0.5, 10.0)
            GL.glMatrixMode(GL.GL_MODELVIEW)
            GL.glLoadIdentity()
            GL.glEnable(GL.GL_LIGHTING)
            GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.05, 0.0, 1.0))
            GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
            GL.glEnable(GL.GL_LIGHT0)
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (4.0, 12.0, 2.0, 1.0))
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.9, 0.6, 0.3, 1.0))
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
            GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, 0.02)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, 0.001)
            GL.glEnable(GL.GL_LIGHT2)
            GL.glLightfv(GL.GL_LIGHT2, GL.GL_POSITION, (-1.0, 0.5, 1.0, 0.0))
            GL.glLightfv(GL.GL_LIGHT2, GL.GL_DIFFUSE, (0.2, 0.3, 0.7, 1.0))
            GL.glLightfv(GL.GL_LIGHT2, GL.GL_AMBIENT, (0.05, 0.05, 0.1, 1.0))
            GL.glEnable(GL.GL_LIGHT5)
            GL.glLightfv(GL.GL_LIGHT5, GL.GL_POSITION, (8.0, 8.0, 6.0, 1.0))
            GL.glLightfv(GL.GL_LIGHT5, GL.GL_SPOT_DIRECTION, (0.0, 0.0, -1.0))
            GL.glLightf(GL.GL_LIGHT5, GL.GL_SPOT_CUTOFF, 30.0)
            GL.glLightf(GL.GL_LIGHT5, GL.GL_SPOT_EXPONENT, 4.0)
            GL.glLightfv(GL.GL_LIGHT5, GL.GL_DIFFUSE, (0.0, 0.7, 0.2, 1.0))
            GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
            GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20.0)
            GL.glMaterialfv(GL.GL_FRONT, GL.GL_EMISSION, (0.05, 0.0, 0.05, 1.0))
            if use_shader:
                phong_shader.use_for_current_state(GL)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glBegin(GL.GL_POINTS)
            for (x, y), nn, zz in zip(xy, n, z):
                GL.glNormal3f(*nn)
                GL.glVertex3f(x, y, zz)
            GL.glEnd()
            GL.glFinish()
            return np.asarray(c.buf).copy()
        finally:
            c.destroy()

    fixed, shaded = draw(False), draw(True)
    assert (fixed[..., 3] == 255).all()                 # every pixel got its point
    assert len(np.unique(fixed[..., :3].reshape(-1, 3), axis=0)) > 100   # a varied scene
    assert np.abs(fixed.astype(int) - shaded.astype(int)).max() <= 1


def test_make_bench_tiny_runs_every_path(tmp_path):
    """``run.py --tiny``: all cases on both engines, 1 repeat, the Markdown written."""
    _need_mesa()
    from benchmarks import run

    out = tmp_path / "latest.md"
    assert run.main(["--tiny", "--out", str(out)]) == 0
    text = out.read_text()
    for heading in ("| case | softgl | mesa | mesa-1t |", "## Scaling", "## Start-up and memory",
                    "## Where softgl's frame time goes"):
        assert heading in text
    gouraud = [line for line in text.splitlines() if "Gouraud" in line and line.startswith("| teapot")]
    assert len(gouraud) == 6
    for line in gouraud:
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert all(float(v) > 0 for v in cells[1:4]), line   # softgl, mesa, mesa-1t all measured
    assert "CPU:" in text and "Mesa:" in text


def test_phong_not_implemented_is_reported_not_raised(monkeypatch):
    """Until glShadeModel(GL_PHONG_SOFTGL) works it raises GLError: the case reads
    "n/a (not implemented)" and the other engines still run."""
    from softgl.compat.errors import GLError

    from benchmarks import run, softgl_side

    def refuse() -> None:
        raise GLError("GL_INVALID_ENUM in glShadeModel")

    monkeypatch.setattr(softgl_side, "enable_phong", refuse)
    case = scenes.Case(3, 32, 24, shading="phong")
    times = run.measure([softgl_side.SoftglEngine()], case, run.TINY, lambda msg: None)
    row = run.Row("phong", case, times)
    assert run._cell(row, "softgl") == "n/a (not implemented)"
    assert row.ratio("softgl", "mesa") is None


def test_pyinstrument_profile_names_the_pipeline(tmp_path):
    """``stage_profile.py --pyinstrument`` (used to decide what to optimise): the call tree of a
    tiny frame reaches the pipeline's triangle route and its raster kernel call."""
    from benchmarks.stage_profile import pyinstrument_tree

    out = tmp_path / "tree.txt"
    text = pyinstrument_tree(scenes.Case(3, 64, 48), 40, out)
    assert out.read_text() == text
    assert "draw_triangles" in text and "raster_indexed" in text


@pytest.mark.parametrize("case", [scenes.Case(6, 96, 72, mesh="glut_spheres"),
                                  scenes.Case(12, 96, 72, mesh="glut_cubes"),
                                  scenes.Case(10, 96, 72, mesh="glut_8_lights")], ids=lambda c: c.mesh)
def test_small_draw_scenes_are_the_same_frame_on_both_engines(case):
    """The small-draw cases draw through each engine's own GLUT (softgl.GLUT and freeglut on
    Mesa): the frames they time must be the same picture, and a lit one."""
    _need_mesa()
    from xserver import require_xvfb_and_freeglut

    require_xvfb_and_freeglut()
    from benchmarks.mesa_side import MesaWorker
    from benchmarks.softgl_side import SoftglEngine

    sg = SoftglEngine()
    assert sg.prepare(case.to_json()) is None
    sg.frames(1)
    ours = sg.image()
    with MesaWorker() as worker:
        assert worker.prepare(case.to_json()) is None
        worker.frames(1)
        theirs = np.array(worker.call(op="image")["image"], np.uint8)
    assert (theirs[..., :3].max(axis=-1) > 60).sum() > 100          # lit objects in view
    assert np.abs(ours[..., :3].astype(int) - theirs[..., :3]).max() <= 1
