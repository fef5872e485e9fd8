"""The softgl side: the same scenes on a softgl.Context in this process.

A frame is glClear .. glFinish as on Mesa; softgl's draw calls are synchronous, so the
image is in ``ctx.framebuffer.color`` when glDrawElements/glEnd returns and glFinish only
runs the (unset) present hook. glReadPixels, when the case asks for it, converts the
colour buffer exactly as PyOpenGL returns it (bytes, bottom row first).
"""
from __future__ import annotations

import time
from typing import Any

import numpy as np

import softgl
from softgl import GL, GLU, GLUT

from .scenes import Case, Prepared, prepare


def enable_phong() -> None:
    """softgl's per-pixel lighting switch; raises GLError until it is implemented."""
    GL.glShadeModel(GL.GL_PHONG_SOFTGL)


class SoftglEngine:
    """Prepares cases and renders frames on a fresh softgl.Context per case."""

    name = "softgl"

    def __init__(self) -> None:
        self.context: softgl.Context | None = None
        self.prepared: Prepared | None = None

    def prepare(self, case_json: dict[str, Any]) -> str | None:
        """None when ready, else why the case cannot run on softgl (e.g. Phong not implemented)."""
        case = Case.from_json(case_json)
        self.context = softgl.Context(case.width, case.height)
        try:
            self.prepared = prepare(case, GL, GLU, enable_phong, GLUT)
        except Exception as exc:
            self.prepared = None
            return f"{type(exc).__name__}: {exc}"
        return None

    def frames(self, n: int = 1) -> list[float]:
        assert self.prepared is not None and self.context is not None
        self.context.make_current()
        out = []
        for _ in range(n):
            t0 = time.perf_counter()
            self.prepared.frame()
            out.append(time.perf_counter() - t0)
        return out

    def image(self) -> np.ndarray:
        """The colour buffer (h, w, 4) uint8, bottom row first."""
        assert self.context is not None
        return self.context.framebuffer.color.copy()

    def close(self) -> None:
        self.context = None
        self.prepared = None
