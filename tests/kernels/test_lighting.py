"""kernels/lighting.py (light_point, per vertex through light_vertices) against its numpy twin
pipeline/lighting.py, over every term of the section 2.14.1 equation; the twin is itself
checked against Mesa (tests/conformance) and by hand (tests/pipeline/test_lighting.py)."""
from __future__ import annotations

import numpy as np
import pytest

import softgl
from softgl import GL
from softgl.kernels.lighting import light_vertices
from softgl.pipeline.lighting import light_batch
from softgl.pipeline.shading import pack_lights, pack_materials, pack_model, pack_tracked


def _state(rng, two_side: bool, separate: bool, local: bool, tracked):
    ctx = softgl.Context(4, 4).make_current()
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.05, 0.2, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local))
    if separate:
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    for i, position in enumerate([(1.0, 2.0, 3.0, 1.0), (-0.5, 0.3, 1.0, 0.0), (0.0, 0.0, 2.0, 0.5)]):
        light = GL.GL_LIGHT0 + i
        GL.glEnable(light)
        GL.glLightfv(light, GL.GL_POSITION, position)
        GL.glLightfv(light, GL.GL_AMBIENT, tuple(rng.uniform(0, 0.3, 3)) + (1.0,))
        GL.glLightfv(light, GL.GL_DIFFUSE, tuple(rng.uniform(0, 1, 3)) + (1.0,))
        GL.glLightfv(light, GL.GL_SPECULAR, tuple(rng.uniform(0, 1, 3)) + (1.0,))
    GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, 0.2)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, 0.05)
    GL.glLightf(GL.GL_LIGHT2, GL.GL_SPOT_CUTOFF, 50.0)
    GL.glLightf(GL.GL_LIGHT2, GL.GL_SPOT_EXPONENT, 3.0)
    GL.glLightfv(GL.GL_LIGHT2, GL.GL_SPOT_DIRECTION, (0.1, -0.2, -1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.8, 0.7, 0.6, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 17.0)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_EMISSION, (0.05, 0.0, 0.02, 1.0))
    GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.2, 0.9, 0.3, 0.5))
    GL.glMaterialfv(GL.GL_BACK, GL.GL_SPECULAR, (0.3, 0.3, 0.9, 1.0))
    if tracked is not None:
        GL.glColorMaterial(GL.GL_FRONT_AND_BACK, tracked)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    return ctx.state


@pytest.mark.parametrize("seed", range(8))
def test_light_vertices_equals_the_numpy_equation(seed):
    rng = np.random.default_rng(seed)
    tracked = [None, GL.GL_AMBIENT_AND_DIFFUSE, GL.GL_SPECULAR, GL.GL_EMISSION][seed % 4]
    state = _state(rng, two_side=seed % 2 == 1, separate=seed % 3 == 0, local=seed % 4 < 2, tracked=tracked)
    n = 500
    eye = np.concatenate([rng.normal(size=(n, 3)) * 2, rng.uniform(0.5, 2.0, (n, 1))], axis=1)
    eye[::7, 3] = 0.0                              # points at infinity: x, y, z used as they are
    normals = rng.normal(size=(n, 3)) * rng.uniform(0.5, 2.0, (n, 1))   # not unit: used as given
    colors = rng.uniform(0, 1, (n, 4))
    model = state.light_model
    fp, fs, bp, bs = light_batch(eye, normals, colors, state.lights, model, state.front_material,
                                 state.back_material, state.color_material)
    out = np.empty((n, 16 if model.two_side else 8))
    light_vertices(eye, normals, colors, pack_lights(state.lights),
                   pack_materials(state.front_material, state.back_material), pack_tracked(state.color_material),
                   pack_model(model), bool(model.two_side), True, out)
    faces = [(fp, fs)] + ([(bp, bs)] if model.two_side else [])
    for k, (primary, secondary) in enumerate(faces):
        np.testing.assert_allclose(out[:, 8 * k:8 * k + 4], primary, rtol=0, atol=1e-12)
        np.testing.assert_allclose(out[:, 8 * k + 4:8 * k + 7], secondary[:, :3], rtol=0, atol=1e-12)
        assert (out[:, 8 * k + 7] == 0.0).all()
    assert 0.05 < fp[:, :3].mean() < 0.95              # a lit, unsaturated test
