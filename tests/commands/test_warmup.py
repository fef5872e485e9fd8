"""``softgl warmup``: every numba kernel compiled into the cache, and a new process served
from it (run on a read-only install as a user without a writable home)."""
from __future__ import annotations

import importlib
import os
import sys

import pytest

from softgl.kernels.cache import COMPILING_NOTICE
from tests.kernels._readonly_install import runs

pytestmark = pytest.mark.skipif(os.environ.get("NUMBA_DISABLE_JIT", "0") != "0",
                                reason="nothing compiles with NUMBA_DISABLE_JIT")


def _kernel_names() -> list[tuple[str, str]]:
    """(module, function) of every cache=True numba function in softgl/kernels/*.py that is
    compiled on its own (inline="always" ones are compiled into their callers), read from
    the modules themselves."""
    from numba.core.dispatcher import Dispatcher

    import softgl.kernels
    names = []
    for path in sorted(os.listdir(softgl.kernels.__path__[0])):
        if not path.endswith(".py") or path.startswith("_"):
            continue
        module = importlib.import_module(f"softgl.kernels.{path[:-3]}")
        for name, obj in vars(module).items():
            if isinstance(obj, Dispatcher) and obj.py_func.__module__ == module.__name__ \
                    and obj.targetoptions.get("inline") != "always":
                names.append((path[:-3], name))
    return names


def test_warmup_caches_every_kernel():
    r = runs()
    assert r.warmup.returncode == 0, r.warmup.stderr
    assert r.warmup.stderr.splitlines() == [COMPILING_NOTICE]  # the first frame left some to compile
    cache = r.install.temp_cache
    assert f"cached in {cache} " in r.warmup.stdout
    index_files = [p.name for p in cache.glob("*/*.nbi")]
    names = _kernel_names()
    assert len(names) > 20
    missing = [f"{m}.{f}" for m, f in names if not any(n.startswith(f"{m}.{f}-") for n in index_files)]
    assert missing == []


def test_warmup_check_compiles_nothing_afterwards():
    r = runs()
    assert r.check.returncode == 0, r.check.stderr
    assert r.check.stderr == ""
    assert "a new process loads every one from the cache" in r.check.stdout


def test_a_kernel_no_scene_compiles_is_reported(tmp_path, monkeypatch):
    import numba

    from softgl.commands import warmup

    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path / "cache"))
    (tmp_path / "never_called.py").write_text(
        "import numba\n\n@numba.njit(cache=True)\ndef kernel(x):\n    return x\n\n"
        "@numba.njit\ndef uncached(x):\n    return x\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    module = importlib.import_module("never_called")
    assert warmup.uncached([("never_called.kernel", module.kernel)]) == [
        f"never_called.kernel is not in numba's cache ({module.kernel.stats.cache_path}): "
        "no warm-up scene compiles it"]
    module.kernel(1)
    assert warmup.uncached([("never_called.kernel", module.kernel)]) == []
    module.uncached(1)
    assert warmup.uncached([("never_called.uncached", module.uncached)]) == [
        "never_called.uncached is compiled anew in every process: numba.njit without cache=True"]
    sys.modules.pop("never_called", None)
