"""Labelled figure images, the contact sheet and index.html of ``softgl gallery``.

Images here are numpy (H, W, 3) uint8 arrays, top row first (as ``ctx.image()``),
or Pillow RGB images when text is drawn on them. A labelled image is the figure
with a caption strip below it (Pillow's default font, black on white).
"""
from __future__ import annotations

import html
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Optional, Sequence

import numpy as np

from ..output.images import save_image, save_text
from .figures import FIGURES, Figure, render_figure

CAPTION_BACKGROUND = (255, 255, 255)
CAPTION_INK = (0, 0, 0)
SHEET_BACKGROUND = (240, 240, 240)
UNAVAILABLE_BACKGROUND = (96, 96, 96)

CONTACT_SHEET = "contact_sheet.png"
INDEX_HTML = "index.html"


def _font(pixels: int):
    """Pillow's default font at about ``pixels`` px (a scalable one when Pillow has
    FreeType, else the fixed bitmap font)."""
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=pixels)
    except TypeError:  # Pillow < 10.1: bitmap font only
        return ImageFont.load_default()


def _text_width(font, text: str) -> float:
    left, _top, right, _bottom = font.getbbox(text)
    return float(right - left)


def _wrap(font, text: str, width: int) -> list[str]:
    """Greedy word wrap of ``text`` to lines at most ``width`` px wide (a single word
    wider than that gets a line of its own)."""
    lines: list[str] = []
    for paragraph in text.splitlines() or [""]:
        words = paragraph.split()
        line = ""
        for word in words:
            trial = f"{line} {word}".strip()
            if not line or _text_width(font, trial) <= width:
                line = trial
            else:
                lines.append(line)
                line = word
        lines.append(line)
    return lines


