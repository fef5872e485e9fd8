"""Attribute groups (GL 2.1 section 6.1.14, the "attribute" column of tables 6.5-6.36).

Each piece of state declares the groups it belongs to once, in its dataclass field's metadata
(`field(..., metadata=groups("enable", "depth_buffer"))`); glPushAttrib and glPushClientAttrib
save whatever carries a requested group, so state added to GLState is saved as soon as it says
where it belongs. A field with groups is saved whole; `groups()` (none) marks state that no
group saves (the matrix stacks, feedback); a field without the metadata must hold a record, or
a list of records, whose fields declare theirs (tests/state/test_attrib.py checks that every
value is covered).

Group names are the attribute bits without GL_ and _BIT, in lower case ("current",
"color_buffer", "client_pixel_store", ...).
"""
from __future__ import annotations

import copy
from dataclasses import fields, is_dataclass

import numpy as np

_KEY = "attrib_groups"
_BY_REFERENCE = "attrib_by_reference"

Path = tuple  # attribute names and list indices from the root record to a record


def groups(*names: str, by_reference: bool = False) -> dict:
    """Field metadata: the attribute groups of the field. by_reference: saved as the object
    itself, not a copy (client array pointers: GL saves the pointer, not the application's data)."""
    return {_KEY: frozenset(names), _BY_REFERENCE: by_reference}


def declared(f) -> bool:
    """Whether dataclass field f names its groups (possibly none)."""
    return _KEY in f.metadata


def _plan(root, wanted: frozenset) -> list[tuple[Path, tuple[tuple[str, bool], ...]]]:
    """[(path of a record, ((field name, by reference), ...))] for the fields of `wanted`."""
    plan = []

    def walk(record, path: Path) -> None:
        chosen = []
        for f in fields(record):
            if _KEY in f.metadata:
                if f.metadata[_KEY] & wanted:
                    chosen.append((f.name, f.metadata[_BY_REFERENCE]))
                continue
            value = getattr(record, f.name)
            if is_dataclass(value):
                walk(value, path + (f.name,))
            elif isinstance(value, list):
                for i, item in enumerate(value):
                    if is_dataclass(item):
                        walk(item, path + (f.name, i))
        if chosen:
            plan.append((path, tuple(chosen)))

    walk(root, ())
    return plan


# The state's shape is fixed (its lists, the lights, have constant length): one plan per
# class and set of groups.
_PLANS: dict = {}
_IMMUTABLE = (bool, int, float, str, tuple, frozenset, type(None))
_PLAIN = frozenset(_IMMUTABLE)   # exact types, the quick test before isinstance


def _snapshot(value):
    """A copy that later changes to the state cannot reach (tuples hold numbers only)."""
    if isinstance(value, _IMMUTABLE):
        return value
    if isinstance(value, np.ndarray):
        return value.copy()
    if is_dataclass(value):
        twin = copy.copy(value)
        for f in fields(value):
            setattr(twin, f.name, _snapshot(getattr(value, f.name)))
        return twin
    return copy.deepcopy(value)


def _record(root, path: Path):
    for step in path:
        root = root[step] if isinstance(step, int) else getattr(root, step)
    return root


def save(root, wanted: frozenset) -> list:
    """Copies of every field of `root` (recursively) in any group of `wanted`, for `restore`."""
    key = (type(root), wanted)
    plan = _PLANS.get(key)
    if plan is None:
        plan = _PLANS[key] = _plan(root, wanted)
    saved = []
    for path, names in plan:
        record = _record(root, path)
        saved.append((path, [(name, value if by_reference or type(value) in _PLAIN else _snapshot(value))
                             for name, by_reference in names for value in (getattr(record, name),)]))
    return saved


def restore(root, saved: list) -> None:
    """Put the values `save` returned back in place."""
    for path, values in saved:
        record = _record(root, path)
        for name, value in values:
            setattr(record, name, value)
