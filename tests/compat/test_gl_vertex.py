"""softgl.compat.gl_vertex: the current vertex state around array draws, against Mesa."""
from __future__ import annotations

import numpy as np
import pytest

from tests.conformance import fuzz
from tests.conformance.mesa import mesa_run, require_mesa
from tests.conformance.softgl_side import softgl_run

CASES = {
    "draw_arrays_colors": ("GL_TRIANGLES", 6, 0, 6, False, True, False, 1),
    "draw_elements_colors": ("GL_TRIANGLES", 6, 0, 6, False, True, True, 1),
    "points_normals_colors": ("GL_POINTS", 3, 0, 3, True, True, False, 2),
}


@pytest.mark.parametrize("color_material", [False, True])
@pytest.mark.parametrize("case", sorted(CASES))
def test_current_color_and_material_after_array_draws_match_mesa(case, color_material):
    require_mesa()
    steps = [fuzz.step("glColor4f", (0.25, 0.5, 0.75, 1.0))]
    if color_material:
        steps.append(fuzz.step("glEnable", ("GL_COLOR_MATERIAL",)))
    steps += [fuzz.step("arrays", CASES[case]),
              fuzz.step("glGetFloatv", ("GL_CURRENT_COLOR",)), fuzz.step("glGetFloatv", ("GL_CURRENT_NORMAL",)),
              fuzz.step("glGetMaterialfv", ("GL_FRONT", "GL_DIFFUSE"))]
    mesa, ours = mesa_run(steps), softgl_run(steps)
    for m, s in zip(mesa[-3:], ours[-3:]):
        assert m.error == s.error == 0
        np.testing.assert_allclose(s.value, m.value, atol=1e-6)
    np.testing.assert_allclose(ours[-3].value, (0.25, 0.5, 0.75, 1.0))  # unchanged by the draw
