"""Ask PyOpenGL 3.1.10 itself, on Mesa, what its GL functions accept and how they report errors.

Executed in a subprocess (``python -m compat._pyopengl_probe`` with ``tests/`` on sys.path)
because PyOpenGL is configured as users have it (error checking ON, the default), while the test
process runs it with ``ERROR_CHECKING = False`` (tests/conftest.py) and that choice is fixed at
the first import of OpenGL.GL. Prints one JSON object:

- ``calls``: per softgl-implemented GL function, the argument tuple used (``base``) and, for
  ``len(base) + k`` positional arguments (k = -1, 0, 1, 2, 3; the extra ones are None),
  whether PyOpenGL ran the call ("ok": it returned or raised GLError, i.e. reached GL) or
  rejected the arguments (the exception's class name);
- ``sizes``: for a function taking fixed-size vectors, whether it runs with each vector one
  element short or one element long;
- ``names``: PyOpenGL's argument names for each function that exposes them (``pyConverterNames``
  or ``argNames`` of its wrapper, or its Python signature);
- ``error``: the GLError PyOpenGL raises for glMaterialf(GL_FRONT, GL_SHININESS, 200).
"""
from __future__ import annotations

import ctypes
import inspect
import json
import os
import sys

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
if not hasattr(ctypes, "voidp"):
    ctypes.voidp = ctypes.c_void_p  # type: ignore[attr-defined]

import numpy as np  # noqa: E402
import OpenGL  # noqa: E402

OpenGL.ERROR_CHECKING = True
import OpenGL.GL as GL  # noqa: E402
import OpenGL.error  # noqa: E402
from OpenGL import lazywrapper, wrapper  # noqa: E402

OFFSETS = (-1, 0, 1, 2, 3)