def font_size_for(width: int) -> int:
    """Caption font size (px) for an image ``width`` px wide: readable at 128 px and up."""
    return int(min(20, max(10, width // 14)))


def label_image(image: np.ndarray, caption: str, font_px: Optional[int] = None):
    """The (H, W, 3) uint8 ``image`` with ``caption`` wrapped in a white strip below it.

    Returns a Pillow RGB image of width W and height H + the strip's height.
    """
    from PIL import Image, ImageDraw

    img = Image.fromarray(np.ascontiguousarray(image, dtype=np.uint8)).convert("RGB")
    w, h = img.size
    font = _font(font_px or font_size_for(w))
    margin = 4
    lines = _wrap(font, caption, max(1, w - 2 * margin))
    ascent, descent = font.getmetrics() if hasattr(font, "getmetrics") else (11, 2)
    line_h = ascent + descent + 2
    strip_h = len(lines) * line_h + 2 * margin
    out = Image.new("RGB", (w, h + strip_h), CAPTION_BACKGROUND)
    out.paste(img, (0, 0))
    draw = ImageDraw.Draw(out)
    for i, line in enumerate(lines):
        x = max(margin, (w - _text_width(font, line)) / 2)
        draw.text((x, h + margin + i * line_h), line, fill=CAPTION_INK, font=font)
    return out


def unavailable_image(width: int, height: int, reason: str) -> np.ndarray:
    """A dark-grey (height, width, 3) placeholder for a figure that could not be
    rendered, with ``reason`` written on it."""
    from PIL import Image, ImageDraw

    img = Image.new("RGB", (width, height), UNAVAILABLE_BACKGROUND)
    draw = ImageDraw.Draw(img)
    font = _font(font_size_for(width))
    lines = _wrap(font, reason, max(1, width - 8))
    ascent, descent = font.getmetrics() if hasattr(font, "getmetrics") else (11, 2)
    for i, line in enumerate(lines):
        draw.text((4, 4 + i * (ascent + descent + 2)), line, fill=(255, 255, 255), font=font)
    return np.asarray(img)


def _one_line(exc: BaseException) -> str:
    """A GLError (PyOpenGL's multi-line repr) or other exception as one line."""
    description = getattr(exc, "description", None)
    if description is not None:
        op = getattr(exc, "baseOperation", None)
        name = getattr(op, "__name__", op)
        text = description.decode() if isinstance(description, bytes) else str(description)
        return f"{type(exc).__name__} in {name}: {text}"
    return f"{type(exc).__name__}: {exc}"


@dataclass(frozen=True)
class Entry:
    """One rendered figure: its labelled PNG (relative to the gallery directory) and
    whether it rendered (``error`` is the one-line reason when it did not)."""

    figure: Figure
    file: str
    error: Optional[str] = None


def sections(entries: Sequence[Entry]) -> list[tuple[str, list[Entry]]]:
    """Entries grouped by figure section, in first-appearance order."""
    out: dict[str, list[Entry]] = {}
    for e in entries:
        out.setdefault(e.figure.section, []).append(e)
    return list(out.items())


def contact_sheet(entries: Sequence[Entry], directory: Path, max_width: int = 1600):
    """All labelled images in one Pillow RGB image: per section a title line, then
    its images left to right (wrapping at ``max_width`` px)."""
    from PIL import Image, ImageDraw

    gap = 8
    title_font = _font(18)
    ascent, descent = title_font.getmetrics() if hasattr(title_font, "getmetrics") else (11, 2)
    title_h = ascent + descent + gap
    # Lay out first (positions), then paste: the sheet size must be known up front.
    placed: list[tuple[Path, int, int]] = []
    titles: list[tuple[str, int]] = []
    y = gap
    width = 0
    for title, group in sections(entries):
        titles.append((title, y))
        y += title_h
        x, row_h = gap, 0
        for e in group:
            with Image.open(directory / e.file) as im:
                w, h = im.size
            if x > gap and x + w > max_width:
                x, y = gap, y + row_h + gap
                row_h = 0
            placed.append((directory / e.file, x, y))
            x += w + gap
            row_h = max(row_h, h)
            width = max(width, x)
        y += row_h + 2 * gap
    sheet = Image.new("RGB", (max(width, 1), max(y, 1)), SHEET_BACKGROUND)
    draw = ImageDraw.Draw(sheet)
    for title, ty in titles:
        draw.text((gap, ty), title, fill=CAPTION_INK, font=title_font)
    for path, px, py in placed:
        with Image.open(path) as im:
            sheet.paste(im.convert("RGB"), (px, py))
    return sheet


def index_html(entries: Sequence[Entry], title: str = "softgl gallery: lighting and shading models") -> str:
    """index.html listing every figure (image + caption) by section, and the contact sheet."""
    esc = html.escape
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        f"<title>{esc(title)}</title>",
        "<style>body{font-family:sans-serif;background:#f0f0f0}"
        "figure{display:inline-block;margin:6px;vertical-align:top;text-align:center}"
        "figcaption{max-width:320px;font-size:90%}</style>",
        "</head>",
        "<body>",
        f"<h1>{esc(title)}</h1>",
        f'<p><a href="{CONTACT_SHEET}">Contact sheet (one PNG)</a></p>',
    ]
    for section, group in sections(entries):
        parts.append(f"<h2>{esc(section)}</h2>")
        for e in group:
            note = f" [not rendered: {esc(e.error)}]" if e.error else ""
            parts.append(
                f'<figure id="{esc(e.figure.name)}"><img src="{esc(e.file)}" alt="{esc(e.figure.caption)}">'
                f"<figcaption>{esc(e.figure.caption)}{note}</figcaption></figure>"
            )
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)


def build_gallery(
    out_dir: Path | str,
    size: int = 256,
    figures: Iterable[Figure] = FIGURES,
    progress: Optional[Callable[[int, int, Figure], None]] = None,
) -> list[Entry]:
    """Render every figure into ``out_dir``: ``<name>.png`` (labelled), ``contact_sheet.png``
    and ``index.html``. Returns one :class:`Entry` per figure.

    A figure raising a GL error (e.g. an extension this build lacks) gets a labelled
    placeholder and its Entry.error; the others still render. ``progress(done, n, fig)``
    is called after each figure.
    """
    from softgl.GL import Error as GLBaseError

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    figs = list(figures)
    entries: list[Entry] = []
    for i, fig in enumerate(figs):
        error: Optional[str] = None
        try:
            image = render_figure(fig, size)
        except (GLBaseError, AttributeError) as exc:
            # Only a figure that needs an extension may fail softly (the build lacks it:
            # GL_INVALID_ENUM, or the enum name itself is missing); anything else is a bug.
            if not fig.extensions:
                raise
            error = _one_line(exc)
            w, h = fig.pixel_size(size)
            image = unavailable_image(w, h, f"not available in this build ({', '.join(fig.extensions) or 'GL'})")
        file = f"{fig.name}.png"
        save_image(label_image(image, fig.caption, font_size_for(size)), out / file)
        entries.append(Entry(fig, file, error))
        if progress is not None:
            progress(i + 1, len(figs), fig)
    save_image(contact_sheet(entries, out), out / CONTACT_SHEET)
    save_text(index_html(entries), out / INDEX_HTML)
    return entries
