"""Vectors shorter than GL reads: glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1)) and the like.

C GL reads 4 (or 3) values whatever PyOpenGL was given; this measures what PyOpenGL + Mesa make
of a short one (set on Mesa, read back with glGet) and requires the same of softgl. In practice
the missing components are 0: a 3-element position is directional (w = 0)."""
from __future__ import annotations

import numpy as np
import pytest

from tests.conformance.compare import assert_images_match
from tests.conformance.mesa import mesa_run, render_mesa, require_mesa
from tests.conformance.scenes import camera, draw_sphere
from tests.conformance.softgl_side import render_softgl, softgl_run

VECTORS = ((0.5, 0.25, 0.75), (0.5, -0.25), (0.75,))
INT_VECTORS = ((2 ** 30, 2 ** 29, 2 ** 28), (2 ** 30,))
LIGHT_VECTORS = ("GL_POSITION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_SPOT_DIRECTION")
MATERIAL_VECTORS = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_COLOR_INDEXES")


def _cases():
    for values in VECTORS:
        for pname in LIGHT_VECTORS:
            yield f"glLightfv {pname} {values}", _light("glLightfv", pname, values)
        for pname in MATERIAL_VECTORS:
            yield f"glMaterialfv {pname} {values}", _material("glMaterialfv", pname, values)
        yield f"glMaterialfv GL_AMBIENT_AND_DIFFUSE {values}", _material("glMaterialfv", "GL_AMBIENT_AND_DIFFUSE",
                                                                         values, read="GL_DIFFUSE")
        yield f"glLightModelfv {values}", _model("glLightModelfv", values)
    for values in INT_VECTORS:
        for pname in LIGHT_VECTORS:
            yield f"glLightiv {pname} {values}", _light("glLightiv", pname, values)
        for pname in ("GL_DIFFUSE", "GL_EMISSION"):
            yield f"glMaterialiv {pname} {values}", _material("glMaterialiv", pname, values)
        yield f"glLightModeliv {values}", _model("glLightModeliv", values)


def _light(function, pname, values):
    def step(GL):
        GL.glLightfv(GL.GL_LIGHT1, getattr(GL, pname), (9.0, 9.0, 9.0, 9.0)[:3 if pname == "GL_SPOT_DIRECTION" else 4])
        getattr(GL, function)(GL.GL_LIGHT1, getattr(GL, pname), values)
        return GL.glGetLightfv(GL.GL_LIGHT1, getattr(GL, pname))
    return step


def _material(function, pname, values, read=None):
    def step(GL):
        getattr(GL, function)(GL.GL_FRONT, getattr(GL, pname), values)
        return GL.glGetMaterialfv(GL.GL_FRONT, getattr(GL, read or pname))
    return step


def _model(function, values):
    def step(GL):
        getattr(GL, function)(GL.GL_LIGHT_MODEL_AMBIENT, values)
        return GL.glGetFloatv(GL.GL_LIGHT_MODEL_AMBIENT)
    return step


CASES = dict(_cases())


@pytest.mark.parametrize("name", list(CASES))
def test_short_vector_reads_back_as_on_mesa(name):
    require_mesa()
    mesa = mesa_run([CASES[name]])[0]
    ours = softgl_run([CASES[name]])[0]
    assert ours.error == mesa.error == 0
    assert np.allclose(ours.value, mesa.value, rtol=1e-6, atol=0.0), f"softgl {ours.value}, Mesa {mesa.value}"


def test_three_element_position_is_directional_after_the_modelview():
    """Section 2.14.1: the position is transformed when specified; with w = 0 the translation
    has no effect, so Mesa reports (1, 1, 1, 0) after a translation."""
    require_mesa()

    def step(GL):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glTranslatef(5.0, -3.0, 2.0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 1.0, 1.0))
        return GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_POSITION)

    mesa = mesa_run([step])[0].value
    assert np.allclose(mesa, [1.0, 1.0, 1.0, 0.0])
    assert np.allclose(softgl_run([step])[0].value, mesa)


def _lit_by_short_vectors(GL, GLU):
    camera(GL, GLU, 96, 72)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.3, 0.6, 2.0))       # directional: w = 0
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.9, 0.8, 0.7))        # alpha 0
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1))          # blue and alpha 0
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.2, 0.7, 0.3))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.5, 0.5, 0.5))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SHININESS, 30.0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0))
    draw_sphere(GL, 1.2, 20, 14)


def test_short_vectors_light_a_sphere_like_mesa():
    require_mesa()
    assert_images_match(render_softgl(_lit_by_short_vectors, 96, 72), render_mesa(_lit_by_short_vectors, 96, 72),
                        "short_vectors")
