"""The lighting equation of GL 2.1 section 2.14.1, for one point: light_point, the one numba
implementation, called per vertex by light_vertices (the triangle route's vertex lighting) and
per fragment by kernels/phong.py (per-pixel Phong). Its numpy twin is pipeline/lighting.py
(shade); tests/kernels/test_lighting.py checks the two agree.

Packed inputs (built once per draw by pipeline/shading.py):
  lights (L, 25) float64, enabled lights only:
    [0:4] ambient [4:8] diffuse [8:12] specular [12:16] eye position (x/w, y/w, z/w, 1) of a
    positional light, or unit direction and 0 of a directional one [16:19] unit spot direction
    [19] spot exponent [20] cos(spot cutoff) [21] is spot (1/0) [22:25] k_c, k_l, k_q
  materials (2, 17) float64, front then back: [0:4] ambient [4:8] diffuse [8:12] specular
    [12:16] emission [16] shininess
  tracked (2, 4) bool: per face, whether ambient / diffuse / specular / emission follow the colour
  model (8,) float64: [0:4] global ambient, [4] local viewer, [5] separate specular,
    [6] reflection specular model, [7] unused
"""
from __future__ import annotations

import math

import numba
import numpy as np

N_LIGHT = 25
N_MATERIAL = 17
VERTICES_PER_BLOCK = 2048


# A call per vertex or fragment would refcount six arrays: inlined. IEEE arithmetic (error_model numpy):
# legal GL input such as all-zero attenuation gives inf, clamped, not an exception.
@numba.njit(cache=True, inline="always", error_model="numpy")
def light_point(px, py, pz, nx, ny, nz, color, face, lights, materials, tracked, model, out):
    """Section 2.14.1 for one point (a vertex, or a fragment of per-pixel Phong): position p and
    normal n in eye coordinates (n as given: the spec does not normalise it), `color` (4,) the
    current or interpolated colour, `face` 0 front / 1 back. Writes primary RGB+A and secondary
    RGB into out (7,), each clamped to [0, 1] (section 2.14.6)."""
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


@numba.njit(cache=True, error_model="numpy", parallel=True)
def light_vertices(eye, normals, colors, lights, materials, tracked, model, two_sided, secondary, out):
    """Lit colours of N vertices: eye (N, 4) positions (divided by w unless w = 0), normals
    (N, 3) as transformed, colors (N, 4). out (N, K): [primary RGBA, secondary RGB, 0] (K = 8,
    or [primary RGBA] with secondary False, K = 4), then with two_sided the back face's, lit
    with the back material and the negated normal (section 2.14.1, two-sided lighting).
    Blocks of vertices are lit by parallel threads (each vertex's result is the same whatever
    the blocks)."""
    back = 8 if secondary else 4
    n = eye.shape[0]
    blocks = (n + VERTICES_PER_BLOCK - 1) // VERTICES_PER_BLOCK
    for block in numba.prange(blocks):
        lit = np.empty(7)
        for i in range(block * VERTICES_PER_BLOCK, min(n, (block + 1) * VERTICES_PER_BLOCK)):
            w = eye[i, 3]
            inv_w = 1.0 / w if w != 0.0 else 1.0
            px, py, pz = eye[i, 0] * inv_w, eye[i, 1] * inv_w, eye[i, 2] * inv_w
            nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
            for face in range(2 if two_sided else 1):
                sign = 1.0 if face == 0 else -1.0
                light_point(px, py, pz, sign * nx, sign * ny, sign * nz, colors[i], face, lights, materials,
                            tracked, model, lit)
                at = face * back
                out[i, at], out[i, at + 1], out[i, at + 2], out[i, at + 3] = lit[0], lit[1], lit[2], lit[3]
                if secondary:
                    out[i, at + 4], out[i, at + 5], out[i, at + 6], out[i, at + 7] = lit[4], lit[5], lit[6], 0.0
