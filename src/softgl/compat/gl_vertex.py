"""Vertex specification and drawing: glBegin/glEnd with glVertex/glNormal/glColor of every type,
client vertex arrays, glDrawArrays/glDrawElements (GL 2.1 sections 2.6-2.8).

The immediate-mode commands are the hottest Python in softgl (one call per vertex attribute), so
they skip the generic command wrapper: they only append tuples; glEnd turns them into arrays.
"""
from __future__ import annotations

import ctypes

import numpy as np

from ..pipeline.lighting import material_arrays
from ..pipeline.records import PRIMITIVE_MODES, VertexBatch
from ..pipeline.transform import homogeneous
from . import core, errors
from .convert import SUFFIX_TYPES, c_array, c_arguments, c_value, exactly, real, reals, signed_to_float, unsigned_to_float, vector
from .core import command, invalid_enum, invalid_value, lookup
from .enums import CONSTANTS as C
from .enums import table
from .gl_lighting import update_color_material

BEGIN_MODES = {int(C["GL_" + m.upper()]): m for m in PRIMITIVE_MODES}


class Recorder:
    """The vertices between glBegin and glEnd, with the attributes current at each glVertex."""

    def __init__(self, mode: str):
        self.mode = mode
        # Flat lists (x, y, z, w, x, y, ...): one numpy conversion at glEnd is far cheaper
        # than converting a list of tuples.
        self.positions: list[float] = []
        self.normals: list[float] = []
        self.colors: list[float] = []
        # (first vertex NOT covered, front, back): the material before each glMaterial inside.
        self.material_marks: list = []
        self.vertex_size = 0       # components of the glVertex calls (Mesa flushes on a change)
        self.edge_flags: list[bool] | None = None   # kept only once glEdgeFlag(False) is used
        self.slow = True           # glVertex3f's shortcut is off until _vertex has seen a vertex

    def note_material_change(self, state) -> None:
        self.material_marks.append((len(self.positions) // 4, state.front_material.copy(),
                                    state.back_material.copy()))

    def batch(self, state) -> VertexBatch:
        n = len(self.positions) // 4
        try:
            positions = np.array(self.positions, dtype=np.float64).reshape(n, 4)
            normals = np.array(self.normals, dtype=np.float64).reshape(n, 3)
            colors = np.array(self.colors, dtype=np.float64).reshape(n, 4)
        except (TypeError, ValueError):
            raise TypeError("glVertex / glNormal: coordinates must be numbers") from None
        materials = None
        if self.material_marks:
            materials = self._per_vertex_materials(state, n)
        edge_flags = None if self.edge_flags is None else np.array(self.edge_flags, bool)
        return VertexBatch(self.mode, positions, normals, colors, materials, edge_flags=edge_flags)

    def _per_vertex_materials(self, state, n: int):
        """Per-vertex (front, back) MaterialArrays from the snapshots taken at each glMaterial."""
        ends = [end for end, _, _ in self.material_marks] + [n]
        fronts = [f for _, f, _ in self.material_marks] + [state.front_material]
        backs = [b for _, _, b in self.material_marks] + [state.back_material]
        segment = np.searchsorted(np.array(ends), np.arange(n), side="right")
        segment = np.minimum(segment, len(ends) - 1)

        def gather(materials):
            arrays = [material_arrays(m, (), None) for m in materials]
            fields = {name: np.concatenate([getattr(a, name) for a in arrays])[segment]
                      for name in ("ambient", "diffuse", "specular", "emission", "shininess")}
            return type(arrays[0])(**fields)

        return gather(fronts), gather(backs)


@command(flushes=False)
def _begin(ctx, mode):
    mode = lookup(BEGIN_MODES, mode, "bad primitive mode")
    ctx.in_begin_end = True
    ctx.recorder = Recorder(mode)


def glBegin(mode):
    mode = c_value("e", mode, 1)
    ctx = core.current()
    if ctx.compiling_list is not None and core.record_in_list(ctx, glBegin, (mode,)):
        return
    # PyOpenGL stops checking errors at glBegin (even a failing one) until glEnd.
    ctx.checks_suspended = True
    _begin(mode)


_begin.__name__ = _begin.__qualname__ = "glBegin"
glBegin.__wrapped_command__ = _begin.__wrapped_command__


