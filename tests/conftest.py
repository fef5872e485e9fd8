"""Top-level pytest configuration shared by every test package.

Runs before any test module imports OpenGL, so it is the one place where the
process-wide PyOpenGL settings can still take effect.
"""
import ctypes
import os

# OSMesa is the Mesa reference renderer; the platform is chosen at the first
# ``import OpenGL`` and cannot change afterwards.
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

# softgl's "compiling its kernels" line would land in whichever test compiles first on a cold
# numba cache; tests/kernels/test_cache.py checks it with the variable removed.
os.environ.setdefault("SOFTGL_COMPILE_NOTICE", "0")

# PyOpenGL 3.1.10 refers to ``ctypes.voidp`` (gone in Python 3.11) in feedback mode.
if not hasattr(ctypes, "voidp"):
    ctypes.voidp = ctypes.c_void_p  # type: ignore[attr-defined]

try:
    import OpenGL

    # C semantics for the Mesa side of the error tests: PyOpenGL reads this when it
    # builds its wrappers, i.e. before OpenGL.GL is first imported.
    OpenGL.ERROR_CHECKING = False
except ImportError:  # pragma: no cover - PyOpenGL is a test dependency
    pass
