"""Typed records passed between pipeline stages. Shapes: N vertices, T triangles."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

PRIMITIVE_MODES = ("points", "lines", "line_loop", "line_strip", "triangles", "triangle_strip",
                   "triangle_fan", "quads", "quad_strip", "polygon")


class MaterialArrays(NamedTuple):
    """One face's material, each field broadcastable against N vertices: (N, 4) or (1, 4);
    shininess (N,) or (1,)."""
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    emission: np.ndarray
    shininess: np.ndarray


class VertexBatch(NamedTuple):
    """The vertices of one draw (a glBegin/glEnd pair or a glDrawArrays/Elements call), in order.

    positions (N, 4) float64 object coordinates, or for vertex arrays of floats a view of the
    application's (N, 2..4) array (pipeline.transform.homogeneous converts it); normals (N, 3)
    object coordinates (likewise float64 or the application's float array); colors (N, 4) the
    current colour of each vertex (unclamped); materials: per-vertex (front, back) MaterialArrays
    when glMaterial was called between glBegin and glEnd, else None (the context's materials apply);
    elements (M,) uint32 (for GL_UNSIGNED_INT, the application's own array): the primitive's
    vertex sequence as indices into the arrays (glDrawElements: each distinct vertex is
    transformed and lit once), or None for the arrays in order;
    edge_flags (N,) bool: glEdgeFlag per vertex (section 2.6.2), or None when all are True.
    """
    mode: str
    positions: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    materials: tuple[MaterialArrays, MaterialArrays] | None = None
    elements: np.ndarray | None = None
    edge_flags: np.ndarray | None = None     # (N,) bool from glEdgeFlag, None: all True


class LitColors(NamedTuple):
    """Per-vertex colours after lighting (GL 2.1 sections 2.14.1 and 2.14.6), clamped to [0, 1].

    primary (N, 4); secondary (N, 4) holds the separate specular colour (zeros unless
    GL_SEPARATE_SPECULAR_COLOR); back_* are None unless two-sided lighting is on."""
    primary: np.ndarray
    secondary: np.ndarray
    back_primary: np.ndarray | None = None
    back_secondary: np.ndarray | None = None


class Triangles(NamedTuple):
    """Assembled triangles: vertex indices (T, 3) into the batch, in the primitive's order, and the
    index of each triangle's provoking vertex (T,) (GL 2.1 section 2.14.7, table 2.12)."""
    indices: np.ndarray
    provoking_vertex: np.ndarray


def merge_batches(batches: list[VertexBatch]) -> VertexBatch:
    """One batch from several of the same list mode (triangles or quads), each trimmed to whole
    primitives, in order; per-vertex materials are not merged (callers keep those apart)."""
    per = {"triangles": 3, "quads": 4}[batches[0].mode]
    keep = [b for b in batches if len(b.positions) >= per]
    if not keep:
        return batches[0]

    def cat(field):
        return np.concatenate([getattr(b, field)[:len(b.positions) // per * per] for b in keep])
    return VertexBatch(batches[0].mode, cat("positions"), cat("normals"), cat("colors"))


def rows_of(batch: VertexBatch, rows: slice) -> VertexBatch:
    """The batch's vertices `rows` (per-vertex arrays sliced, broadcast ones kept; no elements)."""
    n = len(batch.positions)

    def cut(a):
        return a[rows] if np.ndim(a) and len(a) == n else a

    materials = None if batch.materials is None else tuple(
        m._replace(**{f: cut(getattr(m, f)) for f in m._fields}) for m in batch.materials)
    return VertexBatch(batch.mode, batch.positions[rows], cut(batch.normals), cut(batch.colors),
                       materials=materials)


def used_rows(batch: VertexBatch) -> VertexBatch:
    """An indexed batch cut to the vertex rows its elements reach, lowest to highest (the
    elements rebased), so a draw of a few rows of a large array (freeglut draws a sphere one
    stack at a time from one array) transforms and lights only those."""
    elements = batch.elements
    if elements is None or len(elements) == 0 or batch.edge_flags is not None:
        return batch
    low, high = int(elements.min()), int(elements.max()) + 1
    if low == 0 and high == len(batch.positions):
        return batch
    return rows_of(batch, slice(low, high))._replace(elements=elements - elements.dtype.type(low))
