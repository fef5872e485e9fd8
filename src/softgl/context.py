"""softgl.Context: an offscreen RGBA framebuffer (by default with a depth buffer), and all GL
state."""
from __future__ import annotations

import operator
from typing import NamedTuple

import numpy as np

from .compat import core
from .compat.errors import DrawError
from .compat.gl_lists import ListNames
from .framebuffer import Framebuffer
from .state.context import GLState


class Context:
    """An offscreen GL context of `width` x `height` pixels, current once created.

        with softgl.Context(640, 480) as ctx:
            ...GL calls...
            ctx.save("out.png")

    The framebuffer's configuration, as an OSMesa context's: `depth` a 24-bit depth buffer
    (without one the depth test always passes, GL 2.1 section 4.1.5), `stencil` an 8-bit
    stencil buffer (cleared and read back; the stencil test is not implemented), `alpha` an
    alpha channel (without one alpha reads back as 1), `double_buffered` what
    `GL_DOUBLEBUFFER` reports (GLUT's GLUT_DOUBLE windows).
    """

    def __init__(self, width: int, height: int, *, depth: bool = True, stencil: bool = False,
                 alpha: bool = True, double_buffered: bool = False):
        width, height = _size(width, height)
        self.state = GLState()
        self.state.raster.viewport = (0, 0, width, height)
        self._framebuffer = Framebuffer(width, height, depth=_flag("depth", depth),
                                        stencil=_flag("stencil", stencil), alpha=_flag("alpha", alpha))
        self.double_buffered = _flag("double_buffered", double_buffered)
        self.pending: list[Recorded] = []  # draws not yet executed (see draw, submit)
        self.error = 0                 # the GL error flag (section 2.5)
        self.in_begin_end = False
        self.checks_suspended = False  # PyOpenGL does not check errors between glBegin and glEnd
        self.display_lists = ListNames()  # compat/gl_lists.py
        self.compiling_list = None     # the DisplayList between glNewList and glEndList
        self.replaying_list = 0        # glCallList nesting depth
        self.attrib_stack: list = []   # glPushAttrib (compat/gl_attrib.py)
        self.client_attrib_stack: list = []
        self.recorder = None           # immediate-mode vertices between glBegin and glEnd
        self.present_hook = None       # called by glFlush/glFinish (GLUT saves frames with it)
        self._previous: list = []      # the context current before each open `with self:`
        self.make_current()

    @property
    def framebuffer(self) -> Framebuffer:
        """The colour and depth buffers, with every submitted primitive drawn into them."""
        self.flush()
        return self._framebuffer

    @property
    def width(self) -> int:
        return self._framebuffer.width

    @property
    def height(self) -> int:
        return self._framebuffer.height

    def draw(self, batch) -> None:
        """Send a vertex batch down the pipeline (or into the feedback buffer).

        A draw of filled Gouraud / flat triangles is recorded with the matrices current now and
        executed at the next flush, together with the draws recorded after it (any GL command
        that changes other state, reads pixels or finishes a frame flushes first, so every
        recorded draw sees the state of its call); any other draw runs now."""
        # The pipeline (and numba with it) is imported at the first draw, not with softgl.
        from .pipeline.draw import batchable, current_matrices
        from .pipeline.records import used_rows

        given = batch
        batch = used_rows(batch)
        if len(batch.positions) <= RECORD_LIMIT and batchable(self.state, batch):
            self.pending.append(Recorded(_owned(batch, given), current_matrices(self.state), None))
            return
        self.flush()
        self._draw_now(batch)

    def _draw_now(self, batch, matrices=None) -> None:
        from .compat.gl_feedback import record_feedback
        from .pipeline.draw import draw_batch

        for primitives in draw_batch(self.state, self._framebuffer, batch, matrices):
            record_feedback(self, primitives)

    def submit(self, batch, vertex_size: int) -> None:
        """Queue a glBegin/glEnd batch. Like Mesa's vbo module, consecutive GL_TRIANGLES or
        GL_QUADS pairs with no state change between them form one draw (Mesa splits all the
        quads of a draw the same way, depending on whether any of its vertices needs
        clipping); any other GL command draws the queue first (flush)."""
        if batch.mode not in ("triangles", "quads") or batch.materials is not None \
                or batch.edge_flags is not None:
            self.draw(batch)
            return
        from .pipeline.draw import current_matrices

        self.pending.append(Recorded(batch, current_matrices(self.state), (batch.mode, vertex_size)))

    def flush(self) -> None:
        """Execute the recorded draws, in order: consecutive glBegin/glEnd batches of one
        mode under the same matrices merged into one draw (submit), then the triangle draws
        in one pass of the pipeline (pipeline/draw.draw_batches)."""
        if not self.pending:
            return
        from .pipeline.draw import draw_batches
        from .pipeline.records import merge_batches

        recorded, self.pending = self.pending, []
        draws = []
        i = 0
        while i < len(recorded):
            j = i + 1
            if recorded[i].merge_key is not None:
                while j < len(recorded) and recorded[j].merge_key == recorded[i].merge_key \
                        and _same(recorded[j].matrices, recorded[i].matrices):
                    j += 1
            run = [r.batch for r in recorded[i:j]]
            draws.append((merge_batches(run) if len(run) > 1 else run[0], recorded[i].matrices))
            i = j
        try:
            if self.state.render_mode == "render":
                draw_batches(self.state, self._framebuffer, draws)
            else:
                for batch, matrices in draws:
                    self._draw_now(batch, matrices)
        except Exception as exc:
            # Drawing raises for no input (the GL errors were found at the calls); should it
            # fail, say whose primitives failed rather than blame the command that drew them.
            n = sum(len(b.positions) for b, _ in draws)
            modes = ", ".join(sorted({f"GL_{b.mode.upper()}" for b, _ in draws}))
            raise DrawError(f"softgl could not draw the {n} {modes} vertices queued by earlier draws "
                            f"({type(exc).__name__}: {exc}); "
                            "they are dropped, and the command that drew them was not executed") from exc

    def make_current(self) -> "Context":
        core.make_current(self)
        return self

    def resize(self, width: int, height: int) -> None:
        """Reallocate the buffers (contents cleared); GL state, the viewport included, is kept."""
        width, height = _size(width, height)
        self.flush()
        self._framebuffer = self._framebuffer.resized(width, height)

    def image(self) -> np.ndarray:
        """The colour buffer as (height, width, 3) uint8, top row first."""
        return self.framebuffer.image()

    def save(self, path) -> None:
        """Write the colour buffer as an image file (PNG by the name's extension)."""
        from .output.images import save_image
        save_image(self.image(), path)

    def __enter__(self) -> "Context":
        self._previous.append(core.get_current_or_none())
        return self.make_current()

    def __exit__(self, *exc) -> None:
        # One entry per nested `with`, so leaving the outermost restores what was current before it.
        previous = self._previous.pop() if self._previous else None
        if core.get_current_or_none() is self:
            core.make_current(previous)


