"""Per-pixel Phong shading (numba): the section 2.14.1 lighting equation evaluated per fragment.

The rasteriser interpolates the eye-space position, the eye-space normal and the vertex colour
perspective-correctly (the same coverage, fill rule and plane equations as kernels/raster.py),
re-normalises the normal, and lights the fragment with kernels/lighting.light_point, the
equation that also lights every vertex: emission, global ambient, per-light ambient/diffuse/specular with attenuation, spot
cone, local or infinite viewer, half-vector or reflection specular, separate specular colour,
colour material from the interpolated colour, two-sided lighting (facing from the primitive).

Packed inputs (built by pipeline/shading.py):
  lights, materials, tracked, model: the lighting state, laid out as in kernels/lighting.py
  varyings (T, 3, 10): eye position xyz, eye normal xyz, colour RGBA
  front (T,) bool: the triangle shows its front face
"""
from __future__ import annotations

import math

import numba
import numpy as np

from .lighting import N_LIGHT, light_point
from .raster import (DEPTH_NEVER, I_PY0, I_PY1, F_IW0, F_IW1, F_IW2, F_L1DX, F_L1DY, F_L2DX,
                     F_L2DY, F_X0, F_Y0, N_FSETUP, N_ISETUP, depth_passes, float_to_unorm8,
                     float_to_unorm24, row_span, setup_triangles, balanced_bands)

N_PHONG_VARYINGS = 10


@numba.njit(cache=True, error_model="numpy")
def raster_phong_rows(window, varyings, front, isetup, fsetup, color_buffer, depth_buffer,
                      depth_test, depth_func, depth_mask, color_mask,
                      lights, materials, tracked, model, row0, row1):
    """Rasterise set-up triangles into rows [row0, row1), lighting every fragment that passes
    the depth test. Coverage and interpolation are those of kernels.raster.raster_rows."""
    n_tri = window.shape[0]
    write_depth = depth_test and depth_mask
    if depth_test and depth_func == DEPTH_NEVER:
        return
    attr = np.empty(N_PHONG_VARYINGS)
    color = np.empty(4)
    out = np.empty(7)
    for t in range(n_tri):
        py_lo = max(isetup[t, I_PY0], row0)
        py_hi = min(isetup[t, I_PY1], row1 - 1)
        if py_lo > py_hi:
            continue
        fx0, fy0 = fsetup[t, F_X0], fsetup[t, F_Y0]
        l1dx, l1dy = fsetup[t, F_L1DX], fsetup[t, F_L1DY]
        l2dx, l2dy = fsetup[t, F_L2DX], fsetup[t, F_L2DY]
        iw0, iw1, iw2 = fsetup[t, F_IW0], fsetup[t, F_IW1], fsetup[t, F_IW2]
        z0, z1, z2 = window[t, 0, 2], window[t, 1, 2], window[t, 2, 2]
        face = 0 if front[t] else 1
        sign = 1.0 if front[t] else -1.0
        for py in range(py_lo, py_hi + 1):
            lo, hi = row_span(isetup, t, py)
            ry = (py + 0.5) - fy0
            for px in range(lo, hi + 1):
                rx = (px + 0.5) - fx0
                l1 = l1dx * rx + l1dy * ry
                l2 = l2dx * rx + l2dy * ry
                l0 = 1.0 - l1 - l2
                zi = float_to_unorm24(z0 * l0 + z1 * l1 + z2 * l2)
                if depth_test:
                    if not depth_passes(depth_func, zi, depth_buffer[py, px]):
                        continue
                    if write_depth:
                        depth_buffer[py, px] = zi
                p0 = l0 * iw0
                p1 = l1 * iw1
                p2 = l2 * iw2
                inv_q = 1.0 / (p0 + p1 + p2)
                p0 *= inv_q
                p1 *= inv_q
                p2 *= inv_q
                for k in range(N_PHONG_VARYINGS):
                    attr[k] = p0 * varyings[t, 0, k] + p1 * varyings[t, 1, k] + p2 * varyings[t, 2, k]
                nx, ny, nz = attr[3], attr[4], attr[5]
                length = math.sqrt(nx * nx + ny * ny + nz * nz)
                if length > 0.0:
                    nx, ny, nz = sign * nx / length, sign * ny / length, sign * nz / length
                for k in range(4):
                    color[k] = attr[6 + k]
                light_point(attr[0], attr[1], attr[2], nx, ny, nz, color, face,
                               lights, materials, tracked, model, out)
                if color_mask[0]:
                    color_buffer[py, px, 0] = float_to_unorm8(out[0] + out[4])
                if color_mask[1]:
                    color_buffer[py, px, 1] = float_to_unorm8(out[1] + out[5])
                if color_mask[2]:
                    color_buffer[py, px, 2] = float_to_unorm8(out[2] + out[6])
                if color_mask[3]:
                    color_buffer[py, px, 3] = float_to_unorm8(out[3])


