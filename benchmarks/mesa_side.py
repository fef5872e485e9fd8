"""The Mesa side: OSMesa (llvmpipe) driven through PyOpenGL, run as a worker subprocess.

Mesa always runs in its own process so that llvmpipe's thread count can be chosen:
``LP_NUM_THREADS`` is read when llvmpipe creates its first context, so it must be in the
environment before the process starts (:func:`spawn` sets it). The parent talks to the
worker over stdin/stdout, one JSON object per line::

    {"op": "info"}                      -> {"ok": true, "renderer": ..., "version": ...}
    {"op": "prepare", "case": {...}}    -> {"ok": true} | {"ok": false, "error": "..."}
    {"op": "frames", "n": 1}            -> {"ok": true, "times": [seconds, ...]}
    {"op": "image"}                     -> {"ok": true, "image": (h, w, 4) nested lists}
    {"op": "quit"}

Times are measured inside the worker (time.perf_counter around one frame), so the pipe
round trip is not part of them. A frame is glClear .. glFinish (OSMesa has then copied
the image into the client buffer), plus glReadPixels when the case asks for it.

PyOpenGL is used with its defaults (OpenGL.ERROR_CHECKING on), as a user's program
would; inside glBegin/glEnd PyOpenGL does not check errors anyway.
"""
from __future__ import annotations

import ctypes
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
if not hasattr(ctypes, "voidp"):
    ctypes.voidp = ctypes.c_void_p  # type: ignore[attr-defined]

REPO = Path(__file__).resolve().parents[1]


class MesaContext:
    """A current OSMesa RGBA context with 24 depth bits rendering into a (h, w, 4) uint8
    client buffer, bottom row first."""

    def __init__(self, width: int, height: int):
        from OpenGL import GL, arrays, osmesa

        self._osmesa = osmesa
        self.ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
        if not self.ctx:
            raise RuntimeError("OSMesaCreateContextExt failed")
        self.buf = arrays.GLubyteArray.zeros((height, width, 4))
        if not osmesa.OSMesaMakeCurrent(self.ctx, self.buf, GL.GL_UNSIGNED_BYTE, width, height):
            raise RuntimeError("OSMesaMakeCurrent failed")

    def destroy(self) -> None:
        from OpenGL import contextdata

        try:
            contextdata.cleanupContext()
        except Exception:
            pass
        self._osmesa.OSMesaDestroyContext(self.ctx)


def mesa_info() -> dict[str, str]:
    """Renderer and version strings of a fresh context (GL_RENDERER names llvmpipe's
    LLVM version and SIMD width, GL_VERSION the Mesa release)."""
    from OpenGL import GL

    c = MesaContext(4, 4)
    try:
        return {"renderer": GL.glGetString(GL.GL_RENDERER).decode(),
                "version": GL.glGetString(GL.GL_VERSION).decode(),
                "lp_num_threads": os.environ.get("LP_NUM_THREADS", "default")}
    finally:
        c.destroy()


class MesaEngine:
    """Prepares cases and renders frames on OSMesa in this process."""

    name = "mesa"

    def __init__(self) -> None:
        self.context: MesaContext | None = None
        self.prepared = None
        self.glut = None

    def prepare(self, case_json: dict[str, Any]) -> None:
        from OpenGL import GL, GLU

        from benchmarks import phong_shader
        from benchmarks.scenes import GLUT_SCENES, Case, prepare

        if self.context is not None:
            self.context.destroy()
            self.context = None
        case = Case.from_json(case_json)
        self.context = MesaContext(case.width, case.height)

        def enable_phong() -> None:
            phong_shader.use_for_current_state(GL)

        glut = self._glut() if case.mesh in GLUT_SCENES else None
        self.prepared = prepare(case, GL, GLU, enable_phong, glut)

    def _glut(self):
        """freeglut, initialised once: its glutSolid* refuse to draw before glutInit, which
        opens the X display the parent started (the shapes themselves go to the current
        OSMesa context, through the gl* entry points libOSMesa exports)."""
        if self.glut is None:
            if not os.environ.get("DISPLAY"):
                raise RuntimeError("freeglut needs an X display (Xvfb is not installed or did not start)")
            from OpenGL import GLUT

            GLUT.glutInit(["bench"])
            self.glut = GLUT
        return self.glut

    def frames(self, n: int) -> list[float]:
        import time

        out = []
        for _ in range(n):
            t0 = time.perf_counter()
            self.prepared.frame()
            out.append(time.perf_counter() - t0)
        return out

    def image(self):
        """The colour buffer (h, w, 4) uint8, bottom row first."""
        import numpy as np

        return np.asarray(self.context.buf).copy()


