"""glPushAttrib / glPopAttrib (GL 2.1 section 6.1.14): save and restore groups of server state,
and glPushClientAttrib / glPopClientAttrib for the client state.

The state itself says which groups each field belongs to (softgl.state.attrib); here each bit
only names its group. The stacks hold 16 entries, as Mesa's (GL_MAX_ATTRIB_STACK_DEPTH; the
spec's minimum).
"""
from __future__ import annotations

from ..state import attrib
from . import errors
from .core import command, Signal
from .enums import CONSTANTS as C
from .gl_lighting import update_color_material

MAX_ATTRIB_STACK_DEPTH = 16

# Table 6.3's attribute bits -> the group names state fields declare.
_SERVER_BITS = ("CURRENT", "POINT", "LINE", "POLYGON", "POLYGON_STIPPLE", "PIXEL_MODE", "LIGHTING",
                "FOG", "DEPTH_BUFFER", "ACCUM_BUFFER", "STENCIL_BUFFER", "VIEWPORT", "TRANSFORM",
                "ENABLE", "COLOR_BUFFER", "HINT", "EVAL", "LIST", "TEXTURE", "SCISSOR", "MULTISAMPLE")
_CLIENT_BITS = ("CLIENT_PIXEL_STORE", "CLIENT_VERTEX_ARRAY")
SERVER_GROUPS = {int(C[f"GL_{name}_BIT"]): name.lower() for name in _SERVER_BITS}
CLIENT_GROUPS = {int(C[f"GL_{name}_BIT"]): name.lower() for name in _CLIENT_BITS}


def _groups(mask, table: dict[int, str]) -> frozenset:
    mask = int(mask)
    # Bits with no group (GL_ALL_ATTRIB_BITS sets them all) name no state: nothing to save.
    return frozenset(name for bit, name in table.items() if mask & bit)


def _push(ctx, stack: list, mask, table: dict[int, str], what: str) -> None:
    if len(stack) >= MAX_ATTRIB_STACK_DEPTH:
        raise Signal(errors.STACK_OVERFLOW, f"{what} stack is full")
    groups = _groups(mask, table)
    stack.append((groups, attrib.save(ctx.state, groups)))


def _pop(ctx, stack: list, what: str) -> None:
    if not stack:
        raise Signal(errors.STACK_UNDERFLOW, f"{what} stack is empty")
    tracking = ctx.state.color_material.enabled
    groups, saved = stack.pop()
    attrib.restore(ctx.state, saved)
    if ctx.state.color_material.enabled and not tracking and "lighting" not in groups:
        # Turned back on by the enable group alone, as by glEnable: the material takes the
        # current colour (2.14.3). With the lighting group the restored material stands (Mesa
        # restores the enable before the material).
        update_color_material(ctx)


@command
def glPushAttrib(ctx, mask):
    _push(ctx, ctx.attrib_stack, mask, SERVER_GROUPS, "attribute")


@command
def glPopAttrib(ctx):
    _pop(ctx, ctx.attrib_stack, "attribute")


@command
def glPushClientAttrib(ctx, mask):
    _push(ctx, ctx.client_attrib_stack, mask, CLIENT_GROUPS, "client attribute")


@command
def glPopClientAttrib(ctx):
    _pop(ctx, ctx.client_attrib_stack, "client attribute")


__all__ = ["glPushAttrib", "glPopAttrib", "glPushClientAttrib", "glPopClientAttrib"]
