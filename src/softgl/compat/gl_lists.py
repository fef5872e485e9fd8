"""Display lists (GL 2.1 section 5.4): glGenLists, glNewList / glEndList, glCallList(s),
glDeleteLists, glIsList, glListBase.

A list is the sequence of GL calls made between glNewList and glEndList (the command wrapper
and the immediate-mode functions record them, see core.record_in_list); glCallList replays it.
Vertex arrays drawn inside a list are dereferenced when it is compiled, as the spec says.
"""
from __future__ import annotations

import bisect
from dataclasses import dataclass, field

import numpy as np

from .core import command, invalid_enum, invalid_operation, invalid_value
from .enums import CONSTANTS as C

MAX_LIST_NESTING = 64      # GL_MAX_LIST_NESTING's minimum (table 6.x); Mesa has 64 too
LIST_MODES = {int(C["GL_COMPILE"]): False, int(C["GL_COMPILE_AND_EXECUTE"]): True}
CALL_LISTS_TYPES = {int(C["GL_BYTE"]): np.int8, int(C["GL_UNSIGNED_BYTE"]): np.uint8,
                    int(C["GL_SHORT"]): np.int16, int(C["GL_UNSIGNED_SHORT"]): np.uint16,
                    int(C["GL_INT"]): np.int32, int(C["GL_UNSIGNED_INT"]): np.uint32,
                    int(C["GL_FLOAT"]): np.float32}
# Section 5.4: names of 2, 3 or 4 unsigned bytes each, the first byte the most significant.
CALL_LISTS_BYTES = {int(C["GL_2_BYTES"]): 2, int(C["GL_3_BYTES"]): 3, int(C["GL_4_BYTES"]): 4}


MAX_LIST_NAME = 2 ** 32 - 1     # list names are GLuint


def _uint(value) -> int:
    """A GLuint argument as PyOpenGL passes it (ctypes wraps: -1 is 2^32 - 1)."""
    return int(value) & MAX_LIST_NAME


def _sizei(value) -> int:
    """A GLsizei argument as PyOpenGL passes it (ctypes wraps: 2^31 is -2^31)."""
    return (int(value) + 2 ** 31) % 2 ** 32 - 2 ** 31


@dataclass
class DisplayList:
    name: int
    execute: bool                          # GL_COMPILE_AND_EXECUTE
    calls: list = field(default_factory=list)


@dataclass
class ListNames:
    """Section 5.4's name space: the lists glEndList defined (by name), the names glGenLists
    reserved as sorted, disjoint ranges [start, stop) (a reserved name is a list, an empty one,
    without costing anything per name), and the highest name ever used."""
    lists: dict = field(default_factory=dict)
    reserved: list = field(default_factory=list)
    highest: int = 0

    def __contains__(self, name: int) -> bool:
        if name in self.lists:
            return True
        i = bisect.bisect_right(self.reserved, [name, MAX_LIST_NAME + 1]) - 1
        return i >= 0 and self.reserved[i][0] <= name < self.reserved[i][1]

    def get(self, name: int):
        return self.lists.get(name)

    def define(self, display_list: DisplayList) -> None:
        self.lists[display_list.name] = display_list
        self.highest = max(self.highest, display_list.name)

    def reserve(self, n: int) -> int:
        """n unused consecutive names, reserved; their first, or 0 when there are none. As in
        Mesa, the names above the highest one used so far (deleting lists does not lower it),
        else the first gap wide enough."""
        first = self.highest + 1 if self.highest + n <= MAX_LIST_NAME else self._first_gap(n)
        if first and self.reserved and self.reserved[-1][1] == first:
            self.reserved[-1][1] += n          # glGenLists(1) after glGenLists(1): one range
        elif first:
            bisect.insort(self.reserved, [first, first + n])
        if first:
            self.highest = max(self.highest, first + n - 1)
        return first

    def _first_gap(self, n: int) -> int:
        used = sorted([[name, name + 1] for name in self.lists] + self.reserved)
        candidate = 1
        for start, stop in used:
            if start - candidate >= n:
                break
            candidate = max(candidate, stop)
        return candidate if candidate + n - 1 <= MAX_LIST_NAME else 0

    def delete(self, first: int, n: int) -> None:
        """Forget names [first, first + n): time proportional to the names that exist."""
        stop = first + n
        names = range(first, stop) if n <= len(self.lists) else \
            [name for name in self.lists if first <= name < stop]
        for name in names:
            self.lists.pop(name, None)
        lo, hi = self._span(first, stop)
        self.reserved[lo:hi] = [r for start, end in self.reserved[lo:hi]
                                for r in ([start, first], [stop, end]) if r[0] < r[1]]

    def _span(self, first: int, stop: int) -> tuple[int, int]:
        """The slice of `reserved` whose ranges overlap [first, stop)."""
        lo = bisect.bisect_left(self.reserved, [first, 0])
        if lo and self.reserved[lo - 1][1] > first:
            lo -= 1
        return lo, bisect.bisect_left(self.reserved, [stop, 0])


