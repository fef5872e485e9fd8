"""Animations: render frames of a scene (optionally in parallel processes) and write
them as an animated GIF (imageio's Pillow plugin) or an MP4 (imageio-ffmpeg).

Frames are (H, W, 3) uint8 arrays, top row first. Frame k of N is rendered on a
fresh softgl.Context by ``scene(GL, GLU, GLUT, k / N)``: nothing carries over from
one frame to the next, so frame k has the same pixels whichever process renders
it and whatever ``jobs`` is.
"""
from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
import time
from pathlib import Path
from types import ModuleType
from typing import Any, Callable, Iterable, Iterator, Optional, TextIO

import numpy as np

SceneFn = Callable[[ModuleType, ModuleType, Any, float], None]
"""``scene(GL, GLU, GLUT, t)`` drawing one frame at phase t in [0, 1)."""

FORMATS = (".gif", ".mp4")
"""Animation file types :func:`write_animation` knows (by extension)."""


# --------------------------------------------------------------------------- progress


class ProgressBar:
    """A one-line text progress bar, ``label [#####.....] k/N  fps``, on ``stream``.

    On a terminal the line is redrawn in place (carriage return) at every update;
    on anything else (a pipe, a log file) only the final state is written, once, so
    logs do not fill with carriage returns.
    """

    def __init__(self, total: int, label: str = "frames", stream: Optional[TextIO] = None, width: int = 30):
        self.total = max(0, int(total))
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.done = 0
        self.start = time.monotonic()
        isatty = getattr(self.stream, "isatty", None)
        self.interactive = bool(isatty and isatty())
        self._closed = False
        if self.interactive:
            self._draw(end="")

    def line(self) -> str:
        """The bar as text (no carriage return or newline)."""
        frac = self.done / self.total if self.total else 1.0
        filled = int(round(frac * self.width))
        elapsed = max(time.monotonic() - self.start, 1e-9)
        rate = self.done / elapsed
        return (f"{self.label} [{'#' * filled}{'.' * (self.width - filled)}] "
                f"{self.done}/{self.total}  {rate:.1f}/s")

    def _draw(self, end: str) -> None:
        self.stream.write("\r" + self.line() + end if self.interactive else self.line() + end)
        self.stream.flush()

    def update(self, n: int = 1) -> None:
        """Count ``n`` more items done."""
        self.done = min(self.total, self.done + n)
        if self.interactive:
            self._draw(end="")

    def close(self) -> None:
        """Finish the line (the final state ends with a newline)."""
        if self._closed:
            return
        self._closed = True
        self._draw(end="\n")


# --------------------------------------------------------------------------- rendering


def render_frame(scene: SceneFn, k: int, frames: int, width: int, height: int) -> np.ndarray:
    """Frame ``k`` of ``frames`` (t = k / frames) of ``scene`` on a fresh softgl.Context
    of width x height: an (height, width, 3) uint8 array, top row first."""
    import softgl
    from softgl import GL, GLU, GLUT

    ctx = softgl.Context(width, height)
    scene(GL, GLU, GLUT, k / frames)
    GL.glFinish()
    return np.ascontiguousarray(np.asarray(ctx.image())[..., :3], dtype=np.uint8)


def _render_task(task: tuple[SceneFn, int, int, int, int]) -> np.ndarray:
    return render_frame(*task)


def _process_state() -> dict[str, Any]:
    """The process-wide state a frame's pixels can depend on besides (scene, k, N):
    freeglut's teapot normals are evaluated at the size of the process's *first*
    glutSolidTeapot (softgl.geometry.glut_shapes mirrors that, ~1 ulp), so a worker
    must start from the parent's record of it to draw the same teapot."""
    from softgl.geometry import glut_shapes

    return {"first_teapot_size": dict(glut_shapes._FIRST_TEAPOT_SIZE)}


def _init_worker(state: dict[str, Any], threads: int) -> None:
    import signal

    from softgl.geometry import glut_shapes

    # Ctrl-C reaches the whole process group: the parent alone handles it (it terminates the
    # pool and removes the partial file); workers dying of it would print a traceback each.
    signal.signal(signal.SIGINT, signal.SIG_IGN)

    glut_shapes._FIRST_TEAPOT_SIZE.clear()
    glut_shapes._FIRST_TEAPOT_SIZE.update(state["first_teapot_size"])
    try:  # the numba kernels' own threads: share the cores between the workers
        import numba

        numba.set_num_threads(max(1, min(threads, numba.config.NUMBA_NUM_THREADS)))
    except Exception:  # pragma: no cover - numba without a threading layer
        pass


