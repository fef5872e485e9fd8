"""softgl.compat.convert: arguments reach GL as PyOpenGL's ctypes makes them, measured against
PyOpenGL 3.1.10 on Mesa in the same test (error checking off on both sides)."""
from __future__ import annotations

import ctypes
import importlib
import math
import pkgutil

import numpy as np
import pytest

from softgl.compat.convert import PARAMETERS

from tests.conformance.mesa import mesa_run, require_mesa
from tests.conformance.softgl_side import softgl_run

# Parameters whose value PyOpenGL's own Python code reads before ctypes does (so not ctypes'
# rules): glReadPixels' width and height size its output array, glFeedbackBuffer's size its
# buffer.
PYTHON_READ = {("glReadPixels", 2), ("glReadPixels", 3), ("glFeedbackBuffer", 0)}
_CTYPE_OF = {"e": ctypes.c_uint, "u": ctypes.c_uint, "z": ctypes.c_uint, "i": ctypes.c_int, "b": ctypes.c_ubyte,
             "C": ctypes.c_ubyte, "c": ctypes.c_byte, "s": ctypes.c_short, "S": ctypes.c_ushort,
             "f": ctypes.c_float, "d": ctypes.c_double}


def _raw_functions() -> dict:
    require_mesa()
    import OpenGL.raw.GL.VERSION as versions

    out = {}
    for info in pkgutil.iter_modules(versions.__path__):
        module = importlib.import_module(f"OpenGL.raw.GL.VERSION.{info.name}")
        for name in dir(module):
            if name.startswith("gl") and hasattr(getattr(module, name), "argtypes"):
                out.setdefault(name, getattr(module, name))
    return out


def test_parameter_types_are_pyopengls_ctypes_types():
    raw = _raw_functions()
    wrong = []
    for name, codes in PARAMETERS.items():
        argtypes = raw[name].argtypes
        assert len(argtypes) == len(codes), f"{name}: {len(codes)} parameters, PyOpenGL {len(argtypes)}"
        for i, (code, ctype) in enumerate(zip(codes, argtypes)):
            if (name, i) in PYTHON_READ:
                assert code == "p"
            elif code == "p":
                if ctype in _CTYPE_OF.values():
                    wrong.append(f"{name} argument {i + 1}: pointer here, PyOpenGL {ctype.__name__}")
            elif _CTYPE_OF[code] is not ctype:
                wrong.append(f"{name} argument {i + 1}: {_CTYPE_OF[code].__name__}, PyOpenGL {ctype.__name__}")
    assert not wrong, "\n".join(wrong)


def _attempt(call):
    """A step that returns what the call raised (its class name) instead of raising."""
    def step(GL):
        try:
            call(GL)
        except Exception as exc:  # noqa: BLE001 (compared with PyOpenGL's)
            return type(exc).__name__
        return "ok"
    return step


def _begin_end(call):
    def run(GL):
        GL.glBegin(GL.GL_TRIANGLES)
        try:
            call(GL)
        finally:
            GL.glEnd()
    return run


