"""Primitive assembly: a mode and a vertex count -> triangles with their provoking vertex.

GL 2.1 section 2.6.1 defines the primitives; table 2.12 (section 2.14.7) the provoking vertex
used by flat shading: the last vertex of each triangle / strip triangle / fan triangle, the last
of each quad (4i+4) and quad-strip quad (2i+4), and the first vertex of a polygon. Quads, quad
strips and polygons are split into triangles the way Mesa does (measured: a quad with four
different corner colours), which matters for smooth shading: a quad (v0, v1, v2, v3) becomes
(v0, v1, v2), (v0, v2, v3) -- but (v0, v1, v3), (v1, v2, v3) when any vertex of the draw lies
outside the view volume (llvmpipe then takes its clipping path, which splits quads that way) --
a quad-strip quad is split along its v0-v3 diagonal, and a polygon is fanned around v0.
"""
from __future__ import annotations

import functools

import numpy as np

from .records import Triangles


def _empty() -> Triangles:
    return Triangles(np.zeros((0, 3), np.int64), np.zeros(0, np.int64))


def assemble_triangles(mode: str, count: int, needs_clipping: bool = False) -> Triangles:
    """Triangles of a `mode` primitive over vertices 0..count-1 (incomplete primitives dropped).
    For small counts the arrays are shared by every draw of the same mode and count (programs
    draw the same strips and fans over and over: a sphere's stacks), so callers never change them.

    needs_clipping: some vertex of the draw is outside the view volume (only GL_QUADS cares)."""
    if count <= 4096:
        return _shared_triangles(mode, count, bool(needs_clipping))
    return _assemble_triangles(mode, count, needs_clipping)


@functools.lru_cache(maxsize=512)
def _shared_triangles(mode: str, count: int, needs_clipping: bool) -> Triangles:
    return _assemble_triangles(mode, count, needs_clipping)


def _assemble_triangles(mode: str, count: int, needs_clipping: bool) -> Triangles:
    if mode == "triangles":
        t = count // 3
        idx = np.arange(3 * t, dtype=np.int64).reshape(t, 3)
        return Triangles(idx, idx[:, 2].copy())
    if mode == "triangle_strip":
        t = max(count - 2, 0)
        i = np.arange(t, dtype=np.int64)
        odd = (i & 1).astype(bool)
        # Odd strip triangles swap their first two vertices so all keep the strip's winding.
        a = np.where(odd, i + 1, i)
        b = np.where(odd, i, i + 1)
        idx = np.stack([a, b, i + 2], axis=1)
        return Triangles(idx, i + 2)
    if mode == "triangle_fan":
        t = max(count - 2, 0)
        i = np.arange(t, dtype=np.int64)
        idx = np.stack([np.zeros(t, np.int64), i + 1, i + 2], axis=1)
        return Triangles(idx, i + 2)
    if mode == "quads":
        q = count // 4
        base = 4 * np.arange(q, dtype=np.int64)
        if needs_clipping:
            first = np.stack([base, base + 1, base + 3], axis=1)
            second = np.stack([base + 1, base + 2, base + 3], axis=1)
        else:
            first = np.stack([base, base + 1, base + 2], axis=1)
            second = np.stack([base, base + 2, base + 3], axis=1)
        idx = np.stack([first, second], axis=1).reshape(2 * q, 3)
        return Triangles(idx, np.repeat(base + 3, 2))
    if mode == "quad_strip":
        q = max((count - 2) // 2, 0)
        base = 2 * np.arange(q, dtype=np.int64)
        # Quad i of a strip is (v2i, v2i+1, v2i+3, v2i+2) in polygon order.
        v0, v1, v2, v3 = base, base + 1, base + 3, base + 2
        first = np.stack([v0, v1, v2], axis=1)
        second = np.stack([v0, v2, v3], axis=1)
        idx = np.stack([first, second], axis=1).reshape(2 * q, 3)
        return Triangles(idx, np.repeat(base + 3, 2))
    if mode == "polygon":
        t = max(count - 2, 0)
        i = np.arange(t, dtype=np.int64)
        idx = np.stack([np.zeros(t, np.int64), i + 1, i + 2], axis=1)
        return Triangles(idx, np.zeros(t, np.int64))
    return _empty()


def assemble_polygon_edges(mode: str, count: int, edge_flags: np.ndarray | None):
    """Triangles for glPolygonMode(GL_LINE / GL_POINT), in the vertex order Mesa's unfilled
    stage sees, with a flag per triangle edge (corner k -> corner k+1): True for an edge of the
    original polygon whose starting vertex has its edge flag set (section 2.6.2; the flags only
    apply to independent triangles, quads and polygons), False for the diagonals the split adds.

    Returns (indices (T, 3), provoking (T,), edges (T, 3) bool).
    """
    flags = np.ones(count, bool) if edge_flags is None else np.asarray(edge_flags, bool)[:count]
    if mode == "quads":
        q = count // 4
        b = 4 * np.arange(q, dtype=np.int64)
        # Mesa splits quads as (v0, v1, v3), (v1, v2, v3) here; v1-v3 is the inner diagonal.
        idx = np.stack([np.stack([b, b + 1, b + 3], 1), np.stack([b + 1, b + 2, b + 3], 1)], 1).reshape(-1, 3)
        inner = np.zeros(q, bool)
        e0 = np.stack([flags[b], inner, flags[b + 3]], 1)          # v0->v1, v1->v3, v3->v0
        e1 = np.stack([flags[b + 1], flags[b + 2], inner], 1)      # v1->v2, v2->v3, v3->v1
        return idx, np.repeat(b + 3, 2), np.stack([e0, e1], 1).reshape(-1, 3)
    if mode == "polygon":
        t = max(count - 2, 0)
        i = np.arange(t, dtype=np.int64)
        # Fanned as (v[i+1], v[i+2], v0): v[i+1]->v[i+2] is always a polygon edge, v[i+2]->v0
        # only for the last triangle, v0->v[i+1] only for the first.
        idx = np.stack([i + 1, i + 2, np.zeros(t, np.int64)], 1)
        last, first = np.zeros(t, bool), np.zeros(t, bool)
        if t:
            last[-1], first[0] = flags[count - 1], flags[0]
        return idx, np.zeros(t, np.int64), np.stack([flags[i + 1] if t else last, last, first], 1)
    tris = assemble_triangles(mode, count)
    if mode == "triangles":
        return tris.indices, tris.provoking_vertex, flags[tris.indices]
    if mode == "quad_strip":
        # Quad i is (v2i, v2i+1, v2i+3, v2i+2): no edge flags; only the split diagonal is hidden.
        edges = np.ones((len(tris.indices), 3), bool)
        edges[0::2, 2] = False     # (v0, v1, v3): v3 -> v0 is the diagonal
        edges[1::2, 0] = False     # (v0, v3, v2): v0 -> v3 is the diagonal
        return tris.indices, tris.provoking_vertex, edges
    return tris.indices, tris.provoking_vertex, np.ones((len(tris.indices), 3), bool)
