"""softgl.output.images: every output is complete or absent, and never destroys the old file."""
from __future__ import annotations

import os
import stat
import subprocess

import numpy as np
import pytest

from softgl.output.images import OutputError, replacing, save_image, save_text
from tests.conformance._requires import unavailable


def _leftovers(directory):
    return sorted(p.name for p in directory.iterdir() if ".partial" in p.name)


def test_png_is_written_with_the_users_permissions(tmp_path):
    image = np.zeros((4, 6, 3), np.uint8)
    image[0, 0] = (255, 0, 0)
    path = save_image(image, tmp_path / "a.png")
    from PIL import Image

    with Image.open(path) as im:
        assert im.size == (6, 4) and im.getpixel((0, 0)) == (255, 0, 0)
    mask = os.umask(0o022)
    os.umask(mask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~mask  # not mkstemp's 0600
    assert _leftovers(tmp_path) == []


def test_a_failed_write_keeps_the_old_file(tmp_path):
    target = tmp_path / "keep.txt"
    target.write_text("old")
    with pytest.raises(KeyboardInterrupt):
        with replacing(target) as temporary:
            temporary.write_text("half of the new")
            raise KeyboardInterrupt
    assert target.read_text() == "old"
    assert _leftovers(tmp_path) == []


def test_an_empty_result_is_an_error_and_keeps_the_old_file(tmp_path):
    target = tmp_path / "keep.txt"
    target.write_text("old")
    with pytest.raises(OutputError, match="keep.txt"):
        with replacing(target):
            pass
    assert target.read_text() == "old" and _leftovers(tmp_path) == []


def test_an_unwritable_directory_names_the_target(tmp_path):
    directory = tmp_path / "ro"
    directory.mkdir()
    # chattr +i: immutable even for root, who ignores permission bits.
    if subprocess.run(["chattr", "+i", str(directory)], capture_output=True).returncode != 0:
        unavailable("chattr +i (e2fsprogs) does not work on this file system")
    try:
        with pytest.raises(OutputError, match=r"cannot write .*ro/a\.png"):
            save_image(np.zeros((2, 2, 3), np.uint8), directory / "a.png")
        with pytest.raises(OutputError, match=r"cannot write .*index\.html"):
            save_text("<p>", directory / "index.html")
    finally:
        subprocess.run(["chattr", "-i", str(directory)], check=True)
    assert list(directory.iterdir()) == []


def test_unknown_extension_is_refused_before_anything_is_written(tmp_path):
    with pytest.raises(ValueError, match="image format"):
        save_image(np.zeros((2, 2, 3), np.uint8), tmp_path / "a.nope")
    assert list(tmp_path.iterdir()) == []
