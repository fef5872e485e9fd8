"""The ``OpenGL`` package as softgl, for the duration of a ``softgl run``.

:func:`build_modules` makes stand-ins for the PyOpenGL modules programs import --
``OpenGL`` (with its flags: ``OpenGL.ERROR_CHECKING = False`` sets
``softgl.ERROR_CHECKING``), ``OpenGL.GL``, ``OpenGL.GLU``, ``OpenGL.GLUT``,
``OpenGL.error``, ``OpenGL.constants``, ``OpenGL.arrays``, ``OpenGL._bytes``,
``OpenGL.version`` -- and :func:`installed` puts them in ``sys.modules`` behind a
meta-path finder that answers the other ``OpenGL.*`` imports through
:mod:`softgl.runner.submodules` (a view of a stand-in where softgl has the names, an
ImportError of one line naming the module otherwise; the real PyOpenGL is never
half-imported).
Whatever ``OpenGL*`` modules were loaded before are put back afterwards.

The GL/GLUT stand-ins are copies of softgl.GL / softgl.GLUT's namespaces with a
few entries wrapped through :class:`Hooks` (frame presentation, the clock, the
main loop, lenient skipping of unimplemented calls).
"""
from __future__ import annotations

import contextlib
import ctypes
import importlib.abc
import importlib.machinery
import sys
import types
from typing import Any, Callable, Iterator, Optional, Protocol

import numpy as np

import softgl

from ..compat.pyopengl_names import ArrayDatatype
from .lenient import Results

PROVIDED = ("OpenGL", "OpenGL.GL", "OpenGL.GLU", "OpenGL.GLUT", "OpenGL.error", "OpenGL.constants",
            "OpenGL.arrays", "OpenGL._bytes", "OpenGL.version")
"""The module names a run provides."""

PYOPENGL_VERSION = "3.1.10"
"""The PyOpenGL release whose API softgl mirrors."""

# PyOpenGL's OpenGL/__init__.py flags and their defaults (only ERROR_CHECKING changes softgl).
FLAGS: dict[str, bool] = {
    "ERROR_CHECKING": True, "ERROR_LOGGING": False, "ERROR_ON_COPY": False, "ARRAY_SIZE_CHECKING": True,
    "STORE_POINTERS": True, "WARN_ON_FORMAT_UNAVAILABLE": False, "FORWARD_COMPATIBLE_ONLY": False,
    "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": True, "CONTEXT_CHECKING": False, "FULL_LOGGING": False,
    "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True, "MODULE_ANNOTATIONS": False,
    "TYPE_ANNOTATIONS": False,
}

# OpenGL.GLU names a program may star-import that softgl.GLU may lack: they raise NullFunctionError.
GLU_NAMES = (
    "gluBeginCurve", "gluBeginPolygon", "gluBeginSurface", "gluBeginTrim", "gluBuild1DMipmaps",
    "gluBuild2DMipmaps", "gluBuild3DMipmaps", "gluCheckExtension", "gluCylinder", "gluDeleteNurbsRenderer",
    "gluDeleteQuadric", "gluDeleteTess", "gluDisk", "gluEndCurve", "gluEndPolygon", "gluEndSurface",
    "gluEndTrim", "gluGetString", "gluNewNurbsRenderer", "gluNewQuadric", "gluNewTess", "gluNextContour",
    "gluNurbsCallback", "gluNurbsCurve", "gluNurbsProperty", "gluNurbsSurface", "gluPartialDisk",
    "gluPickMatrix", "gluProject", "gluPwlCurve", "gluQuadricCallback", "gluQuadricDrawStyle",
    "gluQuadricNormals", "gluQuadricOrientation", "gluQuadricTexture", "gluScaleImage", "gluSphere",
    "gluTessBeginContour", "gluTessBeginPolygon", "gluTessCallback", "gluTessEndContour", "gluTessEndPolygon",
    "gluTessNormal", "gluTessProperty", "gluTessVertex", "gluUnProject", "gluUnProject4",
)


class Hooks(Protocol):
    """What the stand-ins call back into (implemented by the runner's session)."""

    lenient: bool

    def elapsed_ms(self) -> int:
        """glutGet(GLUT_ELAPSED_TIME)."""

    def main_loop(self, real: Callable[[], None]) -> None:
        """Run glutMainLoop (``real``) with the run's events."""

    def main_loop_event(self, real: Callable[[], None]) -> None:
        """Run one glutMainLoopEvent (``real``)."""

    def skipped(self, name: str) -> None:
        """--lenient: an unimplemented call ``name`` was skipped."""


