"""Random GL call sequences for the differential fuzzer (test_fuzz.py): softgl against Mesa.

A sequence is a list of calls ``(name, args)`` of the commands softgl implements, with valid
and invalid enums and values (NaN, inf, huge, denormal, negative), stack abuse, glBegin/glEnd
misuse and display lists. Both sides run it with error checking off (C semantics) on a fresh
context; after every call glGetError must give the same code, and at the end every query of
the state softgl models must give the same values.

The calls are plain data (names and numbers, no functions), so a failing sequence prints as a
program that reproduces it.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from types import ModuleType
from typing import Any

import numpy as np
from hypothesis import strategies as st

BAD = 0x1234  # no command here accepts it

NASTY = [math.nan, math.inf, -math.inf, 1e39, -1e39, 3e38, 1e-45, 5e-324, -0.0]
"""Values beyond the ordinary: NaN, infinities, beyond GLfloat, denormals, negative zero."""

floats = st.one_of(
    st.sampled_from([0.0, 1.0, -1.0, 0.5, 2.0, 10.0, 45.0, 90.0, 90.5, 128.0, 128.5, 180.0, -0.5]),
    st.floats(-200.0, 200.0, allow_nan=False, width=32),
    st.sampled_from(NASTY),
)
unit = st.floats(-2.0, 2.0, allow_nan=False, width=32)
small_ints = st.sampled_from([-2, -1, 0, 1, 2, 3, 7, 8, 64, 65])
vector4 = st.tuples(floats, floats, floats, floats)
color4 = st.one_of(st.tuples(unit, unit, unit, unit), vector4)


def enum(*names: str) -> st.SearchStrategy:
    """One of the named enums, or one no command accepts."""
    return st.sampled_from([*names, BAD])


CAPS = ("GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT3", "GL_LIGHT7", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_NORMALIZE",
        "GL_RESCALE_NORMAL", "GL_COLOR_MATERIAL", "GL_DITHER")
LIGHTS = ("GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT7")
LIGHT_SCALARS = ("GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                 "GL_QUADRATIC_ATTENUATION")
LIGHT_VECTORS = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION")
FACES = ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
MATERIAL_VECTORS = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE")
PRIMITIVES = ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
              "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
DEPTH_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS")
ATTRIB_BITS = ("GL_CURRENT_BIT", "GL_ENABLE_BIT", "GL_LIGHTING_BIT", "GL_DEPTH_BUFFER_BIT", "GL_TRANSFORM_BIT",
               "GL_VIEWPORT_BIT", "GL_POLYGON_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_COLOR_BUFFER_BIT",
               "GL_ALL_ATTRIB_BITS")


def call(name: str, *args: st.SearchStrategy) -> st.SearchStrategy:
    return st.tuples(st.just(name), st.tuples(*args))


# Calls allowed between glBegin and glEnd (section 2.6.3) -- and, outside, an error or no-op.
VERTEX_CALLS = st.one_of(
    call("glVertex3f", floats, floats, floats),
    call("glVertex2f", unit, unit),
    call("glNormal3f", floats, floats, floats),
    call("glColor4f", *[unit] * 4),
    call("glColor3f", floats, floats, floats),
    call("glMaterialfv", enum(*FACES), enum(*MATERIAL_VECTORS), color4),
)

STATE_CALLS = st.one_of(
    call("glEnable", enum(*CAPS)),
    call("glDisable", enum(*CAPS)),
    call("glLightf", enum(*LIGHTS), enum(*LIGHT_SCALARS), floats),
    call("glLightfv", enum(*LIGHTS), enum(*LIGHT_VECTORS), vector4),
    call("glLightModelf", enum("GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE"), floats),
    call("glLightModelfv", st.just("GL_LIGHT_MODEL_AMBIENT"), color4),
    call("glLightModeli", st.just("GL_LIGHT_MODEL_COLOR_CONTROL"),
         enum("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")),
    call("glMaterialf", enum(*FACES), st.just("GL_SHININESS"), floats),
    call("glColorMaterial", enum(*FACES), enum("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION",
                                               "GL_AMBIENT_AND_DIFFUSE")),
    call("glShadeModel", enum("GL_FLAT", "GL_SMOOTH")),
    call("glMatrixMode", enum("GL_MODELVIEW", "GL_PROJECTION")),
    call("glPushMatrix"),
    call("glPopMatrix"),
    call("glLoadIdentity"),
    call("glTranslatef", floats, floats, floats),
    # Mesa turns degrees into radians in GLfloat: beyond a turn or two its sine is off by more
    # than GLfloat's precision of the result, so the angle stays within two turns; the axis may
    # be anything.
    call("glRotatef", st.floats(-720.0, 720.0, allow_nan=False, width=32), floats, floats, floats),
    call("glScalef", floats, floats, floats),
    call("glFrustum", floats, floats, floats, floats, floats, floats),
    call("glOrtho", floats, floats, floats, floats, floats, floats),
    call("glViewport", small_ints, small_ints, small_ints, small_ints),
    call("glDepthRange", floats, floats),
    call("glDepthFunc", enum(*DEPTH_FUNCS)),
    call("glDepthMask", st.booleans()),
    call("glCullFace", enum(*FACES)),
    call("glFrontFace", enum("GL_CW", "GL_CCW")),
    call("glPolygonMode", enum(*FACES), enum("GL_POINT", "GL_LINE", "GL_FILL")),
    call("glPointSize", floats),
    call("glLineWidth", floats),
    call("glClearColor", floats, floats, floats, floats),
    call("glClearDepth", floats),
    call("glClear", st.sampled_from(["GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT", "COLOR_AND_DEPTH", BAD])),
    call("glPushAttrib", st.sampled_from(ATTRIB_BITS)),
    call("glPopAttrib"),
    call("glPushClientAttrib", st.sampled_from(["GL_CLIENT_PIXEL_STORE_BIT", "GL_CLIENT_VERTEX_ARRAY_BIT"])),
    call("glPopClientAttrib"),
    call("glPixelStorei", enum("GL_UNPACK_ALIGNMENT", "GL_PACK_ALIGNMENT"), small_ints),
    call("glBegin", enum(*PRIMITIVES)),
    call("glEnd"),
    call("glRectf", unit, unit, unit, unit),
    call("glGenLists", small_ints),
    call("glNewList", small_ints, enum("GL_COMPILE", "GL_COMPILE_AND_EXECUTE")),
    call("glEndList"),
    call("glCallList", small_ints),
    call("glDeleteLists", small_ints, small_ints),
    call("glIsList", small_ints),
    call("glIsEnabled", enum(*CAPS)),
    # (PyOpenGL sizes glGet's result from the pname and raises KeyError for an unknown one.)
    call("glGetFloatv", st.sampled_from(["GL_CURRENT_COLOR", "GL_MODELVIEW_MATRIX", "GL_VIEWPORT", "GL_POINT_SIZE"])),
)

# Vertex arrays: (mode, vertex count, first, count, normals?, colours?, indexed?, seed). Counts
# stay within the arrays (C GL would read past them; softgl refuses that, docs/CONFORMANCE.md).
ARRAYS = st.tuples(st.just("arrays"), st.tuples(
    enum(*PRIMITIVES), st.integers(1, 12), st.integers(-1, 3), st.integers(-1, 9), st.booleans(), st.booleans(),
    st.booleans(), st.integers(0, 2**16)))

# Arguments of the wrong type: both sides must refuse them alike (PyOpenGL's ctypes raises
# ArgumentError / TypeError and calls nothing).
NUMERIC_STRING = "'1'"
wrong = st.sampled_from([None, NUMERIC_STRING, b"1", [1.0]])
WRONG_TYPE_CALLS = st.one_of(
    call("glEnable", wrong),
    call("glTranslatef", wrong, floats, floats),
    call("glScalef", floats, wrong, floats),
    call("glViewport", st.sampled_from([0.5, None, NUMERIC_STRING]), small_ints, small_ints, small_ints),
    call("glLightf", st.just("GL_LIGHT0"), st.just("GL_SPOT_EXPONENT"), wrong),
    call("glMaterialf", st.just("GL_FRONT"), wrong, floats),
    call("glDepthFunc", wrong),
    call("glPushAttrib", wrong),
    call("glNewList", wrong, st.just("GL_COMPILE")),
    call("glCallList", wrong),
    call("glColor3f", floats, wrong, floats),
    call("glVertex3f", wrong, floats, floats),
    call("glPointSize", wrong),
)

# Whole primitives, so that sequences draw as well as misuse glBegin/glEnd.
PRIMITIVE = st.tuples(st.just("primitive"), st.tuples(st.sampled_from(PRIMITIVES), st.lists(VERTEX_CALLS,
                                                                                             max_size=8)))

def mesa_survives(sequence: list) -> bool:
    """Mesa 22.3 segfaults on glCallList between glBegin and glEnd while compiling a list
    (glNewList(5, GL_COMPILE); glBegin(GL_LINE_LOOP); glCallList(8)); softgl is fine there."""
    compiling = inside = False
    for name, args in sequence:
        if name == "glNewList":
            compiling = True
        elif name == "glEndList":
            compiling = False
        elif name == "glBegin":
            inside = True
        elif name == "glEnd":
            inside = False
        elif name == "glCallList" and compiling and inside:
            return False
    return True


sequences = st.lists(st.one_of(STATE_CALLS, VERTEX_CALLS, PRIMITIVE, ARRAYS, WRONG_TYPE_CALLS), min_size=1,
                     max_size=25).filter(
    mesa_survives)


def _arg(GL: ModuleType, value: Any) -> Any:
    if value is None or isinstance(value, (bytes, list)):
        return value
    if value == NUMERIC_STRING:
        return "1"
    if value == "COLOR_AND_DEPTH":
        return GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT
    if isinstance(value, str):
        return getattr(GL, value)
    if isinstance(value, tuple):
        return [float(v) for v in value]
    return value


def step(name: str, args: tuple) -> Any:
    """The call as a step for mesa_run / softgl_run: ``step(GL)`` issues it, returns its value."""
    def run(GL: ModuleType) -> Any:
        if name == "arrays":
            return _draw_arrays(GL, *args)
        if name == "primitive":
            mode, inner = args
            GL.glBegin(getattr(GL, mode))
            for inner_name, inner_args in inner:
                getattr(GL, inner_name)(*[_arg(GL, a) for a in inner_args])
            GL.glEnd()
            return None
        try:
            value = getattr(GL, name)(*[_arg(GL, a) for a in args])
        except Exception as exc:  # noqa: BLE001 (compared: both sides must raise alike)
            return ("raised", type(exc).__name__)
        return _plain(value)
    run.__qualname__ = f"{name}{args!r}"
    return run


def _draw_arrays(GL: ModuleType, mode: str, n: int, first: int, count: int, normals: bool, colors: bool,
                 indexed: bool, seed: int) -> None:
    rng = np.random.default_rng(seed)
    vertices = rng.uniform(-1.2, 1.2, (n, 3)).astype(np.float32)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, vertices)
    arrays = [vertices]
    for enabled, cap, pointer, size in ((normals, "GL_NORMAL_ARRAY", "glNormalPointer", 3),
                                        (colors, "GL_COLOR_ARRAY", "glColorPointer", 4)):
        if enabled:
            data = rng.uniform(-1.0, 1.0, (n, size)).astype(np.float32)
            arrays.append(data)
            GL.glEnableClientState(getattr(GL, cap))
            if size == 3:
                getattr(GL, pointer)(GL.GL_FLOAT, 0, data)
            else:
                getattr(GL, pointer)(size, GL.GL_FLOAT, 0, data)
    mode_enum = getattr(GL, mode) if isinstance(mode, str) else mode
    try:
        if indexed:
            k = max(count, 0)
            indices = rng.integers(0, n, k).astype(np.uint32)
            GL.glDrawElements(mode_enum, count, GL.GL_UNSIGNED_INT, indices)
        else:
            GL.glDrawArrays(mode_enum, max(first, 0), min(count, n - max(first, 0)) if count >= 0 else count)
    finally:
        for cap in ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY"):
            GL.glDisableClientState(getattr(GL, cap))
    return None


def _plain(value: Any) -> Any:
    """A query's value as something both sides compare alike (bools, ints, float arrays)."""
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    array = np.asarray(value)
    if array.dtype.kind in "biu" and array.ndim == 0:
        return int(array)
    return np.asarray(array, dtype=np.float64).ravel()


