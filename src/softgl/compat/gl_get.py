"""glGetFloatv / glGetDoublev / glGetIntegerv / glGetBooleanv (GL 2.1 sections 6.1.1-6.1.2).

Each queryable value is described once by a getter and a kind; the four commands only convert:
kind "color" values map [-1, 1] to the whole integer range for glGetIntegerv (section 6.1.2),
"float" values round to the nearest integer, anything non-zero is GL_TRUE for glGetBooleanv.
Results have PyOpenGL's types: a numpy scalar for one value, a (4, 4) array for matrices.
"""
from __future__ import annotations

import numpy as np

from ..state import defaults as D
from .convert import float_to_int, float_to_int_color
from . import core
from .core import Signal, command, invalid_enum
from .enums import CONSTANTS as C
from .gl_lighting import COLOR_MATERIAL_MODES, FACES, SHADE_MODELS
from .gl_matrix import MATRIX_MODES
from .gl_feedback import FEEDBACK_TYPES, RENDER_MODES
from .gl_raster import COLOR_BUFFERS, CULL_MODES, DEPTH_FUNCS, HINT_MODES, HINT_TARGETS, POLYGON_MODES, is_enabled


def _enum_of(table: dict, value) -> int:
    return next(k for k, v in table.items() if v == value)


def _matrix(name):
    return lambda ctx: (getattr(ctx.state, name).top.T.ravel(), "matrix")


def _depth(name):
    return lambda ctx: (getattr(ctx.state, name).depth, "int")


def _client(array: str, what: str):
    def get(ctx):
        a = getattr(ctx.state.client, array)
        src = a.data
        if what == "size":
            return a.size, "int"
        if what == "stride":
            return (src.stride if src is not None else 0), "int"
        gl_type = C["GL_FLOAT"]
        if src is not None:
            from .gl_vertex import GL_TYPES
            gl_type = next(k for k, (dt, _) in GL_TYPES.items() if dt == src.dtype)
        return gl_type, "enum"
    return get


def _color_buffer(ctx, name):
    if name is None:   # section 4.2.1: the back buffer when there is one
        return C["GL_BACK"] if getattr(ctx, "double_buffered", False) else C["GL_FRONT"]
    return _enum_of(COLOR_BUFFERS, name)


def _hint(name: str):
    return lambda ctx: (_enum_of(HINT_MODES, getattr(ctx.state.hints, name)), "enum")