def glEnd():
    ctx = core.current()
    if ctx.compiling_list is not None and core.record_in_list(ctx, glEnd, ()):
        return
    if not ctx.in_begin_end:
        core.fail(ctx, errors.INVALID_OPERATION, glEnd, ())   # deferred if checks are suspended
        ctx.checks_suspended = False
        return core.raise_deferred(ctx, glEnd)
    ctx.checks_suspended = False
    recorder = ctx.recorder
    ctx.in_begin_end = False
    ctx.recorder = None
    if ctx.state.color_material.enabled:
        update_color_material(ctx)
    try:
        if recorder.positions:
            ctx.submit(recorder.batch(ctx.state), recorder.vertex_size)
    finally:
        core.raise_deferred(ctx, glEnd)


# --- per-vertex attributes ---------------------------------------------------------------

def _vertex(x, y, z, w, size=4):
    ctx = core._current.ctx or core.current()
    if ctx.compiling_list is not None and core.record_in_list(ctx, _vertex, (x, y, z, w, size)):
        return
    recorder = ctx.recorder
    if recorder is None:
        return  # glVertex outside glBegin/glEnd has no defined effect; Mesa ignores it.
    recorder.vertex_size = max(recorder.vertex_size, size)
    state = ctx.state
    if recorder.edge_flags is not None:
        recorder.edge_flags.append(state.current_edge_flag)
    recorder.slow = (recorder.edge_flags is not None or recorder.vertex_size < 3
                     or ctx.compiling_list is not None)
    recorder.positions.extend((float(x), float(y), float(z), float(w)))
    recorder.normals.extend(state.current_normal)
    recorder.colors.extend(state.current_color)


def _set_color(rgba):
    ctx = core._current.ctx or core.current()
    if ctx.compiling_list is not None and core.record_in_list(ctx, _set_color, (rgba,)):
        return
    ctx.state.current_color = rgba
    if ctx.state.color_material.enabled and not ctx.in_begin_end:
        update_color_material(ctx)


def _set_normal(n):
    ctx = core._current.ctx or core.current()
    if ctx.compiling_list is not None and core.record_in_list(ctx, _set_normal, (n,)):
        return
    ctx.state.current_normal = n