@numba.njit(cache=True, parallel=True)
def _setup_parallel(window, width, height, isetup, fsetup):
    """setup_triangles over chunks of triangles in parallel."""
    n_tri = window.shape[0]
    chunk = 1024
    for k in numba.prange((n_tri + chunk - 1) // chunk):
        setup_triangles(window, width, height, isetup, fsetup, k * chunk, min(n_tri, (k + 1) * chunk))


@numba.njit(cache=True, parallel=True, error_model="numpy")
def _raster_phong_banded(window, varyings, front, isetup, fsetup, color_buffer, depth_buffer,
                         depth_test, depth_func, depth_mask, color_mask, lights, materials,
                         tracked, model, bounds):
    """raster_phong_rows over the row bands [bounds[k], bounds[k+1]), one per thread."""
    for k in numba.prange(len(bounds) - 1):
        raster_phong_rows(window, varyings, front, isetup, fsetup, color_buffer, depth_buffer,
                          depth_test, depth_func, depth_mask, color_mask, lights, materials,
                          tracked, model, bounds[k], bounds[k + 1])


def raster_phong(window, varyings, front, color_buffer, depth_buffer, depth_test: bool,
                 depth_func: int, depth_mask: bool, color_mask, lights, materials, tracked,
                 model, parallel: bool = True) -> None:
    """Rasterise and light triangles per pixel into the framebuffer (see module docstring for
    the packed inputs). window (T, 3, 4) float64; varyings (T, 3, 10) float64; front (T,) bool."""
    win = np.ascontiguousarray(window, dtype=np.float64)
    var = np.ascontiguousarray(varyings, dtype=np.float64)
    height, width = color_buffer.shape[:2]
    isetup = np.empty((win.shape[0], N_ISETUP), dtype=np.int64)
    fsetup = np.empty((win.shape[0], N_FSETUP), dtype=np.float64)
    if parallel:
        _setup_parallel(win, width, height, isetup, fsetup)
    else:
        setup_triangles(win, width, height, isetup, fsetup, 0, win.shape[0])
    mask = np.ascontiguousarray(np.asarray(color_mask).astype(bool).reshape(4))
    args = (win, var, np.ascontiguousarray(front, dtype=np.bool_), isetup, fsetup, color_buffer,
            depth_buffer, bool(depth_test), int(depth_func), bool(depth_mask), mask,
            np.ascontiguousarray(lights, dtype=np.float64).reshape(-1, N_LIGHT),
            np.ascontiguousarray(materials, dtype=np.float64),
            np.ascontiguousarray(tracked, dtype=np.bool_),
            np.ascontiguousarray(model, dtype=np.float64))
    if parallel:
        # Each band walks every triangle, so there is one band per thread, cut where the
        # estimated work balances (a triangle's set-up counted as two lit fragments).
        bounds = balanced_bands(isetup, height, max(1, numba.get_num_threads()), 2.0)
        _raster_phong_banded(*args, bounds)
    else:
        raster_phong_rows(*args, 0, height)
