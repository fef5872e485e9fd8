"""``softgl warmup [--check]``: compile and cache every numba kernel softgl has, for image
builds (``RUN softgl warmup`` in a Dockerfile), so that the first program run does not spend
about 20 s compiling.

The kernels compile for the argument types they are called with, so warm-up renders small
scenes that take every route of the pipeline -- clear, Gouraud, flat and per-pixel Phong
triangles (immediate mode, glDrawArrays, glDrawElements with each index type, one draw big
enough for the multi-threaded bands), culling and two-sided lighting, glPolygonMode's lines,
points and filled faces, wide and thin lines and points, clipping against the view volume,
and feedback mode. Then it checks that every kernel has an entry in numba's cache (a kernel
no scene reaches is named, exit status 1) and that a new process rendering the same scenes
compiles nothing (else the cache does not serve it: another directory, not writable, another
CPU). ``--check`` skips the rendering in this process and only checks.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
from types import ModuleType
from typing import Any, Iterator

from softgl.cli import Handler, command

SIZE = 64
BIG = 160
"""A framebuffer of at least 128x128 with >= 256 triangles takes the multi-threaded bands."""


def _lit_scene(GL: ModuleType, GLU: ModuleType, shade: int) -> None:
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 1.0, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_LIGHT1)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_CUTOFF, 45.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(shade)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 32.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def _triangles(GL: ModuleType, GLU: ModuleType, GLUT: Any, shade: int) -> None:
    import numpy as np

    _lit_scene(GL, GLU, shade)
    GLUT.glutSolidTeapot(1.0)  # glDrawElements-style mesh
    GL.glBegin(GL.GL_TRIANGLES)  # immediate mode, one triangle crossing the near plane
    GL.glNormal3f(0.0, 0.0, 1.0)
    for v in ((-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (0.0, 1.0, 6.0)):
        GL.glVertex3f(*v)
    GL.glEnd()
    GL.glBegin(GL.GL_QUAD_STRIP)
    for v in ((-2.0, -2.0, -1.0), (-2.0, 2.0, -1.0), (2.0, -2.0, -1.0), (2.0, 2.0, -1.0)):
        GL.glVertex3f(*v)
    GL.glEnd()
    quad = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
    normals = np.array([[0, 0, 1]] * 4, np.float32)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, quad)
    GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    GL.glDrawArrays(GL.GL_TRIANGLE_FAN, 0, 4)
    for kind, dtype in ((GL.GL_UNSIGNED_INT, np.uint32), (GL.GL_UNSIGNED_SHORT, np.uint16),
                        (GL.GL_UNSIGNED_BYTE, np.uint8)):
        GL.glDrawElements(GL.GL_TRIANGLES, 6, kind, np.array([0, 1, 2, 0, 2, 3], dtype))
    GL.glVertexPointer(3, GL.GL_DOUBLE, 0, quad.astype(np.float64))
    GL.glDrawArrays(GL.GL_QUADS, 0, 4)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    # culling and two-sided lighting
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    GL.glEnable(GL.GL_CULL_FACE)
    GLUT.glutSolidSphere(1.0, 8, 6)
    GL.glDisable(GL.GL_CULL_FACE)
    GLUT.glutSolidTorus(0.3, 1.0, 8, 8)
    # glPolygonMode: edges, vertices and filled faces drawn as screen triangles
    for mode in (GL.GL_LINE, GL.GL_POINT, GL.GL_FILL):
        GL.glPolygonMode(GL.GL_FRONT, mode)
        GL.glPolygonMode(GL.GL_BACK, GL.GL_LINE if mode == GL.GL_FILL else GL.GL_FILL)
        GLUT.glutSolidCube(1.0)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    GL.glFinish()


def _lines_and_points(GL: ModuleType, GLU: ModuleType, GLUT: Any, shade: int) -> None:
    _lit_scene(GL, GLU, shade)
    GL.glDisable(GL.GL_LIGHTING)
    for width in (1.0, 3.0):
        GL.glLineWidth(width)
        GL.glPointSize(width)
        for prim in (GL.GL_LINES, GL.GL_LINE_STRIP, GL.GL_LINE_LOOP, GL.GL_POINTS):
            GL.glBegin(prim)
            for i, v in enumerate(((-3.0, -1.0, 0.0), (1.0, 1.5, 7.0), (0.5, -0.5, 0.0), (0.0, 0.5, -1.0))):
                GL.glColor3f(i / 3.0, 1.0 - i / 3.0, 0.5)
                GL.glVertex3f(*v)
            GL.glEnd()
    GLUT.glutWireCube(1.0)
    GL.glFinish()


def _feedback(GL: ModuleType, GLU: ModuleType, GLUT: Any, shade: int) -> None:
    _lit_scene(GL, GLU, shade)
    GL.glFeedbackBuffer(4096, GL.GL_3D_COLOR)
    GL.glRenderMode(GL.GL_FEEDBACK)
    GLUT.glutSolidCube(1.0)
    GL.glBegin(GL.GL_LINES)
    GL.glVertex3f(0.0, 0.0, 0.0)
    GL.glVertex3f(1.0, 1.0, 9.0)
    GL.glEnd()
    GL.glBegin(GL.GL_POINTS)
    GL.glVertex3f(0.0, 0.0, 0.0)
    GL.glEnd()
    GL.glRenderMode(GL.GL_RENDER)


def _render_all() -> None:
    import softgl
    from softgl import GL, GLU, GLUT

    shades = (GL.GL_SMOOTH, GL.GL_FLAT, GL.GL_PHONG_SOFTGL)
    for draw in (_triangles, _lines_and_points, _feedback):
        for shade in shades:
            with softgl.Context(SIZE, SIZE):
                draw(GL, GLU, GLUT, shade)
    for shade in shades:  # the multi-threaded row bands
        with softgl.Context(BIG, BIG):
            _lit_scene(GL, GLU, shade)
            GLUT.glutSolidTeapot(1.0)
            GL.glFinish()


def kernels() -> Iterator[tuple[str, Any]]:
    """(module.name, dispatcher) for every numba function defined in softgl.kernels."""
    from numba.core.dispatcher import Dispatcher

    from softgl.kernels.cache import import_kernels

    for module in import_kernels():
        short = module.__name__.rsplit(".", 1)[-1]
        for name, obj in sorted(vars(module).items()):
            if isinstance(obj, Dispatcher) and obj.py_func.__module__ == module.__name__:
                yield f"{short}.{name}", obj


def _inlined(dispatcher: Any) -> bool:
    # inline="always": numba inlines the function's IR into its callers; it is compiled
    # (and cached) as part of them, never on its own
    return dispatcher.targetoptions.get("inline") == "always"


def uncached(dispatchers: list[tuple[str, Any]]) -> list[str]:
    """Kernels with nothing in numba's cache. A kernel called only from other kernels is
    compiled (and cached) while its caller compiles, and never touched when the caller loads
    from the cache, so what counts is the cache's index, not this process's signatures."""
    problems = []
    for name, disp in dispatchers:
        if _inlined(disp):
            continue
        cache_file = getattr(disp._cache, "_cache_file", None)  # numba's NullCache has none
        if cache_file is None:
            problems.append(f"{name} is compiled anew in every process: numba.njit without cache=True")
        elif not cache_file._load_index():  # numba's index file: {key: data file}
            problems.append(f"{name} is not in numba's cache ({disp.stats.cache_path}): "
                            "no warm-up scene compiles it")
    return problems


def compiled(dispatchers: list[tuple[str, Any]]) -> list[str]:
    """Kernels this process had to compile (cache misses), as ``name(types)``."""
    return [f"{name}({', '.join(map(str, sig))})" for name, disp in dispatchers
            for sig, n in disp.stats.cache_misses.items() if n]


def cache_location() -> str:
    from softgl.kernels.cache import CACHE_ENV, PACKAGE_CACHE

    return os.environ.get(CACHE_ENV) or str(PACKAGE_CACHE)


def _jit_disabled() -> bool:
    import numba

    return bool(numba.config.DISABLE_JIT)


@command("warmup", help="compile and cache every numba kernel (for image builds); --check verifies the cache")
def _warmup_args(p: argparse.ArgumentParser) -> Handler:
    p.add_argument("--check", action="store_true",
                   help="render the warm-up scenes in a new process and fail if any kernel had to be compiled")
    return _run_warmup


def _run_warmup(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    import softgl.kernels  # noqa: F401  chooses the cache directory first

    if _jit_disabled():
        print(f"{parser.prog}: error: numba's JIT is disabled (NUMBA_DISABLE_JIT): there is nothing to compile",
              file=sys.stderr)
        return 1
    if not args.check:
        _render_all()
    dispatchers = list(kernels())
    problems = uncached(dispatchers)
    for line in problems:
        print(f"{parser.prog}: error: {line}", file=sys.stderr)
    if problems:
        return 1
    now = len(compiled(dispatchers))
    status = _served_from_cache(parser)
    if status == 0:
        n = sum(1 for _, d in dispatchers if not _inlined(d))
        print(f"softgl warmup: {n} kernels cached in {cache_location()}"
              + (f" ({now} signatures compiled now)" if not args.check else "")
              + "; a new process loads every one from the cache")
    return status


def _served_from_cache(parser: argparse.ArgumentParser) -> int:
    """Render the scenes in a new process (this one has compiled or loaded everything
    already) and fail if it had to compile anything."""
    proc = subprocess.run([sys.executable, "-c", _CHECK_PROGRAM], capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        print(f"{parser.prog}: error: the warm-up scenes failed in a new process", file=sys.stderr)
        return 1
    misses = [line for line in proc.stdout.splitlines() if line]
    if misses:
        print(f"{parser.prog}: error: a new process had to compile {len(misses)} kernel signatures "
              f"({', '.join(misses[:3])}{', ...' if len(misses) > 3 else ''}): the cache in "
              f"{cache_location()} does not serve it (run softgl warmup as the same user, with the "
              f"same NUMBA_CACHE_DIR, on the same kind of CPU)", file=sys.stderr)
        return 1
    return 0


_CHECK_PROGRAM = """
from softgl.commands import warmup
warmup._render_all()
print("\\n".join(warmup.compiled(list(warmup.kernels()))))
"""
