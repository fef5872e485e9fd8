"""Per-vertex viewport transform and outcodes (project_vertices, used by every triangle draw),
and, for the routes that need explicit screen triangles (feedback, per-pixel Phong), lit
vertices to screen triangles in one pass (gather_triangles): the fast path of the pipeline's
clipping, viewport, facing, culling and corner-gathering stages for triangles that need no
clipping, which is nearly all of them.

The stages are the ones of pipeline/clipping.py (outcodes, to_window), pipeline/rasterize.py
(facing, culling, front/back choice) and pipeline/shading.py (flat / smooth corners); their numpy
code is this kernel's readable twin, and tests/kernels/test_triangles.py checks the two give
bit-identical triangles. Triangles that cross a clip plane are reported back and go through
the general clipper (pipeline/clipping.py).
"""
from __future__ import annotations

from enum import IntEnum

import numba
import numpy as np

# status of each input triangle
DROPPED = 0        # culled, or outside one clip plane
EMITTED = 1        # written to the output
NEEDS_CLIPPING = 2

CULL_NONE, CULL_FRONT, CULL_BACK, CULL_BOTH = 0, 1, 2, 3


class CullMode(IntEnum):
    """glCullFace's faces by name (NONE: culling off), valued as the kernels' CULL_* codes."""
    NONE = CULL_NONE
    FRONT = CULL_FRONT
    BACK = CULL_BACK
    FRONT_AND_BACK = CULL_BOTH


@numba.njit(cache=True, error_model="numpy")
def project_vertices(clip, viewport, depth_range, window, outcodes):
    """Per vertex: clip (N, 4) -> window (N, 4) [x_w, y_w, z_w, w_c] as pipeline.clipping.to_window,
    and outcodes (N,) uint8 as pipeline.clipping.clip_codes (GL 2.1 sections 2.11.1, 2.12)."""
    vx, vy, width, height = viewport[0], viewport[1], viewport[2], viewport[3]
    near, far = depth_range[0], depth_range[1]
    for i in range(clip.shape[0]):
        x, y, z, w = clip[i, 0], clip[i, 1], clip[i, 2], clip[i, 3]
        code = 0
        if not (w - x >= 0):
            code |= 1
        if not (w + x >= 0):
            code |= 2
        if not (w - y >= 0):
            code |= 4
        if not (w + y >= 0):
            code |= 8
        if not (w + z >= 0):
            code |= 16
        if not (w - z >= 0):
            code |= 32
        if not (w > 0):
            code |= 64
        outcodes[i] = code
        window[i, 0] = (x / w + 1.0) * (width / 2.0) + vx
        window[i, 1] = (y / w + 1.0) * (height / 2.0) + vy
        window[i, 2] = (z / w) * ((far - near) / 2.0) + (near + far) / 2.0
        window[i, 3] = w


@numba.njit(cache=True)
def gather_triangles(window, outcodes, per_vertex, corners, provoking, flat, back_offset,
                     k_out, front_ccw, cull_mode, out_window, out_varyings, out_front, status):
    """Screen triangles of every triangle that needs no clipping, in order.

    window (N, 4), outcodes (N,) from project_vertices; per_vertex (N, K) colours (or Phong
    attributes); corners (T, 3), provoking (T,) vertex indices; flat: take every corner's values
    from the provoking vertex; back_offset: column of the back colours in per_vertex (two-sided
    lighting) or -1; k_out: columns written per corner. Writes out_window (T, 3, 4),
    out_varyings (T, 3, k_out), out_front (T,) for the emitted triangles, packed, and status (T,).
    Returns the number emitted.
    """
    n = 0
    for t in range(corners.shape[0]):
        a, b, c = corners[t, 0], corners[t, 1], corners[t, 2]
        ca, cb, cc = outcodes[a], outcodes[b], outcodes[c]
        if ca & cb & cc:
            status[t] = DROPPED           # all outside one plane (or NaN everywhere)
            continue
        if ca | cb | cc:
            status[t] = NEEDS_CLIPPING
            continue
        # Facing from the float32 window-space area, as Mesa (pipeline/rasterize.signed_area).
        x0 = np.float32(window[a, 0])
        y0 = np.float32(window[a, 1])
        x1 = np.float32(window[b, 0])
        y1 = np.float32(window[b, 1])
        x2 = np.float32(window[c, 0])
        y2 = np.float32(window[c, 1])
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if not front_ccw:
            area = -area
        front = area >= 0
        if cull_mode == CULL_BOTH or (cull_mode == CULL_FRONT and not (area < 0)) \
                or (cull_mode == CULL_BACK and not (area > 0)):
            status[t] = DROPPED
            continue
        base = back_offset if (back_offset >= 0 and not front) else 0
        for j in range(3):
            v = corners[t, j]
            for k in range(4):
                out_window[n, j, k] = window[v, k]
            src = provoking[t] if flat else v
            for k in range(k_out):
                out_varyings[n, j, k] = per_vertex[src, base + k]
        out_front[n] = front
        status[t] = EMITTED
        n += 1
    return n
