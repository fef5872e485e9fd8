"""``make bench``: softgl vs Mesa llvmpipe on the same scenes, measured side by side.

    .venv/bin/python benchmarks/run.py            # full run (~2-4 minutes on 2 cores)
    .venv/bin/python benchmarks/run.py --quick    # fewer repeats, ~1 minute
    .venv/bin/python benchmarks/run.py --profile  # also cProfile the 6k/57k frames

Method: every engine renders the same :class:`scenes.Case` -- softgl in this process,
Mesa (OSMesa/llvmpipe through PyOpenGL) in worker subprocesses, one with llvmpipe's
default thread count and one with LP_NUM_THREADS=1 (read by llvmpipe at context
creation, hence a separate process). After warm-up frames the engines take turns, one
frame each per round (the order rotating), and the median of the rounds is reported.
A frame is glClear .. glFinish (the image is then in the colour buffer on both); the
"+glReadPixels" rows add reading the RGBA8 image back to the application.

Prints the table and writes it as Markdown to benchmarks/latest.md.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Sequence

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

from benchmarks.mesa_side import MesaWorker  # noqa: E402
from benchmarks.scenes import Case  # noqa: E402

LATEST = REPO / "benchmarks" / "latest.md"

TEAPOT_6K = Case(11)
TEAPOT_57K = Case(31)
MILLION = Case(500, 1920, 1080, mesh="sphere")
# The small-draw cases of issue 11 (what classroom programs draw): many GLUT solids a frame.
SPHERES = Case(100, mesh="glut_spheres")
CUBES = Case(400, mesh="glut_cubes")
EIGHT_LIGHTS = Case(250, mesh="glut_8_lights")


@dataclass
class Settings:
    """Repeat counts: ``repeats`` rounds at most, fewer when a case would take longer than
    ``budget`` seconds (never fewer than ``min_repeats``)."""

    warmup: int = 5
    repeats: int = 31
    min_repeats: int = 3
    budget: float = 8.0
    subprocess_runs: int = 3


QUICK = Settings(warmup=1, repeats=5, min_repeats=3, budget=3.0, subprocess_runs=2)
TINY = Settings(warmup=1, repeats=1, min_repeats=1, budget=0.0, subprocess_runs=1)


@dataclass
class Row:
    """One measured case: per-engine list of frame times (s) or the reason it did not run."""

    label: str
    case: Case
    times: dict[str, list[float] | str] = field(default_factory=dict)
    target: str = ""
    check: Callable[["Row"], bool | None] | None = None

    def median(self, engine: str) -> float | None:
        t = self.times.get(engine)
        return statistics.median(t) if isinstance(t, list) and t else None

    def ratio(self, engine: str, ref: str) -> float | None:
        a, b = self.median(engine), self.median(ref)
        return a / b if a is not None and b else None


# --------------------------------------------------------------------------- measuring

def measure(engines: Sequence[Any], case: Case, s: Settings, log: Callable[[str], None]) -> dict[str, list[float] | str]:
    """Prepare ``case`` on every engine, warm up, then alternate one frame per engine per
    round; returns {engine name: frame times (s)} or {engine name: why it did not run}."""
    out: dict[str, list[float] | str] = {}
    ready = []
    for e in engines:
        why = e.prepare(case.to_json())
        if why is not None:
            out[e.name] = f"n/a ({why})"
            continue
        try:
            e.frames(s.warmup)
        except Exception as exc:
            out[e.name] = f"n/a ({type(exc).__name__}: {exc})"
            continue
        ready.append(e)
        out[e.name] = []
    if not ready:
        return out
    # Estimate the cost of a round from one more frame each, to fit the budget.
    first = {e.name: e.frames(1)[0] for e in ready}
    per_round = sum(first.values())
    rounds = max(s.min_repeats, min(s.repeats, int(s.budget / max(per_round, 1e-9))))
    for e in ready:
        out[e.name] = [first[e.name]] if s.repeats > 1 else []
    for r in range(rounds - (1 if s.repeats > 1 else 0)):
        k = r % len(ready)
        for e in ready[k:] + ready[:k]:     # rotate who goes first
            out[e.name].append(e.frames(1)[0])  # type: ignore[union-attr]
    log(f"  {case.label()}: " + ", ".join(
        f"{n} {statistics.median(t) * 1e3:.1f} ms" if isinstance(t, list) else f"{n} {t}"
        for n, t in out.items()))
    return out


def _fmt_ms(v: float | None) -> str:
    return "n/a" if v is None else (f"{v * 1e3:.1f}" if v < 10 else f"{v * 1e3:.0f}")


def _fmt_x(v: float | None) -> str:
    return "n/a" if v is None else f"{v:.2f}x"


def _cell(row: Row, engine: str) -> str:
    t = row.times.get(engine)
    if isinstance(t, str):
        return "n/a (not implemented)" if "GL_PHONG_SOFTGL" in t or "GLError" in t or "NotImplemented" in t else t
    return _fmt_ms(row.median(engine))


def _verdict(ok: bool | None) -> str:
    return "" if ok is None else ("yes" if ok else "**no**")


# --------------------------------------------------------------------------- subprocess probes

_STARTUP_SCRIPT = r"""
import os, sys, time, json
sys.path.insert(0, {repo!r})
engine = sys.argv[1]
if engine == "softgl":
    import softgl
    from softgl import GL, GLU
    from benchmarks.scenes import Case, prepare
    ctx = softgl.Context(640, 480)
    prepare(Case(11), GL, GLU).frame()
    done = time.time()
