"""Differential fuzzing: random GL call sequences (fuzz.py) on softgl and on Mesa.

After every call both must report the same glGetError code, and after the sequence every
query of the modelled state must agree (within GLfloat precision), apart from the deviations
docs/CONFORMANCE.md lists. No exception may escape softgl. `make test` runs a fixed set of
SOFTGL_FUZZ_EXAMPLES sequences (default 200); `make fuzz N=10000` runs N new random ones.
"""
from __future__ import annotations

import os

import numpy as np
from hypothesis import HealthCheck, given, settings

from . import fuzz
from .mesa import mesa_run, require_mesa
from .softgl_side import require_softgl, softgl_run

EXAMPLES = int(os.environ.get("SOFTGL_FUZZ_EXAMPLES", "200"))
RANDOM = bool(os.environ.get("SOFTGL_FUZZ_RANDOM"))


def _mismatches(sequence) -> list[str]:
    steps = [fuzz.step(name, args) for name, args in sequence]
    tail = fuzz.finish_steps()
    mesa = mesa_run(steps + tail)
    ours = softgl_run(steps + tail)
    popped = any(name == "glPopAttrib" for name, _ in sequence)
    nasty = fuzz.has_nasty_input(sequence)
    compiled = fuzz.compiled_and_executed_primitive(sequence)
    unread = fuzz.errors_unread(sequence)
    indeterminate = fuzz.indeterminate_after_arrays(sequence)
    names = [f"{n}{tuple(a)!r}" for n, a in sequence] + ["glEnd()", "glEndList()"] + [
        f"{n}{a!r}" for n, a in fuzz.STATE_QUERIES]
    queries = [(n, *a) for n, a in sequence] + [(), ()] + [(n, *a) for n, a in fuzz.STATE_QUERIES]
    out = []
    stale = False
    for i, (m, s) in enumerate(zip(mesa, ours)):
        if i < len(sequence) and unread[i]:
            stale = True  # the error flags may differ until the next read clears them
            continue
        if m.error != s.error:
            if stale:
                stale = False
                continue
            if i < len(sequence) and fuzz.known_deviation(*sequence[i], s.error, m.error):
                break  # the states differ from here on, as documented
            out.append(f"step {i} {names[i]}: error {s.error:#x}, Mesa {m.error:#x}")
            break  # later steps differ because of this one
        stale = False
        if m.error == 0 and not fuzz.values_equal(m.value, s.value):
            query = queries[i]
            if popped and (query[:1] in fuzz.POP_ATTRIB_DEVIATIONS or query[:2] in fuzz.POP_ATTRIB_DEVIATIONS):
                continue
            if compiled and (query[:1] in fuzz.COMPILE_AND_EXECUTE_DEVIATIONS
                             or query[:2] in fuzz.COMPILE_AND_EXECUTE_DEVIATIONS):
                continue
            if query[:1] in indeterminate or query[:2] in indeterminate:
                continue
            if nasty and (fuzz.unspecified(m.value, s.value) or fuzz.through_products(query)):
                continue
            out.append(f"step {i} {names[i]}: softgl {np.round(s.value, 6) if isinstance(s.value, np.ndarray) else s.value!r}, "
                       f"Mesa {np.round(m.value, 6) if isinstance(m.value, np.ndarray) else m.value!r}")
    return out


@settings(max_examples=EXAMPLES, deadline=None, derandomize=not RANDOM, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(fuzz.sequences)
def test_random_sequences_match_mesa(sequence):
    require_mesa()
    require_softgl()
    problems = _mismatches(sequence)
    assert not problems, "\n".join(["sequence:", fuzz.describe(sequence), "differences:", *problems])
