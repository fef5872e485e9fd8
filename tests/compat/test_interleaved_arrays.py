"""glInterleavedArrays (GL 2.1 section 2.8, tables 2.5 and 2.6) for every format, drawn with
glDrawArrays and read back with glGet, against Mesa."""
from __future__ import annotations

import numpy as np
import pytest

from tests.conformance.compare import assert_images_match
from tests.conformance.mesa import mesa_run, render_mesa, require_mesa
from tests.conformance.softgl_side import render_softgl, softgl_run

# format: (texture coordinates, colour components, colour as unsigned bytes, normal, vertex size)
FORMATS = {
    "GL_V2F": (0, 0, False, False, 2), "GL_V3F": (0, 0, False, False, 3),
    "GL_C4UB_V2F": (0, 4, True, False, 2), "GL_C4UB_V3F": (0, 4, True, False, 3),
    "GL_C3F_V3F": (0, 3, False, False, 3), "GL_N3F_V3F": (0, 0, False, True, 3),
    "GL_C4F_N3F_V3F": (0, 4, False, True, 3), "GL_T2F_V3F": (2, 0, False, False, 3),
    "GL_T4F_V4F": (4, 0, False, False, 4), "GL_T2F_C4UB_V3F": (2, 4, True, False, 3),
    "GL_T2F_C3F_V3F": (2, 3, False, False, 3), "GL_T2F_N3F_V3F": (2, 0, False, True, 3),
    "GL_T2F_C4F_N3F_V3F": (2, 4, False, True, 3), "GL_T4F_C4F_N3F_V4F": (4, 4, False, True, 4),
}
POSITIONS = np.array([[-0.9, -0.8, 0.0], [0.8, -0.9, 0.1], [0.1, 0.9, -0.1],
                      [-0.9, 0.2, 0.2], [-0.3, 0.95, 0.0], [-0.95, 0.9, 0.1]])
COLORS = np.array([[1.0, 0.2, 0.1, 1.0], [0.1, 0.9, 0.2, 0.5], [0.2, 0.3, 1.0, 1.0],
                   [0.9, 0.9, 0.1, 1.0], [0.1, 0.8, 0.8, 1.0], [0.8, 0.1, 0.9, 1.0]])
NORMALS = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 0.6, 0.8], [-0.6, 0.0, 0.8],
                    [0.0, -0.6, 0.8], [0.3, 0.3, 0.9]])


def interleaved(format: str, padding: int = 0) -> tuple[bytes, int]:
    """The six vertices packed as `format` lays them out, each record followed by `padding`
    bytes (a stride of 0 when there are none)."""
    st, sc, ubyte, normal, sv = FORMATS[format]
    fields = []
    if st:
        fields.append(("t", np.float32, (st,)))
    if sc:
        fields.append(("c", np.uint8, (4,)) if ubyte else ("c", np.float32, (sc,)))
    if normal:
        fields.append(("n", np.float32, (3,)))
    fields.append(("v", np.float32, (sv,)))
    if padding:
        fields.append(("pad", np.uint8, (padding,)))
    records = np.zeros(len(POSITIONS), dtype=fields)
    if st:
        records["t"] = 0.25
    if sc:
        records["c"] = np.round(COLORS * 255) if ubyte else COLORS[:, :sc]
    if normal:
        records["n"] = NORMALS
    v = np.ones((len(POSITIONS), 4))
    v[:, :3] = POSITIONS
    v[:, 3] = 1.0 if sv < 4 else 1.25
    records["v"] = v[:, :sv] * (1.25 if sv == 4 else 1.0)
    return records.tobytes(), (records.dtype.itemsize if padding else 0)


def _draw(format: str, padding: int):
    data, stride = interleaved(format, padding)

    def draw(GL, GLU):
        GL.glClearColor(0.1, 0.1, 0.1, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        if FORMATS[format][3]:
            GL.glEnable(GL.GL_LIGHTING)
            GL.glEnable(GL.GL_LIGHT0)
            GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glColor3f(0.7, 0.7, 0.7)
        GL.glInterleavedArrays(getattr(GL, format), stride, data)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 6)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glDisableClientState(GL.GL_COLOR_ARRAY)
        GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    return draw


@pytest.mark.parametrize("padding", [0, 8])
@pytest.mark.parametrize("format", list(FORMATS))
def test_interleaved_arrays_draw_like_mesa(format, padding):
    require_mesa()
    draw = _draw(format, padding)
    assert_images_match(render_softgl(draw, 40, 32), render_mesa(draw, 40, 32), f"interleaved_{format}_{padding}")


QUERIES = ("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY", "GL_TEXTURE_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY")
VALUES = ("GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_STRIDE", "GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_TYPE",
          "GL_COLOR_ARRAY_STRIDE", "GL_NORMAL_ARRAY_STRIDE", "GL_TEXTURE_COORD_ARRAY_SIZE",
          "GL_TEXTURE_COORD_ARRAY_STRIDE")


@pytest.mark.parametrize("format", list(FORMATS))
def test_interleaved_arrays_state_like_mesa(format):
    require_mesa()
    data, _ = interleaved(format)

    def state(GL):
        GL.glEnableClientState(GL.GL_EDGE_FLAG_ARRAY)   # glInterleavedArrays disables it
        GL.glColorPointer(3, GL.GL_SHORT, 0, np.zeros(18, np.int16))
        GL.glInterleavedArrays(getattr(GL, format), 0, data)
        enabled = [bool(GL.glIsEnabled(getattr(GL, q))) for q in QUERIES]
        # Sizes, types and strides of the arrays the format uses (the others keep theirs).
        return enabled, [int(GL.glGetIntegerv(getattr(GL, v))) for v in VALUES]

    mesa, ours = mesa_run([state])[0], softgl_run([state])[0]
    assert ours.error == mesa.error == 0
    assert ours.value == mesa.value


def test_interleaved_arrays_errors_like_mesa():
    require_mesa()
    steps = [lambda GL: GL.glInterleavedArrays(GL.GL_RGBA, 0, b"\0" * 64),
             lambda GL: GL.glInterleavedArrays(GL.GL_V3F, -4, b"\0" * 64)]
    assert [r.error for r in softgl_run(steps)] == [r.error for r in mesa_run(steps)]
