"""softgl.Context as a context manager (src/softgl/context.py): which context GL commands reach."""
import numpy as np

import softgl
from softgl import GL


def _clear_current(red: float) -> None:
    GL.glClearColor(red, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)


def _red(ctx) -> int:
    return int(np.asarray(ctx.image())[0, 0, 0])


def test_nested_with_on_the_same_context_restores_the_outer_one():
    outer = softgl.Context(4, 4)
    inner = softgl.Context(4, 4)
    outer.make_current()
    with inner:
        with inner:
            _clear_current(0.2)
        _clear_current(0.6)
    _clear_current(1.0)               # the outer context is current again
    assert (_red(inner), _red(outer)) == (153, 255)      # 0.6 * 255 = 153


def test_with_restores_interleaved_contexts_and_no_context():
    a, b = softgl.Context(4, 4), softgl.Context(4, 4)
    with a:
        with b:
            with a:
                _clear_current(0.2)
            _clear_current(0.6)
        _clear_current(1.0)
    assert (_red(a), _red(b)) == (255, 153)



def test_a_failing_queued_draw_names_the_batch_not_the_next_command(monkeypatch):
    # Drawing never raises for any input (tests/pipeline/test_draw.py); should it fail anyway,
    # the exception says the queued primitives failed, and the context goes on working.
    import pytest

    from softgl.compat.errors import DrawError, GLError
    from softgl.pipeline import draw

    ctx = softgl.Context(4, 4)
    real = draw.draw_triangles

    def failing(state, framebuffer, draws):
        raise ValueError("injected")

    monkeypatch.setattr(draw, "draw_triangles", failing)
    GL.glBegin(GL.GL_TRIANGLES)
    for v in [(0, 0), (1, 0), (0, 1)]:
        GL.glVertex2f(*v)
    GL.glEnd()                                 # queued, returns
    with pytest.raises(DrawError, match="3 GL_TRIANGLES vertices queued") as info:
        GL.glEnable(0x1234)
    assert not isinstance(info.value, GLError)
    monkeypatch.setattr(draw, "draw_triangles", real)
    with pytest.raises(GLError):              # the next command reports its own error again
        GL.glEnable(0x1234)
    _clear_current(1.0)
    assert _red(ctx) == 255