_GETTERS = {
    "GL_MODELVIEW_MATRIX": _matrix("modelview"),
    "GL_PROJECTION_MATRIX": _matrix("projection"),
    "GL_TEXTURE_MATRIX": _matrix("texture"),
    "GL_MODELVIEW_STACK_DEPTH": _depth("modelview"),
    "GL_PROJECTION_STACK_DEPTH": _depth("projection"),
    "GL_TEXTURE_STACK_DEPTH": _depth("texture"),
    "GL_MAX_MODELVIEW_STACK_DEPTH": lambda ctx: (D.MAX_MODELVIEW_STACK_DEPTH, "int"),
    "GL_MAX_PROJECTION_STACK_DEPTH": lambda ctx: (D.MAX_PROJECTION_STACK_DEPTH, "int"),
    "GL_MAX_TEXTURE_STACK_DEPTH": lambda ctx: (D.MAX_TEXTURE_STACK_DEPTH, "int"),
    "GL_MATRIX_MODE": lambda ctx: (_enum_of(MATRIX_MODES, ctx.state.matrix_mode), "enum"),
    "GL_VIEWPORT": lambda ctx: (ctx.state.raster.viewport, "int"),
    "GL_MAX_VIEWPORT_DIMS": lambda ctx: (D.MAX_VIEWPORT_DIMS, "int"),
    "GL_ALIASED_LINE_WIDTH_RANGE": lambda ctx: (D.ALIASED_WIDTH_RANGE, "float"),
    "GL_ALIASED_POINT_SIZE_RANGE": lambda ctx: (D.ALIASED_WIDTH_RANGE, "float"),
    "GL_DEPTH_RANGE": lambda ctx: (ctx.state.raster.depth_range, "color"),
    "GL_MAX_LIGHTS": lambda ctx: (D.MAX_LIGHTS, "int"),
    "GL_SHADE_MODEL": lambda ctx: (_enum_of(SHADE_MODELS, ctx.state.raster.shade_model), "enum"),
    "GL_COLOR_MATERIAL_FACE": lambda ctx: (_enum_of(FACES, ctx.state.color_material.face), "enum"),
    "GL_COLOR_MATERIAL_PARAMETER": lambda ctx: (_enum_of(COLOR_MATERIAL_MODES, ctx.state.color_material.mode), "enum"),
    "GL_LIGHT_MODEL_AMBIENT": lambda ctx: (ctx.state.light_model.ambient, "color"),
    "GL_LIGHT_MODEL_LOCAL_VIEWER": lambda ctx: (ctx.state.light_model.local_viewer, "bool"),
    "GL_LIGHT_MODEL_TWO_SIDE": lambda ctx: (ctx.state.light_model.two_side, "bool"),
    "GL_LIGHT_MODEL_COLOR_CONTROL": lambda ctx: (
        C["GL_SEPARATE_SPECULAR_COLOR"] if ctx.state.light_model.separate_specular else C["GL_SINGLE_COLOR"], "enum"),
    "GL_SPECULAR_MODEL_SOFTGL": lambda ctx: (
        C["GL_REFLECTION_SOFTGL"] if ctx.state.light_model.specular_model == "reflection" else C["GL_HALF_VECTOR_SOFTGL"], "enum"),
    "GL_CURRENT_COLOR": lambda ctx: (ctx.state.current_color, "color"),
    "GL_CURRENT_SECONDARY_COLOR": lambda ctx: (ctx.state.current_secondary_color, "color"),
    "GL_CURRENT_NORMAL": lambda ctx: (ctx.state.current_normal, "color"),
    "GL_DEPTH_FUNC": lambda ctx: (_enum_of(DEPTH_FUNCS, ctx.state.raster.depth_func), "enum"),
    "GL_DEPTH_WRITEMASK": lambda ctx: (ctx.state.raster.depth_mask, "bool"),
    "GL_DEPTH_CLEAR_VALUE": lambda ctx: (ctx.state.raster.clear_depth, "color_double"),
    "GL_COLOR_CLEAR_VALUE": lambda ctx: (ctx.state.raster.clear_color, "color"),
    "GL_COLOR_WRITEMASK": lambda ctx: (ctx.state.raster.color_mask, "bool"),
    "GL_CULL_FACE_MODE": lambda ctx: (_enum_of(CULL_MODES, ctx.state.raster.cull_face_mode), "enum"),
    "GL_POLYGON_MODE": lambda ctx: ((_enum_of(POLYGON_MODES, ctx.state.raster.polygon_mode_front),
                                     _enum_of(POLYGON_MODES, ctx.state.raster.polygon_mode_back)), "enum"),
    "GL_EDGE_FLAG": lambda ctx: (ctx.state.current_edge_flag, "bool"),
    "GL_FRONT_FACE": lambda ctx: (C["GL_CCW"] if ctx.state.raster.front_face_ccw else C["GL_CW"], "enum"),
    "GL_RED_BITS": lambda ctx: (8, "int"),
    "GL_GREEN_BITS": lambda ctx: (8, "int"),
    "GL_BLUE_BITS": lambda ctx: (8, "int"),
    "GL_ALPHA_BITS": lambda ctx: (ctx.framebuffer.alpha_bits, "int"),
    "GL_DEPTH_BITS": lambda ctx: (ctx.framebuffer.depth_bits, "int"),
    "GL_STENCIL_BITS": lambda ctx: (ctx.framebuffer.stencil_bits, "int"),
    "GL_STENCIL_CLEAR_VALUE": lambda ctx: (ctx.state.raster.clear_stencil, "int"),
    # The framebuffer has no accumulation, auxiliary, index, stereo or multisample buffers.
    **{f"GL_ACCUM_{c}_BITS": (lambda ctx: (0, "int")) for c in ("RED", "GREEN", "BLUE", "ALPHA")},
    **{f"GL_{n}": (lambda ctx: (0, "int")) for n in ("AUX_BUFFERS", "INDEX_BITS", "SAMPLE_BUFFERS", "SAMPLES")},
    "GL_STEREO": lambda ctx: (False, "bool"),
    "GL_SUBPIXEL_BITS": lambda ctx: (8, "int"),
    "GL_RGBA_MODE": lambda ctx: (True, "bool"),
    "GL_INDEX_MODE": lambda ctx: (False, "bool"),
    "GL_DOUBLEBUFFER": lambda ctx: (ctx.double_buffered, "bool"),
    "GL_RENDER_MODE": lambda ctx: (_enum_of(RENDER_MODES, ctx.state.render_mode), "enum"),
    "GL_FEEDBACK_BUFFER_SIZE": lambda ctx: (ctx.state.feedback.size, "int"),
    "GL_FEEDBACK_BUFFER_TYPE": lambda ctx: (_enum_of(FEEDBACK_TYPES, ctx.state.feedback.kind), "enum"),
    "GL_VERTEX_ARRAY_SIZE": _client("vertex", "size"),
    "GL_VERTEX_ARRAY_TYPE": _client("vertex", "type"),
    "GL_VERTEX_ARRAY_STRIDE": _client("vertex", "stride"),
    "GL_NORMAL_ARRAY_TYPE": _client("normal", "type"),
    "GL_NORMAL_ARRAY_STRIDE": _client("normal", "stride"),
    "GL_COLOR_ARRAY_SIZE": _client("color", "size"),
    "GL_COLOR_ARRAY_TYPE": _client("color", "type"),
    "GL_COLOR_ARRAY_STRIDE": _client("color", "stride"),
    "GL_TEXTURE_COORD_ARRAY_SIZE": _client("texture_coord", "size"),
    "GL_TEXTURE_COORD_ARRAY_TYPE": _client("texture_coord", "type"),
    "GL_TEXTURE_COORD_ARRAY_STRIDE": _client("texture_coord", "stride"),
    "GL_LIST_INDEX": lambda ctx: (ctx.compiling_list.name if ctx.compiling_list else 0, "int"),
    "GL_LIST_MODE": lambda ctx: ((C["GL_COMPILE_AND_EXECUTE"] if ctx.compiling_list.execute else C["GL_COMPILE"])
                                 if ctx.compiling_list else 0, "enum"),
    "GL_LIST_BASE": lambda ctx: (ctx.state.list_base, "int"),
    "GL_DRAW_BUFFER": lambda ctx: (_color_buffer(ctx, ctx.state.draw_buffer), "enum"),
    "GL_READ_BUFFER": lambda ctx: (_color_buffer(ctx, ctx.state.read_buffer), "enum"),
    "GL_MAX_LIST_NESTING": lambda ctx: (64, "int"),
    "GL_ATTRIB_STACK_DEPTH": lambda ctx: (len(ctx.attrib_stack), "int"),
    "GL_MAX_ATTRIB_STACK_DEPTH": lambda ctx: (16, "int"),
    "GL_POINT_SIZE": lambda ctx: (ctx.state.raster.point_size, "float"),
    "GL_LINE_WIDTH": lambda ctx: (ctx.state.raster.line_width, "float"),
    "GL_CLIENT_ATTRIB_STACK_DEPTH": lambda ctx: (len(ctx.client_attrib_stack), "int"),
    "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH": lambda ctx: (16, "int"),
    "GL_MAX_CLIP_PLANES": lambda ctx: (6, "int"),
    "GL_MAX_TEXTURE_SIZE": lambda ctx: (0, "int"),
    "GL_MAX_ELEMENTS_VERTICES": lambda ctx: (1 << 30, "int"),
    "GL_MAX_ELEMENTS_INDICES": lambda ctx: (1 << 30, "int"),
}
GETTERS = {int(C[name]): getter for name, getter in _GETTERS.items()}
GETTERS.update({target: _hint(name) for target, name in HINT_TARGETS.items()})


