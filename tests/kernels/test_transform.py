"""kernels/transform.py against its numpy twin (pipeline/transform.py) and by hand."""
from __future__ import annotations

import numpy as np
import pytest

from softgl.kernels.transform import DrawMatrices, VertexFlags, transform
from softgl.pipeline.transform import clip_from_eye, eye_from_object, eye_normals
from softgl.state.matrices import frustum, rotation, scaling, translation


def _draws(rng, count):
    sizes = rng.integers(0, 9, count)
    starts = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    modelviews = np.array([translation(*rng.normal(size=3)) @ rotation(rng.uniform(0, 360), *rng.normal(size=3))
                           @ scaling(*rng.uniform(0.3, 3.0, 3)) for _ in range(count)])
    projections = np.array([frustum(-1, 1, -1, 1, rng.uniform(0.5, 2), 20) for _ in range(count)])
    return DrawMatrices(starts, modelviews, projections)


@pytest.mark.parametrize("normalize,rescale", [(False, False), (True, False), (False, True), (True, True)])
def test_each_draw_as_the_numpy_stages(normalize, rescale):
    rng = np.random.default_rng(3)
    m = _draws(rng, 12)
    n = int(m.starts[-1])
    positions = np.concatenate([rng.normal(size=(n, 3)) * 3, rng.uniform(0.5, 2, (n, 1))], axis=1)
    normals = rng.normal(size=(n, 3))
    eye, clip, nrm = transform(positions, normals, m, VertexFlags(normalize, rescale))
    for d in range(12):
        rows = slice(m.starts[d], m.starts[d + 1])
        want_eye = eye_from_object(positions[rows], m.modelviews[d])
        np.testing.assert_allclose(eye[rows], want_eye, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(clip[rows], clip_from_eye(want_eye, m.projections[d]), rtol=1e-12, atol=1e-11)
        np.testing.assert_allclose(nrm[rows], eye_normals(normals[rows], m.modelviews[d], normalize, rescale),
                                   rtol=1e-11, atol=1e-12)


def test_a_vertex_gets_the_same_bits_whatever_it_is_drawn_with():
    # What lets recorded draws run together with the image of drawing each call at once.
    rng = np.random.default_rng(5)
    m = _draws(rng, 6)
    n = int(m.starts[-1])
    positions = np.concatenate([rng.normal(size=(n, 3)), np.ones((n, 1))], axis=1)
    normals = rng.normal(size=(n, 3))
    together = transform(positions, normals, m, VertexFlags(True, False))
    for d in range(6):
        rows = slice(m.starts[d], m.starts[d + 1])
        alone = transform(positions[rows], normals[rows],
                          DrawMatrices(np.array([0, rows.stop - rows.start]), m.modelviews[d:d + 1],
                                       m.projections[d:d + 1]), VertexFlags(True, False))
        for a, b in zip(together, alone):
            np.testing.assert_array_equal(a[rows], b)


def test_by_hand():
    # Section 2.11.3: normals transform by the inverse transpose. A scale (2, 1, 1) maps the
    # normal (1, 1, 0) to (1/2, 1, 0); with GL_NORMALIZE it is (1, 2, 0)/sqrt(5). A singular
    # modelview leaves the normal zero.
    m = DrawMatrices(np.array([0, 1, 2]), np.array([scaling(2.0, 1.0, 1.0), scaling(0.0, 1.0, 1.0)]),
                     np.array([np.eye(4), np.eye(4)]))
    eye, clip, nrm = transform(np.array([[1.0, 2.0, 3.0, 1.0]] * 2), np.array([[1.0, 1.0, 0.0]] * 2),
                               m, VertexFlags(False, False))
    np.testing.assert_array_equal(eye[0], [2.0, 2.0, 3.0, 1.0])
    np.testing.assert_array_equal(clip[0], eye[0])
    np.testing.assert_array_equal(nrm[0], [0.5, 1.0, 0.0])
    np.testing.assert_array_equal(nrm[1], [0.0, 0.0, 0.0])
    _, _, unit = transform(np.array([[1.0, 2.0, 3.0, 1.0]]), np.array([[1.0, 1.0, 0.0]]),
                           DrawMatrices(np.array([0, 1]), m.modelviews[:1], m.projections[:1]), VertexFlags(True, False))
    np.testing.assert_allclose(unit[0], np.array([1.0, 2.0, 0.0]) / np.sqrt(5.0), rtol=1e-15)
