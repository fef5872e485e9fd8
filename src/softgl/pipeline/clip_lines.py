"""Clipping of lines and points (GL 2.1 section 2.12) and Mesa's float32 viewport transform.

Frames: ``clip_pos`` arrays hold clip coordinates (x_c, y_c, z_c, w_c); the view volume is
-w_c <= x_c, y_c, z_c <= w_c.  Attributes are interpolated with the same clip-space
parameter t as the position (GL 2.1 sections 2.12 and 2.14.8).

What Mesa does (gallium draw module ``draw_pipe_clip.c``, ``do_clip_line`` / ``clip_point``,
reproduced in behaviour and verified against OSMesa in ``tests/kernels/test_lines.py``):

* Arithmetic is float32 (the draw module's vertex format).
* A line whose endpoints are both inside passes through untouched; one whose endpoints are
  both outside the same plane is dropped.  Otherwise, for every
  view-volume plane with distance d = w -/+ coord (outcode order x <= w, x >= -w, y <= w,
  y >= -w, z >= -w, z <= w): if d1 < 0, t1 = max(t1, d1 / (d1 - d0)); if d0 < 0,
  t0 = max(t0, d0 / (d0 - d1)); the line is dropped as soon as t0 + t1 >= 1.  An endpoint
  outside any plane is replaced by v0 + t0 (v1 - v0), resp. v1 + t1 (v0 - v1), positions and
  attributes alike.  (The plane order does not change the result: t0, t1 are maxima.)
* A point is kept iff its position is inside every plane (d >= 0; no guard band: points
  outside the viewport but inside the window are not drawn, points exactly on a plane are).
"""
from __future__ import annotations

import numpy as np

_F32 = np.float32


def _plane_distances(p: np.ndarray) -> np.ndarray:
    """(..., 4) float32 clip positions -> (..., 6) float32 distances to the view-volume planes,
    in Mesa's outcode order; >= 0 inside."""
    x, y, z, w = p[..., 0], p[..., 1], p[..., 2], p[..., 3]
    return np.stack([w - x, w + x, w - y, w + y, w + z, w - z], axis=-1)


def clip_points(clip_pos: np.ndarray) -> np.ndarray:
    """Which points survive clipping: (P, 4) clip coordinates -> (P,) bool keep mask.

    GL 2.1 section 2.12: a point is kept iff -w <= x, y, z <= w (tests in float32 as Mesa's
    draw module; NaN coordinates are dropped)."""
    p = np.asarray(clip_pos, dtype=np.float64).astype(_F32)
    with np.errstate(invalid="ignore"):
        d = _plane_distances(p)
        return np.all(d >= 0, axis=-1)