def _query(ctx, pname):
    try:
        pname = int(pname)
    except (TypeError, ValueError):
        raise invalid_enum("bad query") from None
    getter = GETTERS.get(pname)
    if getter is not None:
        value, kind = getter(ctx)
    else:
        value, kind = is_enabled(ctx, pname), "bool"   # every capability is queryable (6.1.1)
    values = np.atleast_1d(np.asarray(value, dtype=np.float64))
    return values, kind


def _shape(values: np.ndarray, kind: str):
    if kind == "matrix":
        return values.reshape(4, 4)
    return values[0] if values.size == 1 else values


def _zeros(dtype):
    """What PyOpenGL returns when GL refuses the query (between glBegin and glEnd, say): its
    output array of the pname's size, zero-filled (None for a pname softgl does not know:
    PyOpenGL raises KeyError for one it does not know)."""
    def result(args):
        if len(args) > 1 and args[1] is not None:
            return args[1]   # the caller's own output array, untouched
        try:
            values, kind = _query(core.current(), args[0])
        except (Signal, IndexError):
            return None
        return _shape(np.zeros(values.size, dtype), kind)
    return result


@command(error_result=_zeros(np.float64))
def glGetDoublev(ctx, pname, params=None):
    values, kind = _query(ctx, pname)
    return _shape(values.astype(np.float64), kind)


@command(error_result=_zeros(np.float32))
def glGetFloatv(ctx, pname, params=None):
    values, kind = _query(ctx, pname)
    with np.errstate(over="ignore"):   # a double beyond GLfloat's range reads as inf, as in Mesa
        return _shape(values.astype(np.float32), kind)


@command(error_result=_zeros(np.int32))
def glGetIntegerv(ctx, pname, params=None):
    values, kind = _query(ctx, pname)
    if kind in ("color", "color_double"):
        ints = float_to_int_color(values, stored_as_float=kind == "color")
    else:
        ints = float_to_int(values)
    return _shape(ints, kind)


@command(error_result=_zeros(np.uint8))
def glGetBooleanv(ctx, pname, params=None):
    values, kind = _query(ctx, pname)
    return _shape((values != 0.0).astype(np.uint8), kind)


glGetDouble = glGetDoublev
glGetFloat = glGetFloatv
glGetInteger = glGetIntegerv
glGetBoolean = glGetBooleanv

__all__ = ["glGetDoublev", "glGetFloatv", "glGetIntegerv", "glGetBooleanv"]