def unimplemented_name(exc: BaseException) -> Optional[str]:
    """The call named by softgl's "not implemented" exceptions (softgl.GL's
    NullFunctionError, softgl.GLUT's NotImplementedError), else None."""
    from softgl.compat.errors import NullFunctionError

    if not isinstance(exc, (NullFunctionError, NotImplementedError)):
        return None
    text = str(exc)
    prefix = "softgl: "
    if text.startswith(prefix) and " is not implemented" in text:
        name = text[len(prefix):].split(" ", 1)[0]
        if name.isidentifier():
            return name
    return None


def _null_function(name: str) -> Callable[..., Any]:
    from softgl.compat.errors import NullFunctionError

    def command(*args: Any, **kwargs: Any) -> Any:
        raise NullFunctionError(f"softgl: {name} is not implemented")

    command.__name__ = command.__qualname__ = name
    command.softgl_unimplemented = True  # type: ignore[attr-defined]
    return command


def _skipping(name: str, hooks: Hooks, results: Results) -> Callable[..., Any]:
    def skip(*args: Any, **kwargs: Any) -> Any:
        hooks.skipped(name)
        return results.value(name, args)

    skip.__name__ = skip.__qualname__ = name
    return skip


class NullFunction:
    """A GL/GLU command softgl does not implement, as PyOpenGL's ``_NullFunctionPointer``:
    false in a boolean test (programs probe ``if glGenBuffers:``), and calling it raises
    NullFunctionError naming it -- or, with --lenient, does nothing (one warning per name)
    and returns a value of PyOpenGL's return type (:mod:`softgl.runner.lenient`)."""

    def __init__(self, name: str, command: Callable[..., Any], hooks: Hooks, results: Results) -> None:
        self.__name__ = self.__qualname__ = name
        self.__doc__ = getattr(command, "__doc__", None)
        self._command = command
        self._hooks = hooks
        self._results = results

    def __bool__(self) -> bool:
        return False

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        if self._hooks.lenient:
            self._hooks.skipped(self.__name__)
            return self._results.value(self.__name__, args)
        return self._command(*args, **kwargs)

    def __repr__(self) -> str:
        return f"<softgl NullFunction {self.__name__}>"


