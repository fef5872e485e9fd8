#!/usr/bin/env python3
"""Generate src/softgl/fonts/stroke_data.py: GLUT's two stroke fonts from the Hershey fonts.

Run at development time (the generated module is committed; neither the tests nor softgl need
the font package):

    apt-get install hershey-fonts-data
    .venv/bin/python tools/gen_stroke_fonts.py

Source: Debian's hershey-fonts-data, /usr/share/hershey-fonts/rowmans.jhf (Hershey's Roman
Simplex, characters in ASCII order from the space) and futural.jhf (the same simplex design;
its '*' and '^' are the ones freeglut draws). James Hurt's .jhf format: per glyph a 5-digit
number, a 3-digit count of coordinate pairs, then the pairs as letters (value = code - 'R'),
the first pair the left and right side bearings, " R" lifting the pen; x grows right, y down,
the baseline at y = 9, the top of the capitals at y = -12.

freeglut's "Roman" and "MonoRoman" (from X11's PEX fonts, which were made from these glyphs)
map a Hershey point (hx, hy) to
    y = (9 - hy) * 100 / 21                       capitals 100 units tall, baseline at 0
    x = left + (hx - hmin) * 100 / 21             Roman: the glyph's ink starts at `left`
    x = roman_x - (roman_xmin + roman_xmax) / 2 + 1100 / 21      MonoRoman: the Roman glyph
                                                  with its ink centred in a 2200/21 cell
each value rounded to 4 decimals and then to 6 significant digits (freeglut's C literals).
Both fonts are 3200 / 21 units tall (glutStrokeHeight, Hershey's 32-unit body). The Roman
font's side bearings are not part of Hershey's data (its .jhf bearings give other widths):
ROMAN_BEARINGS holds them, measured on freeglut 3.4.0 under Xvfb (the leftmost x of the
vertices glutStrokeCharacter draws, and glutStrokeWidthf minus the rightmost x), so that
every advance is freeglut's. MonoRoman advances are all 2200 / 21.

Characters 32..127 exist (freeglut's 128-entry tables, 0..31 empty). Where freeglut's glyph is
not the Hershey one (DIFFERENT_FROM_FREEGLUT) softgl draws Hershey's, see docs/CONFORMANCE.md.
"""
from __future__ import annotations

import argparse
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "src" / "softgl" / "fonts" / "stroke_data.py"
HERSHEY = Path("/usr/share/hershey-fonts")
SOURCES = ("rowmans.jhf", "futural.jhf")
FROM_FUTURAL = frozenset(b"*^")
FIRST, LAST = 32, 127
UNIT = 100 / 21                 # font units per Hershey unit: capitals (21 units) 100 tall
BASELINE = 9                    # Hershey y of the baseline
HEIGHT = 32 * UNIT              # glutStrokeHeight: Hershey's 32-unit body
MONO_ADVANCE = 22 * UNIT

