"""Shading models: what each triangle corner carries to the rasteriser (GL 2.1 section 2.14.7).

- flat: the provoking vertex's lit colour on all three corners;
- smooth (Gouraud): each vertex's lit colour, interpolated;
- phong (softgl extension): eye position, eye normal and colour, interpolated, lit per fragment
  by kernels/phong.py with the same equation as pipeline/lighting.py.

This module also packs the lighting state into the flat arrays the Phong kernel reads.
"""
from __future__ import annotations

import numpy as np

from ..state.lights import Light, LightModel
from ..state.material import ColorMaterial, Material

_TRACKABLE = ("ambient", "diffuse", "specular", "emission")


def _light_vector(position: np.ndarray) -> list[float]:
    """The light's [12:16] slots: (x/w, y/w, z/w, 1) for a positional light, the unit direction
    and 0 for a directional one, computed once per draw as pipeline/lighting.py does per vertex."""
    x, y, z, w = (float(v) for v in position)
    if w != 0.0:
        return [x / w, y / w, z / w, 1.0]
    length = float(np.sqrt(x * x + y * y + z * z))
    inv = 1.0 / length if length > 0.0 else 0.0
    return [x * inv, y * inv, z * inv, 0.0]


def pack_lights(lights: list[Light]) -> np.ndarray:
    """Enabled lights as (L, 25) rows (layout in kernels/phong.py)."""
    rows = []
    for light in lights:
        if not light.enabled:
            continue
        rows.append(np.concatenate([
            light.ambient, light.diffuse, light.specular, _light_vector(light.position),
            light.unit_spot_direction,
            [light.spot_exponent, light.cos_spot_cutoff, 1.0 if light.is_spot else 0.0,
             light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation]]))
    return np.array(rows, dtype=np.float64).reshape(-1, 25)


def pack_materials(front: Material, back: Material) -> np.ndarray:
    """(2, 17): front then back [ambient, diffuse, specular, emission, shininess]."""
    return np.array([np.concatenate([m.ambient, m.diffuse, m.specular, m.emission, [m.shininess]])
                     for m in (front, back)])


def pack_tracked(color_material: ColorMaterial) -> np.ndarray:
    """(2, 4) bool: which of ambient/diffuse/specular/emission follow the colour, per face."""
    return np.array([[name in color_material.tracked(face) for name in _TRACKABLE]
                     for face in ("front", "back")])


def pack_model(model: LightModel) -> np.ndarray:
    return np.array([*model.ambient, float(model.local_viewer), float(model.separate_specular),
                     float(model.specular_model == "reflection"), 0.0])


def flat_corners(per_vertex: np.ndarray, provoking: np.ndarray) -> np.ndarray:
    """(T, 3, K): the provoking vertex's values on every corner (section 2.14.7)."""
    return np.repeat(per_vertex[provoking][:, None, :], 3, axis=1)


def smooth_corners(per_vertex: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """(T, 3, K): each corner's own values, to be interpolated."""
    return per_vertex[corners]
