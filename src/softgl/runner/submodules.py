"""The other ``OpenGL.*`` modules PyOpenGL programs import, during a ``softgl run``.

:func:`resolve` answers an ``OpenGL.X`` import that is not one of the stand-ins of
:mod:`softgl.runner.shim`:

* modules whose names softgl has become views of a stand-in's namespace:
  ``OpenGL.GLUT.freeglut`` (and ``special``, ``fonts``, ``osx``) -> ``OpenGL.GLUT``;
  ``OpenGL.GLU.quadrics`` & co -> ``OpenGL.GLU``; ``OpenGL.GL.VERSION.GL_1_0`` ..
  ``GL_2_1``, ``OpenGL.GL.exceptional`` & co and ``OpenGL.raw.GL`` (``.VERSION.GL_1_x``)
  -> ``OpenGL.GL``; ``OpenGL.raw.GL._types`` -> ``OpenGL.constants``;
* extension modules (``OpenGL.GL.ARB.vertex_buffer_object``, ``OpenGL.GL.EXT.*`` ...):
  softgl implements no extension, so ``glInitVertexBufferObjectARB()`` -- PyOpenGL's
  availability test -- returns False, and the extension's names resolve to their core
  equivalents (``GL_ARRAY_BUFFER_ARB`` -> ``GL_ARRAY_BUFFER``, ``glGenBuffersARB`` ->
  ``glGenBuffers``, a null function where softgl lacks it);
* ``OpenGL.extensions``: ``hasGLExtension`` is False, ``alternate`` picks the first function
  softgl implements;
* everything else raises :class:`UnimplementedModule`, an ImportError whose message is
  one line naming the module and what it is for (``from OpenGL.GL import shaders`` gets
  that line, not Python's "cannot import name ... (unknown location)").
"""
from __future__ import annotations

import re
import types
from typing import Any, Callable, Optional

MODULE_ALIASES: dict[str, str] = {
    "OpenGL.GLUT.freeglut": "OpenGL.GLUT", "OpenGL.GLUT.special": "OpenGL.GLUT", "OpenGL.GLUT.fonts": "OpenGL.GLUT",
    "OpenGL.GLUT.osx": "OpenGL.GLUT",
    "OpenGL.GLU.quadrics": "OpenGL.GLU", "OpenGL.GLU.projection": "OpenGL.GLU", "OpenGL.GLU.tess": "OpenGL.GLU",
    "OpenGL.GLU.glunurbs": "OpenGL.GLU", "OpenGL.GLU.glustruct": "OpenGL.GLU",
    "OpenGL.GL.exceptional": "OpenGL.GL", "OpenGL.GL.images": "OpenGL.GL", "OpenGL.GL.pointers": "OpenGL.GL",
    "OpenGL.GL.glget": "OpenGL.GL", "OpenGL.GL.feedback": "OpenGL.GL", "OpenGL.GL.selection": "OpenGL.GL",
    "OpenGL.raw.GL": "OpenGL.GL", "OpenGL.raw.GLU": "OpenGL.GLU", "OpenGL.raw.GLUT": "OpenGL.GLUT",
    "OpenGL.raw.GL._types": "OpenGL.constants", "OpenGL.arrays.arraydatatype": "OpenGL.arrays",
    "OpenGL.arrays.numpymodule": "OpenGL.arrays",
}
"""Module -> the stand-in whose names it has (PyOpenGL's module of the same name holds a subset of them)."""

PACKAGES = ("OpenGL.raw", "OpenGL.GL.VERSION", "OpenGL.raw.GL.VERSION")
"""Packages that only hold other modules."""

GL_VERSIONS = ("GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5", "GL_2_0", "GL_2_1")
"""``OpenGL.GL.VERSION.GL_x_y`` modules for the versions up to softgl's 2.1: views of OpenGL.GL."""

NOT_IMPLEMENTED: dict[str, str] = {
    "OpenGL.GL.shaders": "GLSL shaders: compileShader, compileProgram",
    "OpenGL.arrays.vbo": "vertex buffer objects (vbo.VBO); vertex arrays from numpy arrays work",
    "OpenGL.GL.framebufferobjects": "framebuffer objects",
    "OpenGL.GLE": "the GLE tubing and extrusion library",
    "OpenGL.GLES1": "OpenGL ES", "OpenGL.GLES2": "OpenGL ES", "OpenGL.GLES3": "OpenGL ES",
    "OpenGL.EGL": "window-system bindings; softgl makes its own contexts",
    "OpenGL.GLX": "window-system bindings; softgl makes its own contexts",
    "OpenGL.WGL": "window-system bindings; softgl makes its own contexts",
    "OpenGL.AGL": "window-system bindings; softgl makes its own contexts",
    "OpenGL.osmesa": "window-system bindings; softgl makes its own contexts",
    "OpenGL.platform": "PyOpenGL's platform layer; softgl makes its own contexts",
    "OpenGL.Tk": "the Togl Tk widget",
}
"""Modules softgl does not implement -> what they are for (the ImportError names both)."""

def _has_extension(specifier: Any) -> bool:
    """PyOpenGL's OpenGL.extensions.hasGLExtension: softgl implements no extension."""
    return False


def _alternate(name: Any, *functions: Any) -> Any:
    """PyOpenGL's OpenGL.extensions.alternate: the first of ``functions`` softgl implements, else
    the first one (false, and calling it says it is not implemented)."""
    if not isinstance(name, (str, bytes)):
        functions = (name, *functions)
    return next((f for f in functions if f), functions[0])