elif engine == "mesa":
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    from OpenGL import GL, GLU
    from benchmarks.mesa_side import MesaContext
    from benchmarks.scenes import Case, prepare
    c = MesaContext(640, 480)
    prepare(Case(11), GL, GLU).frame()
    done = time.time()
else:
    done = time.time()
print(json.dumps({{"elapsed": done - float(os.environ["BENCH_T0"])}}))
"""


def startup(engine: str, runs: int) -> float:
    """Median seconds from spawning ``python`` to the first 6.4k-triangle teapot frame being
    in the colour buffer ("none": an empty interpreter). One untimed run first warms the
    numba and OS caches."""
    script = _STARTUP_SCRIPT.format(repo=str(REPO))
    times = []
    for i in range(runs + 1):
        env = dict(os.environ, BENCH_T0=repr(time.time()))
        r = subprocess.run([sys.executable, "-c", script, engine], env=env, capture_output=True,
                           text=True, check=True, cwd=str(REPO))
        if i:
            times.append(json.loads(r.stdout.strip().splitlines()[-1])["elapsed"])
    return statistics.median(times)


_MEMORY_SCRIPT = r"""
import os, sys, json, resource
sys.path.insert(0, {repo!r})

def hwm_kb():
    # VmHWM: this process's own peak RSS. ru_maxrss is also reported, but Linux carries the
    # forking parent's peak into it across exec, so it over-reports when the parent is big.
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss

