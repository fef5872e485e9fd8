"""softgl installed read-only and run by a user with no writable home, for real: the package
and HOME are in a directory the process cannot write, and only TMPDIR is writable. Root writes
through any mode bits, so as root the directory is a read-only bind mount in a private mount
namespace (``unshare --mount``), or, where mounting is not allowed (an unprivileged container),
the run is as ``nobody`` (setpriv) on a tree of mode a-w; as any other user, mode a-w. One cold
compile serves the tests of softgl.kernels.cache and ``softgl warmup``."""
from __future__ import annotations

import functools
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import softgl

# Clear colour (0.2, 0.4, 0.6) and a red quad over the left half of a 32x32 window. Pixel
# centres sit at x + 0.5, so columns 0..15 are inside the quad and 16..31 outside; colours
# convert to 8 bits as round(c * 255) (GL 2.1 section 2.14.9): 51, 102, 153.
FRAME_PROGRAM = """
import softgl
from softgl.GL import *
print(softgl.__file__)
with softgl.Context(32, 32) as ctx:
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 0.0, 0.0)
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (0, -1), (0, 1), (-1, 1)):
        glVertex2f(x, y)
    glEnd()
    glFinish()
    image = ctx.image()
    print(sorted({tuple(int(c) for c in p) for p in image[:, :16].reshape(-1, 3)}),
          sorted({tuple(int(c) for c in p) for p in image[:, 16:].reshape(-1, 3)}))
"""
LEFT_RIGHT = "[(255, 0, 0)] [(51, 102, 153)]"

# as root: make $0 read-only in a new mount namespace, then run the command
_READ_ONLY_MOUNT = 'mount --bind "$0" "$0" && mount -o remount,ro,bind "$0" "$0" && exec "$@"'
NOBODY = 65534


@dataclass
class Install:
    read_only: Path  # holds site/ (the softgl package) and home/ (HOME)
    tmp: Path        # TMPDIR, the only writable place
    how: str         # "mount", "nobody" or "chmod" (see the module's docstring)

    @property
    def root(self) -> Path:
        return self.read_only / "site"

    @property
    def home(self) -> Path:
        return self.read_only / "home"

    @property
    def package(self) -> Path:
        return self.root / "softgl"

    @property
    def temp_cache(self) -> Path:
        return self.tmp / f"softgl-numba-{NOBODY if self.how == 'nobody' else os.getuid()}"

    def command(self, *args: str) -> list[str]:
        cmd = [sys.executable, *args]
        if self.how == "mount":
            return [shutil.which("unshare") or "unshare", "--mount", "sh", "-c", _READ_ONLY_MOUNT,
                    str(self.read_only), *cmd]
        if self.how == "nobody":
            return [shutil.which("setpriv") or "setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}",
                    "--clear-groups", *cmd]
        return cmd

    def run(self, *args: str) -> subprocess.CompletedProcess:
        """``python args...`` as the user of this install (no NUMBA_CACHE_DIR, no XDG dirs)."""
        env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(self.home),
               "TMPDIR": str(self.tmp), "PYTHONPATH": str(self.root), "SOFTGL_HEADLESS": "1"}
        return subprocess.run(self.command(*args), env=env, capture_output=True, text=True,
                              timeout=900, cwd=self.tmp)


def _read_only_tree(path: Path) -> None:
    for dirpath, dirnames, filenames in os.walk(path):
        for name in filenames:
            os.chmod(Path(dirpath) / name, 0o444)
        os.chmod(dirpath, 0o555)


def make_install() -> Install:
    base = Path(tempfile.mkdtemp(prefix="softgl-readonly-"))
    read_only, tmp = base / "ro", base / "tmp"
    root = read_only / "site"
    root.mkdir(parents=True)
    shutil.copytree(Path(softgl.__file__).parent, root / "softgl",
                    ignore=shutil.ignore_patterns("__pycache__"))
    (root / "program.py").write_text(FRAME_PROGRAM)
    (read_only / "home").mkdir()
    tmp.mkdir()
    if os.geteuid() != 0:
        _read_only_tree(read_only)
        return Install(read_only, tmp, "chmod")
    install = Install(read_only, tmp, "mount")
    probe = install.run("-c", "import os; open(os.path.join(os.environ['HOME'], 'x'), 'w')")
    if "Read-only file system" in probe.stderr:
        return install
    # no mount namespace here: an unprivileged user on an a-w tree
    base.chmod(0o755)
    tmp.chmod(0o1777)
    _read_only_tree(read_only)
    install = Install(read_only, tmp, "nobody")
    probe = install.run("-c", "import numba, numpy")
    assert probe.returncode == 0, (
        "running as root without mount namespaces: cannot run Python as nobody to test a "
        f"read-only install ({probe.stderr.strip()[-300:]})")
    return install


@dataclass
class Runs:
    install: Install
    first_frame: subprocess.CompletedProcess
    second_frame: subprocess.CompletedProcess
    warmup: subprocess.CompletedProcess
    check: subprocess.CompletedProcess


@functools.lru_cache(maxsize=None)
def runs() -> Runs:
    """A first frame (cold: compiles), a second frame, ``softgl warmup`` and ``softgl warmup
    --check`` on one read-only install, in that order."""
    inst = make_install()
    program = str(inst.root / "program.py")
    first = inst.run(program)
    second = inst.run(program)
    warm = inst.run("-m", "softgl", "warmup")
    check = inst.run("-m", "softgl", "warmup", "--check")
    return Runs(inst, first, second, warm, check)


def cleanup() -> None:
    if runs.cache_info().currsize:
        base = runs().install.tmp.parent
        for dirpath, _, _ in os.walk(base):
            os.chmod(dirpath, stat.S_IRWXU)
        shutil.rmtree(base, ignore_errors=True)


import atexit  # noqa: E402

atexit.register(cleanup)