def serve(stdin=sys.stdin, stdout=sys.stdout) -> None:
    """The worker loop: answer one JSON request per line until "quit" or end of input."""
    engine = MesaEngine()
    for line in stdin:
        req = json.loads(line)
        op = req.get("op")
        try:
            if op == "quit":
                stdout.write(json.dumps({"ok": True}) + "\n")
                stdout.flush()
                break
            if op == "info":
                reply: dict[str, Any] = {"ok": True, **mesa_info()}
            elif op == "prepare":
                engine.prepare(req["case"])
                reply = {"ok": True}
            elif op == "image":
                reply = {"ok": True, "image": engine.image().tolist()}
            elif op == "frames":
                reply = {"ok": True, "times": engine.frames(int(req.get("n", 1)))}
            else:
                reply = {"ok": False, "error": f"unknown op {op!r}"}
        except Exception as exc:
            reply = {"ok": False, "error": f"{type(exc).__name__}: {exc}"}
        stdout.write(json.dumps(reply) + "\n")
        stdout.flush()


class MesaWorker:
    """Client of a :func:`serve` subprocess; ``threads`` None keeps llvmpipe's default
    (one rasteriser thread per core), else sets LP_NUM_THREADS."""

    def __init__(self, threads: int | None = None, python: str = sys.executable):
        env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
        self.xvfb = _start_xvfb()
        if self.xvfb is not None:
            env["DISPLAY"] = self.xvfb[1]
        else:
            env.pop("DISPLAY", None)
        env.pop("LP_NUM_THREADS", None)
        if threads is not None:
            env["LP_NUM_THREADS"] = str(threads)
        env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + [p for p in [env.get("PYTHONPATH")] if p])
        self.threads = threads
        self.name = "mesa" if threads is None else f"mesa-{threads}t"
        self.proc = subprocess.Popen([python, "-m", "benchmarks.mesa_side"], cwd=str(REPO), env=env,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)

    def call(self, **req: Any) -> dict[str, Any]:
        assert self.proc.stdin is not None and self.proc.stdout is not None
        self.proc.stdin.write(json.dumps(req) + "\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError(f"{self.name} worker died (exit status {self.proc.poll()})")
        return json.loads(line)

    def info(self) -> dict[str, Any]:
        return self.call(op="info")

    def prepare(self, case_json: dict[str, Any]) -> str | None:
        """None when ready, else the reason the case cannot run."""
        r = self.call(op="prepare", case=case_json)
        return None if r["ok"] else r["error"]

    def frames(self, n: int = 1) -> list[float]:
        r = self.call(op="frames", n=n)
        if not r["ok"]:
            raise RuntimeError(r["error"])
        return r["times"]

    def close(self) -> None:
        if self.proc.poll() is None:
            try:
                self.call(op="quit")
            except Exception:
                pass
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        # After the worker is gone: freeglut ends its process when its X server goes away.
        if self.xvfb is not None:
            from xserver import stop_xvfb

            stop_xvfb(self.xvfb[0])
            self.xvfb = None

    def __enter__(self) -> "MesaWorker":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def _start_xvfb():
    """(Xvfb process, DISPLAY) of a private X server for freeglut's glutInit (tests/xserver.py),
    or None without Xvfb: the GLUT scenes then read n/a on Mesa."""
    import shutil

    if shutil.which("Xvfb") is None:
        return None
    tests = str(REPO / "tests")
    if tests not in sys.path:
        sys.path.insert(0, tests)
    from xserver import start_xvfb

    try:
        return start_xvfb()
    except RuntimeError:
        return None


if __name__ == "__main__":
    sys.path.insert(0, str(REPO))
    serve()