EXTENSIONS_MODULE = {"hasExtension": _has_extension, "hasGLExtension": _has_extension,
                     "hasGLUExtension": _has_extension, "alternate": _alternate}
"""``OpenGL.extensions``' helpers programs use to probe for extensions."""

_NAME = re.compile(r"^(?:gl[A-Z0-9]|glu[A-Z]|glut[A-Z]|GL_|GLU_|GLUT_|GL[a-z])")
_EXTENSION = re.compile(r"^OpenGL\.(?:raw\.)?GL\.([A-Z][A-Z0-9]*)(?:\.([A-Za-z0-9_]+))?$")


class UnimplementedModule(ImportError):
    """An ``OpenGL.*`` module softgl does not implement; the message is one line."""

    def __init__(self, fullname: str, what: str) -> None:
        super().__init__(f"{fullname} is not implemented by softgl ({what})", name=fullname)


def init_function_name(extension: str, vendor: str) -> str:
    """PyOpenGL's availability test of ``OpenGL.GL.<vendor>.<extension>``:
    ``vertex_buffer_object``, ``ARB`` -> ``glInitVertexBufferObjectARB``."""
    return "glInit" + "".join(part[:1].upper() + part[1:] for part in extension.split("_")) + vendor


def _module(fullname: str, namespace: dict[str, Any], doc: str, package: bool = False) -> types.ModuleType:
    import importlib.machinery

    mod = types.ModuleType(fullname, doc)
    mod.__dict__.update(namespace)
    mod.__spec__ = importlib.machinery.ModuleSpec(fullname, None, is_package=package)
    if package:
        mod.__path__ = []  # type: ignore[attr-defined]
    return mod


def _view(fullname: str, target: types.ModuleType) -> types.ModuleType:
    ns = {k: v for k, v in vars(target).items() if not (k.startswith("__") and k.endswith("__"))}
    # a package, as PyOpenGL's OpenGL.raw.GL is: its submodules then resolve too
    mod = _module(fullname, ns, f"softgl: {target.__name__}'s names, as {fullname}", package=True)
    mod.__all__ = list(getattr(target, "__all__", sorted(n for n in ns if not n.startswith("_"))))  # type: ignore[attr-defined]
    return mod


def _extension(fullname: str, vendor: str, extension: str, gl: types.ModuleType) -> types.ModuleType:
    init = init_function_name(extension, vendor)

    def available() -> bool:
        return False  # softgl implements no OpenGL extension

    available.__name__ = available.__qualname__ = init
    available.__doc__ = f"Whether {vendor}_{extension} is available: softgl implements no extension (False)."

    def core_name(name: str) -> Any:
        # an extension's names resolve to the core names they were promoted to, same values
        core = name[:-len(vendor)].rstrip("_") if name.endswith(vendor) else name  # GL_X_ARB, glXARB
        for candidate in (name, core):
            if candidate in vars(gl):
                return vars(gl)[candidate]
        raise AttributeError(f"softgl: {fullname} has no {name!r} (softgl implements no OpenGL extension)")

    mod = _module(fullname, {init: available, "EXTENSION_NAME": f"GL_{vendor}_{extension}"},
                  f"softgl: the {vendor}_{extension} extension, not available")
    mod.__getattr__ = core_name  # type: ignore[attr-defined]
    mod.__all__ = [init]  # type: ignore[attr-defined]
    return mod


def resolve(fullname: str, provided: dict[str, types.ModuleType]) -> types.ModuleType:
    """The module for ``import fullname`` (an ``OpenGL.*`` name not in ``provided``, the
    stand-ins by name), or :class:`UnimplementedModule`."""
    if fullname in NOT_IMPLEMENTED:
        raise UnimplementedModule(fullname, NOT_IMPLEMENTED[fullname])
    target = MODULE_ALIASES.get(fullname)
    if target is not None:
        return _view(fullname, provided[target])
    if fullname in PACKAGES:
        return _module(fullname, {}, f"softgl: the {fullname} package", package=True)
    if fullname == "OpenGL.extensions":
        return _module(fullname, dict(EXTENSIONS_MODULE), "softgl: extension queries (no extension is available)")
    head, _, last = fullname.rpartition(".")
    if _NAME.match(last) and head not in ("OpenGL.GL.VERSION", "OpenGL.raw.GL.VERSION"):
        # ``from OpenGL.GL import glNoSuchName``: a name the module lacks, not a module; Python
        # then says "cannot import name", as it does for PyOpenGL
        raise ModuleNotFoundError(f"No module named {fullname!r}", name=fullname)
    if head in ("OpenGL.GL.VERSION", "OpenGL.raw.GL.VERSION"):
        if last in GL_VERSIONS:
            return _view(fullname, provided["OpenGL.GL"])
        raise UnimplementedModule(fullname, "softgl implements OpenGL up to 2.1")
    match = _EXTENSION.match(fullname)
    if match is not None:
        vendor, extension = match.groups()
        if extension is None:
            return _module(fullname, {}, f"softgl: the {vendor} extensions (none available)", package=True)
        return _extension(fullname, vendor, extension, provided["OpenGL.GL"])
    raise UnimplementedModule(fullname, "softgl run provides " + ", ".join(sorted(provided)))


class Loader:
    """Makes the modules :func:`resolve` answers with (``create_module`` hands it back)."""

    def __init__(self, make: Callable[[], types.ModuleType]) -> None:
        self._make = make
        self.module: Optional[types.ModuleType] = None

    def create_module(self, spec: Any) -> types.ModuleType:
        self.module = self._make()
        return self.module

    def exec_module(self, module: types.ModuleType) -> None:
        return None
