"""Subprocess helper: run _stroke_cases on real freeglut + Mesa (GLX under Xvfb) and save the
results to the .npz named by argv[1]. Needs DISPLAY and PYOPENGL_PLATFORM=glx."""
from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _stroke_cases as cases  # noqa: E402
from _freeglut_text import _c_string  # noqa: E402

from OpenGL import GL, GLUT  # noqa: E402


def main(out: str) -> None:
    GLUT.glutInit([b"freeglut-stroke"])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_SINGLE)
    GLUT.glutInitWindowSize(256, 256)
    GLUT.glutCreateWindow(b"freeglut-stroke")
    glut = SimpleNamespace(
        character=GLUT.glutStrokeCharacter,
        string=GLUT.glutStrokeString,
        width=GLUT.glutStrokeWidth, length=lambda f, s: GLUT.glutStrokeLength(f, _c_string(s)),
        height=GLUT.glutStrokeHeight,
        join_dots=lambda on: GLUT.glutSetOption(cases.JOIN_DOTS_OPTION, int(on)))
    results = {}
    for name in cases.FONTS:
        font = getattr(GLUT, "GLUT_STROKE_" + name)
        for case in (cases.glyphs, cases.join_dots, cases.text):
            for key, value in case(GL, glut, font).items():
                results[f"{name}/{case.__name__}/{key}"] = value
        for key, value in cases.metrics(glut, font).items():
            results[f"{name}/metrics/{key}"] = value
    np.savez_compressed(out, **results)


if __name__ == "__main__":
    main(sys.argv[1])