def _skip_if_unimplemented(fn: Callable[..., Any], name: str, hooks: Hooks, results: Results) -> Callable[..., Any]:
    """--lenient for functions that find out at call time (GLUT shapes softgl lacks)."""

    def call(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except NotImplementedError as exc:
            if unimplemented_name(exc) != name:
                raise
            hooks.skipped(name)
            return results.value(name, args)

    call.__name__ = call.__qualname__ = name
    call.__doc__ = fn.__doc__
    return call


def _namespace(module: types.ModuleType) -> dict[str, Any]:
    return {k: v for k, v in vars(module).items() if not (k.startswith("__") and k.endswith("__"))}


def _module(name: str, namespace: dict[str, Any], doc: str, package: bool = False,
            cls: type = types.ModuleType) -> types.ModuleType:
    mod = cls(name, doc)
    mod.__dict__.update(namespace)
    mod.__spec__ = importlib.machinery.ModuleSpec(name, None, is_package=package)
    if package:
        mod.__path__ = []  # a package, so submodule imports reach the finder (and fail clearly)
    mod.__all__ = sorted(n for n in namespace if not n.startswith("_"))  # type: ignore[attr-defined]
    return mod


class _OpenGLPackage(types.ModuleType):
    """The ``OpenGL`` stand-in: setting ERROR_CHECKING sets softgl.ERROR_CHECKING."""

    def __setattr__(self, name: str, value: Any) -> None:
        super().__setattr__(name, value)
        if name == "ERROR_CHECKING":
            softgl.ERROR_CHECKING = bool(value)


# --------------------------------------------------------------------------- OpenGL.arrays


_ARRAY_TYPES = {
    "GLfloatArray": np.float32, "GLclampfArray": np.float32, "GLdoubleArray": np.float64,
    "GLclampdArray": np.float64, "GLbyteArray": np.int8, "GLcharArray": np.int8, "GLubyteArray": np.uint8,
    "GLbooleanArray": np.uint8, "GLshortArray": np.int16, "GLushortArray": np.uint16, "GLintArray": np.int32,
    "GLsizeiArray": np.int32, "GLuintArray": np.uint32, "GLenumArray": np.uint32, "GLint64Array": np.int64,
    "GLuint64Array": np.uint64,
}


def _arrays_namespace() -> dict[str, Any]:
    ns: dict[str, Any] = {"ArrayDatatype": ArrayDatatype, "ADT": ArrayDatatype}
    for name, dt in _ARRAY_TYPES.items():
        ns[name] = type(name, (ArrayDatatype,), {"dtype": np.dtype(dt), "__doc__": f"{name} over numpy {np.dtype(dt)}"})
    return ns


# --------------------------------------------------------------------------- the other helper modules


def _as_8_bit(value: Any, encoding: str = "utf-8") -> bytes:
    if isinstance(value, bytes):
        return value
    if isinstance(value, str):
        return value.encode(encoding)
    return str(value).encode(encoding)


def _as_str(value: Any, encoding: str = "utf-8") -> str:
    return value.decode(encoding) if isinstance(value, bytes) else str(value)


def _bytes_namespace() -> dict[str, Any]:
    return {"bytes": bytes, "unicode": str, "long": int, "integer_types": (int,), "maxsize": sys.maxsize,
            "STR_IS_BYTES": False, "STR_IS_UNICODE": True, "as_8_bit": _as_8_bit, "as_str": _as_str,
            "as_unicode": _as_str}


def _error_namespace() -> dict[str, Any]:
    from softgl.compat import errors
    from softgl.glut.state import GLUTError

    class CopyError(errors.Error):
        """PyOpenGL's ERROR_ON_COPY error (softgl never copies behind the program's back)."""

    class GLUError(errors.Error):
        """A GLU error."""

    return {"Error": errors.Error, "GLError": errors.GLError, "GLerror": errors.GLError,
            "NullFunctionError": errors.NullFunctionError, "NoContext": errors.NoContextError,
            "CopyError": CopyError, "GLUError": GLUError, "GLUerror": GLUError, "GLUTError": GLUTError,
            "GLUTerror": GLUTError, "ArgumentError": ctypes.ArgumentError}


def _constants_namespace(gl: dict[str, Any]) -> dict[str, Any]:
    ns = {k: v for k, v in gl.items()
          if k.startswith("GL") and isinstance(v, type) and issubclass(v, (ctypes._SimpleCData, ctypes.Array))}
    ns["GLvoid"] = None
    for k in ("GL_FALSE", "GL_TRUE", "GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT", "GL_INT",
              "GL_UNSIGNED_INT", "GL_FLOAT", "GL_DOUBLE"):
        if k in gl:
            ns[k] = gl[k]
    ns.update({"GLvoidp": ctypes.c_void_p, "GLsizeiptr": ctypes.c_ssize_t, "GLintptr": ctypes.c_ssize_t,
               "GLint64": ctypes.c_int64, "GLuint64": ctypes.c_uint64, "GLhandle": ctypes.c_uint,
               "ctypes": ctypes, "sizeof": ctypes.sizeof, "bytes": bytes, "unicode": str, "long": int,
               "as_8_bit": _as_8_bit})
    if "Constant" in gl:
        ns["Constant"] = gl["Constant"]
    return ns


# --------------------------------------------------------------------------- building and installing


def build_modules(hooks: Hooks) -> dict[str, types.ModuleType]:
    """Fresh stand-in modules for :data:`PROVIDED`, wired to ``hooks``."""
    from softgl import GL, GLU, GLUT
    from softgl.glut import loop as glut_loop
    from softgl.glut import shapes as glut_shapes
    from softgl.glut import stubs as glut_stubs

    results = Results()  # what --lenient's skipped calls return
    gl = _namespace(GL)
    glu = _namespace(GLU)
    for name in GLU_NAMES:
        glu.setdefault(name, _null_function(name))
    glut = _namespace(GLUT)
    real_get = GLUT.glutGet
    real_loop, real_loop_event = GLUT.glutMainLoop, GLUT.glutMainLoopEvent
    real_check_loop = glut_loop.glutCheckLoop
    elapsed = GLUT.GLUT_ELAPSED_TIME

    def glutGet(query: int) -> int:
        if int(query) == elapsed:
            return hooks.elapsed_ms()
        return real_get(query)

    def glutMainLoop() -> None:
        hooks.main_loop(real_loop)

    def glutMainLoopEvent() -> None:
        hooks.main_loop_event(real_loop_event)

    def glutCheckLoop() -> None:
        hooks.main_loop_event(real_check_loop)

    glut.update(glutGet=glutGet, glutMainLoop=glutMainLoop,
                glutMainLoopEvent=glutMainLoopEvent, glutCheckLoop=glutCheckLoop)
    for fn in (glutGet, glutMainLoop, glutMainLoopEvent, glutCheckLoop):
        fn.__doc__ = getattr(GLUT, fn.__name__).__doc__
    for ns in (gl, glu):
        for name, value in list(ns.items()):
            if getattr(value, "softgl_unimplemented", False):
                ns[name] = NullFunction(name, value, hooks, results)
    if hooks.lenient:
        for name in glut_stubs._NOT_IMPLEMENTED:
            glut[name] = _skipping(name, hooks, results)
        for name in glut_shapes.__dict__:
            if name.startswith("glut") and name in glut:
                glut[name] = _skip_if_unimplemented(glut[name], name, hooks, results)

    package = _module("OpenGL", dict(FLAGS, ERROR_CHECKING=bool(softgl.ERROR_CHECKING),
                                     __version__=PYOPENGL_VERSION), "softgl standing in for PyOpenGL",
                      package=True, cls=_OpenGLPackage)
    mods = {
        "OpenGL": package,
        "OpenGL.GL": _module("OpenGL.GL", gl, GL.__doc__ or "", package=True),
        "OpenGL.GLU": _module("OpenGL.GLU", glu, GLU.__doc__ or "", package=True),
        "OpenGL.GLUT": _module("OpenGL.GLUT", glut, GLUT.__doc__ or "", package=True),
        "OpenGL.error": _module("OpenGL.error", _error_namespace(), "PyOpenGL's exception classes (softgl's)"),
        "OpenGL.constants": _module("OpenGL.constants", _constants_namespace(gl), "ctypes GL types and basic enums"),
        "OpenGL.arrays": _module("OpenGL.arrays", _arrays_namespace(), "array-type helpers on numpy", package=True),
        "OpenGL._bytes": _module("OpenGL._bytes", _bytes_namespace(), "bytes/str helpers"),
        "OpenGL.version": _module("OpenGL.version", {"__version__": PYOPENGL_VERSION}, "version"),
    }
    # star imports export what softgl.GL / softgl.GLUT export
    mods["OpenGL.GL"].__all__ = list(GL.__all__)  # type: ignore[attr-defined]
    mods["OpenGL.GLUT"].__all__ = list(GLUT.__all__)  # type: ignore[attr-defined]
    mods["OpenGL.GLU"].__all__ = sorted(n for n in glu if n.startswith(("glu", "GLU")))  # type: ignore[attr-defined]
    for full, mod in mods.items():
        if full != "OpenGL":
            types.ModuleType.__setattr__(package, full.split(".", 1)[1], mod)
    return mods


class _Finder(importlib.abc.MetaPathFinder):
    """Answers the ``OpenGL.*`` imports the stand-ins are not (:func:`softgl.runner.submodules.resolve`):
    a module where softgl has the names, :class:`~softgl.runner.submodules.UnimplementedModule` otherwise."""

    def __init__(self, modules: dict[str, types.ModuleType]) -> None:
        self.modules = modules

    def find_spec(self, fullname: str, path: Any, target: Any = None) -> Optional[importlib.machinery.ModuleSpec]:
        if not _is_opengl(fullname):
            return None
        from .submodules import Loader, resolve

        module = resolve(fullname, self.modules)
        return importlib.machinery.ModuleSpec(fullname, Loader(lambda: module), is_package=hasattr(module, "__path__"))


def _is_opengl(name: str) -> bool:
    return name == "OpenGL" or name.startswith("OpenGL.")


@contextlib.contextmanager
def installed(modules: dict[str, types.ModuleType]) -> Iterator[dict[str, types.ModuleType]]:
    """``modules`` are ``sys.modules``' OpenGL* entries (and no other OpenGL* import works)
    inside the block; sys.modules, sys.meta_path and softgl.ERROR_CHECKING are restored after."""
    saved = {k: v for k, v in sys.modules.items() if _is_opengl(k)}
    saved_checking = softgl.ERROR_CHECKING
    finder = _Finder(modules)
    for k in saved:
        del sys.modules[k]
    sys.modules.update(modules)
    sys.meta_path.insert(0, finder)
    try:
        yield modules
    finally:
        with contextlib.suppress(ValueError):
            sys.meta_path.remove(finder)
        for k in [k for k in sys.modules if _is_opengl(k)]:
            del sys.modules[k]
        sys.modules.update(saved)
        softgl.ERROR_CHECKING = saved_checking
