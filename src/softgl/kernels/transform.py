"""Vertex and normal transformation (GL 2.1 sections 2.11, 2.11.3) for many draws in one pass,
each by its own matrices: the vertex kernel of the batched triangle route (pipeline/draw.py).

Its numpy twin is pipeline/transform.py (eye_from_object, clip_from_eye, eye_normals);
tests/kernels/test_transform.py checks the two agree. Every vertex's result is computed by the
same operations in the same order whatever draws it is transformed with, which is what lets
recorded draws run together with images bit-identical to drawing each call at once.
"""
from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np


class DrawMatrices(NamedTuple):
    """The matrices of D draws whose vertices lie one after the other: draw d owns vertex rows
    starts[d]..starts[d + 1] - 1 (starts (D + 1,) int64), transformed by modelviews[d] and
    projections[d] ((D, 4, 4) float64, column-vector convention as state/matrices.py)."""
    starts: np.ndarray
    modelviews: np.ndarray
    projections: np.ndarray


class VertexFlags(NamedTuple):
    """glEnable(GL_NORMALIZE) and glEnable(GL_RESCALE_NORMAL) (section 2.11.3)."""
    normalize: bool
    rescale: bool


@numba.njit(cache=True, error_model="numpy")
def _normal_matrix(m, out):
    """out = the inverse of m's upper-left 3x3 (its adjugate over its determinant); zeros when it
    is singular (pipeline.transform.eye_normals)."""
    a, b, c = m[0, 0], m[0, 1], m[0, 2]
    d, e, f = m[1, 0], m[1, 1], m[1, 2]
    g, h, k = m[2, 0], m[2, 1], m[2, 2]
    c00, c01, c02 = e * k - f * h, f * g - d * k, d * h - e * g
    det = a * c00 + b * c01 + c * c02
    if det == 0.0:
        out[:, :] = 0.0
        return
    out[0, 0], out[0, 1], out[0, 2] = c00 / det, (c * h - b * k) / det, (b * f - c * e) / det
    out[1, 0], out[1, 1], out[1, 2] = c01 / det, (a * k - c * g) / det, (c * d - a * f) / det
    out[2, 0], out[2, 1], out[2, 2] = c02 / det, (b * g - a * h) / det, (a * e - b * d) / det


@numba.njit(cache=True, error_model="numpy")
def transform_draws(positions, normals, starts, modelviews, projections, normalize, rescale,
                    eye, clip, eye_normals):
    """positions (N, 4) and normals (N, 3) float64 object coordinates -> eye (N, 4), clip (N, 4)
    and eye normals (N, 3): eye = M p, clip = P eye, n_eye = n M^-1 (n a row vector, M^-1 of the
    upper 3x3), divided by the length of M^-1's third row with rescale (and not normalize), or
    normalised (zero stays zero) with normalize."""
    inverse = np.empty((3, 3))
    for d in range(len(starts) - 1):
        m = modelviews[d]
        p = projections[d]
        _normal_matrix(m, inverse)
        scale = 1.0
        if rescale and not normalize:
            length = np.sqrt(inverse[2, 0] * inverse[2, 0] + inverse[2, 1] * inverse[2, 1]
                             + inverse[2, 2] * inverse[2, 2])
            if length > 0.0:
                scale = length
        for i in range(starts[d], starts[d + 1]):
            x, y, z, w = positions[i, 0], positions[i, 1], positions[i, 2], positions[i, 3]
            for r in range(4):
                eye[i, r] = m[r, 0] * x + m[r, 1] * y + m[r, 2] * z + m[r, 3] * w
            ex, ey, ez, ew = eye[i, 0], eye[i, 1], eye[i, 2], eye[i, 3]
            for r in range(4):
                clip[i, r] = p[r, 0] * ex + p[r, 1] * ey + p[r, 2] * ez + p[r, 3] * ew
            nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
            for j in range(3):
                eye_normals[i, j] = (nx * inverse[0, j] + ny * inverse[1, j] + nz * inverse[2, j]) / scale
            if normalize:
                ox, oy, oz = eye_normals[i, 0], eye_normals[i, 1], eye_normals[i, 2]
                length = np.sqrt(ox * ox + oy * oy + oz * oz)
                if length > 0.0:
                    eye_normals[i, 0], eye_normals[i, 1], eye_normals[i, 2] = ox / length, oy / length, oz / length
                else:
                    eye_normals[i, 0], eye_normals[i, 1], eye_normals[i, 2] = 0.0, 0.0, 0.0


def transform(positions: np.ndarray, normals: np.ndarray, matrices: DrawMatrices, flags: VertexFlags):
    """transform_draws on new arrays: (eye (N, 4), clip (N, 4), eye normals (N, 3))."""
    n = len(positions)
    eye, clip, eye_normals = np.empty((n, 4)), np.empty((n, 4)), np.empty((n, 3))
    transform_draws(np.ascontiguousarray(positions, np.float64), np.ascontiguousarray(normals, np.float64),
                    np.ascontiguousarray(matrices.starts, np.int64),
                    np.ascontiguousarray(matrices.modelviews, np.float64),
                    np.ascontiguousarray(matrices.projections, np.float64),
                    bool(flags.normalize), bool(flags.rescale), eye, clip, eye_normals)
    return eye, clip, eye_normals
