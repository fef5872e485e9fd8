"""softgl.compat.gl_raster: results too large for the machine's memory (GL 2.1 section 2.5)."""
import pytest

import softgl
from softgl import GL

OUT_OF_MEMORY, INVALID_OPERATION = 0x0505, 0x0502


def test_huge_reads_and_feedback_buffers_are_out_of_memory_at_once(monkeypatch):
    # 10^6 x 10^6 RGBA pixels (4 TB as bytes) and 2^40 floats: GL_OUT_OF_MEMORY before anything
    # is allocated, the command ignored (no feedback buffer is established), the context usable.
    monkeypatch.setattr(softgl, "ERROR_CHECKING", False)
    with softgl.Context(8, 6):
        assert GL.glReadPixels(0, 0, 10 ** 6, 10 ** 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE) is None
        assert GL.glGetError() == OUT_OF_MEMORY
        GL.glFeedbackBuffer(2 ** 40, GL.GL_3D)
        assert GL.glGetError() == OUT_OF_MEMORY
        GL.glRenderMode(GL.GL_FEEDBACK)        # section 5.3: no buffer was ever given
        assert GL.glGetError() == INVALID_OPERATION
        assert len(GL.glReadPixels(0, 0, 8, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)) == 8 * 6 * 4
        assert GL.glGetError() == 0


def test_out_of_memory_raises_with_error_checking_on(monkeypatch):
    monkeypatch.setattr(softgl, "ERROR_CHECKING", True)
    with softgl.Context(8, 6):
        with pytest.raises(GL.GLError) as info:
            GL.glReadPixels(0, 0, 10 ** 6, 10 ** 6, GL.GL_RGBA, GL.GL_FLOAT)
        assert info.value.err == OUT_OF_MEMORY and info.value.baseOperation.__name__ == "glReadPixels"
