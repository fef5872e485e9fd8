"""Where numba keeps softgl's compiled kernels, and one line on stderr while they compile.

softgl's kernels are ``cache=True`` numba functions. numba picks each one's cache directory
when the function is decorated (at import of its module): ``$NUMBA_CACHE_DIR`` if set, else
the ``__pycache__`` beside the source, else its user-wide ``~/.cache/numba``; with none
writable -- a read-only install (a Docker image, a system site-packages) run by a user
without a writable HOME -- the decoration raises ``cannot cache function ...: no locator
available``. :func:`configure` runs from ``softgl.kernels``' ``__init__``, before any kernel
module, and when the package directory is not writable and the user set no
``NUMBA_CACHE_DIR`` it sets one: ``$XDG_CACHE_HOME/softgl/numba`` (default
``~/.cache/softgl/numba``) if writable, else a private directory under the system temporary
directory, which it says once, in the process that creates it.

The first run compiles the kernels (about 20 s): numba broadcasts ``numba:compile`` exactly
when a function is not in its cache (a cache hit is loaded without the event), so a listener
on it prints :data:`COMPILING_NOTICE` once, and only then.
"""
from __future__ import annotations

import importlib
import os
import pkgutil
import stat
import sys
import tempfile
from pathlib import Path
from types import ModuleType
from typing import Mapping, MutableMapping, Optional, TextIO

CACHE_ENV = "NUMBA_CACHE_DIR"
NOTICE_ENV = "SOFTGL_COMPILE_NOTICE"
"""``0``: no compile notice. Set so once the notice is printed, so that child processes
(animation workers) do not repeat it; the test suite sets it for the processes it checks."""
COMPILING_NOTICE = "softgl: compiling its kernels, first run only (about 20 s)..."
PACKAGE_CACHE = Path(__file__).resolve().parent / "__pycache__"
"""numba's in-tree cache of the kernels (they all live in this package)."""


def writable(path: Path) -> bool:
    """Whether files can be created in ``path`` (made if missing). Tried for real, as numba
    does: ``os.access`` answers yes to root even on a read-only mount."""
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except OSError:
        return False
    return True


def user_cache_dir(environ: Mapping[str, str]) -> Optional[Path]:
    """``$XDG_CACHE_HOME/softgl/numba`` (XDG base directories; default ``~/.cache``), or
    None when there is no home directory to put it in."""
    base = environ.get("XDG_CACHE_HOME")
    if not base:
        home = environ.get("HOME")
        if not home:
            try:
                home = str(Path.home())  # the passwd entry
            except (RuntimeError, KeyError):
                return None
        base = str(Path(home) / ".cache")
    return Path(base) / "softgl" / "numba"


def temporary_cache_dir() -> tuple[Path, bool]:
    """(a private per-user cache directory under the temporary directory, whether it was
    just made). numba's cache files are pickles, loaded as code: a directory someone else
    owns or can write into (a name squatted in a shared /tmp) is never used; a fresh
    ``mkdtemp`` directory replaces it."""
    uid = os.getuid() if hasattr(os, "getuid") else 0
    try:
        path = Path(tempfile.gettempdir()) / f"softgl-numba-{uid}"
        try:
            path.mkdir(mode=0o700)
            created = True
        except FileExistsError:
            created = False
        st = path.lstat()
        if stat.S_ISDIR(st.st_mode) and st.st_uid == uid and not st.st_mode & 0o022 and writable(path):
            return path, created
        return Path(tempfile.mkdtemp(prefix="softgl-numba-")), True
    except OSError:  # includes gettempdir's "No usable temporary directory"
        raise RuntimeError(f"softgl: no writable directory for numba's kernel cache (the package, "
                           f"~/.cache, the temporary directory): set {CACHE_ENV} to one") from None


def choose_cache_dir(environ: Mapping[str, str], package_cache: Path = PACKAGE_CACHE
                     ) -> tuple[Optional[Path], Optional[str]]:
    """(the directory to set NUMBA_CACHE_DIR to, or None to leave numba's own choice; the line
    to print, or None)."""
    if environ.get(CACHE_ENV) or environ.get("NUMBA_DISABLE_JIT", "0") not in ("", "0"):
        return None, None
    if writable(package_cache):
        return None, None
    user = user_cache_dir(environ)
    if user is not None and writable(user):
        return user, None
    tmp, created = temporary_cache_dir()
    where = f"beside the package ({package_cache.parent}) or in {user}" if user else \
        f"beside the package ({package_cache.parent}) and there is no home directory"
    notice = (f"softgl: cannot keep compiled kernels {where}; caching them in {tmp} until it "
              f"is cleared (set {CACHE_ENV} to a writable directory to keep them)")
    return tmp, notice if created else None


def set_cache_dir(path: Path, environ: MutableMapping[str, str] = os.environ) -> None:
    """Point numba's cache at ``path``: the environment (numba re-reads it before compiling,
    and child processes inherit it) and numba's config if numba is already imported."""
    environ[CACHE_ENV] = str(path)
    config = sys.modules.get("numba.core.config")
    if config is not None:
        config.CACHE_DIR = str(path)


def compile_notice(stream: Optional[TextIO] = None):
    """A numba ``numba:compile`` listener printing COMPILING_NOTICE on the first softgl
    function numba compiles in this process (user code's own numba functions are not
    softgl's); ``stream`` defaults to sys.stderr at the time of printing."""
    from numba.core import event

    class CompileNotice(event.Listener):
        shown = os.environ.get(NOTICE_ENV) == "0"  # off, or said by the parent process

        def on_start(self, ev) -> None:
            py_func = getattr(ev.data.get("dispatcher"), "py_func", None)
            if not self.shown and getattr(py_func, "__module__", "").startswith("softgl."):
                self.shown = True
                os.environ[NOTICE_ENV] = "0"
                print(COMPILING_NOTICE, file=stream if stream is not None else sys.stderr, flush=True)

        def on_end(self, ev) -> None:
            pass

    return CompileNotice()


def import_kernels() -> list[ModuleType]:
    """Import every kernel module: the kernels with explicit signatures compile (or load from
    the cache) now. A parent process does this before starting workers, so that it, not each
    worker, compiles them and says so."""
    import softgl.kernels as package

    return [importlib.import_module(f"{package.__name__}.{info.name}")
            for info in pkgutil.iter_modules(package.__path__)]


_configured = False


def configure() -> None:
    """Choose the cache directory and install the compile notice; once per process, before
    the first kernel module is imported."""
    global _configured
    if _configured:
        return
    _configured = True
    numba_config = sys.modules.get("numba.core.config")
    if getattr(numba_config, "CACHE_DIR", ""):  # set in code after importing numba
        path, notice = None, None
    else:
        path, notice = choose_cache_dir(os.environ)
    if path is not None:
        set_cache_dir(path)
    if notice:
        print(notice, file=sys.stderr, flush=True)
    from numba.core import event

    event.register("numba:compile", compile_notice())