# Roman side bearings (left, right) in 1/10000 font units, by character code: measured on
# freeglut 3.4.0 (see the module docstring). Where freeglut's glyph differs from Hershey's the
# right bearing is what gives freeglut's advance with Hershey's ink width.
ROMAN_BEARINGS = {
    32: (0, 1047619), 33: (86200, 84800), 34: (40200, 93200), 35: (32000, 48600),
    36: (48200, 47200), 37: (63600, 45000), 38: (59800, 5400), 39: (44400, -3438),
    40: (75800, 62600), 41: (52800, 89200), 42: (69600, 48600), 43: (59800, 55600),
    44: (87600, 77800), 45: (73800, 76600), 46: (83400, 86200), 47: (72400, -108476),
    48: (49800, 54200), 49: (118200, 309000), 50: (54200, 55600), 51: (50000, 53800),
    52: (38800, 48600), 53: (48600, 61600), 54: (55800, 63200), 55: (55600, 50000),
    56: (56000, 54000), 57: (66000, 55600), 58: (93200, 73800), 59: (82000, 85800),
    60: (30600, 23600), 61: (57000, 58400), 62: (27800, 26400), 63: (84200, 83400),
    64: (63600, -319952), 65: (25000, 18000), 66: (114200, 55400), 67: (66600, 64000),
    68: (119600, 66600), 69: (114200, 48600), 70: (114200, 54200), 71: (70600, 112800),
    72: (114200, 110000), 73: (108600, 104400), 74: (25000, 98800), 75: (112800, 13800),
    76: (116800, 25000), 77: (108600, 101600), 78: (111400, 110000), 79: (62400, 64000),
    80: (121000, 69000), 81: (53000, 66000), 82: (116800, 40200), 83: (80000, 61600),
    84: (23600, 29200), 85: (115400, 112800), 86: (23600, 30600), 87: (22200, 30600),
    88: (25000, 32000), 89: (15200, 19400), 90: (25000, 45800), 91: (77800, 50000),
    92: (58400, 57000), 93: (44400, 86200), 94: (59800, 80600), 95: (-11000, 289711),
    96: (282600, 457876), 97: (66800, 27800), 98: (87600, 45600), 99: (55200, 62600),
    100: (46400, 84800), 101: (57200, 56600), 102: (6800, -1200), 103: (53600, 84800),
    104: (96000, 90400), 105: (100200, 93200), 106: (-16600, 93200), 107: (96000, 5400),
    108: (100200, 93200), 109: (96000, 96000), 110: (91800, 93200), 111: (49800, 48600),
    112: (94600, 42000), 113: (48400, 87600), 114: (94600, 19400), 115: (47000, 52400),
    116: (5400, 6800), 117: (94600, 93200), 118: (18000, 16600), 119: (25000, 18000),
    120: (16600, 23600), 121: (18000, 23600), 122: (44400, 50000), 123: (73800, 104400),
    124: (115400, 122400), 125: (91800, 84800), 126: (29200, 26400), 127: (0, 285715),
}
# Codes whose freeglut glyph is not Hershey's (shape, stroke count or stroke direction differ):
# ' and ` are straight ticks in freeglut (Hershey: curly), '/' runs bottom to top and is
# shorter, '@' has 2 strokes (Hershey: 4), '_' is a closed box the cell wide, DEL is a slashed
# circle (Hershey's last Roman glyph is a small ring).
DIFFERENT_FROM_FREEGLUT = frozenset({39, 47, 64, 95, 96, 127})


def read_jhf(path: Path) -> list[tuple[int, int, list[list[tuple[int, int]]]]]:
    """The glyphs of a .jhf file in file order: (left, right, strokes), strokes as lists of
    Hershey (x, y) points. A record may continue on following lines."""
    records: list[str] = []
    for line in path.read_text(encoding="latin-1").splitlines():
        if not line.strip():
            continue
        if records and len(records[-1]) < 8 + 2 * int(records[-1][5:8]):
            records[-1] += line
        else:
            records.append(line)
    glyphs = []
    for record in records:
        body = record[8:8 + 2 * int(record[5:8])]
        if len(body) < 2:
            raise ValueError(f"{path}: truncated glyph record {record[:8]!r}")
        left, right = ord(body[0]) - 82, ord(body[1]) - 82
        strokes: list[list[tuple[int, int]]] = [[]]
        for i in range(2, len(body), 2):
            pair = body[i:i + 2]
            if pair == " R":
                strokes.append([])
            else:
                strokes[-1].append((ord(pair[0]) - 82, ord(pair[1]) - 82))
        glyphs.append((left, right, [s for s in strokes if s]))
    return glyphs


def fmt(value: float) -> str:
    """freeglut's literal for a coordinate: 4 decimals, then 6 significant digits."""
    return "%.6g" % (round(value, 4) + 0.0)


