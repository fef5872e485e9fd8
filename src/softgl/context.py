"""softgl.Context: an offscreen RGBA framebuffer (by default with a depth buffer), and all GL
state."""
from __future__ import annotations

import operator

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
        self.pending: list = []        # immediate-mode batches not yet drawn (see submit)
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
        """Send a vertex batch down the pipeline (or into the feedback buffer) now."""
        from .compat.gl_feedback import record_feedback
        from .pipeline.draw import draw_batch

        self.flush()
        for primitives in draw_batch(self.state, self._framebuffer, batch):
            record_feedback(self, primitives)

    def submit(self, batch, vertex_size: int) -> None:
        """Queue a glBegin/glEnd batch. Like Mesa's vbo module, consecutive GL_TRIANGLES or
        GL_QUADS pairs with no state change between them form one draw (Mesa splits all the
        quads of a draw the same way, depending on whether any of its vertices needs
        clipping); any other GL command draws the queue first (flush)."""
        key = (batch.mode, vertex_size)
        if batch.mode not in ("triangles", "quads") or batch.materials is not None \
                or batch.edge_flags is not None:
            self.draw(batch)
            return
        if self.pending and self._pending_key != key:
            self.flush()
        self._pending_key = key
        self.pending.append(batch)

    def flush(self) -> None:
        """Draw the queued immediate-mode batches as one draw."""
        if not self.pending:
            return
        from .pipeline.records import merge_batches

        batches, self.pending = self.pending, []
        batch = merge_batches(batches) if len(batches) > 1 else batches[0]
        try:
            self.draw(batch)
        except Exception as exc:
            # Drawing raises for no input (the GL errors were found at the calls); should it
            # fail, say whose primitives failed rather than blame the command that drew them.
            raise DrawError(f"softgl could not draw the {len(batch.positions)} GL_{batch.mode.upper()} "
                            f"vertices queued by earlier glBegin/glEnd pairs ({type(exc).__name__}: {exc}); "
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
