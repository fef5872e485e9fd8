"""``softgl run --lenient``: what a skipped call returns.

A call softgl does not implement is skipped under --lenient; one that returns a value in
PyOpenGL returns a value of PyOpenGL 3.1.10's return type for it (measured on PyOpenGL +
Mesa, see tests/runner/test_lenient.py), so the program gets further:

* ``glGenTextures(1)`` / ``glGenBuffers(1)`` a ``numpy.uint32`` id, ``(n)`` an array of n
  new ids; the other ``glGen*(n)`` an array of n ids; ``glCreateShader`` /
  ``glCreateProgram`` a new int id;
* ``glIs*`` 0 (an int, as PyOpenGL returns GLboolean); ``glGetString*`` ``b""``;
  ``glGet*InfoLog`` / ``glGetShaderSource`` ``""``; ``glGetTexImage`` ``b""``;
* ``glGet*{i,f,d,...}v``: a numpy scalar of the suffix's type, or an array of 4 for the
  four-valued parameters (colours, planes); ``glGetShaderiv`` / ``glGetProgramiv`` 1 for the
  compile / link / validate status (so the program proceeds), 0 otherwise;
* ``glGetUniformLocation`` & co a new location; ``glCheckFramebufferStatus``
  GL_FRAMEBUFFER_COMPLETE; ``glClientWaitSync`` GL_ALREADY_SIGNALED; ``glUnmapBuffer`` 1; ``glFenceSync`` an
  opaque object; other functions returning an enum or count 0;
* GLU: ``gluNewTess`` / ``gluNewQuadric`` / ``gluNewNurbsRenderer`` an opaque object,
  ``gluErrorString`` / ``gluGetString`` ``b""``, ``gluProject`` & co a tuple of zeros,
  the mipmap builders and ``gluScaleImage`` 0, ``gluCheckExtension`` 0;
* GLUT: the queries 0 (``glutGetColor`` 0.0, ``glutGetModeValues`` ``[]``).

Functions that return nothing in PyOpenGL return None; so do pointer-returning ones
(``glMapBuffer``, ``glutGetProcAddress``: PyOpenGL's None for a null pointer).
"""
from __future__ import annotations

import itertools
import re
from typing import Any, Callable

import numpy as np

GL_FRAMEBUFFER_COMPLETE = 0x8CD5
GL_ALREADY_SIGNALED = 0x911A
_STATUS_PNAMES = {0x8B81, 0x8B82, 0x8B83}  # GL_COMPILE_STATUS, GL_LINK_STATUS, GL_VALIDATE_STATUS
_FOUR_VALUED = {0x1004, 0x2201, 0x2501, 0x2502}  # BORDER_COLOR, TEXTURE_ENV_COLOR, OBJECT_PLANE, EYE_PLANE

_SUFFIX_TYPES = (  # glGet...<suffix>: the element type PyOpenGL returns
    ("ui64v", np.uint64), ("i64v", np.int64), ("i64_v", np.int64), ("Iuiv", np.uint32), ("uiv", np.uint32),
    ("usv", np.uint16), ("Iiv", np.int32), ("iv", np.int32), ("i_v", np.int32), ("fv", np.float32),
    ("f_v", np.float32), ("dv", np.float64), ("d_v", np.float64), ("bv", np.uint8), ("b_v", np.uint8),
)


class Opaque:
    """An opaque handle a skipped call returned (a GLU tessellator, a sync object ...)."""

    def __init__(self, kind: str) -> None:
        self.kind = kind

    def __repr__(self) -> str:
        return f"<softgl --lenient {self.kind} (skipped)>"


class Results:
    """Return values for one run's skipped calls (ids are new on every call, per name)."""

    def __init__(self) -> None:
        self._ids: dict[str, Any] = {}

    def _next(self, name: str, start: int = 1) -> int:
        counter = self._ids.setdefault(name, itertools.count(start))
        return int(next(counter))

    def _gen(self, name: str, n: Any, scalar_for_one: bool) -> Any:
        count = _int(n, 1)
        ids = np.array([self._next(name) for _ in range(max(count, 0))], dtype=np.uint32)
        return ids[0] if scalar_for_one and count == 1 else ids

    def value(self, name: str, args: tuple[Any, ...]) -> Any:
        """What the skipped call ``name(*args)`` returns."""
        for pattern, make in _RULES:
            if pattern.fullmatch(name):
                return make(self, name, args)
        return None


