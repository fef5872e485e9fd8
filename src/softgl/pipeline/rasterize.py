"""From clipped triangles to fragments: facing, culling, front/back colour choice, then the
rasteriser kernel (GL 2.1 sections 3.5.1 and 2.14.1 two-sided lighting).

Facing is decided in window coordinates from the sign of the triangle's area (section 3.5.1,
equation 3.6) and glFrontFace; culling and the choice of the back colours both follow from it.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..state.raster_state import RasterState


class ScreenTriangles(NamedTuple):
    """Triangles ready for the rasteriser: window (T, 3, 4) [x_w, y_w, z_w, w_clip] and
    varyings (T, 3, 8) [primary RGBA, secondary RGB, 0] of the face each triangle shows."""
    window: np.ndarray
    varyings: np.ndarray


def signed_area(window: np.ndarray) -> np.ndarray:
    """Twice the window-space area of each triangle (T,), positive when counter-clockwise.

    Computed in float32 from float32 window coordinates, as Mesa does: a sliver whose vertices
    coincide in float32 has exactly zero area (and shows its front face)."""
    x, y = window[..., 0].astype(np.float32), window[..., 1].astype(np.float32)
    return (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])


class PhongTriangles(NamedTuple):
    """Triangles for per-pixel lighting: window (T, 3, 4), varyings (T, 3, 10) [eye position,
    eye normal, colour] and front (T,) bool, the face each triangle shows."""
    window: np.ndarray
    varyings: np.ndarray
    front: np.ndarray


def facing(window: np.ndarray, raster: RasterState) -> tuple[np.ndarray, np.ndarray]:
    """(front (T,) bool, keep (T,) bool): which face each triangle shows and whether culling
    keeps it. As Mesa, a zero-area triangle shows its front, and culling drops it."""
    area = signed_area(window)
    if not raster.front_face_ccw:
        area = -area
    front = area >= 0.0
    keep = np.ones(len(window), bool)
    if raster.cull_face:
        mode = raster.cull_face_mode
        if mode == "front_and_back":
            keep[:] = False
        else:
            keep = (area < 0.0) if mode == "front" else (area > 0.0)
    return front, keep


def select_faces(varyings: np.ndarray, front: np.ndarray, back_offset: int, k_out: int) -> np.ndarray:
    """(T, 3, k_out): each triangle's front values (columns 0..k_out), or, where it shows its
    back and back_offset >= 0, the back values (columns back_offset..back_offset+k_out)."""
    chosen = varyings[..., :k_out]
    if back_offset >= 0:
        chosen = np.where(front[:, None, None], chosen, varyings[..., back_offset:back_offset + k_out])
    return np.ascontiguousarray(chosen)


def depth_code(raster: RasterState) -> int:
    """glDepthFunc as the kernels' code (kernels/raster.DepthFunc)."""
    from ..kernels.raster import DepthFunc

    return int(DepthFunc[raster.depth_func.upper()])


def cull_code(raster: RasterState) -> int:
    """glCullFace as the kernels' code, CullMode.NONE with culling off (kernels/triangles.CullMode)."""
    from ..kernels.triangles import CullMode

    return int(CullMode[raster.cull_face_mode.upper()] if raster.cull_face else CullMode.NONE)


def raster_bands(n_triangles: int, framebuffer) -> int:
    """Row bands for the rasterisers: one per thread when the draw is big enough to pay for
    waking the thread pool, else 1."""
    import numba

    if n_triangles >= 256 and framebuffer.width * framebuffer.height >= 128 * 128:
        return numba.get_num_threads()
    return 1


def rasterize(triangles: ScreenTriangles, framebuffer, raster: RasterState) -> None:
    """Write the triangles' fragments into the framebuffer (depth test, masks)."""
    from ..kernels.raster import raster_triangles

    if len(triangles.window) == 0:
        return
    # Explicit screen triangles (glPolygonMode's filled faces): one thread. Ordinary draws
    # take pipeline/draw.draw_triangles, which uses raster_bands.
    raster_triangles(triangles.window, triangles.varyings.astype(np.float64, copy=False),
                     framebuffer.color, framebuffer.depth,
                     framebuffer.tests_depth(raster.depth_test), depth_code(raster),
                     bool(raster.depth_mask), np.array(raster.color_mask, np.uint8))


def rasterize_phong(triangles: PhongTriangles, framebuffer, state) -> None:
    """Rasterise and light per fragment (kernels/phong.py); two-sided lighting off means every
    triangle is lit with the front material and its own normal."""
    from ..kernels.phong import raster_phong
    from .shading import pack_lights, pack_materials, pack_model, pack_tracked

    if len(triangles.window) == 0:
        return
    raster = state.raster
    front = triangles.front if state.light_model.two_side else np.ones(len(triangles.front), bool)
    raster_phong(triangles.window, triangles.varyings, front, framebuffer.color, framebuffer.depth,
                 framebuffer.tests_depth(raster.depth_test), depth_code(raster),
                 bool(raster.depth_mask), np.array(raster.color_mask, np.uint8),
                 pack_lights(state.lights), pack_materials(state.front_material, state.back_material),
                 pack_tracked(state.color_material), pack_model(state.light_model),
                 parallel=raster_bands(len(triangles.window), framebuffer) > 1)