def _query(name: str, *args: str):
    return (name, args)


STATE_QUERIES: list[tuple[str, tuple]] = (
    [_query("glIsEnabled", cap) for cap in CAPS]
    + [_query("glGetFloatv", p) for p in (
        "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_VIEWPORT", "GL_DEPTH_RANGE", "GL_CURRENT_NORMAL",
        "GL_COLOR_CLEAR_VALUE", "GL_DEPTH_CLEAR_VALUE", "GL_LIGHT_MODEL_AMBIENT", "GL_POINT_SIZE", "GL_LINE_WIDTH",
        "GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE")]
    + [_query("glGetIntegerv", p) for p in (
        "GL_MATRIX_MODE", "GL_SHADE_MODEL", "GL_DEPTH_FUNC", "GL_DEPTH_WRITEMASK", "GL_CULL_FACE_MODE",
        "GL_FRONT_FACE", "GL_POLYGON_MODE", "GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH",
        "GL_ATTRIB_STACK_DEPTH", "GL_CLIENT_ATTRIB_STACK_DEPTH", "GL_LIGHT_MODEL_COLOR_CONTROL",
        "GL_COLOR_MATERIAL_FACE", "GL_COLOR_MATERIAL_PARAMETER", "GL_UNPACK_ALIGNMENT", "GL_PACK_ALIGNMENT",
        "GL_LIST_INDEX", "GL_LIST_MODE")]
    + [_query("glGetLightfv", light, p) for light in LIGHTS for p in LIGHT_VECTORS + LIGHT_SCALARS]
    + [_query("glGetMaterialfv", face, p) for face in ("GL_FRONT", "GL_BACK")
       for p in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS")]
    + [_query("glGetFloatv", "GL_CURRENT_COLOR")]
)
"""Every query of the state the sequences touch, run after the sequence (outside any list)."""

# GL 2.1 section 6.1.2 vs Mesa, and the values softgl keeps on purpose (docs/CONFORMANCE.md,
# "Where softgl differs from Mesa"): glGetMaterialfv and GL_CURRENT_COLOR after glPopAttrib.
POP_ATTRIB_DEVIATIONS = {("glGetMaterialfv",), ("glGetFloatv", "GL_CURRENT_COLOR")}


# Mesa does not update the current colour, normal or material from a glBegin/glEnd compiled
# with GL_COMPILE_AND_EXECUTE (section 5.4: the commands are executed as they are compiled;
# docs/CONFORMANCE.md).
COMPILE_AND_EXECUTE_DEVIATIONS = {("glGetMaterialfv",), ("glGetFloatv", "GL_CURRENT_COLOR"),
                                  ("glGetFloatv", "GL_CURRENT_NORMAL")}


def compiled_and_executed_primitive(sequence: Sequence[tuple[str, tuple]]) -> bool:
    compiling = False
    for name, args in sequence:
        if name == "glNewList":
            compiling = compiling or args[1] == "GL_COMPILE_AND_EXECUTE"
        elif name == "glEndList":
            compiling = False
        elif compiling and name in ("primitive", "glBegin"):
            return True
    return False


def errors_unread(sequence: Sequence[tuple[str, tuple]]) -> list[bool]:
    """Per call: whether softgl and Mesa are no longer compared from it on. Compiling with
    GL_COMPILE_AND_EXECUTE, Mesa runs the commands issued between glBegin and glEnd as if
    outside a primitive (glGetError answers, glEndList ends the list) and can go on treating
    commands as inside one after its glEnd (docs/CONFORMANCE.md)."""
    out, inside, compiling, drew = [], False, False, False
    for name, args in sequence:
        if name == "glNewList":
            compiling = compiling or args[1] == "GL_COMPILE_AND_EXECUTE"
        elif name == "glEndList":
            if compiling and (inside or drew):
                out.append(True)
                continue
            compiling = drew = False
        elif name == "glBegin":
            inside = inside or args[0] != BAD
        elif name == "glEnd":
            inside = False
        # Once a primitive has been compiled and executed, Mesa's idea of being inside one can
        # stay set after its glEnd (a later glEnable gives INVALID_OPERATION) until glEndList.
        drew = drew or (compiling and name in ("primitive", "glBegin", "arrays"))
        out.append(compiling and (inside or drew))
    return out


def indeterminate_after_arrays(sequence: Sequence[tuple[str, tuple]]) -> set[tuple]:
    """Queries section 2.8 leaves indeterminate: the current normal / colour (and a material
    following the colour) after a draw from normal / colour arrays. (Mesa leaves them as they
    were, but sets them from the arrays while compiling GL_COMPILE_AND_EXECUTE.)"""
    out: set[tuple] = set()
    for name, args in sequence:
        if name == "arrays":
            if args[4]:
                out.add(("glGetFloatv", "GL_CURRENT_NORMAL"))
            if args[5]:
                out |= {("glGetFloatv", "GL_CURRENT_COLOR"), ("glGetMaterialfv",)}
    return out


def mesa_color_size_quirk(sequence: Sequence[tuple[str, tuple]]) -> bool:
    """Whether a glBegin/glEnd switches its colour between 3 and 4 components twice: Mesa 22.3
    then keeps the 4-component alpha for a glColor3 after the last vertex (glColor4f(.., 0),
    glVertex, glColor3f, glColor4f(.., 0), glVertex, glColor3f leaves alpha 0, not 1;
    docs/CONFORMANCE.md)."""
    for name, args in sequence:
        if name == "primitive":
            sizes = [c[-2] for c, _ in args[1] if c.startswith("glColor")]
            if sum(1 for a, b in zip(sizes, sizes[1:]) if a != b) >= 2:
                return True
    return False


def finish_steps() -> list:
    """End any primitive and list the sequence left open, then query the state."""
    return [step("glEnd", ()), step("glEndList", ())] + [step(name, args) for name, args in STATE_QUERIES]


def _raised(value: Any) -> bool:
    return isinstance(value, tuple) and len(value) == 2 and value[0] == "raised"


def values_equal(a: Any, b: Any) -> bool:
    """Equal as GL values: NaN equals NaN; floats to the spec's accuracy (Mesa keeps GLfloat,
    softgl float64); a refused call (("raised", exception type)) only equals itself."""
    if _raised(a) or _raised(b):
        return a == b
    if a is None or b is None or isinstance(a, (bool, int)) or isinstance(b, (bool, int)):
        if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
            a, b = np.atleast_1d(np.asarray(a, np.float64)), np.atleast_1d(np.asarray(b, np.float64))
        else:
            return a == b
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if a.shape != b.shape:
        return False
    with np.errstate(invalid="ignore"):
        same = (a == b) | (np.isnan(a) & np.isnan(b))
        # 2.1.1: results "accurate to about 1 part in 10^5", relative to the values' magnitude
        # (Mesa's GLfloat sine of 359 degrees is off by 3e-5 of itself, 5e-7 of the matrix).
        finite = np.concatenate([a[np.isfinite(a)], b[np.isfinite(b)]])
        scale = max(1.0, float(np.abs(finite).max())) if finite.size else 1.0
        close = np.isclose(a, b, rtol=1e-5, atol=1e-5 * scale)
    return bool((same | close).all())


def known_deviation(name: str, args: tuple, softgl_error: int, mesa_error: int) -> bool:
    """Mesa's errors where it does not follow GL 2.1 (docs/CONFORMANCE.md); softgl follows the spec."""
    # 5.4: CallList of a name that is not a list does nothing; Mesa says INVALID_VALUE for 0.
    return name == "glCallList" and args == (0,) and (softgl_error, mesa_error) == (0, 0x501)


def _numbers(value: Any):
    if isinstance(value, (list, tuple)):
        for v in value:
            yield from _numbers(v)
    elif isinstance(value, float):
        yield value


def has_nasty_input(sequence: Sequence[tuple[str, tuple]]) -> bool:
    """Whether a call got NaN, an infinity or a value near or beyond GLfloat's range."""
    # Denormals are predictable input (2.1.1), but dividing by one overflows GLfloat in Mesa
    # where softgl's doubles do not (glOrtho with far - near = 1e-45).
    return any(not math.isfinite(x) or abs(x) >= 1e30 or 0.0 < abs(x) < 1.2e-38
               for _, args in sequence for x in _numbers(list(args)))


PRODUCTS = {("glGetFloatv", "GL_MODELVIEW_MATRIX"), ("glGetFloatv", "GL_PROJECTION_MATRIX")}
"""Queries of values computed as matrix products, where Mesa's GLfloat intermediates overflow
for inputs near GLfloat's range (a rotation axis of 3e38 squares to inf) and softgl's doubles
do not."""


def through_products(query: tuple) -> bool:
    return query[:2] in PRODUCTS or (query[:1] == ("glGetLightfv",) and query[2:3] in (("GL_POSITION",),
                                                                                      ("GL_SPOT_DIRECTION",)))


def unspecified(a: Any, b: Any) -> bool:
    """GL 2.1 section 2.1.1: NaN or infinite input gives unspecified results (Mesa overflows
    GLfloat where softgl computes in double): a value either side holds as non-finite."""
    try:
        return not (np.isfinite(np.asarray(a, np.float64)).all() and np.isfinite(np.asarray(b, np.float64)).all())
    except (TypeError, ValueError):
        return False


def describe(sequence: Sequence[tuple[str, tuple]]) -> str:
    return "\n".join(f"  {name}{tuple(args)!r}" for name, args in sequence)


class MesaWorker:
    """Mesa in a child process, so that a sequence Mesa itself crashes on (it segfaults on a few,
    see mesa_survives) ends that sequence, not the test run. The sequences are plain data, so
    they cross the pipe as they are; :meth:`run` returns mesa_run's results, or None when the
    child died (it is restarted for the next sequence)."""

    def __init__(self) -> None:
        self._process: Any = None
        self._conn: Any = None
        self.crashes: list[list] = []

    def _start(self) -> None:
        import multiprocessing

        context = multiprocessing.get_context("spawn")
        self._conn, child = context.Pipe()
        self._process = context.Process(target=_mesa_worker_main, args=(child,), daemon=True)
        self._process.start()
        child.close()

    def run(self, sequence: list) -> Any:
        if self._process is None or not self._process.is_alive():
            self._start()
        try:
            self._conn.send(sequence)
            return self._conn.recv()
        except (EOFError, OSError, BrokenPipeError):
            self._process.join(5)
            self._process = None
            self.crashes.append(sequence)
            return None

    def close(self) -> None:
        if self._process is not None:
            self._conn.close()
            self._process.join(5)
            if self._process.is_alive():
                self._process.kill()
            self._process = None


def _mesa_worker_main(conn: Any) -> None:
    from .mesa import mesa_run

    while True:
        try:
            sequence = conn.recv()
        except EOFError:
            return
        steps = [step(name, args) for name, args in sequence] + finish_steps()
        conn.send(mesa_run(steps))
