"""Vertex and normal transformation (GL 2.1 sections 2.11 and 2.11.3)."""
from __future__ import annotations

import numpy as np


def homogeneous(positions: np.ndarray) -> np.ndarray:
    """(N, k) object coordinates, k = 2..4, any float dtype -> (N, 4) float64 with the missing
    z = 0 and w = 1 (section 2.7); (N, 4) float64 is returned as it is."""
    if positions.ndim == 2 and positions.shape[1] == 4 and positions.dtype == np.float64:
        return positions
    out = np.zeros((len(positions), 4))
    out[:, 3] = 1.0
    out[:, :positions.shape[1]] = positions
    return out


def eye_from_object(positions: np.ndarray, modelview: np.ndarray) -> np.ndarray:
    """positions (N, 2..4) object coordinates (see homogeneous) -> (N, 4) eye coordinates
    (column-vector convention)."""
    return homogeneous(positions) @ modelview.T


def clip_from_eye(eye: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """eye (N, 4) -> clip (N, 4)."""
    return eye @ projection.T


def eye_normals(normals: np.ndarray, modelview: np.ndarray, normalize: bool, rescale: bool) -> np.ndarray:
    """normals (N, 3) object coordinates -> (N, 3) eye coordinates.

    Section 2.11.3: n_eye = n M^-1 (n as a row vector, M the upper-left 3x3 of the modelview),
    then optionally rescaled by f = 1/sqrt(m31^2 + m32^2 + m33^2) of M^-1's third row, then
    optionally normalised. A singular modelview leaves normals at zero rather than raising.
    """
    upper = modelview[:3, :3]
    try:
        inverse = np.linalg.inv(upper)
    except np.linalg.LinAlgError:
        inverse = np.zeros((3, 3))
    n = normals @ inverse
    if rescale and not normalize:
        row = inverse[2]
        length = float(np.sqrt(row @ row))
        if length > 0.0:
            n = n / length
    if normalize:
        length = np.sqrt(np.einsum("ij,ij->i", n, n))[:, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            n = np.where(length > 0.0, n / np.where(length > 0.0, length, 1.0), 0.0)
    return n
