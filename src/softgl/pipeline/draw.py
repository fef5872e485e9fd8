"""The pipeline, stage by stage, for one batch of vertices:

    object -> eye (modelview) -> lighting -> clip (projection) -> primitive assembly
    -> clipping -> window (viewport, depth range) -> facing / culling -> rasterisation

Each stage is a function over whole arrays (see the modules named below); this module only
connects them. Per-pixel Phong shading moves lighting after rasterisation: the vertices then
carry eye position, normal and colour instead of lit colours.

Two routes lead from the vertex stages to pixels. Filled Gouraud / flat triangles
(draw_triangles) go straight from the lit vertices to the indexed rasteriser, which performs
facing, culling and the corner-colour choice per triangle itself; only triangles that cross a
clip plane are clipped here first. Feedback and per-pixel Phong take screen_triangles, which
builds each triangle's window coordinates and attributes explicitly (ScreenTriangles /
PhongTriangles); tests/pipeline/test_draw.py checks both routes give the same pixels.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..framebuffer import Framebuffer
from ..state.context import GLState
from .assembly import assemble_polygon_edges, assemble_triangles
from .clip_lines import clip_lines, clip_points, to_window_f32
from .clipping import clip_triangles, clip_triangles_with_edges, to_window
from .lighting import clamp_colors, light_batch
from .line_assembly import assemble_lines
from .rasterize import (
    PhongTriangles,
    ScreenTriangles,
    cull_code,
    depth_code,
    facing,
    raster_bands,
    rasterize,
    rasterize_phong,
    select_faces,
)
from .records import LitColors, VertexBatch, rows_of
from .shading import flat_corners, smooth_corners
from .transform import clip_from_eye, eye_from_object, eye_normals, homogeneous

TRIANGLE_MODES = ("triangles", "triangle_strip", "triangle_fan", "quads", "quad_strip", "polygon")
LINE_MODES = ("lines", "line_strip", "line_loop")


class Matrices(NamedTuple):
    """The modelview and projection matrices a draw was issued under (section 2.11: a vertex
    is transformed by the matrices current when it is specified)."""
    modelview: np.ndarray
    projection: np.ndarray


def current_matrices(state: GLState) -> Matrices:
    return Matrices(state.modelview.top, state.projection.top)


class ScreenLines(NamedTuple):
    """Clipped segments: window (L, 2, 4), varyings (L, 2, 8); first (L,) True for the first
    segment of a primitive (feedback's GL_LINE_RESET_TOKEN)."""
    window: np.ndarray
    varyings: np.ndarray
    first: np.ndarray


class ScreenPoints(NamedTuple):
    """Points inside the view volume: window (P, 4), varyings (P, 8)."""
    window: np.ndarray
    varyings: np.ndarray


def light(state: GLState, batch: VertexBatch, eye: np.ndarray, normals: np.ndarray) -> LitColors:
    """Section 2.14: lit colours when lighting is on, else the clamped current colours."""
    if not state.lighting:
        primary = clamp_colors(batch.colors)
        return LitColors(primary, np.zeros_like(primary))
    return LitColors(*light_batch(eye, normals, batch.colors, state.lights, state.light_model,
                                  state.front_material, state.back_material,
                                  state.color_material, batch.materials))


def _corners(batch: VertexBatch, clip: np.ndarray):
    """Triangle corners (T, 3) and provoking vertices (T,) as indices into the batch arrays."""
    elements = batch.elements
    needs_clipping = False
    if batch.mode == "quads":
        used = clip if elements is None else clip[elements]
        w = used[:, 3:4]
        needs_clipping = bool((np.abs(used[:, :3]) > w).any())
    count = len(batch.positions) if elements is None else len(elements)
    if batch.mode == "triangles" and elements is not None:
        # Independent triangles: the corners are the element list itself (views, no copies).
        t = count // 3
        return elements[:3 * t].reshape(t, 3), elements[2:3 * t:3]
    triangles = assemble_triangles(batch.mode, count, needs_clipping)
    if elements is None:
        return triangles.indices, triangles.provoking_vertex
    return elements[triangles.indices], elements[triangles.provoking_vertex]


def _screen(state: GLState, clip: np.ndarray, per_vertex: np.ndarray, corners: np.ndarray,
            provoking: np.ndarray, flat: bool, back_offset: int, k_out: int):
    """Clipping, viewport, facing, culling and corner values for every triangle.

    Triangles inside the view volume take the fused kernel (kernels/triangles.py); the few
    that cross a plane go through the general clipper and the numpy stages, and the two are
    merged back into primitive order. Returns (window (T', 3, 4), varyings (T', 3, k_out),
    front (T',) bool).
    """
    from ..kernels.triangles import EMITTED, NEEDS_CLIPPING, gather_triangles

    raster = state.raster
    n_triangles = len(corners)
    window_v, codes = _project(state, clip)
    window = np.empty((n_triangles, 3, 4))
    varyings = np.empty((n_triangles, 3, k_out))
    front = np.empty(n_triangles, np.bool_)
    status = np.empty(n_triangles, np.int8)
    n = gather_triangles(window_v, codes, np.ascontiguousarray(per_vertex), corners, provoking,
                         flat, back_offset, k_out, raster.front_face_ccw, cull_code(raster),
                         window, varyings, front, status)
    pieces = _clipped_pieces(state, clip, codes, per_vertex, corners, provoking, flat) \
        if (status == NEEDS_CLIPPING).any() else None
    if pieces is None:
        return window[:n], varyings[:n], front[:n]

    # Triangles crossing a clip plane: the stage-by-stage path, then merge in order.
    piece_window = pieces[0].reshape(-1, 3, 4)
    piece_front, keep = facing(piece_window, raster)
    piece_vary = select_faces(pieces[1].reshape(len(piece_window), 3, per_vertex.shape[1]), piece_front,
                              back_offset, k_out)
    order = np.argsort(np.concatenate([np.flatnonzero(status == EMITTED), pieces[2][keep]]), kind="stable")
    return (np.concatenate([window[:n], piece_window[keep]])[order],
            np.concatenate([varyings[:n], piece_vary[keep]])[order],
            np.concatenate([front[:n], piece_front[keep]])[order])


# Triangles go through clipping and rasterisation this many at a time: the per-triangle arrays
# (about 500 bytes a triangle) then stay small whatever the draw's size.
TRIANGLE_CHUNK = 1 << 16


def _transform(state: GLState, batch: VertexBatch, matrices: Matrices | None = None):
    """Section 2.11: eye (N, 4) and clip (N, 4) positions, and eye normals (N, 3) when lighting
    is on (else None), by `matrices` (None: the current ones)."""
    modelview, projection = matrices or current_matrices(state)
    eye = eye_from_object(batch.positions, modelview)
    clip = clip_from_eye(eye, projection)
    normals = eye_normals(batch.normals, modelview, state.normalize, state.rescale_normal) \
        if state.lighting else None
    return eye, clip, normals


def _has_secondary(state: GLState) -> bool:
    """Whether lit vertices can have a non-zero secondary colour (section 2.14.1)."""
    return state.lighting and state.light_model.separate_specular


def _lit_vertices(state: GLState, batch: VertexBatch, eye: np.ndarray, normals, compact: bool = False):
    """Lit colours per vertex: (N, 8) [primary RGBA, secondary RGB, 0], then the back face's 8
    when two-sided lighting is on (N, 16); and whether it is. compact, when no secondary colour
    can arise: primary RGBA only, (N, 4) or (N, 8)."""
    lit = light(state, batch, eye, normals)
    two_sided = lit.back_primary is not None
    if compact and not _has_secondary(state):
        parts = [lit.primary] + ([lit.back_primary] if two_sided else [])
        return np.concatenate(parts, axis=1), two_sided
    parts = [lit.primary, lit.secondary]
    if two_sided:
        parts += [lit.back_primary, lit.back_secondary]
    per_vertex = np.concatenate(parts, axis=1)
    per_vertex[:, 7::8] = 0.0                                # secondary alpha is unused
    return per_vertex, two_sided


def screen_triangles(state: GLState, batch: VertexBatch, matrices: Matrices | None = None):
    """Run the vertex stages once, then clipping, viewport and facing per chunk of triangles;
    yields ScreenTriangles (or PhongTriangles) in primitive order."""
    if batch.mode not in TRIANGLE_MODES or len(batch.positions) == 0:
        return
    eye, clip, normals = _transform(state, batch, matrices)
    corners, provoking = _corners(batch, clip)
    corners, provoking = corners.astype(np.int64, copy=False), provoking.astype(np.int64)

    # Feedback reports per-vertex colours, so it takes the Gouraud path.
    if state.raster.shade_model == "phong" and state.lighting and state.render_mode == "render":
        w = eye[:, 3:4]
        with np.errstate(divide="ignore", invalid="ignore"):
            eye3 = np.where(w != 0.0, eye[:, :3] / np.where(w != 0.0, w, 1.0), eye[:, :3])
        per_vertex = np.concatenate([eye3, normals, batch.colors], axis=1)     # (N, 10)
        for part in _chunks(len(corners)):
            yield PhongTriangles(*_screen(state, clip, per_vertex, corners[part], provoking[part], False, -1, 10))
        return

    per_vertex, two_sided = _lit_vertices(state, batch, eye, normals)
    flat = state.raster.shade_model == "flat"
    for part in _chunks(len(corners)):
        window, varyings, _ = _screen(state, clip, per_vertex, corners[part], provoking[part], flat,
                                      8 if two_sided else -1, 8)
        yield ScreenTriangles(window, varyings)


def _project(state: GLState, clip: np.ndarray):
    """Section 2.11.1 per vertex: window (N, 4) [x_w, y_w, z_w, w_c] and outcodes (N,) uint8."""
    from ..kernels.triangles import project_vertices

    raster = state.raster
    window = np.empty((len(clip), 4))
    codes = np.empty(len(clip), np.uint8)
    project_vertices(np.ascontiguousarray(clip), np.asarray(raster.viewport, np.float64),
                     np.asarray(raster.depth_range, np.float64), window, codes)
    return window, codes


def _clipped_pieces(state: GLState, clip, codes, per_vertex, corners, provoking, flat):
    """Section 2.12 for the triangles that cross a clip plane (the rasteriser skips them by their
    codes): their pieces as (window (3P, 4), colours (3P, K), after (P,)), piece p to be drawn
    right after triangle after[p], so primitive order is kept; None when no triangle crosses."""
    c = codes[corners]
    crossing = ((c[:, 0] | c[:, 1] | c[:, 2]) != 0) & ((c[:, 0] & c[:, 1] & c[:, 2]) == 0)
    need = np.flatnonzero(crossing)
    if len(need) == 0:
        return None
    values = flat_corners(per_vertex, provoking[need]) if flat else smooth_corners(per_vertex, corners[need])
    piece_clip, piece_values, source = clip_triangles(clip[corners[need]], values)
    piece_window = to_window(piece_clip, state.raster.viewport, state.raster.depth_range)
    # a flat piece has the provoking colours at every corner already; the column count is
    # explicit because every triangle may clip away (no pieces: a reshape cannot infer it)
    return (piece_window.reshape(-1, 4), piece_values.reshape(3 * len(piece_window), per_vertex.shape[1]),
            need[source])


def batchable(state: GLState, batch: VertexBatch) -> bool:
    """Whether a draw takes draw_triangles' route (filled Gouraud / flat triangles, rendered),
    where many draws recorded under the same state can run as one (draw_triangles)."""
    return (batch.mode in TRIANGLE_MODES and batch.materials is None and state.render_mode == "render"
            and not _uses_polygon_mode(state) and not (state.raster.shade_model == "phong" and state.lighting))


def draw_triangles(state: GLState, framebuffer: Framebuffer, draws: list[tuple[VertexBatch, Matrices | None]]) -> None:
    """Filled triangles with per-vertex (Gouraud or flat) colours, straight from the lit
    vertices: the rasteriser reads each triangle's corners through its indices and decides
    facing, culling and the face's colours itself (kernels/raster.raster_indexed), so no
    per-triangle arrays are built. Same result as rasterising screen_triangles().

    `draws` are draws issued in this order under the same GL state, each with the matrices of
    its call: each is transformed on its own, then all are lit, projected and rasterised in one
    pass (every vertex and triangle gets exactly the values it would get drawn alone, and the
    triangles reach the rasteriser in the same order)."""
    from ..kernels.raster import raster_indexed

    draws = [(b, m) for b, m in draws if b.mode in TRIANGLE_MODES and len(b.positions)]
    if not draws:
        return
    clip, per_vertex, two_sided, window, codes = _vertex_stage(state, draws)
    if len(draws) == 1:
        corners, provoking = _corners(draws[0][0], clip)
    else:
        parts, start = [], 0
        for batch, _ in draws:
            n = len(batch.positions)
            c, p = _corners(batch, clip[start:start + n])
            parts.append((c.astype(np.int64) + start, p.astype(np.int64) + start))
            start += n
        corners = np.concatenate([c for c, _ in parts])
        provoking = np.concatenate([p for _, p in parts])
    flat = state.raster.shade_model == "flat"
    pieces = _clipped_pieces(state, clip, codes, per_vertex, corners, provoking, flat) \
        if codes.any() else None
    raster = state.raster
    face_columns = 8 if _has_secondary(state) else 4
    raster_indexed(window, codes, per_vertex, corners, provoking, flat, face_columns if two_sided else -1,
                   raster.front_face_ccw, cull_code(raster),
                   framebuffer.color, framebuffer.depth, framebuffer.tests_depth(raster.depth_test),
                   depth_code(raster), bool(raster.depth_mask),
                   np.array(raster.color_mask, np.bool_), bands=raster_bands(len(corners), framebuffer),
                   pieces=pieces, secondary=face_columns == 8)


# The vertex stages run on this many vertices at a time: their temporaries (lighting's are
# about 300 bytes a vertex) then stay small whatever the draw's size.
VERTEX_BLOCK = 1 << 15


def _vertex_stage(state: GLState, draws: list[tuple[VertexBatch, Matrices | None]]):
    """Transform (each draw by its own matrices, kernels/transform.py), lighting and viewport for
    every vertex of the draws, in order, VERTEX_BLOCK vertices at a time (the eye positions and
    normals then stay small whatever the draws' size).

    Returns clip (N, 4), per-vertex colours (see _lit_vertices, compact), whether two-sided,
    window (N, 4) and outcodes (N,)."""
    from ..kernels.transform import DrawMatrices, VertexFlags, transform

    batches = [b for b, _ in draws]
    matrices = [m or current_matrices(state) for _, m in draws]
    if len(draws) == 1:
        positions, normals, colors = batches[0].positions, batches[0].normals, batches[0].colors
    else:
        positions = np.concatenate([homogeneous(b.positions) for b in batches])
        normals = np.concatenate([b.normals for b in batches])
        colors = np.concatenate([b.colors for b in batches])
    n = len(positions)
    starts = np.zeros(len(draws) + 1, np.int64)
    np.cumsum([len(b.positions) for b in batches], out=starts[1:])
    modelviews = np.array([m.modelview for m in matrices])
    projections = np.array([m.projection for m in matrices])
    flags = VertexFlags(state.normalize, state.rescale_normal)
    # Lighting reads the eye positions, eye normals and colours (and per-vertex materials, which
    # only a draw of its own has: batchable).
    materials = batches[0].materials if len(draws) == 1 else None
    by_kernel = state.lighting and materials is None
    clip = np.empty((n, 4))
    per_vertex, two_sided = None, False
    for start in range(0, n, VERTEX_BLOCK):
        rows = slice(start, min(n, start + VERTEX_BLOCK))
        # the draws' row ranges within this block (draws outside it get empty ranges)
        block_starts = np.clip(starts, rows.start, rows.stop) - rows.start
        eye, clip[rows], eye_normals = transform(homogeneous(positions[rows]), normals[rows],
                                                 DrawMatrices(block_starts, modelviews, projections), flags)
        if by_kernel:
            lit, two_sided = _lit_by_kernel(state, eye, eye_normals, colors[rows])
        else:
            block = rows_of(VertexBatch("triangles", positions, normals, colors, materials=materials), rows)
            block = block._replace(positions=eye, normals=eye_normals)
            lit, two_sided = _lit_vertices(state, block, eye, eye_normals if state.lighting else None,
                                           compact=True)
        if per_vertex is None:
            per_vertex = np.empty((n, lit.shape[1]))
        per_vertex[rows] = lit
    window, codes = _project(state, clip)
    return clip, per_vertex, two_sided, window, codes


def _lit_by_kernel(state: GLState, eye: np.ndarray, normals: np.ndarray, colors: np.ndarray):
    """Section 2.14.1 per vertex by kernels/lighting.light_vertices (the equation per-pixel Phong
    also uses): the per-vertex colours of _lit_vertices (compact) and whether two-sided."""
    from ..kernels.lighting import light_vertices
    from .shading import pack_lights, pack_materials, pack_model, pack_tracked

    model = state.light_model
    two_sided, secondary = bool(model.two_side), _has_secondary(state)
    out = np.empty((len(eye), (8 if secondary else 4) * (2 if two_sided else 1)))
    light_vertices(eye, normals, np.ascontiguousarray(colors, np.float64), pack_lights(state.lights),
                   pack_materials(state.front_material, state.back_material), pack_tracked(state.color_material),
                   pack_model(model), two_sided, secondary, out)
    return out, two_sided


def _chunks(count: int):
    return [slice(start, start + TRIANGLE_CHUNK) for start in range(0, count, TRIANGLE_CHUNK)]


def _colour_vertices(state: GLState, batch: VertexBatch, matrices: Matrices | None):
    """Vertex stages shared by lines and points: (clip (N, 4), colours (N, 8), sequence (M,) of
    vertex indices in primitive order). Lines and points are lit with the front material only
    (two-sided lighting is for polygons, section 2.14.1)."""
    eye, clip, normals = _transform(state, batch, matrices)
    lit = light(state, batch, eye, normals)
    colours = np.concatenate([lit.primary, lit.secondary], axis=1)
    colours[:, 7] = 0.0
    sequence = np.arange(len(batch.positions)) if batch.elements is None else batch.elements
    return clip, colours, sequence


def screen_lines(state: GLState, batch: VertexBatch, framebuffer_height: int,
                 matrices: Matrices | None = None) -> ScreenLines:
    """Section 3.4: segments of GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP, clipped (section 2.12)
    and mapped with Mesa's float32 viewport transform (lines are sensitive to its last bits)."""
    clip, colours, sequence = _colour_vertices(state, batch, matrices)
    segments, provoking = assemble_lines(batch.mode, len(sequence))
    segments, provoking = sequence[segments], sequence[provoking]
    flat = state.raster.shade_model == "flat"
    ends = clip[segments]
    values = np.repeat(colours[provoking][:, None], 2, axis=1) if flat else colours[segments]
    pos, var, source = clip_lines(ends, values)
    if flat:
        var = np.repeat(colours[provoking[source]][:, None], 2, axis=1)
    new_ends = ~clip_points(ends[source].reshape(-1, 4)).reshape(-1, 2)
    window = to_window_f32(pos, state.raster.viewport, state.raster.depth_range, framebuffer_height,
                           from_clipper=new_ends)
    first = np.ones(len(segments), bool) if batch.mode == "lines" else np.arange(len(segments)) == 0
    return ScreenLines(np.ascontiguousarray(window), np.ascontiguousarray(var), first[source])


def screen_points(state: GLState, batch: VertexBatch, framebuffer_height: int,
                  matrices: Matrices | None = None) -> ScreenPoints:
    """Section 3.3: points (of glPointSize, drawn by kernels/lines.py); a point outside the view
    volume is discarded, whatever its size."""
    clip, colours, sequence = _colour_vertices(state, batch, matrices)
    keep = sequence[clip_points(clip[sequence])]
    window = to_window_f32(clip[keep], state.raster.viewport, state.raster.depth_range, framebuffer_height)
    return ScreenPoints(np.ascontiguousarray(window), np.ascontiguousarray(colours[keep]))


def _uses_polygon_mode(state: GLState) -> bool:
    raster = state.raster
    return raster.polygon_mode_front != "fill" or raster.polygon_mode_back != "fill"


def draw_polygon_mode(state: GLState, framebuffer: Framebuffer, batch: VertexBatch,
                      matrices: Matrices | None = None) -> None:
    """Section 3.5.4, glPolygonMode: each polygon drawn as its boundary edges, vertices, or
    filled, by the face it shows, in Mesa's order (pipeline/polygon_mode.py)."""
    from ..kernels.lines import raster_lines, raster_points
    from .polygon_mode import LINE, POINT, mode_runs, polygon_edges

    eye, clip, normals = _transform(state, batch, matrices)
    per_vertex, two_sided = _lit_vertices(state, batch, eye, normals)
    sequence = np.arange(len(batch.positions)) if batch.elements is None else batch.elements
    flags = None if batch.edge_flags is None else batch.edge_flags[sequence]
    corners, provoking, edges = assemble_polygon_edges(batch.mode, len(sequence), flags)
    corners, provoking = sequence[corners], sequence[provoking]
    values = flat_corners(per_vertex, provoking) if state.raster.shade_model == "flat" \
        else smooth_corners(per_vertex, corners)
    tri_pos = clip[corners]
    pos, var, edge_out, source = clip_triangles_with_edges(tri_pos, values, edges)
    new = ~(pos[:, :, None] == tri_pos[source][:, None]).all(-1).any(-1)
    raster = state.raster
    window = to_window_f32(pos, raster.viewport, raster.depth_range, framebuffer.height, from_clipper=new)
    # Mesa's unfilled stage: a zero-area triangle counts as clockwise.
    area = (window[:, 1, 0] - window[:, 0, 0]) * (window[:, 2, 1] - window[:, 0, 1]) \
        - (window[:, 2, 0] - window[:, 0, 0]) * (window[:, 1, 1] - window[:, 0, 1])
    front = (area > 0) if raster.front_face_ccw else ~(area > 0)
    keep = np.ones(len(window), bool)
    if raster.cull_face:
        keep = {"front": ~front, "back": front, "front_and_back": np.zeros(len(window), bool)}[raster.cull_face_mode]
    window, var, edge_out, front = window[keep], var[keep], edge_out[keep], front[keep]
    colours = select_faces(var, front, 8 if two_sided else -1, 8)
    prims = polygon_edges(window, colours, edge_out, front, raster.polygon_mode_front, raster.polygon_mode_back)
    buffers = (framebuffer.color, framebuffer.depth, framebuffer.tests_depth(raster.depth_test),
               depth_code(raster), bool(raster.depth_mask),
               np.array(raster.color_mask, np.bool_))
    for mode, tris, sl in mode_runs(prims):
        if mode == LINE:
            raster_lines(np.ascontiguousarray(prims.lines_window[sl]), np.ascontiguousarray(prims.lines_varyings[sl]), *buffers,
                         float(raster.line_width))
        elif mode == POINT:
            raster_points(np.ascontiguousarray(prims.points_window[sl]), np.ascontiguousarray(prims.points_varyings[sl]), *buffers,
                          float(raster.point_size))
        else:
            rasterize(ScreenTriangles(np.ascontiguousarray(window[tris]), np.ascontiguousarray(colours[tris])),
                      framebuffer, raster)


def draw_batch(state: GLState, framebuffer: Framebuffer, batch: VertexBatch,
               matrices: Matrices | None = None) -> list:
    """Draw a batch into the framebuffer, transformed by `matrices` (None: the current ones);
    in feedback mode draw nothing and return its screen primitives (a list of ScreenTriangles /
    ScreenLines / ScreenPoints groups).

    NaN and infinite input is legal GL (the primitives it touches are dropped), so numpy's
    floating-point warnings are silenced here rather than shown to the user."""
    with np.errstate(all="ignore"):
        return _draw_batch(state, framebuffer, batch, matrices)


def draw_batches(state: GLState, framebuffer: Framebuffer,
                 draws: list[tuple[VertexBatch, Matrices | None]]) -> None:
    """Draws recorded in this order under the current state (each with its own matrices),
    rendered: consecutive batchable ones as one draw_triangles pass, the others one by one."""
    with np.errstate(all="ignore"):
        run: list[tuple[VertexBatch, Matrices | None]] = []
        for batch, matrices in draws:
            if batchable(state, batch):
                run.append((batch, matrices))
                continue
            if run:
                draw_triangles(state, framebuffer, run)
                run = []
            _draw_batch(state, framebuffer, batch, matrices)
        if run:
            draw_triangles(state, framebuffer, run)


def _draw_batch(state: GLState, framebuffer: Framebuffer, batch: VertexBatch, matrices: Matrices | None) -> list:
    from ..kernels.lines import raster_lines, raster_points

    if len(batch.positions) == 0:
        return []
    raster = state.raster
    render = state.render_mode == "render"
    if batch.mode in LINE_MODES or batch.mode == "points":
        if batch.mode == "points":
            prims = screen_points(state, batch, framebuffer.height, matrices)
            draw, width = raster_points, raster.point_size
        else:
            prims = screen_lines(state, batch, framebuffer.height, matrices)
            draw, width = raster_lines, raster.line_width
        if render and len(prims.window):
            draw(prims.window, prims.varyings, framebuffer.color, framebuffer.depth,
                 framebuffer.tests_depth(raster.depth_test), depth_code(raster),
                 bool(raster.depth_mask), np.array(raster.color_mask, np.bool_), float(width))
        return [] if render else [prims]
    if render and _uses_polygon_mode(state):
        draw_polygon_mode(state, framebuffer, batch, matrices)
        return []
    if render and not (state.raster.shade_model == "phong" and state.lighting):
        draw_triangles(state, framebuffer, [(batch, matrices)])
        return []
    groups = []
    for triangles in screen_triangles(state, batch, matrices):
        if not render:
            groups.append(triangles)
        elif isinstance(triangles, PhongTriangles):
            rasterize_phong(triangles, framebuffer, state)
        else:
            rasterize(triangles, framebuffer, state.raster)
    return groups
