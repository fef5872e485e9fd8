"""Per-fragment and rasterisation state: viewport, depth, culling, shading, masks, clears
(GL 2.1 sections 2.11.1, 2.14.7, 3.5.1, 4.1.5, 4.2)."""
from __future__ import annotations

from dataclasses import dataclass, field

from . import defaults as D

DEPTH_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")
SHADE_MODELS = ("flat", "smooth", "phong")
CULL_FACE_MODES = ("front", "back", "front_and_back")
POLYGON_MODES = ("point", "line", "fill")


@dataclass
class RasterState:
    viewport: tuple[int, int, int, int] = (0, 0, 0, 0)
    depth_range: tuple[float, float] = D.DEPTH_RANGE
    depth_test: bool = False
    depth_func: str = D.DEPTH_FUNC
    depth_mask: bool = D.DEPTH_WRITEMASK
    color_mask: tuple[bool, bool, bool, bool] = D.COLOR_WRITEMASK
    clear_color: tuple[float, float, float, float] = D.COLOR_CLEAR_VALUE
    clear_depth: float = D.DEPTH_CLEAR_VALUE
    clear_stencil: int = 0  # glClearStencil, as given
    cull_face: bool = False
    cull_face_mode: str = D.CULL_FACE_MODE
    front_face_ccw: bool = D.FRONT_FACE_CCW
    shade_model: str = D.SHADE_MODEL
    polygon_mode_front: str = "fill"     # section 3.5.4, glPolygonMode
    polygon_mode_back: str = "fill"
    # Recorded and read back; softgl draws 1-pixel lines and points whatever they are.
    line_width: float = 1.0
    point_size: float = 1.0
    # Enables that have no effect on softgl's images but must read back as set (glIsEnabled).
    other_enables: set[int] = field(default_factory=set)