WRONG_TYPES = {
    "translatef_none": lambda GL: GL.glTranslatef(None, 0, 0),
    "translatef_numeric_string": lambda GL: GL.glTranslatef("1", 0, 0),
    "translated_bytes": lambda GL: GL.glTranslated(b"1", 0, 0),
    "translatef_list": lambda GL: GL.glTranslatef([1.0], 0, 0),
    "rotatef_complex": lambda GL: GL.glRotatef(1j, 0, 0, 1),
    "enable_string": lambda GL: GL.glEnable("x"),
    "enable_inf": lambda GL: GL.glEnable(math.inf),
    "enable_float": lambda GL: GL.glEnable(float(GL.GL_LIGHTING)),
    "enable_numpy_float": lambda GL: GL.glEnable(np.float64(GL.GL_LIGHTING)),
    "isenabled_none": lambda GL: GL.glIsEnabled(None),
    "push_attrib_none": lambda GL: GL.glPushAttrib(None),
    "push_attrib_string": lambda GL: GL.glPushAttrib("x"),
    "viewport_float_width": lambda GL: GL.glViewport(0, 0, 10.5, 10),
    "point_size_string": lambda GL: GL.glPointSize("2"),
    "lighti_float": lambda GL: GL.glLighti(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 2.5),
    "lightfv_numeric_strings": lambda GL: GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, ["1", 0, 0, 0]),
    "lightfv_none_element": lambda GL: GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, [None, 0, 0, 0]),
    "materialf_string": lambda GL: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, "3"),
    "color3f_string": lambda GL: GL.glColor3f("1", 0, 0),
    "color3ub_float": lambda GL: GL.glColor3ub(1.5, 0, 0),
    "color3fv_strings": lambda GL: GL.glColor3fv(["1", 0, 0]),
    "normal3f_none": lambda GL: GL.glNormal3f(None, 0, 0),
    "vertex3f_string_in_begin_end": _begin_end(lambda GL: GL.glVertex3f("1", 0, 0)),
    "vertex2i_float_in_begin_end": _begin_end(lambda GL: GL.glVertex2i(0.5, 0)),
    "load_matrixf_strings": lambda GL: GL.glLoadMatrixf(["1"] * 16),
    "begin_none": lambda GL: GL.glBegin(None),
    "call_list_float": lambda GL: GL.glCallList(1.5),
    "gen_lists_float": lambda GL: GL.glGenLists(1.0),
    "depth_mask_float": lambda GL: GL.glDepthMask(1.0),
    "clear_none": lambda GL: GL.glClear(None),
    "rectf_none": lambda GL: GL.glRectf(None, 0, 1, 1),
    "ortho_none": lambda GL: GL.glOrtho(None, 1, -1, 1, -1, 1),
    "raster_pos_none": lambda GL: GL.glRasterPos2f(None, 0),
    "draw_arrays_float_count": lambda GL: GL.glDrawArrays(GL.GL_POINTS, 0, 1.0),
    "pixel_storei_float": lambda GL: GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4.0),
    "edge_flag_none": lambda GL: GL.glEdgeFlag(None),
    "draw_elements_float_indices": lambda GL: GL.glDrawElements(GL.GL_POINTS, 3, GL.GL_UNSIGNED_INT, [0.5, 1, 2]),
    "vertex_pointer_strings": lambda GL: GL.glVertexPointer(3, GL.GL_FLOAT, 0, ["1", 0, 0] * 3),
    "draw_elements_string_indices": lambda GL: GL.glDrawElements(GL.GL_POINTS, 3, GL.GL_UNSIGNED_INT, ["0", "1", "2"]),
}

_STATE = (lambda GL: GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), lambda GL: GL.glGetFloatv(GL.GL_CURRENT_COLOR),
          lambda GL: GL.glGetFloatv(GL.GL_VIEWPORT), lambda GL: GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE),
          lambda GL: bool(GL.glIsEnabled(GL.GL_LIGHTING)), lambda GL: GL.glGetIntegerv(GL.GL_ATTRIB_STACK_DEPTH))


@pytest.mark.parametrize("name", sorted(WRONG_TYPES))
def test_wrong_argument_types_raise_what_pyopengl_raises(name):
    """The same exception class as PyOpenGL (ctypes.ArgumentError for a scalar, TypeError for an
    array element), no GL error, and the state untouched (glTranslatef(None, 0, 0) made the
    modelview NaN; numeric strings were read as numbers)."""
    require_mesa()
    steps = [_attempt(WRONG_TYPES[name]), *_STATE]
    mesa, ours = mesa_run(steps), softgl_run(steps)
    assert mesa[0].value != "ok", f"PyOpenGL accepted {name}"
    assert (ours[0].value, ours[0].error) == (mesa[0].value, mesa[0].error)
    for m, s in zip(mesa[1:], ours[1:]):
        assert np.allclose(np.asarray(s.value, float), np.asarray(m.value, float)), (s.value, m.value)


WRAPPED = {
    # ctypes wraps an integer to its C type's width.
    "enable_wrapped_enum": (lambda GL: GL.glEnable(2 ** 32 + GL.GL_LIGHTING), lambda GL: bool(GL.glIsEnabled(GL.GL_LIGHTING))),
    "enable_intenum": (lambda GL: GL.glEnable(np.uint32(GL.GL_LIGHTING)), lambda GL: bool(GL.glIsEnabled(GL.GL_LIGHTING))),
    "depth_mask_256_is_false": (lambda GL: GL.glDepthMask(256), lambda GL: GL.glGetBooleanv(GL.GL_DEPTH_WRITEMASK)),
    "translatef_rounds_to_glfloat": (lambda GL: GL.glTranslatef(0.1, 1e39, 0),
                                     lambda GL: GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX)[3]),
    "clear_color_rounds_to_glfloat": (lambda GL: GL.glClearColor(0.1, 0.2, 0.3, 0.4),
                                      lambda GL: GL.glGetDoublev(GL.GL_COLOR_CLEAR_VALUE)),
}


