"""All GL state of one context, as plain data (GL 2.1 chapter 6 lists it).

The facade (softgl.GL) validates arguments and writes here; the pipeline reads it.
Nothing in this package knows GL enum values.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import defaults as D
from .attrib import groups
from .enables import Enables
from .lights import Light, LightModel, default_lights
from .material import ColorMaterial, Material
from .matrices import MatrixStack
from .raster_pos import PixelStores, RasterPos
from .raster_state import RasterState


def _vec(values) -> np.ndarray:
    return np.array(values, dtype=np.float64)


CLIENT_VERTEX_ARRAY = groups("client_vertex_array")


@dataclass
class ClientArray:
    """One client-side vertex array (glVertexPointer & co): data as (count, size) float64."""
    enabled: bool = field(default=False, metadata=CLIENT_VERTEX_ARRAY)
    size: int = field(default=4, metadata=CLIENT_VERTEX_ARRAY)
    # The application's array: glPushClientAttrib saves the pointer, not the data.
    data: np.ndarray | None = field(default=None, metadata=groups("client_vertex_array", by_reference=True))


@dataclass
class ClientArrays:
    vertex: ClientArray = field(default_factory=ClientArray)
    normal: ClientArray = field(default_factory=lambda: ClientArray(size=3))
    color: ClientArray = field(default_factory=ClientArray)
    # Accepted and kept so programs (and freeglut's teapot) can set them; softgl has no textures.
    texture_coord: ClientArray = field(default_factory=ClientArray)
    # Only enabled and disabled (glEnableClientState); softgl has no pointers for them.
    index: ClientArray = field(default_factory=lambda: ClientArray(size=1))
    edge_flag: ClientArray = field(default_factory=lambda: ClientArray(size=1))
    secondary_color: ClientArray = field(default_factory=lambda: ClientArray(size=3))
    fog_coord: ClientArray = field(default_factory=lambda: ClientArray(size=1))


HINT = groups("hint")


@dataclass
class Hints:
    """glHint targets (GL 2.1 section 5.6, table 6.34): "dont_care", "fastest" or "nicest".
    Recorded and read back; softgl renders the one exact way whatever they say."""
    perspective_correction: str = field(default="dont_care", metadata=HINT)
    point_smooth: str = field(default="dont_care", metadata=HINT)
    line_smooth: str = field(default="dont_care", metadata=HINT)
    polygon_smooth: str = field(default="dont_care", metadata=HINT)
    fog: str = field(default="dont_care", metadata=HINT)
    generate_mipmap: str = field(default="dont_care", metadata=HINT)
    texture_compression: str = field(default="dont_care", metadata=HINT)
    fragment_shader_derivative: str = field(default="dont_care", metadata=HINT)


@dataclass
class Feedback:
    """Feedback-mode buffer (GL 2.1 section 5.3): the floats written so far and the capacity."""
    size: int = 0
    kind: str = "2d"            # table 6.32's initial GL_FEEDBACK_BUFFER_TYPE
    values: list[float] = field(default_factory=list)
    buffer: Any = None          # the array returned to the caller, filled on leaving feedback mode
    overflow: bool = False


@dataclass
class GLState:
    """Everything glGet* can read back, plus the transient begin/end recording.

    Every field, or every field of the record it holds, names its attribute groups
    (state/attrib.py, GL 2.1 tables 6.5-6.36): glPushAttrib saves what that says, nothing else.
    """
    lights: list[Light] = field(default_factory=default_lights)
    light_model: LightModel = field(default_factory=LightModel, metadata=groups("lighting"))
    front_material: Material = field(default_factory=Material, metadata=groups("lighting"))
    back_material: Material = field(default_factory=Material, metadata=groups("lighting"))
    color_material: ColorMaterial = field(default_factory=ColorMaterial)
    lighting: bool = field(default=False, metadata=groups("lighting", "enable"))
    normalize: bool = field(default=False, metadata=groups("transform", "enable"))
    rescale_normal: bool = field(default=False, metadata=groups("transform", "enable"))

    # The matrix stacks are in no attribute group (they have their own push and pop).
    modelview: MatrixStack = field(default_factory=lambda: MatrixStack(D.MAX_MODELVIEW_STACK_DEPTH),
                                   metadata=groups())
    projection: MatrixStack = field(default_factory=lambda: MatrixStack(D.MAX_PROJECTION_STACK_DEPTH),
                                    metadata=groups())
    texture: MatrixStack = field(default_factory=lambda: MatrixStack(D.MAX_TEXTURE_STACK_DEPTH),
                                 metadata=groups())
    matrix_mode: str = field(default="modelview", metadata=groups("transform"))

    raster: RasterState = field(default_factory=RasterState)
    enables: Enables = field(default_factory=Enables)
    hints: Hints = field(default_factory=Hints)

    # Tuples, not arrays: glColor / glNormal replace them at immediate-mode call rates.
    current_color: tuple[float, float, float, float] = field(default=D.CURRENT_COLOR, metadata=groups("current"))
    current_secondary_color: tuple[float, float, float, float] = field(
        default=D.CURRENT_SECONDARY_COLOR, metadata=groups("current"))
    current_normal: tuple[float, float, float] = field(default=D.CURRENT_NORMAL, metadata=groups("current"))
    current_edge_flag: bool = field(default=True, metadata=groups("current"))
    raster_pos: RasterPos = field(default_factory=RasterPos, metadata=groups("current"))

    # glDrawBuffer / glReadBuffer: "front", "back", ...; None is the framebuffer's default
    # (the back buffer of a double-buffered window, else the front one).
    draw_buffer: str | None = field(default=None, metadata=groups("color_buffer"))
    read_buffer: str | None = field(default=None, metadata=groups("pixel_mode"))
    list_base: int = field(default=0, metadata=groups("list"))

    client: ClientArrays = field(default_factory=ClientArrays)
    pixel_store: PixelStores = field(default_factory=PixelStores, metadata=groups("client_pixel_store"))
    # Section 5.3: the render mode and the feedback buffer are in no attribute group.
    render_mode: str = field(default="render", metadata=groups())
    feedback: Feedback = field(default_factory=Feedback, metadata=groups())


    @property
    def current_matrix_stack(self) -> MatrixStack:
        return getattr(self, self.matrix_mode)

    def material(self, face: str) -> Material:
        return self.front_material if face == "front" else self.back_material
