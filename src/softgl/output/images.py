"""Writing files: one way, so every command writes them the same way.

Every output (PNG frames, the gallery, GIF, MP4) is written to a temporary name beside its
target and renamed over it only once it is complete, so an interrupted or failed write never
leaves a broken file, and never destroys the file that was there before.
"""
from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import Any, Iterator

import numpy as np


class OutputError(OSError):
    """An output file could not be written; the message names the file and the reason."""


@contextlib.contextmanager
def replacing(path) -> Iterator[Path]:
    """A fresh temporary path beside ``path`` (same extension, so writers that go by the
    extension still know the format); renamed to ``path`` when the block completes, deleted
    when it raises (KeyboardInterrupt included). The directory is created if missing."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".partial{path.suffix}", dir=path.parent)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
    os.close(fd)
    temporary = Path(name)
    os.chmod(temporary, 0o666 & ~_umask())  # mkstemp's 0600 would otherwise stay on the output
    try:
        yield temporary
        if temporary.stat().st_size == 0:
            raise OutputError(f"cannot write {path}: the writer produced nothing")
        try:
            os.replace(temporary, path)
        except OSError as exc:
            raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
    except BaseException:
        with contextlib.suppress(OSError):
            temporary.unlink()
        raise


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def save_image(image: Any, path) -> Path:
    """Save an image, a (H, W, 3|4) uint8 array (top row first) or a PIL image; the format
    follows the file's extension."""
    from PIL import Image

    path = Path(path)
    picture = image if isinstance(image, Image.Image) else Image.fromarray(np.ascontiguousarray(image))
    fmt = Image.registered_extensions().get(path.suffix.lower())
    if fmt is None:
        raise ValueError(f"cannot tell the image format of {str(path)!r} from its extension")
    with replacing(path) as temporary:
        picture.save(temporary, format=fmt)
    return path


def save_text(text: str, path) -> Path:
    """Write a text file (UTF-8) the same way."""
    path = Path(path)
    with replacing(path) as temporary:
        temporary.write_text(text, encoding="utf-8")
    return path
