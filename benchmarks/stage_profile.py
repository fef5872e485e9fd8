"""Where softgl's frame time goes, stage by stage.

:func:`stage_times` wraps, for the duration of a measurement, every pipeline stage that
``softgl.pipeline.draw`` calls (the functions it imports from the other pipeline modules:
transform, lighting, assembly, clipping, window mapping, face resolve, rasteriser), plus
the vertex-array fetch, ``Context.draw`` and ``Framebuffer.clear``, with wall-clock
timers. Nothing under src/ is modified: the wrappers are installed on the module objects
in this process and removed afterwards. The remainder of a frame is reported as
"pipeline glue" (numpy work in draw.py between stages) and "GL API + Python" (the
PyOpenGL-style entry points, argument conversion, matrix calls).

    .venv/bin/python benchmarks/stage_profile.py              # stage table, 6k and 57k
    .venv/bin/python benchmarks/stage_profile.py --cprofile   # + cProfile top functions,
                                                              #   written to benchmarks/profile_*.txt
    .venv/bin/python benchmarks/stage_profile.py --pyinstrument  # + pyinstrument call trees,
                                                              #   benchmarks/pyinstrument_*.txt
"""
from __future__ import annotations

import argparse
import cProfile
import contextlib
import io
import pstats
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path
from typing import Any, Callable, Iterator

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from benchmarks.scenes import Case  # noqa: E402

#: The brief's stage names for the pipeline functions draw.py calls (others keep their own).
CATEGORY = {
    "eye_from_object": "transform", "clip_from_eye": "transform", "eye_normals": "transform",
    "light_batch": "lighting", "clamp_colors": "lighting",
    "assemble_triangles": "assembly", "smooth_corners": "assembly", "flat_corners": "assembly",
    "clip_triangles": "clipping", "to_window": "window mapping",
    "resolve_faces": "face resolve", "facing": "face resolve",
    "rasterize": "raster kernel", "rasterize_phong": "raster kernel (Phong)",
    "_array_batch": "vertex fetch",
    "transform": "transform (kernel)", "_lit_by_kernel": "lighting (kernel)",
}


@contextlib.contextmanager
def _timers() -> Iterator[dict[str, float]]:
    """Install the timing wrappers; yields {name: seconds accumulated} (reset by the caller)."""
    import softgl.compat.gl_vertex as gl_vertex
    import softgl.context as context_mod
    import softgl.framebuffer as framebuffer_mod
    import softgl.pipeline.draw as draw

    import softgl.kernels.transform as transform_kernel

    acc: dict[str, float] = defaultdict(float)
    saved: list[tuple[Any, str, Any]] = []
    active: dict[str, int] = defaultdict(int)

    def wrap(owner: Any, attr: str, key: str) -> None:
        fn = getattr(owner, attr)

        def timed(*a: Any, **k: Any) -> Any:
            # a key timed once however its functions nest (Context.draw may flush)
            active[key] += 1
            t0 = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                active[key] -= 1
                if not active[key]:
                    acc[key] += time.perf_counter() - t0

        saved.append((owner, attr, fn))
        setattr(owner, attr, timed)

    for name, obj in list(vars(draw).items()):
        if (callable(obj) and not isinstance(obj, type) and getattr(obj, "__module__", "").startswith("softgl.")
                and obj.__module__ != draw.__name__):
            wrap(draw, name, name)
    if hasattr(gl_vertex, "_array_batch"):
        wrap(gl_vertex, "_array_batch", "_array_batch")
    wrap(draw, "_lit_by_kernel", "_lit_by_kernel")
    wrap(transform_kernel, "transform", "transform")
    # recorded draws run at the flush: both are the pipeline's time
    wrap(context_mod.Context, "draw", "<Context.draw>")
    wrap(context_mod.Context, "flush", "<Context.draw>")
    wrap(framebuffer_mod.Framebuffer, "clear", "<clear>")
    try:
        yield acc
    finally:
        for owner, attr, fn in reversed(saved):
            setattr(owner, attr, fn)


