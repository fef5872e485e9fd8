"""softgl.GL accepts and rejects the same argument counts as PyOpenGL 3.1.10's own wrappers.

PyOpenGL is asked, on Mesa and with its default error checking, which counts each function
runs with (tests/compat/_pyopengl_probe.py): ctypes entry points run with extra trailing
arguments (glColor3f(r, g, b, a) draws), Python-level helpers (glBegin, glRenderMode, glColor,
glVertex ...) do not. softgl is then called with the same arguments."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.conformance.mesa import require_mesa

TESTS = Path(__file__).resolve().parents[1]


def softgl_names() -> list[str]:
    import softgl.GL as GL

    return [n for n in GL.__all__ if n.startswith("gl") and callable(getattr(GL, n))
            and not getattr(getattr(GL, n), "softgl_unimplemented", False)]


_PROBED: dict[tuple[str, ...], dict] = {}


def run_probe(names: list[str]) -> dict:
    """The probe's JSON for `names` (PyOpenGL with error checking on, in a subprocess; once
    per test session for the same names)."""
    require_mesa()
    if tuple(names) in _PROBED:
        return _PROBED[tuple(names)]
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    env["PYTHONPATH"] = os.pathsep.join([str(TESTS), env.get("PYTHONPATH", "")])
    proc = subprocess.run([sys.executable, "-m", "compat._pyopengl_probe"], cwd=TESTS, env=env,
                          input=json.dumps(names), capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    _PROBED[tuple(names)] = json.loads(proc.stdout)
    return _PROBED[tuple(names)]


@pytest.fixture(scope="module")
def probe() -> dict:
    return run_probe(softgl_names())


def _argument(spec):
    if isinstance(spec, dict):
        return np.zeros(spec["zeros"], dtype=spec["dtype"])
    return spec


def softgl_outcome(name: str, args) -> str:
    """"ok" when softgl ran the call (returned, or raised GLError as PyOpenGL would), else the
    class of the exception that rejected the arguments."""
    import softgl
    import softgl.GL as GL

    ctx = softgl.Context(16, 16)
    try:
        getattr(GL, name)(*args)
    except GL.GLError:
        return "ok"
    except Exception as exc:
        return type(exc).__name__
    finally:
        ctx.in_begin_end = False
        ctx.checks_suspended = False
    return "ok"


def test_probe_covers_every_implemented_function(probe):
    """Every GL function softgl implements was called on PyOpenGL with working arguments."""
    missing = [n for n in softgl_names() if n not in probe["calls"]]
    assert not missing, missing
    unworkable = [n for n, c in probe["calls"].items() if c["results"]["0"] != "ok"]
    assert not unworkable, unworkable


def test_argument_counts_match_pyopengl(probe):
    mismatches = []
    for name, call in sorted(probe["calls"].items()):
        base = tuple(_argument(a) for a in call["base"])
        for k, theirs in call["results"].items():
            k = int(k)
            args = (base + (None,) * max(k, 0))[:len(base) + k]
            ours = softgl_outcome(name, args)
            if (ours == "ok") != (theirs == "ok"):
                mismatches.append(f"{name} with {len(args)} arguments: PyOpenGL {theirs}, softgl {ours}")
    assert not mismatches, "\n".join(mismatches)


def test_vector_sizes_match_pyopengl(probe):
    """PyOpenGL checks the size of fixed-size vectors (glColor3fv, glVertex4dv, glLoadMatrixf,
    ...): a vector one element short or long is refused; softgl refuses the same."""
    mismatches = []
    checked = 0
    for name, call in sorted(probe["calls"].items()):
        for label, theirs in call.get("sizes", {}).items():
            delta = -1 if label == "short" else 1
            args = tuple(np.resize(_argument(a), a["zeros"] + delta) if isinstance(a, dict) else a
                         for a in call["base"])
            ours = softgl_outcome(name, args)
            checked += 1
            if (ours == "ok") != (theirs == "ok"):
                mismatches.append(f"{name} with a vector {label}: PyOpenGL {theirs}, softgl {ours}")
    assert checked > 100
    assert not mismatches, "\n".join(mismatches)


def test_extra_trailing_arguments_run_as_in_pyopengl(probe):
    """The issue's example: glColor3f(r, g, b, a) runs on PyOpenGL, so it runs on softgl."""
    assert probe["calls"]["glColor3f"]["results"]["1"] == "ok"
    import softgl
    import softgl.GL as GL

    with softgl.Context(4, 4):
        GL.glColor3f(0.25, 0.5, 0.75, 0.1)
        assert np.allclose(GL.glGetFloatv(GL.GL_CURRENT_COLOR), [0.25, 0.5, 0.75, 1.0])
