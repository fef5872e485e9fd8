"""The current raster position (GL 2.1 section 2.13, table 6.5) and the pixel store modes
(section 3.6.1, table 6.14), kept per context.

Both are fields of GLState (state/context.py), so glPushAttrib(GL_CURRENT_BIT) and
glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) save them like any other state. Values are stored as float32, as Mesa keeps them (GLfloat): glBitmap's advance accumulates in
float32 and glGet reads the same numbers back.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _vec4(*values: float) -> np.ndarray:
    return np.array(values, dtype=np.float32)


@dataclass
class RasterPos:
    """position: (4,) float32 window x_w, y_w (pixels, origin bottom-left), z_w (after
    glDepthRange, in [0, 1]) and the clip coordinate w_c. color / secondary_color: (4,) float32
    RGBA in [0, 1] (lit when lighting is on). distance: eye-space distance to the origin."""
    position: np.ndarray = field(default_factory=lambda: _vec4(0.0, 0.0, 0.0, 1.0))
    valid: bool = True
    color: np.ndarray = field(default_factory=lambda: _vec4(1.0, 1.0, 1.0, 1.0))
    secondary_color: np.ndarray = field(default_factory=lambda: _vec4(0.0, 0.0, 0.0, 1.0))
    distance: float = 0.0
    texture_coords: np.ndarray = field(default_factory=lambda: _vec4(0.0, 0.0, 0.0, 1.0))


@dataclass
class PixelStore:
    """One direction's (pack or unpack) pixel store modes, GL 2.1 table 3.1 defaults."""
    swap_bytes: bool = False
    lsb_first: bool = False
    row_length: int = 0
    skip_rows: int = 0
    skip_pixels: int = 0
    alignment: int = 4
    image_height: int = 0
    skip_images: int = 0


@dataclass
class PixelStores:
    unpack: PixelStore = field(default_factory=PixelStore)
    pack: PixelStore = field(default_factory=PixelStore)


def raster_pos_of(ctx) -> RasterPos:
    """ctx's raster position."""
    return ctx.state.raster_pos


def pixel_store_of(ctx) -> PixelStores:
    """ctx's pixel store modes."""
    return ctx.state.pixel_store