import softgl
from softgl import GL, GLU
from benchmarks.scenes import Case, prepare
case = Case.from_json(json.loads(sys.argv[1]))
ctx = softgl.Context(case.width, case.height)
base = hwm_kb()
p = prepare(case, GL, GLU)
p.frame(); p.frame()
print(json.dumps({{"import_kb": base, "peak_kb": hwm_kb(), "vertex_bytes": p.mesh.nbytes,
                   "ru_maxrss_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}}))
"""


def memory(case: Case) -> dict[str, float]:
    """Peak RSS (MB, /proc VmHWM) of a fresh process importing softgl and rendering two
    frames of ``case``, its getrusage ru_maxrss, the budget 2 (framebuffer + vertex data)
    + 200 MB, and the peak right after import + context creation."""
    r = subprocess.run([sys.executable, "-c", _MEMORY_SCRIPT.format(repo=str(REPO)), json.dumps(case.to_json())],
                       capture_output=True, text=True, check=True, cwd=str(REPO))
    d = json.loads(r.stdout.strip().splitlines()[-1])
    fb = case.width * case.height * (4 + 4)   # RGBA8 colour + 32-bit word per depth sample
    mb = 1024 * 1024
    return {"peak_mb": d["peak_kb"] / 1024, "import_mb": d["import_kb"] / 1024,
            "ru_maxrss_mb": d["ru_maxrss_kb"] / 1024,
            "data_mb": (fb + d["vertex_bytes"]) / mb,
            "budget_mb": (2 * (fb + d["vertex_bytes"]) + 200 * mb) / mb}


# --------------------------------------------------------------------------- machine

def machine(mesa_info: dict[str, Any]) -> list[str]:
    """Lines describing the machine and the software versions."""
    import numba
    import numpy
    import OpenGL

    import softgl

    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    commit = ""
    try:
        commit = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        commit += " + uncommitted changes" if dirty else ""
    except OSError:
        pass
    return [
        f"CPU: {cpu}, {os.cpu_count()} logical cores ({platform.machine()}, Linux {platform.release()})",
        f"Python {platform.python_version()}, numpy {numpy.__version__}, numba {numba.__version__} "
        f"({numba.config.NUMBA_NUM_THREADS} threads), PyOpenGL {OpenGL.__version__}",
        f"Mesa: {mesa_info.get('version', '?')}, {mesa_info.get('renderer', '?')}",
        f"softgl {softgl.__version__} at {commit or '?'}",
    ]


# --------------------------------------------------------------------------- report

def linear_fit(xs: Sequence[float], ys: Sequence[float]) -> tuple[float, float, float]:
    """Least-squares y = a + b x; returns (a, b, worst |residual| / y)."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else 0.0
    a = my - b * mx
    worst = max(abs(y - (a + b * x)) / y for x, y in zip(xs, ys))
    return a, b, worst


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats (about a minute)")
    ap.add_argument("--tiny", action="store_true", help="1 repeat of tiny scenes (the smoke test)")
    ap.add_argument("--profile", action="store_true", help="also run benchmarks/stage_profile.py --cprofile --pyinstrument")
    ap.add_argument("--out", type=Path, default=LATEST, help="where to write the Markdown table")
    ap.add_argument("--no-single-thread", action="store_true", help="skip the LP_NUM_THREADS=1 Mesa")
    args = ap.parse_args(argv)
    s = TINY if args.tiny else QUICK if args.quick else Settings()
    t_start = time.perf_counter()

    def log(msg: str) -> None:
        print(msg, flush=True)

    if args.tiny:
        # The smoke test: every code path, on scenes small enough to take seconds.
        small = dict(width=64, height=48)
        t6, t57, big = Case(3, **small), Case(4, **small), Case(8, 96, 54, mesh="sphere")
        small_draws = (Case(4, mesh="glut_spheres", **small), Case(8, mesh="glut_cubes", **small),
                       Case(12, mesh="glut_8_lights", **small))
        tri_counts, resolutions = (3, 4), ((32, 24), (64, 48))
    else:
        t6, t57, big = TEAPOT_6K, TEAPOT_57K, MILLION
        small_draws = (SPHERES, CUBES, EIGHT_LIGHTS)
        tri_counts, resolutions = (6, 11, 21, 31), ((320, 240), (640, 480), (1280, 960), (1920, 1440))

    from benchmarks.softgl_side import SoftglEngine

    sg = SoftglEngine()
    workers = [MesaWorker()]
    if not args.no_single_thread:
        workers.append(MesaWorker(threads=1))
    try:
        info = workers[0].info()
        mach = machine(info)
        for line in mach:
            log(line)
        engines = [sg] + workers
        names = [e.name for e in engines]
        rows: list[Row] = []

        def row(label: str, case: Case, target: str, check=None, which=engines) -> Row:
            r = Row(label, case, measure(which, case, s, log), target, check)
            rows.append(r)
            return r

        def le(ref: str, factor: float):
            return lambda r: (None if r.ratio("softgl", ref) is None else r.ratio("softgl", ref) <= factor)

        both = lambda r: (None if r.ratio("softgl", "mesa") is None else  # noqa: E731
                          r.ratio("softgl", "mesa") <= 1.0 and (r.ratio("softgl", "mesa-1t") or 0) <= 1.0)
        log("small draws:")
        for c in small_draws:
            row(c.label(), c, "<= 1.0x llvmpipe", le("mesa", 1.0))
        log("main cases:")
        for name, c in (("teapot 6k", t6), ("teapot 57k", t57)):
            row(f"{name}, glDrawElements, Gouraud", c, "<= 1.0x llvmpipe (both)", both)
        for name, c in (("teapot 6k", t6), ("teapot 57k", t57)):
            row(f"{name}, glDrawElements, Gouraud, +glReadPixels", replace(c, readback=True),
                "(informational)", None)
        for name, c in (("teapot 6k", t6), ("teapot 57k", t57)):
            row(f"{name}, immediate mode, Gouraud", replace(c, mode="immediate"), "<= 0.5x llvmpipe", le("mesa", 0.5))
        for name, c in (("teapot 6k", t6), ("teapot 57k", t57)):
            row(f"{name}, glDrawElements, per-pixel Phong", replace(c, shading="phong"), "<= 1.5x llvmpipe",
                le("mesa", 1.5))
        r1m = row(f"sphere {big.triangles:,} tris at {big.width}x{big.height}, Gouraud", big,
                  "softgl < 1 s/frame", lambda r: None if r.median("softgl") is None else r.median("softgl") < 1.0)

        log("scaling:")
        scale_engines = [sg, workers[0]]
        by_count = [(Case(n, t6.width, t6.height), measure(scale_engines, Case(n, t6.width, t6.height), s, log))
                    for n in tri_counts]
        by_res = [(Case(t6.subdivisions, w, h), measure(scale_engines, Case(t6.subdivisions, w, h), s, log))
                  for (w, h) in resolutions]

        log("startup and memory (subprocesses):")
        start = {e: startup(e, s.subprocess_runs) for e in ("none", "softgl", "mesa")}
        log(f"  startup: " + ", ".join(f"{k} {v:.2f} s" for k, v in start.items()))
        mem = [(c, memory(c)) for c in (t57, big)]
        for c, m in mem:
            log(f"  memory {c.label()}: peak {m['peak_mb']:.0f} MB, budget {m['budget_mb']:.0f} MB")

        log("stage breakdown (softgl):")
        from benchmarks import stage_profile
        stages = [(c, stage_profile.stage_times(c, frames=max(1, min(5, s.repeats)))) for c in (t6, t57)]
    finally:
        for w in workers:
            w.close()

    # ---- tables
    md: list[str] = ["# softgl benchmark results", "",
                     f"`make bench` ({'--tiny' if args.tiny else '--quick' if args.quick else 'full'}), "
                     f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.", ""]
    md += [f"- {line}" for line in mach] + [""]
    md += ["Median frame time in ms (glClear .. glFinish; softgl's draws are synchronous). "
           "`mesa` = llvmpipe with its default thread count, `mesa-1t` = LP_NUM_THREADS=1; "
           "engines alternate frame by frame after warm-up.", ""]
    hdr = ["case"] + names + [f"softgl/{n}" for n in names[1:]] + ["target", "met", "n"]
    md += ["| " + " | ".join(hdr) + " |", "|" + "---|" * len(hdr)]
    for r in rows:
        n_rep = len(r.times["softgl"]) if isinstance(r.times.get("softgl"), list) else 0
        cells = [r.label] + [_cell(r, n) for n in names] + [_fmt_x(r.ratio("softgl", n)) for n in names[1:]]
        cells += [r.target, _verdict(r.check(r) if r.check else None), str(n_rep)]
        md.append("| " + " | ".join(cells) + " |")
    md += ["", "## Scaling (softgl and llvmpipe, default threads)", "",
           "| case | softgl ms | mesa ms | softgl/mesa |", "|---|---|---|---|"]
    for c, t in by_count + by_res:
        r = Row("", c, t)
        md.append(f"| {c.label()} | {_cell(r, 'softgl')} | {_cell(r, 'mesa')} | {_fmt_x(r.ratio('softgl', 'mesa'))} |")
    for what, data, unit, xs in (("triangles", by_count, "ms per 1k triangles", [c.triangles / 1e3 for c, _ in by_count]),
                                 ("pixels", by_res, "ms per megapixel", [c.width * c.height / 1e6 for c, _ in by_res])):
        ys = [Row("", c, t).median("softgl") for c, t in data]
        if all(y is not None for y in ys) and len(xs) > 1:
            a, b, worst = linear_fit(xs, [y * 1e3 for y in ys])  # type: ignore[operator]
            md.append(f"\nsoftgl vs {what}: t = {a:.1f} ms + {b:.3f} {unit} "
                      f"(worst deviation from the line {worst * 100:.0f}%).")
    md += ["", "## Start-up and memory (fresh processes)", "",
           "| measure | value | target | met |", "|---|---|---|---|",
           f"| python -c (empty interpreter) | {start['none']:.2f} s | | |",
           f"| import softgl + first 6.4k teapot frame, numba cache warm | {start['softgl']:.2f} s | < 1.5 s | "
           f"{_verdict(start['softgl'] < 1.5)} |",
           f"| import PyOpenGL + OSMesa context + first frame (reference) | {start['mesa']:.2f} s | | |"]
    for c, m in mem:
        md.append(f"| peak RSS (VmHWM), {c.label()} | {m['peak_mb']:.0f} MB (after import: {m['import_mb']:.0f} MB; "
                  f"ru_maxrss {m['ru_maxrss_mb']:.0f} MB; "
                  f"framebuffer + vertex data {m['data_mb']:.0f} MB) | < {m['budget_mb']:.0f} MB | "
                  f"{_verdict(m['peak_mb'] < m['budget_mb'])} |")
    md += ["", "## Where softgl's frame time goes (stage timers, median ms per frame)", ""]
    md += stage_profile.markdown(stages)
    md += ["", f"Total benchmark time: {time.perf_counter() - t_start:.0f} s."]
    text = "\n".join(md) + "\n"
    print()
    print(text)
    args.out.write_text(text)
    print(f"wrote {args.out}")
    if args.profile:
        subprocess.run([sys.executable, str(REPO / "benchmarks" / "stage_profile.py"), "--cprofile", "--pyinstrument"],
                       check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
