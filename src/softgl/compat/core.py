"""The current context (softgl's only global) and the wrapper every GL command goes through:
it refuses commands not allowed between glBegin and glEnd and turns validation failures into
PyOpenGL-style GLError exceptions or, with softgl.ERROR_CHECKING off, the GL error flag."""
from __future__ import annotations

import functools
import inspect
import threading

from . import errors
from .convert import PARAMETERS, c_arguments
from .errors import GLError, NoContextError, Signal

class _CurrentContext(threading.local):
    """The current context of each thread, as in GL (and PyOpenGL): a context made current
    in one thread is not current in another."""

    ctx = None


_current = _CurrentContext()


def current():
    """The current context; raises NoContextError (one clear line) when there is none."""
    ctx = _current.ctx
    if ctx is None:
        raise NoContextError("no current softgl context in this thread: create one with "
                             "softgl.Context(width, height) or glutCreateWindow() before calling GL commands")
    return ctx


def make_current(ctx) -> None:
    _current.ctx = ctx


def get_current_or_none():
    return _current.ctx


def _error_checking() -> bool:
    import softgl
    return bool(getattr(softgl, "ERROR_CHECKING", True))


def fail(ctx, code: int, operation, args, why: str = ""):
    """Report error `code` for `operation`: raise GLError, or record the flag (first error wins).

    Like PyOpenGL, checking is suspended from glBegin to glEnd: an error there is recorded and
    glEnd raises it (see raise_deferred)."""
    if _error_checking() and not ctx.checks_suspended:
        description = errors.DESCRIPTIONS.get(code)
        # from None: the Signal that carried the error is softgl's business, not the caller's.
        raise GLError(err=code, baseOperation=operation, cArguments=tuple(args), pyArgs=tuple(args),
                      description=description, reason=why) from None
    if ctx.error == errors.NO_ERROR:
        ctx.error = code
        ctx.error_reason = why
    return None


def raise_deferred(ctx, operation) -> None:
    """At glEnd with error checking on: raise the error recorded while checks were suspended."""
    if _error_checking() and ctx.error != errors.NO_ERROR:
        code, ctx.error = ctx.error, errors.NO_ERROR
        raise GLError(err=code, baseOperation=operation, cArguments=(), pyArgs=(),
                      description=errors.DESCRIPTIONS.get(code), reason=getattr(ctx, "error_reason", ""))


# GL 2.1 section 5.4: commands executed immediately even while a display list is compiled.
NOT_COMPILED = frozenset({
    "glGenLists", "glDeleteLists", "glIsList", "glNewList", "glEndList", "glFeedbackBuffer",
    "glSelectBuffer", "glRenderMode", "glReadPixels", "glFinish", "glFlush", "glIsEnabled",
    "glGetError", "glGetString", "glGetFloatv", "glGetDoublev", "glGetIntegerv", "glGetBooleanv",
    "glGetLightfv", "glGetLightiv", "glGetMaterialfv", "glGetMaterialiv", "glGetPointerv", "glInterleavedArrays", "glVertexPointer",
    "glNormalPointer", "glColorPointer", "glTexCoordPointer", "glEnableClientState",
    "glDisableClientState", "glPixelStorei", "glPixelStoref", "glPushClientAttrib", "glPopClientAttrib",
    # These read the client arrays when compiled, so they record their vertices themselves.
    "glDrawArrays", "glDrawElements", "glArrayElement",
})


def record_in_list(ctx, function, args) -> bool:
    """While a display list is being compiled, append the call to it; True when the call must
    not also be executed now (GL_COMPILE rather than GL_COMPILE_AND_EXECUTE)."""
    target = ctx.compiling_list
    if target is None or ctx.replaying_list:
        return False
    target.calls.append((function, args))
    return not target.execute


def positional_limit(f, skip: int = 0):
    """How many positional arguments `f` takes after its first `skip` (None: any number)."""
    params = list(inspect.signature(f).parameters.values())[skip:]
    if any(p.kind is p.VAR_POSITIONAL for p in params):
        return None
    return sum(p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) for p in params)


def command(func=None, *, inside_begin_end: bool = False, error_result=None, flushes: bool = True,
            extra_arguments: bool = True):
    """Wrap `func(ctx, *args)` as the GL command `func.__name__(*args)`.

    GL 2.1 section 2.6.3: only a few commands may run between glBegin and glEnd; any other is
    an INVALID_OPERATION and is ignored. Outside glBegin/glEnd a command first draws the
    queued immediate-mode batches (Context.submit), so state changes apply in order. Between
    glNewList and glEndList a command is recorded into the list (section 5.4).

    Like PyOpenGL's ctypes entry points (C calls take surplus arguments), a command ignores
    arguments past its last one; extra_arguments=False for those PyOpenGL writes in Python,
    which do not. Scalar arguments are first converted as ctypes converts them for PyOpenGL
    (convert.PARAMETERS): a wrong type raises ctypes.ArgumentError and GL never sees the call.

    A failing command returns `error_result` (called with the arguments when callable): what
    PyOpenGL returns when GL refuses the call.
    """
    def wrap(f):
        compiled = f.__name__ not in NOT_COMPILED
        limit = positional_limit(f, skip=1) if extra_arguments else None
        codes = PARAMETERS.get(f.__name__)
        failed = error_result if callable(error_result) else (lambda args: error_result)

        @functools.wraps(f)
        def gl_command(*args):
            if limit is not None and len(args) > limit:
                args = args[:limit]
            if codes:
                args = c_arguments(codes, args)
            ctx = _current.ctx or current()
            if compiled and ctx.compiling_list is not None and record_in_list(ctx, gl_command, args):
                return failed(args)
            if ctx.in_begin_end:
                if not inside_begin_end:
                    fail(ctx, errors.INVALID_OPERATION, gl_command, args)
                    return failed(args)
            elif flushes and ctx.pending:
                ctx.flush()
            try:
                return f(ctx, *args)
            except Signal as signal:
                fail(ctx, signal.code, gl_command, args, signal.why)
                return failed(args)
        gl_command.__wrapped_command__ = f
        return gl_command
    return wrap(func) if func is not None else wrap


def invalid_enum(why: str = "") -> Signal:
    return Signal(errors.INVALID_ENUM, why)


def invalid_value(why: str = "") -> Signal:
    return Signal(errors.INVALID_VALUE, why)


def invalid_operation(why: str = "") -> Signal:
    return Signal(errors.INVALID_OPERATION, why)


def require_memory(n_bytes: int, what: str) -> None:
    """GL_OUT_OF_MEMORY (section 2.5) for a result larger than the machine's memory, before
    anything is allocated (numpy allocates lazily: the failure would come later, or as a kill)."""
    import os

    try:
        physical = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        physical = 1 << 34
    if n_bytes > physical:
        raise Signal(errors.OUT_OF_MEMORY, f"{what} needs {n_bytes / 2 ** 30:.1f} GiB")


def lookup(table: dict, value, why: str = ""):
    """table[value] or an INVALID_ENUM signal (also for values that are not integers)."""
    try:
        return table[int(value)]
    except (KeyError, TypeError, ValueError, OverflowError):
        raise invalid_enum(why) from None
