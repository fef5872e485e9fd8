"""glClear's fill (numba): the colour buffer's 32-bit pixels and the depth words, rows split
between the threads. Its numpy twin is ``ndarray.fill`` (tests/kernels/test_clear.py)."""
from __future__ import annotations

import numba
import numpy as np


@numba.njit("void(uint32[:,::1], uint32, boolean, uint32[:,::1], uint32, boolean)", cache=True,
            parallel=True)
def fill_buffers(color32: np.ndarray, color_value: int, clear_color: bool,
                 depth: np.ndarray, depth_value: int, clear_depth: bool) -> None:
    """color32 (H, W) uint32 view of the RGBA8 buffer and depth (H, W) uint32: fill the ones
    asked for with their value."""
    for row in numba.prange(color32.shape[0]):
        if clear_color:
            color32[row, :] = color_value
        if clear_depth:
            depth[row, :] = depth_value