# Arguments for the functions PyOpenGL writes in Python (no ctypes types to derive them from).
MANUAL = {
    "glBegin": ("GL_POINTS",), "glEnd": (), "glCallLists": ([1, 2],),
    "glColor": (0.5, 0.25, 0.75), "glVertex": (1.0, 2.0, 3.0), "glRasterPos": (1.0, 2.0, 3.0),
    "glMaterial": ("GL_FRONT", "GL_SHININESS", 10.0), "glFeedbackBuffer": (16, "GL_3D"),
    "glRenderMode": ("GL_RENDER",), "glSelectBuffer": (16,),
    "glReadPixels": (0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE"),
    # glGet* size their result by pname, the pointer setters look their array type up.
    "glGetBooleanv": ("GL_CURRENT_COLOR",), "glGetDoublev": ("GL_CURRENT_COLOR",),
    "glGetFloatv": ("GL_CURRENT_COLOR",), "glGetIntegerv": ("GL_CURRENT_COLOR",),
    "glGetBoolean": ("GL_CURRENT_COLOR",), "glGetDouble": ("GL_CURRENT_COLOR",),
    "glGetFloat": ("GL_CURRENT_COLOR",), "glGetInteger": ("GL_CURRENT_COLOR",),
    "glGetLightfv": ("GL_LIGHT0", "GL_AMBIENT"), "glGetLightiv": ("GL_LIGHT0", "GL_AMBIENT"),
    "glGetMaterialfv": ("GL_FRONT", "GL_AMBIENT"), "glGetMaterialiv": ("GL_FRONT", "GL_AMBIENT"),
    "glVertexPointer": (3, "GL_FLOAT", 0, [0.0] * 12),
    "glColorPointer": (3, "GL_FLOAT", 0, [0.0] * 12),
    "glTexCoordPointer": (2, "GL_FLOAT", 0, [0.0] * 12),
    "glNormalPointer": ("GL_FLOAT", 0, [0.0] * 12),
    "glDrawElements": ("GL_POINTS", 0, "GL_UNSIGNED_INT", [0]),
}

MANUAL.update({f"glReadPixels{t}": (0, 0, 1, 1, "GL_RGBA") for t in ("b", "d", "f", "i", "s", "ub", "ui", "us")})
MANUAL.update({f"glInitGl{v}VERSION": () for v in ("10", "11", "12", "13", "14", "15", "20", "21", "30", "31",
                                                   "32", "33", "40", "41", "42", "43", "44", "45", "46")})

_INTS = (ctypes.c_int, ctypes.c_uint, ctypes.c_short, ctypes.c_ushort, ctypes.c_byte,
         ctypes.c_ubyte, ctypes.c_long, ctypes.c_ulong, ctypes.c_int64, ctypes.c_uint64)


def _value(ctype):
    """A harmless scalar argument of C type `ctype`: 0.5 for floats, else 0."""
    if isinstance(ctype, type) and issubclass(ctype, (ctypes.c_float, ctypes.c_double)):
        return 0.5
    return 0


def _array_value(ctype):
    """A zero array big enough for any pointer argument, of the pointer's element type."""
    try:
        return np.zeros(256, dtype=ctype.dtype)
    except Exception:
        return np.zeros(256, dtype=np.float64)


def base_args(name: str, fn):
    """(arguments, argument names) of a valid call of PyOpenGL's `fn`, or (None, names)."""
    if name in MANUAL:
        args = tuple(getattr(GL, a) if isinstance(a, str) else a for a in MANUAL[name])
        if isinstance(fn, wrapper.Wrapper):
            return args, list(getattr(fn, "pyConverterNames", None) or fn.wrappedOperation.argNames)
        if getattr(fn, "argtypes", None) is not None:
            return args, list(getattr(fn, "argNames", ()))
        return args, _signature_names(fn)
    if isinstance(fn, wrapper.Wrapper):
        op = fn.wrappedOperation
        names = list(getattr(fn, "pyConverterNames", None) or op.argNames)
        required = [n for n, conv in zip(names, getattr(fn, "pyConverters", [None] * len(names)))
                    if not getattr(conv, "optional", False)]
        args = []
        for n in required:
            ctype = op.argtypes[list(op.argNames).index(n)]
            args.append(_array_value(ctype) if _is_array(ctype) else _value(ctype))
        return tuple(args), names
    argtypes = getattr(fn, "argtypes", None)
    if argtypes is not None:
        return tuple(_array_value(t) if _is_array(t) else _value(t) for t in argtypes), list(
            getattr(fn, "argNames", ()))
    return None, _signature_names(fn)


def _is_array(ctype) -> bool:
    return not (isinstance(ctype, type) and issubclass(ctype, _INTS + (ctypes.c_float, ctypes.c_double)))


def _signature_names(fn):
    target = fn
    if isinstance(fn, lazywrapper._LazyWrapper):
        target = fn.wrapperFunction
    try:
        params = list(inspect.signature(target).parameters.values())
    except (TypeError, ValueError):
        return None
    if isinstance(fn, lazywrapper._LazyWrapper):
        params = params[1:]   # baseFunction
    return [p.name for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]


def _sized(args, size: int):
    """`args` with every array argument cut to `size` elements (for fixed-size vectors)."""
    return tuple(a[:size] if isinstance(a, np.ndarray) else a for a in args)


def _resized(args, delta: int):
    """`args` with every array argument one element shorter (delta -1) or longer (+1)."""
    return tuple(np.resize(a, a.size + delta) if isinstance(a, np.ndarray) else a for a in args)


def _working(fn, args):
    """`args`, or the first cut of its arrays to 16, 4, 3, 2 or 1 elements that PyOpenGL takes."""
    if outcome(fn, args) == "ok" or not any(isinstance(a, np.ndarray) for a in args):
        return args
    for size in (16, 4, 3, 2, 1):
        if outcome(fn, _sized(args, size)) == "ok":
            return _sized(args, size)
    return args


def _clean() -> None:
    # Leave no glBegin open: PyOpenGL's error checker is global and stops checking in one.
    try:
        GL.glEnd()
    except Exception:
        pass


def outcome(fn, args) -> str:
    try:
        fn(*args)
    except OpenGL.error.GLError:
        return "ok"
    except Exception as exc:  # PyOpenGL's own argument checks (TypeError, ValueError, ...)
        return type(exc).__name__
    finally:
        _clean()
    return "ok"


def probe_calls(names) -> tuple[dict, dict]:
    from conformance.mesa import _context

    calls, argnames = {}, {}
    for name in names:
        fn = getattr(GL, name, None)
        if fn is None:
            continue
        with _context(16, 16):
            args, arg_names = base_args(name, fn)
            if args is not None:
                args = _working(fn, args)
        argnames[name] = arg_names
        if args is None:
            continue
        results = {}
        for k in OFFSETS:
            n = len(args) + k
            if n < 0:
                continue
            trial = (args + (None,) * max(k, 0))[:n]
            with _context(16, 16):
                results[str(k)] = outcome(fn, trial)
        sizes = {}
        arrays = [a.size for a in args if isinstance(a, np.ndarray)]
        if arrays and max(arrays) < 256:    # a fixed-size vector: one element fewer, one more
            for label, delta in (("short", -1), ("long", 1)):
                with _context(16, 16):
                    sizes[label] = outcome(fn, _resized(args, delta))
        calls[name] = {"base": [_jsonable(a) for a in args], "results": results, "sizes": sizes}
    return calls, argnames


def _jsonable(a):
    if isinstance(a, np.ndarray):
        return {"zeros": int(a.size), "dtype": str(a.dtype)}
    if isinstance(a, (list, tuple)):
        return list(a)
    return float(a) if isinstance(a, float) else int(a)


def probe_error() -> dict:
    from conformance.mesa import _context

    with _context(16, 16):
        try:
            GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 200.0)
        except OpenGL.error.GLError as exc:
            str(exc)   # PyOpenGL fills in the description (gluErrorString) when it formats it
            return {"err": int(exc.err), "description": exc.description.decode(),
                "baseOperation": exc.baseOperation.__name__,
                "cArguments": [float(a) if isinstance(a, float) else int(a) for a in exc.cArguments]}
    return {}


def main() -> None:
    names = json.load(sys.stdin)
    calls, argnames = probe_calls(names)
    json.dump({"calls": calls, "names": argnames, "error": probe_error()}, sys.stdout)


if __name__ == "__main__":
    main()