def roman_glyph(code: int, strokes: list[list[tuple[int, int]]]) -> tuple[str, list[list[tuple[str, str]]]]:
    left, right = (b / 10000 for b in ROMAN_BEARINGS[code])
    xs = [hx for s in strokes for hx, _ in s]
    hmin = min(xs, default=0)
    width = (max(xs, default=0) - hmin) * UNIT
    out = [[(fmt(left + (hx - hmin) * UNIT), fmt((BASELINE - hy) * UNIT)) for hx, hy in s]
           for s in strokes]
    return fmt(left + width + right), out


def mono_glyph(roman: list[list[tuple[str, str]]]) -> tuple[str, list[list[tuple[str, str]]]]:
    xs = [float(x) for s in roman for x, _ in s]
    centre = (min(xs) + max(xs)) / 2 if xs else 0.0
    return fmt(MONO_ADVANCE), [[(fmt(float(x) - centre + MONO_ADVANCE / 2), y) for x, y in s]
                               for s in roman]


def encode(strokes: list[list[tuple[str, str]]]) -> str:
    """A glyph as text: strokes separated by ';', points by ' ', x and y by ','."""
    return ";".join(" ".join(f"{x},{y}" for x, y in s) for s in strokes)


def build(hershey_dir: Path) -> str:
    rowmans, futural = (read_jhf(hershey_dir / name) for name in SOURCES)
    if len(rowmans) < LAST - FIRST + 1 or len(futural) < LAST - FIRST + 1:
        raise SystemExit(f"{hershey_dir}: fewer than {LAST - FIRST + 1} glyphs in {SOURCES}")
    fonts: dict[str, list[tuple[str, str]]] = {"ROMAN": [], "MONO_ROMAN": []}
    for code in range(FIRST, LAST + 1):
        source = futural if code in FROM_FUTURAL else rowmans
        advance, roman = roman_glyph(code, source[code - FIRST][2])
        fonts["ROMAN"].append((advance, encode(roman)))
        mono_advance, mono = mono_glyph(roman)
        fonts["MONO_ROMAN"].append((mono_advance, encode(mono)))
    lines = [
        '"""GLUT stroke font data, generated by tools/gen_stroke_fonts.py: do not edit.',
        "",
        "Glyphs of the Hershey fonts (Roman Simplex, Debian hershey-fonts-data: rowmans.jhf and",
        "futural.jhf), placed and scaled as freeglut's GLUT_STROKE_ROMAN / GLUT_STROKE_MONO_ROMAN.",
        "- The Hershey Fonts were originally created by Dr. A. V. Hershey while working at the",
        "  U. S. National Bureau of Standards.",
        "- The format of the Font data in this distribution was originally created by James Hurt,",
        "  Cognition, Inc., 900 Technology Park Drive, Billerica, MA 01821.",
        "(The acknowledgements the Hershey fonts' licence asks for; see",
        "/usr/share/doc/hershey-fonts-data/copyright.)",
        "",
        f"FONTS[name] = (font name, height, first code, glyphs): glyphs[code - first] =",
        "(advance, strokes), strokes as text: GL_LINE_STRIPs separated by ';', vertices by ' ',",
        "x and y by ','; the numbers are freeglut's float literals.",
        '"""',
        "",
        "FONTS = {",
    ]
    for key, glyphs in fonts.items():
        lines.append(f"    {key!r}: (")
        lines.append(f"        {'Roman' if key == 'ROMAN' else 'MonoRoman'!r}, {fmt(HEIGHT)!r}, {FIRST}, (")
        for code, (advance, text) in zip(range(FIRST, LAST + 1), glyphs):
            chunks = [text[i:i + 76] for i in range(0, len(text), 76)] or [""]
            body = "\n             ".join(repr(c) for c in chunks)
            lines.append(f"            ({advance!r},  # {code}")
            lines.append(f"             {body}),")
        lines.append("        ),")
        lines.append("    ),")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hershey", type=Path, default=HERSHEY, help="directory of the .jhf files")
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    missing = [name for name in SOURCES if not (args.hershey / name).exists()]
    if missing:
        raise SystemExit(f"{args.hershey}: missing {', '.join(missing)} "
                         "(apt-get install hershey-fonts-data)")
    args.out.write_text(build(args.hershey))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