def _int(value: Any, default: int) -> int:
    try:
        return int(value)
    except (TypeError, ValueError):
        return default


def _arg(args: tuple[Any, ...], i: int) -> Any:
    return args[i] if len(args) > i else None


def _get(results: Results, name: str, args: tuple[Any, ...]) -> Any:
    dtype = next((t for suffix, t in _SUFFIX_TYPES if name.endswith(suffix)), np.int32)
    if name in ("glGetShaderiv", "glGetProgramiv", "glGetObjectParameterivARB"):
        return dtype(1 if _int(_arg(args, 1), 0) in _STATUS_PNAMES else 0)
    if name in ("glGetClipPlane", "glGetClipPlanef") or any(_int(a, -1) in _FOUR_VALUED for a in args[:2]):
        return np.zeros(4, dtype=np.float64 if name == "glGetClipPlane" else dtype)
    return dtype(0)


_Rule = Callable[[Results, str, tuple[Any, ...]], Any]
_RULES: list[tuple[re.Pattern[str], _Rule]] = [(re.compile(p), f) for p, f in (
    (r"glGen(Textures|Buffers)(ARB|EXT)?", lambda r, n, a: r._gen(n, _arg(a, 0), True)),
    (r"glGen\w+", lambda r, n, a: r._gen(n, _arg(a, 0), False)),
    (r"glCreateQueries", lambda r, n, a: r._gen(n, _arg(a, 1), False)),  # (target, n)
    (r"glCreate(Buffers|Framebuffers|ProgramPipelines|Renderbuffers|Samplers|Textures|TransformFeedbacks|"
     r"VertexArrays)", lambda r, n, a: r._gen(n, _arg(a, len(a) - 1 if len(a) == 2 else 0), False)),
    (r"glCreate\w+", lambda r, n, a: r._next(n)),
    (r"glIs\w+", lambda r, n, a: 0),
    (r"glGetString\w*", lambda r, n, a: b""),
    (r"glGet\w*(InfoLog|Source)\w*", lambda r, n, a: ""),
    (r"glGet\w*(Location|Index|Indices)\w*", lambda r, n, a: r._next(n, 0)),
    (r"glGet(n)?(Compressed)?Tex(ture)?(Sub)?Image\w*", lambda r, n, a: b""),
    (r"glAreTexturesResident\w*", lambda r, n, a: np.zeros(len(a[0]) if a and hasattr(a[0], "__len__") else 1,
                                                            dtype=np.uint8)),
    (r"glGetActive(Attrib|Uniform)(ARB)?", lambda r, n, a: ("", 1, 0x1406)),  # (name, size, GL_FLOAT)
    (r"glGet\w+", _get),
    (r"glCheck(Named)?FramebufferStatus\w*", lambda r, n, a: GL_FRAMEBUFFER_COMPLETE),
    (r"glClientWaitSync\w*", lambda r, n, a: GL_ALREADY_SIGNALED),
    (r"glFenceSync\w*", lambda r, n, a: Opaque("GLsync")),
    (r"glUnmap\w*", lambda r, n, a: 1),  # GL_TRUE: the buffer's contents are intact
    (r"gl(GetGraphicsResetStatus|RenderMode|ObjectPurgeable\w*|TestFence\w*|ObjectUnpurgeable\w*|"
     r"VideoCapture\w*|PollAsync\w*|FinishAsync\w*|GetInstruments\w*|PollInstruments\w*|"
     r"ImportSync\w*|GenSymbols\w*|BindMaterialParameter\w*|BindLightParameter\w*)",
     lambda r, n, a: 0),
    (r"gluNew(Tess|Quadric|NurbsRenderer)", lambda r, n, a: Opaque(n[len("gluNew"):])),
    (r"glu(ErrorString|GetString)", lambda r, n, a: b""),
    (r"gluUnProject4", lambda r, n, a: (0.0, 0.0, 0.0, 0.0)),
    (r"glu(Un)?Project", lambda r, n, a: (0.0, 0.0, 0.0)),
    (r"glu(Build\w*Mipmap\w*|ScaleImage|CheckExtension)", lambda r, n, a: 0),
    (r"glutGetColor", lambda r, n, a: 0.0),
    (r"glutGetModeValues", lambda r, n, a: []),
    (r"glut(CreateSubWindow|EnterGameMode|GameModeGet|VideoResizeGet|LayerGet|DeviceGet|Get\w*)",
     lambda r, n, a: 0),
)]
