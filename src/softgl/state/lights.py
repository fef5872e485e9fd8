"""Light sources and the light model (GL 2.1 section 2.14.1, state of table 6.10 and 6.9).

Positions and spot directions are stored in eye coordinates: the spec transforms them by the
modelview matrix current at the time of glLight, not at draw time. Derived values the lighting
equation needs (cos of the cutoff, the unit spot direction) are recomputed once when a light
changes, as Mesa's light.c does, not per vertex.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import defaults as D
from .attrib import groups

LIGHTING = groups("lighting")


def _vec(values) -> np.ndarray:
    return np.array(values, dtype=np.float64)


@dataclass
class Light:
    """One light source. Vectors are float64 numpy arrays; positions in eye coordinates."""
    ambient: np.ndarray = field(default_factory=lambda: _vec(D.LIGHT_AMBIENT), metadata=LIGHTING)
    diffuse: np.ndarray = field(default_factory=lambda: _vec(D.LIGHTN_DIFFUSE), metadata=LIGHTING)
    specular: np.ndarray = field(default_factory=lambda: _vec(D.LIGHTN_SPECULAR), metadata=LIGHTING)
    position: np.ndarray = field(default_factory=lambda: _vec(D.LIGHT_POSITION), metadata=LIGHTING)    # (4,) eye
    spot_direction: np.ndarray = field(default_factory=lambda: _vec(D.SPOT_DIRECTION), metadata=LIGHTING)  # (3,) eye
    spot_exponent: float = field(default=D.SPOT_EXPONENT, metadata=LIGHTING)
    spot_cutoff: float = field(default=D.SPOT_CUTOFF, metadata=LIGHTING)
    constant_attenuation: float = field(default=D.CONSTANT_ATTENUATION, metadata=LIGHTING)
    linear_attenuation: float = field(default=D.LINEAR_ATTENUATION, metadata=LIGHTING)
    quadratic_attenuation: float = field(default=D.QUADRATIC_ATTENUATION, metadata=LIGHTING)
    enabled: bool = field(default=False, metadata=groups("lighting", "enable"))

    @classmethod
    def default(cls, index: int) -> "Light":
        light = cls()
        if index == 0:
            light.diffuse = _vec(D.LIGHT0_DIFFUSE)
            light.specular = _vec(D.LIGHT0_SPECULAR)
        return light

    # Derived values, recomputed from the stored state on demand (cheap, a handful of floats).
    @property
    def is_positional(self) -> bool:
        return self.position[3] != 0.0

    @property
    def is_spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def cos_spot_cutoff(self) -> float:
        return math.cos(math.radians(self.spot_cutoff))

    @property
    def unit_spot_direction(self) -> np.ndarray:
        # Section 2.14.1 uses the unit-length spot direction s_dli.
        norm = float(np.linalg.norm(self.spot_direction))
        return self.spot_direction / norm if norm > 0.0 else self.spot_direction.copy()


@dataclass
class LightModel:
    ambient: np.ndarray = field(default_factory=lambda: _vec(D.LIGHT_MODEL_AMBIENT))
    local_viewer: bool = D.LIGHT_MODEL_LOCAL_VIEWER
    two_side: bool = D.LIGHT_MODEL_TWO_SIDE
    separate_specular: bool = D.LIGHT_MODEL_SEPARATE_SPECULAR
    # softgl extension: "half_vector" (OpenGL's (n.h)^s) or "reflection" (the lecture's (R.V)^s).
    specular_model: str = D.LIGHT_MODEL_SPECULAR_MODEL


def default_lights() -> list[Light]:
    return [Light.default(i) for i in range(D.MAX_LIGHTS)]
