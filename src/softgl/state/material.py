"""Front and back materials and colour-material tracking (GL 2.1 sections 2.14.1-2.14.3)."""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from . import defaults as D
from .attrib import groups

# The material properties glColorMaterial can make follow the current colour.
COLOR_MATERIAL_MODES = ("ambient", "diffuse", "specular", "emission", "ambient_and_diffuse")
FACES = ("front", "back", "front_and_back")


def _vec(values) -> np.ndarray:
    return np.array(values, dtype=np.float64)


@dataclass
class Material:
    ambient: np.ndarray = field(default_factory=lambda: _vec(D.MATERIAL_AMBIENT))
    diffuse: np.ndarray = field(default_factory=lambda: _vec(D.MATERIAL_DIFFUSE))
    specular: np.ndarray = field(default_factory=lambda: _vec(D.MATERIAL_SPECULAR))
    emission: np.ndarray = field(default_factory=lambda: _vec(D.MATERIAL_EMISSION))
    shininess: float = D.MATERIAL_SHININESS
    color_indexes: np.ndarray = field(default_factory=lambda: _vec(D.MATERIAL_COLOR_INDEXES))

    def copy(self) -> "Material":
        return replace(self, ambient=self.ambient.copy(), diffuse=self.diffuse.copy(),
                       specular=self.specular.copy(), emission=self.emission.copy(),
                       color_indexes=self.color_indexes.copy())


@dataclass
class ColorMaterial:
    enabled: bool = field(default=False, metadata=groups("lighting", "enable"))
    face: str = field(default=D.COLOR_MATERIAL_FACE, metadata=groups("lighting"))      # one of FACES
    mode: str = field(default=D.COLOR_MATERIAL_MODE, metadata=groups("lighting"))      # one of COLOR_MATERIAL_MODES

    def tracked(self, face: str) -> tuple[str, ...]:
        """Material fields of `face` ('front' or 'back') that follow the current colour."""
        if not self.enabled or self.face not in (face, "front_and_back"):
            return ()
        return ("ambient", "diffuse") if self.mode == "ambient_and_diffuse" else (self.mode,)


def apply_color(material: Material, fields: tuple[str, ...], color: np.ndarray) -> None:
    """Set the colour-tracked fields of `material` to `color` (4,)."""
    for name in fields:
        setattr(material, name, np.array(color, dtype=np.float64))