def stage_times(case: Case, frames: int = 5) -> dict[str, float]:
    """Median seconds per frame spent in each stage over ``frames`` frames (after one
    warm-up frame) of ``case`` on softgl; keys are the stage function names plus
    "frame", "pipeline glue" and "GL API + Python"."""
    from benchmarks.softgl_side import SoftglEngine

    e = SoftglEngine()
    why = e.prepare(case.to_json())
    if why is not None:
        return {"n/a": 0.0}
    e.frames(1)
    per_frame: list[dict[str, float]] = []
    with _timers() as acc:
        for _ in range(frames):
            acc.clear()
            t = e.frames(1)[0]
            d = dict(acc)
            d["frame"] = t
            per_frame.append(d)
    keys = sorted({k for d in per_frame for k in d})
    med = {k: statistics.median(d.get(k, 0.0) for d in per_frame) for k in keys}
    inner = sum(v for k, v in med.items() if not k.startswith("<") and k not in ("frame", "_array_batch"))
    med["pipeline glue"] = max(med.get("<Context.draw>", 0.0) - inner, 0.0)
    outside = med.get("<Context.draw>", 0.0) + med.get("<clear>", 0.0) + med.get("_array_batch", 0.0)
    med["GL API + Python"] = max(med["frame"] - outside, 0.0)
    return med


def markdown(results: list[tuple[Case, dict[str, float]]]) -> list[str]:
    """A table: one row per stage, one column (ms and % of the frame) per case."""
    keys: list[str] = []
    for _, med in results:
        keys += [k for k in med if k not in keys]
    order = [k for k in keys if not k.startswith("<") and k not in ("frame", "pipeline glue", "GL API + Python")]
    order += ["<clear>", "pipeline glue", "GL API + Python", "<Context.draw>", "frame"]
    lines = ["| stage (function) | " + " | ".join(c.label() for c, _ in results) + " |",
             "|---|" + "---|" * len(results)]
    for k in order:
        if not any(k in med for _, med in results):
            continue
        label = {"<clear>": "glClear", "<Context.draw>": "= pipeline total (Context.draw, flush)",
                 "frame": "= frame"}.get(k, f"{CATEGORY.get(k, k)} (`{k}`)" if k in CATEGORY else k)
        cells = []
        for _, med in results:
            v, f = med.get(k), med.get("frame") or 1.0
            cells.append("" if v is None else f"{v * 1e3:.2f} ({100 * v / f:.0f}%)")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def _warm_engine(case: Case):
    """A softgl engine with ``case`` prepared and two frames drawn, or None if it cannot run."""
    from benchmarks.softgl_side import SoftglEngine

    e = SoftglEngine()
    if e.prepare(case.to_json()) is not None:
        return None
    e.frames(2)
    return e


def cprofile(case: Case, frames: int, out: Path, top: int = 30) -> str:
    """cProfile ``frames`` frames of ``case`` (after warm-up); writes the top functions by
    internal time and by cumulative time to ``out`` and returns that text."""
    e = _warm_engine(case)
    if e is None:
        return ""
    prof = cProfile.Profile()
    prof.enable()
    e.frames(frames)
    prof.disable()
    buf = io.StringIO()
    st = pstats.Stats(prof, stream=buf).strip_dirs()
    buf.write(f"# {case.label()}: {frames} frames\n")
    st.sort_stats("tottime").print_stats(top)
    st.sort_stats("cumulative").print_stats(top)
    out.write_text(buf.getvalue())
    return buf.getvalue()


def pyinstrument_tree(case: Case, frames: int, out: Path) -> str:
    """pyinstrument's call tree (a sampling profiler: time spent inside numba kernels shows on
    the Python frame that called them) over ``frames`` frames of ``case``, written to ``out``."""
    from pyinstrument import Profiler

    e = _warm_engine(case)
    if e is None:
        return ""
    prof = Profiler(interval=0.0002)
    prof.start()
    e.frames(frames)
    prof.stop()
    # show_all: keep frames below the default 1% cut too (a loaded machine spreads the samples).
    text = f"# {case.label()}: {frames} frames\n" + prof.output_text(unicode=False, color=False, show_all=True)
    out.write_text(text)
    return text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="softgl per-stage frame time")
    ap.add_argument("--frames", type=int, default=7)
    ap.add_argument("--cprofile", action="store_true")
    ap.add_argument("--pyinstrument", action="store_true")
    ap.add_argument("--phong", action="store_true", help="profile the per-pixel Phong cases too")
    args = ap.parse_args(argv)
    from dataclasses import replace

    cases = [Case(11), Case(31)]
    if args.phong:
        cases += [replace(c, shading="phong") for c in cases[:2]]
    cases += [replace(c, mode="immediate") for c in cases[:2]]
    print("\n".join(markdown([(c, stage_times(c, args.frames)) for c in cases])))
    for wanted, prefix, profile in ((args.cprofile, "profile", cprofile),
                                    (args.pyinstrument, "pyinstrument", pyinstrument_tree)):
        if not wanted:
            continue
        for c in cases:
            path = REPO / "benchmarks" / f"{prefix}_{c.triangles // 1000}k_{c.mode}_{c.shading}.txt"
            profile(c, args.frames, path)
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
