"""Matrix commands (GL 2.1 section 2.11.2). GL passes matrices in column-major order; the state
keeps them as ordinary (row, column) numpy matrices."""
from __future__ import annotations

import numpy as np

from ..state import matrices
from . import errors
from .convert import exactly
from .core import command, invalid_value, lookup
from .core import Signal
from .enums import table

MATRIX_MODES = table(MODELVIEW="modelview", PROJECTION="projection", TEXTURE="texture")


def _from_gl(m, dtype=np.float64) -> np.ndarray:
    """16 values in GL's column-major order (or a 4x4 array as glGet returns it) -> matrix
    (the f commands' GLfloats: dtype float32)."""
    return exactly(m, 16).astype(dtype).astype(np.float64).reshape(4, 4).T


@command(flushes=False)
def glMatrixMode(ctx, mode):
    ctx.state.matrix_mode = lookup(MATRIX_MODES, mode, "bad matrix mode")


@command(flushes=False)
def glLoadIdentity(ctx):
    ctx.state.current_matrix_stack.top = np.eye(4)


@command(flushes=False)
def glLoadMatrixf(ctx, m):
    ctx.state.current_matrix_stack.top = _from_gl(m, np.float32)


@command(flushes=False)
def glLoadMatrixd(ctx, m):
    ctx.state.current_matrix_stack.top = _from_gl(m)


@command(flushes=False)
def glMultMatrixf(ctx, m):
    ctx.state.current_matrix_stack.multiply(_from_gl(m, np.float32))


@command(flushes=False)
def glMultMatrixd(ctx, m):
    ctx.state.current_matrix_stack.multiply(_from_gl(m))


@command(flushes=False)
def glLoadTransposeMatrixf(ctx, m):
    ctx.state.current_matrix_stack.top = _from_gl(m, np.float32).T


@command(flushes=False)
def glLoadTransposeMatrixd(ctx, m):
    ctx.state.current_matrix_stack.top = _from_gl(m).T


@command(flushes=False)
def glMultTransposeMatrixf(ctx, m):
    ctx.state.current_matrix_stack.multiply(_from_gl(m, np.float32).T)


@command(flushes=False)
def glMultTransposeMatrixd(ctx, m):
    ctx.state.current_matrix_stack.multiply(_from_gl(m).T)


@command(flushes=False)
def glPushMatrix(ctx):
    stack = ctx.state.current_matrix_stack
    if stack.depth >= stack.max_depth:
        raise Signal(errors.STACK_OVERFLOW, "matrix stack is full")
    stack.push()


@command(flushes=False)
def glPopMatrix(ctx):
    stack = ctx.state.current_matrix_stack
    if stack.depth <= 1:
        raise Signal(errors.STACK_UNDERFLOW, "matrix stack has one matrix")
    stack.pop()


def _f32(*values):
    # The values as GLfloats: round through float32 as C would (1e39 is inf).
    with np.errstate(over="ignore"):
        return np.array(values, np.float64).astype(np.float32).tolist()


@command(flushes=False)
def glTranslatef(ctx, x, y, z):
    ctx.state.current_matrix_stack.multiply(matrices.translation(*_f32(x, y, z)))


@command(flushes=False)
def glTranslated(ctx, x, y, z):
    ctx.state.current_matrix_stack.multiply(matrices.translation(float(x), float(y), float(z)))


@command(flushes=False)
def glScalef(ctx, x, y, z):
    ctx.state.current_matrix_stack.multiply(matrices.scaling(*_f32(x, y, z)))


@command(flushes=False)
def glScaled(ctx, x, y, z):
    ctx.state.current_matrix_stack.multiply(matrices.scaling(float(x), float(y), float(z)))


@command(flushes=False)
def glRotatef(ctx, angle, x, y, z):
    ctx.state.current_matrix_stack.multiply(matrices.rotation(*_f32(angle, x, y, z)))


@command(flushes=False)
def glRotated(ctx, angle, x, y, z):
    ctx.state.current_matrix_stack.multiply(matrices.rotation(float(angle), float(x), float(y), float(z)))


@command(flushes=False)
def glFrustum(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = map(float, (left, right, bottom, top, near, far))
    # Section 2.11.2: n, f must be positive, and no side may have zero extent. Tested on the
    # GLfloats Mesa converts the arguments to (far = 5e-324 is 0; section 2.1.1 leaves GL's
    # internal representation to the implementation); the matrix itself is computed in double.
    fl, fr, fb, ft, fn, ff = _f32(l, r, b, t, n, f)
    if fn <= 0.0 or ff <= 0.0 or fl == fr or fb == ft or fn == ff:
        raise invalid_value("glFrustum needs near, far > 0, left != right, bottom != top, near != far")
    ctx.state.current_matrix_stack.multiply(matrices.frustum(l, r, b, t, n, f))


@command(flushes=False)
def glOrtho(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = map(float, (left, right, bottom, top, near, far))
    # As glFrustum: -1e39 and -inf are the same GLfloat, so glOrtho(-1e39, -inf, ...) is an error.
    fl, fr, fb, ft, fn, ff = _f32(l, r, b, t, n, f)
    if fl == fr or fb == ft or fn == ff:
        raise invalid_value("glOrtho needs left != right, bottom != top, near != far")
    ctx.state.current_matrix_stack.multiply(matrices.ortho(l, r, b, t, n, f))


__all__ = [n for n in dir() if n.startswith("gl")]
