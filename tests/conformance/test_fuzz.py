"""Differential fuzzing: random GL call sequences (fuzz.py) on softgl and on Mesa.

After every call both must report the same glGetError code, and after the sequence every
query of the modelled state must agree (to 1 part in 10^5, section 2.1.1), apart from the deviations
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


_WORKER = fuzz.MesaWorker()


def _mismatches(sequence, mesa_in_child: bool = False) -> list[str]:
    steps = [fuzz.step(name, args) for name, args in sequence]
    tail = fuzz.finish_steps()
    mesa = _WORKER.run(sequence) if mesa_in_child else mesa_run(steps + tail)
    ours = softgl_run(steps + tail)  # softgl must survive whatever Mesa does with it
    if mesa is None:
        return []  # Mesa crashed (counted in _WORKER.crashes, reported at the end)
    popped = any(name == "glPopAttrib" for name, _ in sequence)
    nasty = fuzz.has_nasty_input(sequence)
    compiled = fuzz.compiled_and_executed_primitive(sequence)
    unread = fuzz.errors_unread(sequence)
    indeterminate = fuzz.indeterminate_after_arrays(sequence)
    if fuzz.mesa_color_size_quirk(sequence):
        indeterminate |= {("glGetFloatv", "GL_CURRENT_COLOR"), ("glGetMaterialfv",)}
    names = [f"{n}{tuple(a)!r}" for n, a in sequence] + ["glEnd()", "glEndList()"] + [
        f"{n}{a!r}" for n, a in fuzz.STATE_QUERIES]
    queries = [(n, *a) for n, a in sequence] + [(), ()] + [(n, *a) for n, a in fuzz.STATE_QUERIES]
    out = []
    for i, (m, s) in enumerate(zip(mesa, ours)):
        if i < len(sequence) and unread[i]:
            # From here Mesa's begin/end and list bookkeeping departs from the spec's (it
            # executes such a primitive as if outside one; docs/CONFORMANCE.md): softgl must
            # still not raise, but the two are not compared any further.
            break
        if m.error != s.error:
            if i < len(sequence) and fuzz.known_deviation(*sequence[i], s.error, m.error):
                break  # the states differ from here on, as documented
            out.append(f"step {i} {names[i]}: error {s.error:#x}, Mesa {m.error:#x}")
            break  # later steps differ because of this one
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
    problems = _mismatches(sequence, mesa_in_child=RANDOM)
    assert not problems, "\n".join(["sequence:", fuzz.describe(sequence), "differences:", *problems])


def test_report_the_sequences_mesa_crashed_on():
    # Only a random run (make fuzz) runs Mesa in a child process; list what it crashed on, so
    # a new Mesa crash is seen (and, if softgl's fault, not hidden: softgl ran them in-process).
    _WORKER.close()
    for sequence in _WORKER.crashes:
        print("Mesa crashed on:\n" + fuzz.describe(sequence))
