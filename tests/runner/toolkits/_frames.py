"""The toolkit reference harnesses' output: frames of possibly different sizes (a program that
resizes its window) in one .npz -- ``frames`` all frames' pixels flattened one after another
(uint8, each (H, W, 3) top row first), ``shapes`` their (H, W, 3), ``renderer`` (GL_RENDERER)."""
from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np


def save_frames(out: str | Path, images: Sequence[np.ndarray], renderer: str) -> None:
    flat = np.concatenate([im.reshape(-1) for im in images]) if images else np.zeros(0, np.uint8)
    np.savez(out, frames=flat, shapes=np.array([im.shape for im in images], np.int64).reshape(-1, 3),
             renderer=np.array(renderer))


def split_frames(flat: np.ndarray, shapes: np.ndarray) -> list[np.ndarray]:
    """``frames`` and ``shapes`` of such a file -> the frames."""
    frames, at = [], 0
    for shape in shapes:
        n = int(np.prod(shape))
        frames.append(flat[at:at + n].reshape(tuple(int(v) for v in shape)))
        at += n
    return frames


def load_frames(out: str | Path) -> tuple[list[np.ndarray], str]:
    with np.load(out) as data:
        return split_frames(data["frames"], data["shapes"]), str(data["renderer"])
