"""The parallel clear kernel against its numpy twin (ndarray.fill), and through Framebuffer."""
from __future__ import annotations

import numpy as np
import pytest

from softgl.framebuffer import Framebuffer
from softgl.kernels.clear import fill_buffers


@pytest.mark.parametrize("clear_color, clear_depth", [(True, True), (True, False), (False, True), (False, False)])
def test_fill_buffers_matches_ndarray_fill(clear_color, clear_depth):
    rng = np.random.default_rng(1)
    color = rng.integers(0, 2**32, (37, 53), dtype=np.uint32)
    depth = rng.integers(0, 2**24, (37, 53), dtype=np.uint32)
    want_c, want_d = color.copy(), depth.copy()
    if clear_color:
        want_c.fill(0x11223344)
    if clear_depth:
        want_d.fill(0xABCDEF)
    fill_buffers(color, np.uint32(0x11223344), clear_color, depth, np.uint32(0xABCDEF), clear_depth)
    np.testing.assert_array_equal(color, want_c)
    np.testing.assert_array_equal(depth, want_d)


def test_framebuffer_clear_values_by_hand():
    # 0.3 -> rint(f32(0.3) * 255) = 76 (ties to even as Mesa); depth 0.5 -> 8388608.
    for size in ((7, 5), (300, 200)):             # the small path and the threaded one
        fb = Framebuffer(*size)
        fb.clear(True, True, (0.3, 1.0, 0.0, 0.5), 0.5)
        assert (fb.color == np.array([76, 255, 0, 128], np.uint8)).all()
        assert (fb.depth == 8388608).all()
