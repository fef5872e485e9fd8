"""``--events SPEC``: input events delivered to a program at frame boundaries.

SPEC is a comma-separated list of ``FRAME:KIND:...`` items, e.g.
``2:key:f,3:special:UP,4:mouse:left:down:120:80,4:mouse:left:up:120:80,5:motion:130:90``.
An event numbered N is delivered right before frame N is drawn, i.e. in the first
main-loop iteration after frame N-1 was presented, or in the same pass over the input
when an input callback presented frame N-1 (as freeglut handles X events sent then;
frame-1 events: in the first iteration).  Coordinates are window pixels with the origin at the top-left, as
GLUT callbacks receive them.

Kinds (x, y default to 0, 0 where optional):

=========================================  =====================================
``N:key:K[:X:Y]``                          glutKeyboardFunc(K as 1-byte bytes)
``N:keyup:K[:X:Y]``                        glutKeyboardUpFunc
``N:special:NAME[:X:Y]``                   glutSpecialFunc(GLUT_KEY_NAME)
``N:specialup:NAME[:X:Y]``                 glutSpecialUpFunc
``N:mouse:BUTTON:down|up:X:Y``             glutMouseFunc (BUTTON left/middle/right)
``N:motion:X:Y``                           glutMotionFunc (a drag: button held)
``N:passive:X:Y``                          glutPassiveMotionFunc
=========================================  =====================================

K is one character, or a name for the characters SPEC cannot hold or type:
``comma colon space esc enter tab backspace delete``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

KEY_NAMES: dict[str, bytes] = {
    "comma": b",", "colon": b":", "space": b" ", "esc": b"\x1b", "escape": b"\x1b",
    "enter": b"\r", "return": b"\r", "tab": b"\t", "backspace": b"\x08", "delete": b"\x7f",
}
"""Named keyboard keys (freeglut passes Enter as CR, Delete as DEL, Backspace as BS on X11)."""

SPECIAL_NAMES = ("F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12", "LEFT", "UP",
                 "RIGHT", "DOWN", "PAGE_UP", "PAGE_DOWN", "HOME", "END", "INSERT")
"""``special:NAME`` names: GLUT_KEY_<NAME>."""

BUTTONS = {"left": "GLUT_LEFT_BUTTON", "middle": "GLUT_MIDDLE_BUTTON", "right": "GLUT_RIGHT_BUTTON"}
STATES = {"down": "GLUT_DOWN", "up": "GLUT_UP"}
MAX_COORD = 16384


class EventSpecError(ValueError):
    """A malformed ``--events`` item; the message is one line naming the item."""


@dataclass(frozen=True)
class Event:
    """One input event: ``frame`` (1-based) it precedes, GLUT callback type name
    (``Keyboard``, ``Special``, ``Mouse``, ...) and symbolic arguments (keys as bytes,
    special keys / buttons / states as GLUT constant names, coordinates as ints)."""

    frame: int
    kind: str
    args: tuple[Any, ...]

    def callback_args(self, glut: Any) -> tuple[Any, ...]:
        """The callback's arguments, GLUT constant names resolved in module ``glut``
        (softgl.GLUT, or PyOpenGL's OpenGL.GLUT on the reference side), as the plain ints
        freeglut passes to callbacks."""
        return tuple(int(getattr(glut, a)) if isinstance(a, str) else a for a in self.args)


def _coord(item: str, text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise EventSpecError(f"event {item!r}: coordinate {text!r} is not an integer") from None
    if not 0 <= v < MAX_COORD:
        raise EventSpecError(f"event {item!r}: coordinate {v} out of range 0..{MAX_COORD - 1}")
    return v


def _xy(item: str, rest: list[str], optional: bool) -> tuple[int, int]:
    if not rest and optional:
        return 0, 0
    if len(rest) != 2:
        raise EventSpecError(f"event {item!r}: expected X:Y coordinates")
    return _coord(item, rest[0]), _coord(item, rest[1])


def _key(item: str, text: str) -> bytes:
    if text.lower() in KEY_NAMES:
        return KEY_NAMES[text.lower()]
    if len(text) == 1 and 32 < ord(text) < 127:
        return text.encode("ascii")
    raise EventSpecError(f"event {item!r}: key {text!r} is not one printable character or one of "
                         f"{', '.join(sorted(KEY_NAMES))}")


def parse_item(item: str) -> Event:
    """One ``FRAME:KIND:...`` item -> :class:`Event` (raises :class:`EventSpecError`)."""
    parts = item.strip().split(":")
    if len(parts) < 2 or not parts[0]:
        raise EventSpecError(f"event {item!r}: expected FRAME:KIND:..., e.g. 2:key:f")
    try:
        frame = int(parts[0])
    except ValueError:
        raise EventSpecError(f"event {item!r}: frame {parts[0]!r} is not an integer") from None
    if frame < 1:
        raise EventSpecError(f"event {item!r}: frame numbers start at 1")
    kind, rest = parts[1].lower(), parts[2:]
    if kind in ("key", "keyup"):
        if not rest:
            raise EventSpecError(f"event {item!r}: expected {kind}:KEY")
        cb = "Keyboard" if kind == "key" else "KeyboardUp"
        return Event(frame, cb, (_key(item, rest[0]), *_xy(item, rest[1:], True)))
    if kind in ("special", "specialup"):
        if not rest or rest[0].upper() not in SPECIAL_NAMES:
            raise EventSpecError(f"event {item!r}: expected {kind}:NAME with NAME one of {' '.join(SPECIAL_NAMES)}")
        cb = "Special" if kind == "special" else "SpecialUp"
        return Event(frame, cb, (f"GLUT_KEY_{rest[0].upper()}", *_xy(item, rest[1:], True)))
    if kind == "mouse":
        if len(rest) != 4 or rest[0].lower() not in BUTTONS or rest[1].lower() not in STATES:
            raise EventSpecError(f"event {item!r}: expected mouse:left|middle|right:down|up:X:Y")
        return Event(frame, "Mouse", (BUTTONS[rest[0].lower()], STATES[rest[1].lower()], *_xy(item, rest[2:], False)))
    if kind in ("motion", "passive"):
        cb = "Motion" if kind == "motion" else "PassiveMotion"
        return Event(frame, cb, _xy(item, rest, False))
    raise EventSpecError(f"event {item!r}: unknown kind {parts[1]!r} (key, keyup, special, specialup, "
                         f"mouse, motion, passive)")


def parse_events(spec: str) -> dict[int, list[Event]]:
    """``--events`` SPEC -> {frame: [events in SPEC order]} (raises :class:`EventSpecError`)."""
    schedule: dict[int, list[Event]] = {}
    if not spec.strip():
        raise EventSpecError("empty event list")
    for item in spec.split(","):
        if not item.strip():
            raise EventSpecError(f"empty event in {spec!r} (use key:comma for the ',' key)")
        ev = parse_item(item)
        schedule.setdefault(ev.frame, []).append(ev)
    return dict(sorted(schedule.items()))
