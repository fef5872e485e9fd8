"""softgl/fonts/bitmap_data.py is what tools/gen_bitmap_fonts.py makes from Debian's X11 fonts
(xfonts-base, xfonts-75dpi), and softgl/fonts/stroke_data.py what tools/gen_stroke_fonts.py
makes from Debian's Hershey fonts (hershey-fonts-data): the committed glyphs have a
reproducible, freely licensed source."""
from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"


def _generator(name: str = "gen_bitmap_fonts"):
    spec = importlib.util.spec_from_file_location(name, TOOLS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, module)     # dataclasses look their module up there
    spec.loader.exec_module(sys.modules[spec.name])
    module = sys.modules[spec.name]
    return module


# generator -> (committed module, its sources' folder and files, the Debian packages with them)
GENERATED = {
    "gen_bitmap_fonts": ("bitmap_data.py", lambda g: (g.X11, [f for _, f, *_ in g.FONTS]),
                         "xfonts-base xfonts-75dpi"),
    "gen_stroke_fonts": ("stroke_data.py", lambda g: (g.HERSHEY, list(g.SOURCES)), "hershey-fonts-data"),
}


@pytest.mark.parametrize("tool", sorted(GENERATED))
def test_committed_font_data_is_regenerated_identically(tool):
    gen = _generator(tool)
    data, sources, packages = GENERATED[tool]
    folder, files = sources(gen)
    missing = [f for f in files if not (folder / f).exists()]
    if missing:
        reason = f"{tool}'s source fonts missing (apt-get install {packages}): {missing}"
        if os.environ.get("CI"):
            pytest.fail(reason, pytrace=False)
        pytest.skip(reason)
    committed = (ROOT / "src" / "softgl" / "fonts" / data).read_text()
    assert gen.build(folder) == committed
