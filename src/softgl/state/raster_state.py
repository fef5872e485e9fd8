"""Per-fragment and rasterisation state: viewport, depth, culling, shading, masks, clears
(GL 2.1 sections 2.11.1, 2.14.7, 3.5.1, 4.1.5, 4.2)."""
from __future__ import annotations

from dataclasses import dataclass, field

from . import defaults as D
from .attrib import groups

DEPTH_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")
SHADE_MODELS = ("flat", "smooth", "phong")
CULL_FACE_MODES = ("front", "back", "front_and_back")
POLYGON_MODES = ("point", "line", "fill")


@dataclass
class RasterState:
    """Each field names its attribute groups (state/attrib.py), as GL 2.1 tables 6.8-6.18 do."""
    viewport: tuple[int, int, int, int] = field(default=(0, 0, 0, 0), metadata=groups("viewport"))
    depth_range: tuple[float, float] = field(default=D.DEPTH_RANGE, metadata=groups("viewport"))
    depth_test: bool = field(default=False, metadata=groups("enable", "depth_buffer"))
    depth_func: str = field(default=D.DEPTH_FUNC, metadata=groups("depth_buffer"))
    depth_mask: bool = field(default=D.DEPTH_WRITEMASK, metadata=groups("depth_buffer"))
    color_mask: tuple[bool, bool, bool, bool] = field(default=D.COLOR_WRITEMASK, metadata=groups("color_buffer"))
    clear_color: tuple[float, float, float, float] = field(default=D.COLOR_CLEAR_VALUE, metadata=groups("color_buffer"))
    clear_depth: float = field(default=D.DEPTH_CLEAR_VALUE, metadata=groups("depth_buffer"))
    clear_stencil: int = field(default=0, metadata=groups("stencil_buffer"))  # glClearStencil, as given
    cull_face: bool = field(default=False, metadata=groups("enable", "polygon"))
    cull_face_mode: str = field(default=D.CULL_FACE_MODE, metadata=groups("polygon"))
    front_face_ccw: bool = field(default=D.FRONT_FACE_CCW, metadata=groups("polygon"))
    shade_model: str = field(default=D.SHADE_MODEL, metadata=groups("lighting"))
    polygon_mode_front: str = field(default="fill", metadata=groups("polygon"))     # section 3.5.4, glPolygonMode
    polygon_mode_back: str = field(default="fill", metadata=groups("polygon"))
    line_width: float = field(default=1.0, metadata=groups("line"))
    point_size: float = field(default=1.0, metadata=groups("point"))
