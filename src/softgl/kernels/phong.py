"""Per-pixel Phong shading (numba): the section 2.14.1 lighting equation evaluated per fragment.

The rasteriser interpolates the eye-space position, the eye-space normal and the vertex colour
perspective-correctly (the same coverage, fill rule and plane equations as kernels/raster.py),
re-normalises the normal, and lights the fragment exactly as pipeline/lighting.py lights a
vertex: emission, global ambient, per-light ambient/diffuse/specular with attenuation, spot
cone, local or infinite viewer, half-vector or reflection specular, separate specular colour,
colour material from the interpolated colour, two-sided lighting (facing from the primitive).

Packed inputs (built by pipeline/shading.py):
  lights (L, 25) float64, enabled lights only:
    [0:4] ambient [4:8] diffuse [8:12] specular [12:16] eye position (x/w, y/w, z/w, 1) of a
    positional light, or unit direction and 0 of a directional one [16:19] unit spot direction
    [19] spot exponent [20] cos(spot cutoff) [21] is spot (1/0) [22:25] k_c, k_l, k_q
  materials (2, 17) float64, front then back: [0:4] ambient [4:8] diffuse [8:12] specular
    [12:16] emission [16] shininess
  tracked (2, 4) bool: per face, whether ambient / diffuse / specular / emission follow the colour
  model (8,) float64: [0:4] global ambient, [4] local viewer, [5] separate specular,
    [6] reflection specular model, [7] unused
  varyings (T, 3, 10): eye position xyz, eye normal xyz, colour RGBA
  front (T,) bool: the triangle shows its front face
"""
from __future__ import annotations

import math

import numba
import numpy as np

from .raster import (DEPTH_NEVER, I_PY0, I_PY1, F_IW0, F_IW1, F_IW2, F_L1DX, F_L1DY, F_L2DX,
                     F_L2DY, F_X0, F_Y0, N_FSETUP, N_ISETUP, depth_passes, float_to_unorm8,
                     float_to_unorm24, row_span, setup_triangles, balanced_bands)

N_LIGHT = 25
N_MATERIAL = 17
N_PHONG_VARYINGS = 10


# A call per fragment would refcount six arrays: inlined. IEEE arithmetic (error_model numpy):
# legal GL input such as all-zero attenuation gives inf, clamped, not an exception.
@numba.njit(cache=True, inline="always", error_model="numpy")
def light_fragment(px, py, pz, nx, ny, nz, color, face, lights, materials, tracked, model, out):
    """Light one fragment: position p and unit normal n in eye coordinates, `color` (4,) the
    interpolated colour, `face` 0 front / 1 back. Writes primary RGB+A and secondary RGB into
    out (7,), each clamped to [0, 1]."""
    m = materials[face]
    amb_r, amb_g, amb_b = m[0], m[1], m[2]
    dif_r, dif_g, dif_b, dif_a = m[4], m[5], m[6], m[7]
    spe_r, spe_g, spe_b = m[8], m[9], m[10]
    emi_r, emi_g, emi_b = m[12], m[13], m[14]
    if tracked[face, 0]:
        amb_r, amb_g, amb_b = color[0], color[1], color[2]
    if tracked[face, 1]:
        dif_r, dif_g, dif_b, dif_a = color[0], color[1], color[2], color[3]
    if tracked[face, 2]:
        spe_r, spe_g, spe_b = color[0], color[1], color[2]
    if tracked[face, 3]:
        emi_r, emi_g, emi_b = color[0], color[1], color[2]
    shininess = m[16]

    r = emi_r + amb_r * model[0]
    g = emi_g + amb_g * model[1]
    b = emi_b + amb_b * model[2]
    sr = 0.0
    sg = 0.0
    sb = 0.0
    # Direction to the eye: -p normalised (local viewer) or (0, 0, 1).
    ex, ey, ez = 0.0, 0.0, 1.0
    if model[4] != 0.0:
        length = math.sqrt(px * px + py * py + pz * pz)
        if length > 0.0:
            ex, ey, ez = -px / length, -py / length, -pz / length
    for i in range(lights.shape[0]):
        lt = lights[i]
        if lt[15] != 0.0:
            # VP_pli, normalised as pipeline/lighting.py does (times the inverse length).
            lx = lt[12] - px
            ly = lt[13] - py
            lz = lt[14] - pz
            d = math.sqrt(lx * lx + ly * ly + lz * lz)
            inv_d = 1.0 / d if d > 0.0 else 0.0
            lx, ly, lz = lx * inv_d, ly * inv_d, lz * inv_d
            if lt[23] == 0.0 and lt[24] == 0.0:
                att = 1.0 / lt[22]
            else:
                att = 1.0 / (lt[22] + lt[23] * d + lt[24] * d * d)
        else:
            lx, ly, lz = lt[12], lt[13], lt[14]      # already a unit vector
            att = 1.0
        spot = 1.0
        if lt[21] != 0.0:
            cos_angle = -(lx * lt[16] + ly * lt[17] + lz * lt[18])
            if cos_angle >= lt[20]:
                spot = max(cos_angle, 0.0) ** lt[19]
            else:
                spot = 0.0
        factor = att * spot
        n_dot_l = nx * lx + ny * ly + nz * lz
        diffuse = max(n_dot_l, 0.0)
        r += factor * (amb_r * lt[0] + diffuse * dif_r * lt[4])
        g += factor * (amb_g * lt[1] + diffuse * dif_g * lt[5])
        b += factor * (amb_b * lt[2] + diffuse * dif_b * lt[6])
        # f_i; a black specular colour contributes exactly nothing (skip its pow).
        if n_dot_l > 0.0 and (spe_r * lt[8] != 0.0 or spe_g * lt[9] != 0.0 or spe_b * lt[10] != 0.0
                              or not abs(factor) < np.inf):
            if model[6] != 0.0:
                # The lecture's R . V with R = 2 (n . L) n - L.
                cos_s = ((2.0 * n_dot_l * nx - lx) * ex + (2.0 * n_dot_l * ny - ly) * ey
                         + (2.0 * n_dot_l * nz - lz) * ez)
            else:
                hx, hy, hz = lx + ex, ly + ey, lz + ez
                h = math.sqrt(hx * hx + hy * hy + hz * hz)
                inv_h = 1.0 / h if h > 0.0 else 0.0
                cos_s = nx * (hx * inv_h) + ny * (hy * inv_h) + nz * (hz * inv_h)
            power = max(cos_s, 0.0) ** shininess
            sr += factor * power * spe_r * lt[8]
            sg += factor * power * spe_g * lt[9]
            sb += factor * power * spe_b * lt[10]
    if model[5] == 0.0:
        r += sr
        g += sg
        b += sb
        sr = 0.0
        sg = 0.0
        sb = 0.0
    out[0] = _clamp(r)
    out[1] = _clamp(g)
    out[2] = _clamp(b)
    out[3] = _clamp(dif_a)
    out[4] = _clamp(sr)
    out[5] = _clamp(sg)
    out[6] = _clamp(sb)


@numba.njit("float64(float64)", cache=True)
def _clamp(c):
    if not c > 0.0:       # also NaN -> 0
        return 0.0
    return min(c, 1.0)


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
                light_fragment(attr[0], attr[1], attr[2], nx, ny, nz, color, face,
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