def _set_edge_flag(flag: bool):
    ctx = core._current.ctx or core.current()
    if ctx.compiling_list is not None and core.record_in_list(ctx, _set_edge_flag, (flag,)):
        return
    ctx.state.current_edge_flag = flag
    recorder = ctx.recorder
    if recorder is not None and recorder.edge_flags is None and not flag:
        recorder.edge_flags = [True] * (len(recorder.positions) // 4)
        recorder.slow = True


# Like PyOpenGL's ctypes entry points, the per-vertex commands ignore surplus trailing
# arguments (glColor3f(r, g, b, a) is glColor3f(r, g, b)): hence the *_ignored below.

def glEdgeFlag(flag, *_ignored):
    """glEdgeFlag(flag): GL 2.1 section 2.6.2, whether the following vertices start boundary edges."""
    _set_edge_flag(bool(c_value("b", flag, 1)))


def glEdgeFlagv(flag, *_ignored):
    """glEdgeFlagv(flag): GL 2.1 section 2.6.2, the edge flag from a one-element array."""
    _set_edge_flag(bool(exactly(flag, 1)[0]))


def _named(func, name: str):
    func.__name__ = func.__qualname__ = name
    return func


# Table 2.9 conversions per GL type suffix: (bits, signed) for the integer types.
_INT_TYPES = {"b": (8, True), "s": (16, True), "i": (32, True),
              "ub": (8, False), "us": (16, False), "ui": (32, False)}


def _to_float(suffix: str, vector_form: bool):
    """Components of a gl*{suffix} call as ctypes passes them (a vector's as the numbers
    convert.exactly read), integers mapped by table 2.9."""
    codes = SUFFIX_TYPES[suffix] * 4
    if suffix in ("f", "d"):
        return reals
    bits, signed = _INT_TYPES[suffix]
    to_float = signed_to_float if signed else unsigned_to_float
    if vector_form:
        return lambda values: to_float(c_arguments(codes, tuple(int(v) for v in values)), bits)
    return lambda values: to_float(c_arguments(codes, tuple(values)), bits)


def _coordinates(suffix: str):
    """Vertex coordinates as ctypes accepts them (a wrong type raises ArgumentError); float
    coordinates are kept in double precision, integers as ctypes wraps them."""
    if suffix in ("f", "d"):
        return lambda *values: reals(values)
    codes = SUFFIX_TYPES[suffix] * 4
    return lambda *values: c_arguments(codes, values)


def _make_vertex(n: int, suffix: str, vector_form: bool):
    pad = {2: (0.0, 1.0), 3: (1.0,), 4: ()}[n]
    convert = _coordinates(suffix)
    if vector_form:
        def f(v, *_ignored):
            values = tuple(exactly(v, n))
            _vertex(*(values + pad), n)
    elif n == 3:
        def f(x, y, z, *_ignored):
            _vertex(*convert(x, y, z), 1.0, 3)
    elif n == 2:
        def f(x, y, *_ignored):
            _vertex(*convert(x, y), 0.0, 1.0, 2)
    else:
        def f(x, y, z, w, *_ignored):
            _vertex(*convert(x, y, z, w), 4)
    return _named(f, f"glVertex{n}{suffix}{'v' if vector_form else ''}")


def _make_normal(suffix: str, vector_form: bool):
    convert = _to_float(suffix, vector_form)
    if vector_form:
        def f(v, *_ignored):
            _set_normal(convert(exactly(v, 3).tolist()))
    elif suffix in ("f", "d"):
        def f(nx, ny, nz, *_ignored):
            _set_normal((real(nx, 1), real(ny, 2), real(nz, 3)))
    else:
        def f(nx, ny, nz, *_ignored):
            _set_normal(convert((nx, ny, nz)))
    return _named(f, f"glNormal3{suffix}{'v' if vector_form else ''}")


def _make_color(n: int, suffix: str, vector_form: bool):
    convert = _to_float(suffix, vector_form)
    if vector_form:
        def f(v, *_ignored):
            c = convert(exactly(v, n).tolist())
            _set_color(c if n == 4 else c + (1.0,))
    elif n == 3:
        def f(red, green, blue, *_ignored):
            _set_color(convert((red, green, blue)) + (1.0,))
    else:
        def f(red, green, blue, alpha, *_ignored):
            _set_color(convert((red, green, blue, alpha)))
    return _named(f, f"glColor{n}{suffix}{'v' if vector_form else ''}")


_generated = {}
for _suffix in ("d", "f", "i", "s"):
    for _n in (2, 3, 4):
        for _v in (False, True):
            _f = _make_vertex(_n, _suffix, _v)
            _generated[_f.__name__] = _f
for _suffix in ("b", "d", "f", "i", "s"):
    for _v in (False, True):
        _f = _make_normal(_suffix, _v)
        _generated[_f.__name__] = _f
for _suffix in ("b", "d", "f", "i", "s", "ub", "ui", "us"):
    for _n in (3, 4):
        for _v in (False, True):
            _f = _make_color(_n, _suffix, _v)
            _generated[_f.__name__] = _f
globals().update(_generated)


def glVertex3f(x, y, z, *_ignored):
    # The hottest call of immediate mode: the common case inline, everything else (display
    # lists, edge flags, the first vertex of a batch) through _vertex. Coordinates are
    # converted, and checked, all at once at glEnd.
    ctx = core._current.ctx or core.current()
    recorder = ctx.recorder
    if recorder is None or recorder.slow or not type(x) is type(y) is type(z) is float:
        return _vertex(real(x, 1), real(y, 2), real(z, 3), 1.0, 3)
    recorder.positions.extend((x, y, z, 1.0))
    state = ctx.state
    recorder.normals.extend(state.current_normal)
    recorder.colors.extend(state.current_color)


def glNormal3f(nx, ny, nz, *_ignored):
    ctx = core._current.ctx or core.current()
    if type(nx) is type(ny) is type(nz) is float:  # the common case, without three calls
        normal = (nx, ny, nz)
    else:
        normal = (real(nx, 1), real(ny, 2), real(nz, 3))
    if ctx.compiling_list is not None:
        return _set_normal(normal)
    ctx.state.current_normal = normal


_generated["glVertex3f"] = glVertex3f
_generated["glNormal3f"] = glNormal3f


# --- client vertex arrays ----------------------------------------------------------------

GL_TYPES = {int(C["GL_BYTE"]): (np.int8, "b"), int(C["GL_UNSIGNED_BYTE"]): (np.uint8, "ub"),
            int(C["GL_SHORT"]): (np.int16, "s"), int(C["GL_UNSIGNED_SHORT"]): (np.uint16, "us"),
            int(C["GL_INT"]): (np.int32, "i"), int(C["GL_UNSIGNED_INT"]): (np.uint32, "ui"),
            int(C["GL_FLOAT"]): (np.float32, "f"), int(C["GL_DOUBLE"]): (np.float64, "d")}
VERTEX_TYPES = {C["GL_SHORT"], C["GL_INT"], C["GL_FLOAT"], C["GL_DOUBLE"]}
NORMAL_TYPES = {C["GL_BYTE"], C["GL_SHORT"], C["GL_INT"], C["GL_FLOAT"], C["GL_DOUBLE"]}
COLOR_TYPES = set(GL_TYPES)
INDEX_TYPES = {int(C["GL_UNSIGNED_BYTE"]): np.uint8, int(C["GL_UNSIGNED_SHORT"]): np.uint16,
               int(C["GL_UNSIGNED_INT"]): np.uint32}
CLIENT_STATES = table(VERTEX_ARRAY="vertex", NORMAL_ARRAY="normal", COLOR_ARRAY="color",
                      TEXTURE_COORD_ARRAY="texture_coord", INDEX_ARRAY="index",
                      EDGE_FLAG_ARRAY="edge_flag", SECONDARY_COLOR_ARRAY="secondary_color",
                      FOG_COORD_ARRAY="fog_coord")


class PointerSource:
    """What a gl*Pointer call named: the caller's data (kept by reference, read at draw time, as
    GL reads client memory at draw time), its GL type, components and stride."""

    def __init__(self, data, gl_type: int, size: int, stride: int, normalized: bool):
        dtype, _ = GL_TYPES[gl_type]
        if isinstance(data, (bytes, bytearray, memoryview)):
            data = np.frombuffer(data, dtype=dtype)
        elif isinstance(data, (list, tuple)):
            # PyOpenGL converts a Python sequence once, when the pointer is set.
            data = c_array(data, dtype)
        elif not isinstance(data, (np.ndarray, ctypes.Array)):
            data = _array_of(data)
        self.data = data
        self.dtype = dtype
        self.size = size
        self.stride = stride
        self.normalized = normalized and np.issubdtype(dtype, np.integer)

    def rows(self, in_place: bool = False) -> np.ndarray:
        """(count, size) float64, integers normalised when the array is normalised (table 2.9);
        in_place: a float array as a view of the application's data instead (no copy)."""
        arr = np.asarray(self.data, dtype=self.dtype).ravel()
        itemsize = np.dtype(self.dtype).itemsize
        per_row = self.size if self.stride in (0, self.size * itemsize) else max(self.stride // itemsize, self.size)
        count = arr.size // per_row if per_row else 0
        if count * per_row < arr.size and arr.size - count * per_row >= self.size:
            count += 1  # a final row need not carry the stride's padding
            arr = np.concatenate([arr, np.zeros(count * per_row - arr.size, arr.dtype)])
        rows = arr[:count * per_row].reshape(count, per_row)[:, :self.size]
        if in_place and np.issubdtype(rows.dtype, np.floating):
            return rows
        rows = rows.astype(np.float64)
        if self.normalized:
            info = np.iinfo(self.dtype)
            if info.min < 0:
                rows = (2.0 * rows + 1.0) / (2.0 ** info.bits - 1.0)
            else:
                rows = rows / float(info.max)
        return rows


def _array_of(data) -> np.ndarray:
    """Client memory given as another object: one with the buffer or array interface. A ctypes
    pointer, an address or a string has no length softgl could read it by: TypeError, one line."""
    try:
        arr = np.asarray(data)
    except (TypeError, ValueError, NotImplementedError):
        arr = None
    if arr is None or arr.ndim == 0 or arr.dtype.kind not in "biuf":
        raise TypeError(f"softgl reads client arrays from Python objects of known size (a numpy or ctypes "
                        f"array, a list, bytes), not from {type(data).__name__}: a pointer or an address "
                        f"has no length to read by")
    return arr


def _pointer_as_passed(gl_type, pointer):
    """What PyOpenGL's gl*Pointer returns, also when GL refuses the call: the array it passed
    (a sequence as a ctypes array of the type, a numpy array converted to the type)."""
    types = GL_TYPES.get(gl_type)
    if types is None or pointer is None:
        return None if types is None else pointer
    if isinstance(pointer, (list, tuple)):
        return c_array(pointer, types[0])
    if isinstance(pointer, np.ndarray):
        return pointer.astype(types[0], copy=False)
    return pointer


def _pointer_result(type_index: int):
    return lambda args: _pointer_as_passed(args[type_index], args[-1]) if len(args) > type_index + 2 else None


def _pointer(ctx, name, size, gl_type, stride, pointer, sizes, types, normalized):
    if int(size) not in sizes:
        raise invalid_value(f"size must be one of {sizes}")
    if int(gl_type) not in types:
        raise invalid_enum("bad array type")
    if int(stride) < 0:
        raise invalid_value("negative stride")
    source = PointerSource(pointer, int(gl_type), int(size), int(stride), normalized) if pointer is not None else None
    array = getattr(ctx.state.client, name)
    array.size = int(size)
    array.data = source
    if isinstance(pointer, (list, tuple)):
        return source.data   # the ctypes array the sequence became, as PyOpenGL's
    return _pointer_as_passed(gl_type, pointer)


@command(inside_begin_end=True, flushes=False, error_result=_pointer_result(1))
def glVertexPointer(ctx, size, type, stride, pointer):
    return _pointer(ctx, "vertex", size, type, stride, pointer, (2, 3, 4), VERTEX_TYPES, False)


@command(inside_begin_end=True, flushes=False, error_result=_pointer_result(0))
def glNormalPointer(ctx, type, stride, pointer):
    return _pointer(ctx, "normal", 3, type, stride, pointer, (3,), NORMAL_TYPES, True)


@command(inside_begin_end=True, flushes=False, error_result=_pointer_result(1))
def glColorPointer(ctx, size, type, stride, pointer):
    return _pointer(ctx, "color", size, type, stride, pointer, (3, 4), COLOR_TYPES, True)


@command(inside_begin_end=True, error_result=_pointer_result(1))
def glTexCoordPointer(ctx, size, type, stride, pointer):
    # Stored (glGet answers) but unused: softgl does no texturing (docs/CONFORMANCE.md).
    return _pointer(ctx, "texture_coord", size, type, stride, pointer, (1, 2, 3, 4), VERTEX_TYPES, False)


def _typed_pointer(kind: str, gl_type_name: str):
    """PyOpenGL's glVertexPointerf(array) & co: the size is the array's last dimension (a flat
    array: 2 texture coordinates, else 3)."""
    # As PyOpenGL's: glVertexPointerb passes its bytes as GL_INT (GL has no byte vertices).
    gl_type = C["GL_INT"] if (kind, gl_type_name) == ("Vertex", "GL_BYTE") else C[gl_type_name]
    dtype = GL_TYPES[int(gl_type)][0]

    def f(pointer, *_ignored):
        arr = np.asarray(pointer, dtype=dtype)
        size = arr.shape[-1] if arr.ndim > 1 else (2 if kind == "TexCoord" else 3)
        if kind == "Vertex":
            glVertexPointer(size, gl_type, 0, arr)
        elif kind == "Normal":
            glNormalPointer(gl_type, 0, arr)
        elif kind == "Color":
            glColorPointer(size, gl_type, 0, arr)
        else:
            glTexCoordPointer(size, gl_type, 0, arr)
        return arr   # PyOpenGL returns the array it converted
    suffix = {"GL_FLOAT": "f", "GL_DOUBLE": "d", "GL_INT": "i", "GL_SHORT": "s", "GL_BYTE": "b",
              "GL_UNSIGNED_BYTE": "ub", "GL_UNSIGNED_INT": "ui", "GL_UNSIGNED_SHORT": "us"}[gl_type_name]
    return _named(f, f"gl{kind}Pointer{suffix}")


# PyOpenGL's typed pointer functions (OpenGL/GL/pointers.py), each type it defines, including
# those the command then refuses (glVertexPointerb: GL_BYTE is no vertex type, INVALID_ENUM).
for _kind, _types in (("Vertex", ("GL_FLOAT", "GL_DOUBLE", "GL_INT", "GL_SHORT", "GL_BYTE")),
                      ("Normal", ("GL_FLOAT", "GL_DOUBLE", "GL_INT", "GL_SHORT", "GL_BYTE")),
                      ("Color", ("GL_FLOAT", "GL_DOUBLE", "GL_INT", "GL_SHORT", "GL_BYTE", "GL_UNSIGNED_BYTE",
                                 "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT")),
                      ("TexCoord", ("GL_FLOAT", "GL_DOUBLE", "GL_INT", "GL_SHORT", "GL_BYTE"))):
    for _t in _types:
        _f = _typed_pointer(_kind, _t)
        _generated[_f.__name__] = _f
globals().update(_generated)


# GL 2.1 table 2.5: (texture coordinates, colour size, colour type, normal, vertex size) of
# each glInterleavedArrays format; the offsets and stride follow from them (table 2.6).
_INTERLEAVED = {int(C["GL_" + name]): layout for name, layout in {
    "V2F": (0, 0, None, False, 2), "V3F": (0, 0, None, False, 3),
    "C4UB_V2F": (0, 4, "GL_UNSIGNED_BYTE", False, 2), "C4UB_V3F": (0, 4, "GL_UNSIGNED_BYTE", False, 3),
    "C3F_V3F": (0, 3, "GL_FLOAT", False, 3), "N3F_V3F": (0, 0, None, True, 3),
    "C4F_N3F_V3F": (0, 4, "GL_FLOAT", True, 3), "T2F_V3F": (2, 0, None, False, 3),
    "T4F_V4F": (4, 0, None, False, 4), "T2F_C4UB_V3F": (2, 4, "GL_UNSIGNED_BYTE", False, 3),
    "T2F_C3F_V3F": (2, 3, "GL_FLOAT", False, 3), "T2F_N3F_V3F": (2, 0, None, True, 3),
    "T2F_C4F_N3F_V3F": (2, 4, "GL_FLOAT", True, 3), "T4F_C4F_N3F_V4F": (4, 4, "GL_FLOAT", True, 4),
}.items()}
_FLOAT = 4   # sizeof(GLfloat)


def _bytes_from(pointer, offset: int):
    """The application's memory from byte `offset` on (a view: GL reads it at draw time)."""
    if isinstance(pointer, (list, tuple)):
        pointer = vector(pointer).astype(np.float32)   # PyOpenGL converts a sequence to GLfloats
    if isinstance(pointer, np.ndarray):
        return memoryview(np.ascontiguousarray(pointer).reshape(-1).view(np.uint8))[offset:]
    return memoryview(pointer).cast("B")[offset:]


@command(inside_begin_end=True, error_result=lambda args: args[2] if len(args) > 2 else None)
def glInterleavedArrays(ctx, format, stride, pointer):
    """glInterleavedArrays(format, stride, pointer): GL 2.1 section 2.8, tables 2.5 and 2.6.
    Returns pointer, as PyOpenGL."""
    st, sc, color_type, normal, sv = lookup(_INTERLEAVED, format, "bad interleaved format")
    if int(stride) < 0:
        raise invalid_value("negative stride")
    color_bytes = sc * _FLOAT if color_type == "GL_FLOAT" else (4 if sc else 0)
    pc = st * _FLOAT
    pn = pc + color_bytes
    pv = pn + (3 * _FLOAT if normal else 0)
    stride = int(stride) or pv + sv * _FLOAT
    client = ctx.state.client
    for name in ("edge_flag", "index", "secondary_color", "fog_coord"):
        getattr(client, name).enabled = False
    for name, size, gl_type, offset, wanted in (
            ("texture_coord", st, "GL_FLOAT", 0, st > 0), ("color", sc, color_type, pc, sc > 0),
            ("normal", 3, "GL_FLOAT", pn, normal), ("vertex", sv, "GL_FLOAT", pv, True)):
        array = getattr(client, name)
        array.enabled = wanted
        if wanted:
            array.size = size
            array.data = PointerSource(_bytes_from(pointer, offset), int(C[gl_type]), size, stride,
                                       normalized=name in ("color", "normal"))
    return pointer


_POINTERS = {int(C["GL_VERTEX_ARRAY_POINTER"]): "vertex", int(C["GL_NORMAL_ARRAY_POINTER"]): "normal",
             int(C["GL_COLOR_ARRAY_POINTER"]): "color", int(C["GL_TEXTURE_COORD_ARRAY_POINTER"]): "texture_coord",
             # softgl has no arrays of these: their pointers stay NULL.
             int(C["GL_EDGE_FLAG_ARRAY_POINTER"]): None, int(C["GL_INDEX_ARRAY_POINTER"]): None,
             int(C["GL_SECONDARY_COLOR_ARRAY_POINTER"]): None, int(C["GL_FOG_COORD_ARRAY_POINTER"]): None,
             int(C["GL_SELECTION_BUFFER_POINTER"]): None, int(C["GL_FEEDBACK_BUFFER_POINTER"]): "feedback"}


@command(error_result=None)
def glGetPointerv(ctx, pname, params=None):
    """glGetPointerv(pname, params=None): GL 2.1 section 6.1.11. As PyOpenGL's OpenGL.GL.glGetPointerv: the
    address (numpy.uint64) of the array a gl*Pointer or glFeedbackBuffer call was given, 0 for
    none."""
    name = lookup(_POINTERS, pname, "bad pointer name")
    if name == "feedback":
        data = ctx.state.feedback.buffer
    else:
        source = getattr(ctx.state.client, name).data if name is not None else None
        data = source.data if source is not None else None
    if data is None:
        return np.uint64(0)
    if isinstance(data, np.ndarray):
        return np.uint64(data.ctypes.data)
    if isinstance(data, ctypes.Array):
        return np.uint64(ctypes.addressof(data))
    return np.uint64(np.frombuffer(data, np.uint8).ctypes.data)   # bytes-like


@command(inside_begin_end=True, flushes=False)
def glEnableClientState(ctx, cap):
    _client_state(ctx, cap, True)


@command(inside_begin_end=True, flushes=False)
def glDisableClientState(ctx, cap):
    _client_state(ctx, cap, False)


def _client_state(ctx, cap, enabled: bool) -> None:
    name = lookup(CLIENT_STATES, cap, "bad client state")
    getattr(ctx.state.client, name).enabled = enabled


def _array_batch(ctx, mode: str, first: int, count: int, elements: np.ndarray | None) -> VertexBatch | None:
    """The enabled arrays as a batch: rows first..first+count (glDrawArrays), or every row the
    element indices reach (glDrawElements; the batch keeps the indices). Attributes without an
    enabled array take the current value."""
    client = ctx.state.client
    if not client.vertex.enabled or client.vertex.data is None:
        return None
    state = ctx.state
    # Float positions and normals stay views of the application's arrays (the vertex stage
    # converts them block by block); a display list dereferences them now (section 5.4).
    in_place = ctx.compiling_list is None
    vertices = client.vertex.data.rows(in_place)
    if elements is not None:
        count = int(elements.max()) + 1 if len(elements) else 0
        if len(elements) and elements.min() < 0:
            raise invalid_value("negative element index")
    if first + count > len(vertices):
        raise invalid_value("the draw reads beyond the end of the vertex array")
    rows = slice(first, first + count)
    positions = vertices[rows] if in_place else homogeneous(vertices[rows])

    def attribute(array, current, width, view=False):
        if array.enabled and array.data is not None:
            data = array.data.rows(view)
            if first + count > len(data):
                raise invalid_value("the draw reads beyond the end of an attribute array")
            if view:                             # normals: always 3 components
                return data[rows], True
            out = np.ones((count, width))        # a 3-component colour array has alpha 1
            out[:, :data.shape[1]] = data[rows]
            return out, True
        return np.broadcast_to(np.asarray(current, np.float64), (count, width)), False

    normals, _ = attribute(client.normal, state.current_normal, 3, view=in_place)
    # Section 2.8 leaves the current colour indeterminate after a draw from a colour array;
    # Mesa leaves it (and the colour-material-tracked material) as it was, and so does softgl.
    colors, _ = attribute(client.color, state.current_color, 4)
    return VertexBatch(mode, positions, normals, colors, elements=elements)


@command(flushes=False)   # Context.draw flushes unless it records the draw
def glDrawArrays(ctx, mode, first, count):
    # Of two faults, a negative first or count is reported before a bad mode, as Mesa does
    # (section 2.5 does not order them).
    first, count = int(first), int(count)
    if count < 0 or first < 0:
        raise invalid_value("negative first or count")
    mode = lookup(BEGIN_MODES, mode, "bad primitive mode")
    batch = _array_batch(ctx, mode, first, count, None)
    if batch is not None and count:
        _draw_or_record(ctx, batch)


def _draw_recorded(batch) -> None:
    core.current().draw(batch)


def _draw_or_record(ctx, batch) -> None:
    """Draw an array batch, or, while compiling a display list, store it: GL 2.1 section 5.4
    dereferences the arrays when the list is compiled."""
    if ctx.compiling_list is not None and core.record_in_list(ctx, _draw_recorded, (batch,)):
        return
    ctx.draw(batch)


def _indices_as_passed(type, indices):
    """glDrawElements' indices as PyOpenGL passes them to GL, and returns them: a sequence as a
    ctypes array (ctypes wraps -1 to 2^32 - 1, an index the arrays do not have), a numpy array
    as one of the index type, bytes and ctypes arrays as given."""
    dtype = INDEX_TYPES.get(type)
    if dtype is None or indices is None or isinstance(indices, (bytes, bytearray, memoryview, ctypes.Array)):
        return indices
    if isinstance(indices, (list, tuple)):
        return c_array(indices, dtype)
    return _array_of(indices).astype(dtype, copy=False).ravel()


@command(flushes=False,   # Context.draw flushes unless it records the draw
         error_result=lambda args: _indices_as_passed(*args[2:4]) if len(args) >= 4 else None)
def glDrawElements(ctx, mode, count, type, indices):
    """glDrawElements(mode, count, type, indices): GL 2.1 section 2.8. Returns the indices as
    PyOpenGL does (see _indices_as_passed)."""
    indices = _indices_as_passed(type, indices)
    if count < 0:   # reported before a bad mode or type, as Mesa does (see glDrawArrays)
        raise invalid_value("negative count")
    mode = lookup(BEGIN_MODES, mode, "bad primitive mode")
    dtype = lookup(INDEX_TYPES, type, "type must be GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT")
    if indices is None:
        idx = np.zeros(0, dtype)   # no index memory: nothing drawn
    elif isinstance(indices, np.ndarray):
        idx = indices
    else:
        buffer = memoryview(indices).cast("B")
        idx = np.frombuffer(buffer, dtype=dtype, count=len(buffer) // np.dtype(dtype).itemsize)
    result = indices
    idx = idx[:count]
    if idx.dtype != np.uint32 or ctx.compiling_list is not None:
        # The pipeline indexes with uint32 (the rasteriser's corner type): GL_UNSIGNED_INT
        # indices are used in place (a 1M-triangle mesh's are 12 MB), the others widened; a
        # display list keeps its own copy (section 5.4: arrays are dereferenced at compile time).
        idx = idx.astype(np.uint32)
    batch = _array_batch(ctx, mode, 0, 0, idx)
    if batch is not None and count:
        _draw_or_record(ctx, batch)
    return result


def _draw_elements_typed(gl_type_name: str, suffix: str):
    gl_type = C[gl_type_name]

    def f(mode, indices, *_ignored):
        arr = np.asarray(indices).ravel()
        return glDrawElements(mode, arr.size, gl_type, arr)
    return _named(f, f"glDrawElements{suffix}")


for _t, _s in (("GL_UNSIGNED_BYTE", "ub"), ("GL_UNSIGNED_SHORT", "us"), ("GL_UNSIGNED_INT", "ui")):
    _f = _draw_elements_typed(_t, _s)
    _generated[_f.__name__] = _f
globals().update(_generated)


@command(inside_begin_end=True)
def glArrayElement(ctx, i):
    i = int(i)
    client = ctx.state.client
    if client.normal.enabled and client.normal.data is not None:
        rows = client.normal.data.rows()
        if 0 <= i < len(rows):
            _set_normal(tuple(rows[i].tolist()))
    if client.color.enabled and client.color.data is not None:
        rows = client.color.data.rows()
        if 0 <= i < len(rows):
            c = rows[i].tolist()
            _set_color(tuple(c) if len(c) == 4 else tuple(c) + (1.0,))
    if client.vertex.enabled and client.vertex.data is not None:
        rows = client.vertex.data.rows()
        if 0 <= i < len(rows):
            v = tuple(rows[i].tolist())
            _vertex(*(v + {2: (0.0, 1.0), 3: (1.0,), 4: ()}[len(v)]), len(v))


def _make_rect(suffix: str, vector_form: bool):
    """glRect (GL 2.1 section 2.10): Begin(POLYGON), the four corners counter-clockwise, End."""
    convert = _coordinates(suffix)

    def rect(x1, y1, x2, y2):
        x1, y1, x2, y2 = convert(x1, y1, x2, y2)
        ctx = core.current()
        if ctx.in_begin_end:
            # Section 2.6.3: not allowed between glBegin and glEnd; the open primitive goes on.
            core.fail(ctx, errors.INVALID_OPERATION, f, (x1, y1, x2, y2))
            return
        glBegin(C["GL_POLYGON"])
        for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
            _vertex(x, y, 0.0, 1.0, 2)
        glEnd()
    if vector_form:
        def f(v1, v2, *_ignored):
            a, b = exactly(v1, 2), exactly(v2, 2)
            corners = (a[0], a[1], b[0], b[1])
            rect(*(corners if suffix in ("f", "d") else (int(c) for c in corners)))
    else:
        def f(x1, y1, x2, y2, *_ignored):
            rect(x1, y1, x2, y2)
    return _named(f, f"glRect{suffix}{'v' if vector_form else ''}")


for _suffix in ("d", "f", "i", "s"):
    for _v in (False, True):
        _f = _make_rect(_suffix, _v)
        _generated[_f.__name__] = _f
globals().update(_generated)


__all__ = ["glEdgeFlag", "glEdgeFlagv", "glBegin", "glEnd", "glGetPointerv", "glInterleavedArrays", "glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer",
           "glEnableClientState", "glDisableClientState", "glDrawArrays", "glDrawElements",
           "glArrayElement", *sorted(_generated)]