def clip_lines(
    clip_pos: np.ndarray, varyings: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Clip line segments to the view volume, GL 2.1 section 2.12, as Mesa's draw module.

    clip_pos (L, 2, 4) clip coordinates of the endpoints; varyings (L, 2, K) attributes
    (K may be 0).  Returns ``(clip_pos_out (L2, 2, 4) float64, varyings_out (L2, 2, K)
    float64, source (L2,) int64)``: the surviving segments in input order, source[j] the
    input segment j came from (one output per input at most).  Endpoints inside are copied
    unchanged (float64 in, float64 out); new endpoints are computed in float32 like Mesa.
    Flat shading: take the colour from the input's provoking vertex via ``source`` (the
    clipped endpoint's colour is interpolated).  The endpoints the clipper replaced are
    those outside the view volume: ``~clip_points(clip_pos[source].reshape(-1, 4))`` (pass
    that, reshaped to (L2, 2), as ``from_clipper`` to :func:`to_window_f32`).
    """
    pos = np.asarray(clip_pos, dtype=np.float64)
    var = np.asarray(varyings, dtype=np.float64)
    if pos.ndim != 3 or pos.shape[1:] != (2, 4):
        raise ValueError(f"clip_pos must have shape (L, 2, 4), got {pos.shape}")
    if var.ndim != 3 or var.shape[:2] != pos.shape[:2]:
        raise ValueError(f"varyings must have shape (L, 2, K) with L = {pos.shape[0]}, "
                         f"got {var.shape}")
    p32 = pos.astype(_F32)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        d = _plane_distances(p32)  # (L, 2, 6)
        d0 = d[:, 0, :]
        d1 = d[:, 1, :]
        out0 = ~(d0 >= 0)  # NaN counts as outside
        out1 = ~(d1 >= 0)
        # d0 / (d0 - d1) where the start is outside a plane (llvmpipe's t0), likewise t1.
        t0_p = np.where(d0 < 0, d0 / (d0 - d1), _F32(0))
        t1_p = np.where(d1 < 0, d1 / (d1 - d0), _F32(0))
        t0 = np.max(t0_p, axis=1).astype(_F32)
        t1 = np.max(t1_p, axis=1).astype(_F32)
        finite = np.isfinite(p32).all(axis=(1, 2))
        clipped0 = out0.any(axis=1)
        clipped1 = out1.any(axis=1)
        # Both endpoints outside one plane: rejected before any t is computed (Mesa's
        # clip_line; a segment parallel to that plane would give d0 / (d0 - d1) = -inf).
        outside_one_plane = (out0 & out1).any(axis=1)
        # Mesa drops the segment as soon as the running t0 + t1 reaches 1; the final sums
        # are the running maxima, so testing the final values is the same.
        keep = finite & ~outside_one_plane & ~(t0 + t1 >= 1) & ~np.isnan(t0) & ~np.isnan(t1)
    idx = np.flatnonzero(keep)
    out_pos = pos[idx].copy()
    out_var = var[idx].copy()
    c0 = clipped0[idx]
    c1 = clipped1[idx]
    if c0.any() or c1.any():
        v32 = var[idx].astype(_F32)
        a = p32[idx, 0]
        b = p32[idx, 1]
        va = v32[:, 0]
        vb = v32[:, 1]
        ta = t0[idx][:, None]
        tb = t1[idx][:, None]
        # Mesa's LINTERP(t, out, in) = out + t * (in - out), in float32.
        new0 = (a + ta * (b - a)).astype(np.float64)
        new1 = (b + tb * (a - b)).astype(np.float64)
        nv0 = (va + ta * (vb - va)).astype(np.float64)
        nv1 = (vb + tb * (va - vb)).astype(np.float64)
        out_pos[c0, 0] = new0[c0]
        out_pos[c1, 1] = new1[c1]
        out_var[c0, 0] = nv0[c0]
        out_var[c1, 1] = nv1[c1]
    return out_pos, out_var, idx.astype(np.int64)


def _round_f32(x: np.ndarray) -> np.ndarray:
    """float64 -> nearest float32 value (as float64)."""
    return np.asarray(x, dtype=np.float64).astype(_F32).astype(np.float64)


def to_window_f32(
    clip_pos: np.ndarray,
    viewport: tuple[int, int, int, int],
    depth_range: tuple[float, float],
    framebuffer_height: int,
    from_clipper: np.ndarray | None = None,
) -> np.ndarray:
    """Mesa's viewport transform for lines and points, bit for bit (GL 2.1 section 2.11.1).

    clip_pos (..., 4) -> (..., 4) float64 [x_w, y_w, z_w, w_c] in the frame of
    :func:`softgl.pipeline.clipping.to_window`, but with Mesa's float32 rounding:

    * llvmpipe's JIT-compiled vertex path computes ``ndc = clip * (1 / w_c)`` and then one
      fused multiply-add per axis, ``x_d = fma(x_ndc, width / 2, x + width / 2)``;
    * y is computed in the y-down frame the state tracker gives a window-system framebuffer,
      ``y_d = fma(y_ndc, -height / 2, H - y - height / 2)`` (H = framebuffer_height), and
      returned as ``y_w = H - y_d`` exactly (float64), so that the line / point kernels,
      which work in that frame, recover Mesa's float32 y_d exactly;
    * vertices made by the clipper (``from_clipper`` (...,) bool True) get their position
      from C code in ``draw_pipe_clip.c`` instead: the same formula with a separate float32
      multiply and add (no fma).

    Lines and points are sensitive to these last bits (llvmpipe tests an endpoint's offset
    from the pixel centre), so use this for them.  The fma is emulated in float64 (exact
    product; the sum is rounded twice, which can differ from a true fma only when it lands
    exactly half-way between two float32 values).
    """
    c = np.asarray(clip_pos, dtype=np.float64).astype(_F32)
    vx, vy, vw, vh = (float(v) for v in viewport)
    near, far = float(depth_range[0]), float(depth_range[1])
    fb_h = float(framebuffer_height)
    scale = np.array([vw / 2, -vh / 2, (far - near) / 2], dtype=_F32)
    trans = np.array([vx + vw / 2, fb_h - (vy + vh / 2), (far + near) / 2], dtype=_F32)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        oow = _F32(1.0) / c[..., 3]
        ndc = c[..., :3] * oow[..., None]  # float32
        fused = _round_f32(ndc.astype(np.float64) * scale.astype(np.float64)
                           + trans.astype(np.float64))
        if from_clipper is not None and np.any(from_clipper):
            separate = ((ndc * scale) + trans).astype(np.float64)  # float32 mul, then add
            fused = np.where(np.asarray(from_clipper, dtype=bool)[..., None], separate, fused)
    out = np.empty(c.shape, dtype=np.float64)
    out[..., 0] = fused[..., 0]
    out[..., 1] = fb_h - fused[..., 1]
    out[..., 2] = fused[..., 2]
    out[..., 3] = np.asarray(clip_pos, dtype=np.float64)[..., 3]
    return out