@command(error_result=0)
def glGenLists(ctx, range):
    n = _sizei(range)
    if n < 0:
        raise invalid_value("negative range")
    if n == 0:
        return 0
    return ctx.display_lists.reserve(n)


@command
def glNewList(ctx, list, mode):
    # Of two faults, a list already being compiled is reported first, as Mesa does.
    if ctx.compiling_list is not None:
        raise invalid_operation("glNewList inside glNewList")
    name = _uint(list)
    if name == 0:
        raise invalid_value("list name 0")
    if int(mode) not in LIST_MODES:
        raise invalid_enum("mode must be GL_COMPILE or GL_COMPILE_AND_EXECUTE")
    ctx.compiling_list = DisplayList(name, LIST_MODES[int(mode)])


@command
def glEndList(ctx):
    if ctx.compiling_list is None:
        raise invalid_operation("glEndList without glNewList")
    done, ctx.compiling_list = ctx.compiling_list, None
    ctx.display_lists.define(done)           # replaces the old contents only now


def execute_list(ctx, name: int) -> None:
    target = ctx.display_lists.get(_uint(name))
    if target is None or ctx.replaying_list >= MAX_LIST_NESTING:
        return    # calling an undefined list does nothing (section 5.4)
    ctx.replaying_list += 1
    try:
        for function, args in target.calls:
            function(*args)
    finally:
        ctx.replaying_list -= 1


@command(inside_begin_end=True)
def glCallList(ctx, list):
    execute_list(ctx, list)


@command(inside_begin_end=True)
def glCallLists(ctx, *args):
    """glCallLists(n, type, lists) as in C, or PyOpenGL's glCallLists(lists)."""
    if len(args) == 1:
        names = np.asarray(args[0]).ravel()
        if names.dtype.kind not in "iuf":
            names = np.frombuffer(bytes(args[0]), dtype=np.uint8) if isinstance(args[0], (bytes, bytearray)) \
                else names.astype(np.int64)
    else:
        n, gl_type, lists = args
        n = _sizei(n)
        if n < 0:
            raise invalid_value("negative count")
        dtype = CALL_LISTS_TYPES.get(int(gl_type))
        width = CALL_LISTS_BYTES.get(int(gl_type))
        if dtype is None and width is None:
            raise invalid_enum("bad type")
        if width is not None:
            raw = np.frombuffer(lists, np.uint8) if isinstance(lists, (bytes, bytearray)) \
                else np.asarray(lists, np.uint8).ravel()
            count = min(int(n), len(raw) // width)
            digits = raw[:width * count].reshape(count, width).astype(np.int64)
            names = digits @ (256 ** np.arange(width - 1, -1, -1, dtype=np.int64))
        elif isinstance(lists, (bytes, bytearray)):
            names = np.frombuffer(lists, dtype=dtype)[:int(n)]
        else:
            names = np.asarray(lists, dtype=dtype).ravel()[:int(n)]
    base = ctx.state.list_base
    if names.dtype.kind == "f":
        # GL_FLOAT names are truncated to integers; a NaN, infinite or out-of-range one names no list.
        names = np.trunc(names[np.abs(names) < 2.0 ** 32])
    for name in names.astype(np.int64).tolist():
        execute_list(ctx, base + name)


@command
def glListBase(ctx, base):
    ctx.state.list_base = int(base)


@command
def glDeleteLists(ctx, list, range):
    n = _sizei(range)
    if n < 0:
        raise invalid_value("negative range")
    ctx.display_lists.delete(_uint(list), n)


@command(error_result=0)
def glIsList(ctx, list):
    # Mesa counts names reserved by glGenLists as lists already (they hold empty lists).
    return int(_uint(list) in ctx.display_lists)


__all__ = ["glGenLists", "glNewList", "glEndList", "glCallList", "glCallLists", "glListBase",
           "glDeleteLists", "glIsList"]