@pytest.mark.parametrize("name", sorted(WRAPPED))
def test_numbers_convert_as_ctypes_converts_them(name):
    require_mesa()
    call, query = WRAPPED[name]
    steps = [_attempt(call), query]
    mesa, ours = mesa_run(steps), softgl_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0, 0]
    assert ours[0].value == mesa[0].value == "ok"
    m, s = np.asarray(mesa[1].value, np.float64), np.asarray(ours[1].value, np.float64)
    assert m.shape == s.shape and np.array_equal(m, s, equal_nan=True), (s, m)


def _draw_elements(indices, index_type="GL_UNSIGNED_INT", mode="GL_POINTS"):
    def step(GL):
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, np.zeros(30, np.float32))
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        result = GL.glDrawElements(getattr(GL, mode), 3, getattr(GL, index_type), indices)
        kind = "ctypes" if isinstance(result, ctypes.Array) else type(result).__name__
        values = None if result is None else np.frombuffer(bytes(memoryview(result)), np.uint8).tolist()
        dtype = str(result.dtype) if isinstance(result, np.ndarray) else None
        return kind, dtype, values
    return step


@pytest.mark.parametrize("indices", [[0, 1, 2], (2, 1, 0), [0, 1, -1], np.array([0, 1, 2], np.int64),
                                     np.array([1, 2, 0], np.uint8), b"\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00"],
                         ids=["list", "tuple", "minus_one", "int64_array", "uint8_array", "bytes"])
@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_TRIANGLES", "BAD"])
def test_draw_elements_returns_the_indices_as_pyopengl(indices, mode):
    """PyOpenGL returns the index array it passed to GL (a ctypes array for a sequence, an
    array of the index type for numpy), also when GL refuses the call; softgl returned None.
    -1 is 2^32 - 1 as a GLuint: GL_INVALID_VALUE in softgl (beyond the arrays, see
    docs/CONFORMANCE.md), nothing drawn in Mesa."""
    require_mesa()
    if mode == "BAD":
        mode = "GL_LIGHTING"   # no primitive mode: GL_INVALID_ENUM on both
    steps = [_draw_elements(indices, mode=mode)]
    mesa, ours = mesa_run(steps), softgl_run(steps)
    assert ours[0].value == mesa[0].value
    if not (isinstance(indices, list) and -1 in indices) or mode == "GL_LIGHTING":
        assert ours[0].error == mesa[0].error


def test_client_array_from_a_pointer_is_one_clear_type_error():
    """PyOpenGL passes a ctypes pointer or an address on to C; softgl cannot know how much
    memory is behind it, so it says so (was: ValueError "'<P' is not a valid PEP 3118 buffer
    format string" from numpy)."""
    import softgl
    from softgl import GL

    data = (ctypes.c_float * 9)()
    with softgl.Context(8, 8):
        for pointer in (ctypes.cast(data, ctypes.POINTER(ctypes.c_float)), ctypes.c_void_p(ctypes.addressof(data)),
                        ctypes.addressof(data), "abc"):
            with pytest.raises(TypeError, match="client arrays from Python objects of known size") as info:
                GL.glVertexPointer(3, GL.GL_FLOAT, 0, pointer)
            assert "\n" not in str(info.value)
        assert GL.glGetIntegerv(GL.GL_VERTEX_ARRAY_SIZE) == 4   # the call changed nothing


@pytest.mark.parametrize("size", [(10.7, 10.2), (math.inf, 5), (5, math.nan), ("8", 8), (None, 8)])
def test_context_size_must_be_integers(size):
    """As ctypes refuses a float for a C int (PyOpenGL's glutInitWindowSize(10.7, 10.2) is an
    ArgumentError): TypeError in one line; was 10 x 10 silently, and OverflowError for inf."""
    import softgl

    with pytest.raises(TypeError, match="width and height must be integers") as info:
        softgl.Context(*size)
    assert "\n" not in str(info.value)
    assert softgl.Context(np.int64(6), True).width == 6   # integers of any kind are integers
