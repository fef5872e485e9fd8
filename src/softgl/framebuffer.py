"""The colour, depth and stencil buffers of a context (GL 2.1 chapter 4).

Colour is RGBA8 (H, W, 4) uint8 and depth 24-bit unsigned normalised in a (H, W) uint32, as an
OSMesa context created with 24 depth bits; row 0 is the bottom row of the window, as in GL.
A framebuffer may lack the depth buffer, the stencil buffer (8 bits when present) or the alpha
channel, as an OSMesa context created as OSMESA_RGB and/or with 0 depth / stencil bits: without
alpha the colour buffer still stores four bytes, but alpha reads back as 1 (255), as Mesa's.
"""
from __future__ import annotations

import numpy as np

DEPTH_MAX = (1 << 24) - 1


def color_to_unorm8(color) -> np.ndarray:
    """Floats in [0, 1] -> uint8 (GL 2.1 section 2.14.9, equation 2.3), rounded as Mesa and the
    rasteriser do: rint(float32(c) * 255f), ties to even (a clear colour of 0.3 gives 76)."""
    c = np.clip(np.nan_to_num(np.asarray(color, dtype=np.float64), nan=0.0), 0.0, 1.0)
    return np.rint(c.astype(np.float32) * np.float32(255.0)).astype(np.uint8)


def depth_to_unorm24(depth: float) -> int:
    d = min(max(float(depth), 0.0), 1.0)
    return int(np.floor(d * DEPTH_MAX + 0.5))


STENCIL_BITS = 8


class Framebuffer:
    def __init__(self, width: int, height: int, *, depth: bool = True, stencil: bool = False,
                 alpha: bool = True):
        self.width = int(width)
        self.height = int(height)
        self.depth_bits = 24 if depth else 0
        self.stencil_bits = STENCIL_BITS if stencil else 0
        self.alpha_bits = 8 if alpha else 0
        self.color = np.zeros((self.height, self.width, 4), np.uint8)
        # Without a depth buffer the kernels still get an array of the right shape, never tested.
        self.depth = np.full((self.height, self.width), DEPTH_MAX, np.uint32)
        self.stencil = np.zeros((self.height, self.width), np.uint8) if stencil else None

    def resized(self, width: int, height: int) -> "Framebuffer":
        """A new, cleared framebuffer of the same configuration."""
        return Framebuffer(width, height, depth=self.depth_bits > 0, stencil=self.stencil_bits > 0,
                           alpha=self.alpha_bits > 0)

    def tests_depth(self, depth_test: bool) -> bool:
        """Whether fragments are depth-tested: "if there is no depth buffer, it is as if the depth
        test always passes" (section 4.1.5), and nothing is written."""
        return bool(depth_test) and self.depth_bits > 0

    def clear(self, color: bool, depth: bool, clear_color, clear_depth: float,
              color_mask=(True, True, True, True), depth_mask: bool = True,
              stencil: bool = False, clear_stencil: int = 0) -> None:
        """glClear: the masks limit which channels / whether depth is written (section 4.2.3);
        buffers the framebuffer lacks are left alone (the stencil value is masked to its bits)."""
        mask = np.asarray(color_mask, bool)
        depth = depth and self.depth_bits > 0
        if stencil and self.stencil is not None:
            self.stencil.fill(int(clear_stencil) & ((1 << self.stencil_bits) - 1))
        if color and mask.all() and depth and depth_mask and self.width * self.height >= 128 * 128:
            from .kernels.clear import fill_buffers

            # Both buffers in one pass of both threads (a cleared 640x480 frame is 2.4 MB).
            fill_buffers(self.color.view(np.uint32).reshape(self.height, self.width),
                         np.uint32(color_to_unorm8(clear_color).view(np.uint32)[0]), True,
                         self.depth, np.uint32(depth_to_unorm24(clear_depth)), True)
            return
        if color:
            value = color_to_unorm8(clear_color)
            if mask.all():
                # One 32-bit fill is ~70x faster than broadcasting the 4-byte pixel.
                self.color.view(np.uint32).fill(int(value.view(np.uint32)[0]))
            elif mask.any():
                self.color[..., mask] = value[mask]
        if depth and depth_mask:
            self.depth.fill(depth_to_unorm24(clear_depth))

    def image(self) -> np.ndarray:
        """(H, W, 3) uint8 copy of the colour buffer, top row first."""
        return self.color[::-1, :, :3].copy()

    def _read(self, buffer: np.ndarray, x: int, y: int, width: int, height: int) -> np.ndarray:
        """The window rectangle of `buffer`, bottom row first; pixels outside the buffer read as
        zero (GL leaves them undefined)."""
        out = np.zeros((max(height, 0), max(width, 0), *buffer.shape[2:]), buffer.dtype)
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + width, self.width), min(y + height, self.height)
        if x1 > x0 and y1 > y0:
            out[y0 - y:y1 - y, x0 - x:x1 - x] = buffer[y0:y1, x0:x1]
        return out

    def read_rgba(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width, 4) uint8 of the window rectangle, bottom row first."""
        out = self._read(self.color, x, y, width, height)
        if not self.alpha_bits:
            out[..., 3] = 255  # no alpha buffer: alpha reads as 1, as Mesa's OSMESA_RGB contexts
        return out

    def read_depth(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width) float64 depth in [0, 1] of the window rectangle, bottom row first."""
        return self._read(self.depth, x, y, width, height) / DEPTH_MAX

    def read_stencil(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """(height, width) uint8 stencil indices of the window rectangle, bottom row first."""
        return self._read(self.stencil, x, y, width, height)