# Draws of at most this many vertices are recorded (their arrays copied, GL reads them at the
# call, section 2.8); larger ones run at once on the application's arrays.
RECORD_LIMIT = 1 << 14


class Recorded(NamedTuple):
    """A draw waiting in Context.pending: its batch, the matrices of its call, and for
    glBegin/glEnd batches the (mode, vertex size) that consecutive ones merge on (else None)."""
    batch: object
    matrices: tuple        # pipeline.draw.Matrices
    merge_key: tuple | None


def _same(a, b) -> bool:
    """The same matrix objects (a matrix on the stacks is replaced, never changed in place)."""
    return a.modelview is b.modelview and a.projection is b.projection


def _owned(batch, given):
    """The batch (`given` cut by used_rows) with its own copies of the arrays the application
    may change after the call (GL reads them at the call, section 2.8)."""
    from .pipeline.records import VertexBatch
    from .pipeline.transform import homogeneous

    positions = homogeneous(batch.positions)          # a new (N, 4) float64 array, or the batch's own
    elements = batch.elements
    if elements is not None and elements is given.elements:    # not already rebased into a new array
        elements = elements.copy()
    return VertexBatch(batch.mode, positions.copy() if positions is batch.positions else positions,
                       np.array(batch.normals, np.float64), np.array(batch.colors), elements=elements,
                       edge_flags=None if batch.edge_flags is None else batch.edge_flags.copy())


def _flag(name: str, value) -> bool:
    if not isinstance(value, (bool, int, np.integer)):
        raise ValueError(f"softgl.Context: {name} must be True or False, got {value!r}")
    return bool(value)


def _size(width, height) -> tuple[int, int]:
    # Integers only, as ctypes takes a C int (glutInitWindowSize(10.7, 10.2) is an ArgumentError
    # in PyOpenGL): 10.7 is no longer silently 10, inf no OverflowError.
    try:
        w, h = operator.index(width), operator.index(height)
    except TypeError:
        raise TypeError(f"softgl.Context: width and height must be integers, got {width!r} x {height!r}") from None
    if w <= 0 or h <= 0 or w > 16384 or h > 16384:
        raise ValueError(f"softgl.Context: size must be between 1 and 16384 pixels, got {w} x {h}")
    return w, h
