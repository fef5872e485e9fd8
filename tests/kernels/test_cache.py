"""softgl.kernels.cache: a writable numba cache wherever softgl is installed, and one line on
stderr when (and only when) the kernels compile."""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from softgl.kernels import cache
from tests.kernels._readonly_install import LEFT_RIGHT, runs


@pytest.fixture
def unwritable(tmp_path) -> Path:
    """A directory nobody, root included, can create: its parent is a regular file."""
    (tmp_path / "file").write_text("")
    return tmp_path / "file" / "__pycache__"


@pytest.fixture
def temp_root(tmp_path, monkeypatch) -> Path:
    root = tmp_path / "tmp"
    root.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(root))
    return root


def test_writable_is_tried_for_real(tmp_path, unwritable):
    assert cache.writable(tmp_path / "new" / "dir")
    assert (tmp_path / "new" / "dir").is_dir()
    assert not cache.writable(unwritable)


def test_numba_chooses_when_the_user_set_a_cache_or_the_package_is_writable(tmp_path, unwritable):
    assert cache.choose_cache_dir({"NUMBA_CACHE_DIR": "/somewhere"}, unwritable) == (None, None)
    assert cache.choose_cache_dir({}, tmp_path / "__pycache__") == (None, None)


def test_read_only_package_uses_the_user_cache(tmp_path, unwritable):
    env = {"XDG_CACHE_HOME": str(tmp_path / "xdg"), "HOME": str(tmp_path / "home")}
    assert cache.choose_cache_dir(env, unwritable) == (tmp_path / "xdg" / "softgl" / "numba", None)
    assert cache.choose_cache_dir({"HOME": str(tmp_path / "home")}, unwritable) == (
        tmp_path / "home" / ".cache" / "softgl" / "numba", None)


def test_no_writable_home_uses_a_private_temp_dir_said_once(unwritable, temp_root):
    env = {"XDG_CACHE_HOME": str(unwritable)}
    path, notice = cache.choose_cache_dir(env, unwritable)
    assert path == temp_root / f"softgl-numba-{os.getuid()}"
    assert path.stat().st_mode & 0o777 == 0o700
    assert notice is not None and str(path) in notice and "\n" not in notice
    assert cache.choose_cache_dir(env, unwritable) == (path, None)  # said once


def test_a_temp_dir_others_can_write_is_not_used(unwritable, temp_root):
    squatted = temp_root / f"softgl-numba-{os.getuid()}"
    squatted.mkdir()
    squatted.chmod(0o777)  # numba's cache files are pickles: never load them from here
    path, notice = cache.choose_cache_dir({"XDG_CACHE_HOME": str(unwritable)}, unwritable)
    assert path != squatted and path.parent == temp_root and path.stat().st_mode & 0o777 == 0o700
    assert str(path) in notice


def test_nowhere_writable_is_one_clear_error(unwritable, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(unwritable))
    with pytest.raises(RuntimeError) as info:
        cache.choose_cache_dir({"XDG_CACHE_HOME": str(unwritable)}, unwritable)
    assert str(info.value) == ("softgl: no writable directory for numba's kernel cache (the package, "
                               "~/.cache, the temporary directory): set NUMBA_CACHE_DIR to one")


def test_set_cache_dir_updates_numba_already_imported(tmp_path):
    import numba.core.config as config

    env: dict[str, str] = {}
    saved = config.CACHE_DIR
    try:
        cache.set_cache_dir(tmp_path, env)
        assert env == {"NUMBA_CACHE_DIR": str(tmp_path)} and config.CACHE_DIR == str(tmp_path)
    finally:
        config.CACHE_DIR = saved


# --------------------------------------------------------------------------- in subprocesses

_NOTICE_PROGRAM = """
import numba

@numba.njit(cache=True)
def users_own(x):      # a user's numba function compiling is not softgl's notice
    return x + 1

users_own(1)
import softgl.kernels.clear   # fill_buffers compiles at import (an explicit signature)
import os
print(softgl.kernels.clear.fill_buffers.stats.cache_misses, os.environ.get("SOFTGL_COMPILE_NOTICE"))
"""


def test_compile_notice_only_on_a_cache_miss(tmp_path):
    if os.environ.get("NUMBA_DISABLE_JIT", "0") != "0":
        pytest.skip("nothing compiles with NUMBA_DISABLE_JIT")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    env.pop("SOFTGL_COMPILE_NOTICE", None)  # tests/conftest.py turns it off for the suite
    (tmp_path / "prog.py").write_text(_NOTICE_PROGRAM)
    cold = subprocess.run([sys.executable, "prog.py"], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert cold.returncode == 0, cold.stderr
    assert cold.stderr.splitlines() == [cache.COMPILING_NOTICE]
    assert cold.stdout.split()[-1] == "0"  # said: a child process would not repeat it
    assert "})" in cold.stdout  # a miss
    warm = subprocess.run([sys.executable, "prog.py"], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert warm.returncode == 0, warm.stderr
    assert warm.stderr == ""
    assert warm.stdout.split() == ["Counter()", "None"]  # no miss, nothing said


def test_a_child_of_a_process_that_said_it_compiles_quietly(tmp_path):
    if os.environ.get("NUMBA_DISABLE_JIT", "0") != "0":
        pytest.skip("nothing compiles with NUMBA_DISABLE_JIT")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"), SOFTGL_COMPILE_NOTICE="0")
    (tmp_path / "prog.py").write_text(_NOTICE_PROGRAM)
    child = subprocess.run([sys.executable, "prog.py"], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert child.returncode == 0, child.stderr
    assert "})" in child.stdout and child.stderr == ""  # compiled, without a second notice


@pytest.fixture(scope="module")
def read_only():
    if os.environ.get("NUMBA_DISABLE_JIT", "0") != "0":
        pytest.skip("nothing is cached with NUMBA_DISABLE_JIT")
    return runs()


def test_read_only_install_renders_its_first_frame_and_says_where_the_cache_is(read_only):
    first = read_only.first_frame
    assert first.returncode == 0, first.stderr
    out = first.stdout.splitlines()
    assert out[0] == str(read_only.install.package / "__init__.py")  # the read-only copy ran
    assert out[1] == LEFT_RIGHT
    cache_line, compiling = first.stderr.splitlines()
    assert cache_line.startswith("softgl: cannot keep compiled kernels beside the package")
    assert f"caching them in {read_only.install.temp_cache} " in cache_line
    assert compiling == cache.COMPILING_NOTICE
    assert not any((read_only.install.package / "kernels").glob("__pycache__/*.nbi"))


def test_read_only_install_second_run_is_silent_from_the_cache(read_only):
    second = read_only.second_frame
    assert second.returncode == 0, second.stderr
    assert second.stdout.splitlines()[1] == LEFT_RIGHT
    assert second.stderr == ""
    assert any(read_only.install.temp_cache.glob("*/*.nbi"))