def _pool_context() -> multiprocessing.context.BaseContext:
    # spawn, not fork: numba's parallel kernels may have started GNU OpenMP threads in
    # this process, and forking after that aborts the child ("fork() called from a
    # process already using GNU OpenMP"). spawn skips re-running a package's
    # __main__.py, so ``python -m softgl`` is safe too.
    return multiprocessing.get_context("spawn")


def iter_frames(scene: SceneFn, frames: int, width: int, height: int, jobs: int = 1) -> Iterator[np.ndarray]:
    """Frames 0 .. frames-1 of ``scene`` in order, rendered in this process
    (``jobs`` <= 1) or by a pool of ``jobs`` worker processes (``scene`` must then be
    picklable: a module-level function or a functools.partial of one)."""
    if frames < 1:
        raise ValueError(f"frames must be >= 1, not {frames}")
    tasks = [(scene, k, frames, width, height) for k in range(frames)]
    if jobs <= 1 or frames == 1:
        for task in tasks:
            yield _render_task(task)
        return
    from softgl.kernels.cache import import_kernels

    import_kernels()  # a cold cache compiles here, with one notice, not once per worker
    workers = min(jobs, frames)
    threads = max(1, (os.cpu_count() or 1) // workers)
    with _pool_context().Pool(processes=workers, initializer=_init_worker,
                              initargs=(_process_state(), threads)) as pool:
        yield from pool.imap(_render_task, tasks, chunksize=1)


def counted(images: Iterable[np.ndarray], progress: Optional[ProgressBar]) -> Iterator[np.ndarray]:
    """``images`` unchanged, updating ``progress`` (if given) per image and closing it at the end."""
    try:
        for image in images:
            yield image
            if progress is not None:
                progress.update()
    finally:
        if progress is not None:
            progress.close()


def render_frames(scene: SceneFn, frames: int, width: int, height: int, jobs: int = 1,
                  progress: Optional[ProgressBar] = None) -> list[np.ndarray]:
    """All frames of ``scene`` as a list of (height, width, 3) uint8 arrays (to write them,
    stream :func:`iter_frames` into :func:`write_animation` instead: no list is kept)."""
    return list(counted(iter_frames(scene, frames, width, height, jobs), progress))


# --------------------------------------------------------------------------- writing


def _frame(image: np.ndarray) -> np.ndarray:
    frame = np.asarray(image)
    if frame.ndim != 3 or frame.shape[-1] not in (3, 4):
        raise ValueError(f"frames must be (H, W, 3) images, got shape {frame.shape}")
    return np.ascontiguousarray(frame[..., :3], dtype=np.uint8)


class AnimationWriter:
    """Frames in, one at a time; a GIF or MP4 out (by the path's extension), written under a
    temporary name beside the target and renamed over it when :meth:`close` completes.

    Frames are not kept as RGB arrays: an MP4 streams each frame to ffmpeg, a GIF keeps each
    one as the 8-bit palette image it will be stored as (Pillow converts every RGB frame so
    when it writes a GIF; converting here gives the same file at a third of the memory).
    :meth:`abort` (or an exception in a ``with`` block) deletes the temporary file and leaves
    any earlier file at the target untouched.
    """

    def __init__(self, path: Path | str, fps: float):
        self.path = Path(path)
        self.suffix = self.path.suffix.lower()
        if self.suffix not in FORMATS:
            raise ValueError(f"cannot write an animation as {self.suffix or 'a file without extension'!r} "
                             "(use .gif or .mp4)")
        if self.suffix == ".mp4":
            _require_ffmpeg()
        self.fps = float(fps)
        self.count = 0
        self._size: Optional[tuple[int, int]] = None
        self._palette_frames: list[Any] = []
        self._ffmpeg: Any = None
        from .images import replacing

        self._replacing = replacing(self.path)
        self._temporary = self._replacing.__enter__()

    def append(self, image: np.ndarray) -> None:
        frame = _frame(image)
        h, w = frame.shape[:2]
        if self._size is None:
            self._size = (w, h)
        elif self._size != (w, h):
            raise ValueError(f"frame {self.count} is {w}x{h}, the first was {self._size[0]}x{self._size[1]}")
        if self.suffix == ".gif":
            from PIL import Image

            self._palette_frames.append(Image.fromarray(frame).convert("P", palette=Image.Palette.ADAPTIVE))
        else:
            self._send_mp4(frame)
        self.count += 1

    def _send_mp4(self, frame: np.ndarray) -> None:
        # yuv420p (playable everywhere) needs even dimensions: an odd width or height is padded
        # by repeating the last column or row (the picture is not rescaled).
        h, w = frame.shape[:2]
        pad_h, pad_w = h % 2, w % 2
        if pad_h or pad_w:
            frame = np.pad(frame, ((0, pad_h), (0, pad_w), (0, 0)), mode="edge")
        if self._ffmpeg is None:
            import imageio_ffmpeg

            self._ffmpeg = imageio_ffmpeg.write_frames(
                str(self._temporary), (w + pad_w, h + pad_h), fps=self.fps, codec="libx264",
                pix_fmt_in="rgb24", pix_fmt_out="yuv420p", macro_block_size=1, quality=8,
                ffmpeg_log_level="error")
            self._ffmpeg.send(None)  # start the ffmpeg process
        self._ffmpeg.send(np.ascontiguousarray(frame))

    def close(self) -> Path:
        """Finish the file and rename it to the target; raises (and removes the partial file)
        when there were no frames or the encoder failed."""
        try:
            if self.count == 0:
                raise ValueError("no frames to write")
            if self.suffix == ".gif":
                first, *rest = self._palette_frames
                # GIF stores delays in 1/100 s, so the delay is rounded to 10 ms steps; Pillow
                # merges consecutive identical frames into one longer frame (same playback).
                first.save(self._temporary, format="GIF", save_all=True, append_images=rest,
                           duration=1000.0 / self.fps, loop=0)
                self._palette_frames = []
            else:
                writer, self._ffmpeg = self._ffmpeg, None
                writer.close()
        except BaseException as exc:
            self.abort(exc)
            raise
        self._replacing.__exit__(None, None, None)
        return self.path

    def abort(self, exc: Optional[BaseException] = None) -> None:
        """Stop without writing the target (the partial file is deleted)."""
        if self._ffmpeg is not None:
            writer, self._ffmpeg = self._ffmpeg, None
            with contextlib.suppress(Exception):
                writer.close()
        self._palette_frames = []
        error = exc if exc is not None else KeyboardInterrupt()
        with contextlib.suppress(BaseException):
            self._replacing.__exit__(type(error), error, None)

    def __enter__(self) -> "AnimationWriter":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc is None:
            self.close()
        else:
            self.abort(exc)


def _require_ffmpeg() -> None:
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        raise MissingExtraError("MP4 output needs imageio-ffmpeg: pip install 'softgl[mp4]'") from None


class MissingExtraError(RuntimeError):
    """An optional dependency (a pip extra of softgl) is not installed; the message names it."""


def require_extras(path: Path | str) -> None:
    """Raise MissingExtraError (naming the pip extra) when writing ``path``'s format needs a
    package that is not installed: for a command to say so before it renders anything."""
    if Path(path).suffix.lower() == ".mp4":
        _require_ffmpeg()


def write_animation(frames: Iterable[np.ndarray], path: Path | str, fps: float) -> Path:
    """Write ``frames`` (any iterable: a list, or :func:`iter_frames` to stream them) as a GIF
    or MP4, chosen by ``path``'s extension (see FORMATS), replacing ``path`` only when done."""
    with AnimationWriter(path, fps) as writer:
        for frame in frames:
            writer.append(frame)
    return Path(path)


def write_gif(frames: Iterable[np.ndarray], path: Path | str, fps: float) -> Path:
    """An animated, endlessly looping GIF of ``frames`` at ``fps`` frames per second."""
    if Path(path).suffix.lower() != ".gif":
        raise ValueError(f"{str(path)!r} is not a .gif path")
    return write_animation(frames, path, fps)


def write_mp4(frames: Iterable[np.ndarray], path: Path | str, fps: float) -> Path:
    """An H.264 MP4 (yuv420p) of ``frames`` at ``fps``."""
    if Path(path).suffix.lower() != ".mp4":
        raise ValueError(f"{str(path)!r} is not a .mp4 path")
    return write_animation(frames, path, fps)
