"""softgl.GL: PyOpenGL's OpenGL.GL namespace over softgl.

Same names, constant values, call signatures and return types as PyOpenGL, so that a program
written `from OpenGL.GL import *` runs on softgl by changing only that line. Commands softgl
does not implement exist (so star imports match) and raise NullFunctionError naming the call.
"""
from __future__ import annotations

from ._gl_names import COMMANDS as _COMMANDS
from .compat import gl_attrib as _gl_attrib
from .compat import gl_convenience as _gl_convenience
from .compat import gl_feedback as _gl_feedback
from .compat import gl_get as _gl_get
from .compat import gl_lighting as _gl_lighting
from .compat import gl_lists as _gl_lists
from .compat import gl_matrix as _gl_matrix
from .compat import gl_pixels as _gl_pixels
from .compat import gl_raster as _gl_raster
from .compat import gl_vertex as _gl_vertex
from .compat.enums import CONSTANTS as _CONSTANTS
from .compat.enums import Constant  # noqa: F401 (exported)
from .compat.errors import Error, GLError, NoContextError, NullFunctionError  # noqa: F401

globals().update(_CONSTANTS)

_modules = (_gl_attrib, _gl_convenience, _gl_feedback, _gl_lighting, _gl_lists, _gl_matrix, _gl_pixels, _gl_raster, _gl_vertex, _gl_get)
for _module in _modules:
    globals().update({name: getattr(_module, name) for name in _module.__all__})


# PyOpenGL's convenience aliases.
glRotate = glRotated  # noqa: F821
glTranslate = glTranslated  # noqa: F821
glScale = glScaled  # noqa: F821
glNormal = glNormal3d  # noqa: F821
glLight = glLightfv  # noqa: F821
glGetDouble, glGetFloat, glGetInteger, glGetBoolean = (_gl_get.glGetDouble, _gl_get.glGetFloat,
                                                       _gl_get.glGetInteger, _gl_get.glGetBoolean)

# The ctypes types, helpers and modules PyOpenGL's star import gives as well
# (programs build parameter arrays with them: GLfloat_4(1, 0, 0, 1)).
from .compat import pyopengl_names as _names  # noqa: E402

globals().update({name: getattr(_names, name) for name in _names.TYPES + _names.HELPERS})
globals().update({name: module for name, module in _names.MODULES.items() if name in ("ctypes", "error")})


from .compat.signatures import present as _present  # noqa: E402

for _name, _obj in list(globals().items()):
    if _name.startswith("gl") and callable(_obj) and not isinstance(_obj, type):
        _present(_obj)


def _unimplemented(name: str):
    def command(*args, **kwargs):
        raise NullFunctionError(f"softgl: {name} is not implemented (softgl implements the "
                                f"fixed-function lighting pipeline; see docs/CONFORMANCE.md)")
    command.__name__ = command.__qualname__ = name
    command.softgl_unimplemented = True
    return command


for _name in _COMMANDS:
    if _name not in globals():
        globals()[_name] = _unimplemented(_name)

__all__ = sorted(n for n in globals() if not n.startswith("_") and n != "annotations")
