"""GL errors: PyOpenGL-style exceptions by default, the C error flag when
softgl.ERROR_CHECKING is False (GL 2.1 section 2.5)."""
from __future__ import annotations

from .._gl_names import ENUMS

NO_ERROR = 0
INVALID_ENUM = ENUMS["GL_INVALID_ENUM"]
INVALID_VALUE = ENUMS["GL_INVALID_VALUE"]
INVALID_OPERATION = ENUMS["GL_INVALID_OPERATION"]
STACK_OVERFLOW = ENUMS["GL_STACK_OVERFLOW"]
STACK_UNDERFLOW = ENUMS["GL_STACK_UNDERFLOW"]
OUT_OF_MEMORY = ENUMS["GL_OUT_OF_MEMORY"]

DESCRIPTIONS = {
    INVALID_ENUM: b"invalid enumerant",
    INVALID_VALUE: b"invalid value",
    INVALID_OPERATION: b"invalid operation",
    STACK_OVERFLOW: b"stack overflow",
    STACK_UNDERFLOW: b"stack underflow",
    OUT_OF_MEMORY: b"out of memory",
}


class Error(Exception):
    """Base class of softgl's GL errors (PyOpenGL: OpenGL.error.Error)."""


class GLError(Error):
    """A GL error raised by a command, with the fields of PyOpenGL's OpenGL.error.GLError."""

    def __init__(self, err=None, result=None, cArguments=None, baseOperation=None, pyArgs=None,
                 cArgs=None, description=None, reason=""):
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        self.description = description if description is not None else DESCRIPTIONS.get(err)
        # softgl's own addition: why the command failed ("GL_SHININESS must be in [0, 128]").
        self.reason = reason
        super().__init__(err, result, cArguments, baseOperation)

    def __str__(self) -> str:
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        reason = f"\treason = {self.reason},\n" if self.reason else ""
        return (f"GLError(\n\terr = {self.err},\n\tdescription = {self.description!r},\n{reason}"
                f"\tbaseOperation = {name},\n\tcArguments = {self.cArguments!r}\n)")


class NullFunctionError(Error):
    """Raised for a GL command softgl does not implement (PyOpenGL raises this for functions
    the GL implementation lacks)."""


class NoContextError(Error):
    """A GL command was called with no current softgl context."""


class DrawError(Error):
    """Drawing primitives an earlier glEnd queued failed (a softgl bug, or no memory left): not
    the error of the command that happened to draw them, which is not executed."""


class Signal(Exception):
    """Raised inside a command to report a GL error; the command wrapper turns it into a GLError
    or the error flag. Never escapes softgl."""

    def __init__(self, code: int, why: str = ""):
        super().__init__(code, why)
        self.code = code
        self.why = why
