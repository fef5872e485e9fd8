"""Attribute groups (GL 2.1 section 6.1.14, the "attribute" column of tables 6.5-6.36).

Each piece of state declares the groups it belongs to once, in its dataclass field's metadata
(`field(..., metadata=groups("enable", "depth_buffer"))`); glPushAttrib and glPushClientAttrib
save whatever carries a requested group, so state added to GLState is saved as soon as it says
where it belongs. A field without groups that holds a record (or a list of records) is looked
into; a field with groups is saved whole.

Group names are the attribute bits without GL_ and _BIT, in lower case ("current",
"color_buffer", "client_pixel_store", ...).
"""
from __future__ import annotations

import copy
from dataclasses import fields, is_dataclass
from typing import Any

_KEY = "attrib_groups"
_BY_REFERENCE = "attrib_by_reference"

Path = tuple  # attribute names and list indices from the root record


def groups(*names: str, by_reference: bool = False) -> dict:
    """Field metadata: the attribute groups of the field. by_reference: saved as the object
    itself, not a copy (client array pointers: GL saves the pointer, not the application's data)."""
    return {_KEY: frozenset(names), _BY_REFERENCE: by_reference}


def declared(f) -> bool:
    """Whether dataclass field f names its groups (possibly none)."""
    return _KEY in f.metadata


def save(root, wanted: frozenset | set) -> list[tuple[Path, Any]]:
    """(path, copy of the value) for every field of `root` (recursively) in any group of `wanted`."""
    saved: list[tuple[Path, Any]] = []

    def walk(record, path: Path) -> None:
        for f in fields(record):
            value = getattr(record, f.name)
            if _KEY in f.metadata:
                if f.metadata[_KEY] & wanted:
                    saved.append((path + (f.name,), value if f.metadata[_BY_REFERENCE] else copy.deepcopy(value)))
            elif is_dataclass(value):
                walk(value, path + (f.name,))
            elif isinstance(value, list):
                for i, item in enumerate(value):
                    if is_dataclass(item):
                        walk(item, path + (f.name, i))

    walk(root, ())
    return saved


def restore(root, saved: list[tuple[Path, Any]]) -> None:
    """Put the values `save` returned back in place."""
    for path, value in saved:
        record = root
        for step in path[:-1]:
            record = record[step] if isinstance(step, int) else getattr(record, step)
        setattr(record, path[-1], value)
