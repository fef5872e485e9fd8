"""Capabilities softgl records but does not apply (glEnable / glIsEnabled answer them; see
docs/CONFORMANCE.md, "Not implemented"), each with its attribute groups from the GL 2.1 state
tables (6.x): every one is in the enable group, most in a second one too. The capabilities
softgl applies live with the state they switch (lighting, lights, depth test, culling, ...).

Field names are the capabilities' GL names without GL_, in lower case; the facade derives its
enum table from them. The imaging subset's capabilities (GL_HISTOGRAM, GL_COLOR_TABLE, ...) are
not here: softgl does not offer ARB_imaging, so they are GL_INVALID_ENUM (section 3.6.2), as in Mesa.
"""
from __future__ import annotations

from dataclasses import field, make_dataclass

from .attrib import groups

# name -> (initial value, the group besides "enable"; None when it is only in the enable group)
_CAPABILITIES = {
    "alpha_test": (False, "color_buffer"),
    "blend": (False, "color_buffer"),
    "color_logic_op": (False, "color_buffer"),
    "index_logic_op": (False, "color_buffer"),
    # Table 6.18: dithering starts enabled.
    "dither": (True, "color_buffer"),
    "fog": (False, "fog"),
    "color_sum": (False, "fog"),
    "line_smooth": (False, "line"),
    "line_stipple": (False, "line"),
    "point_smooth": (False, "point"),
    "point_sprite": (False, "point"),
    "polygon_smooth": (False, "polygon"),
    "polygon_stipple": (False, "polygon"),
    "polygon_offset_point": (False, "polygon"),
    "polygon_offset_line": (False, "polygon"),
    "polygon_offset_fill": (False, "polygon"),
    # Table 6.16: multisampling starts enabled.
    "multisample": (True, "multisample"),
    "sample_alpha_to_coverage": (False, "multisample"),
    "sample_alpha_to_one": (False, "multisample"),
    "sample_coverage": (False, "multisample"),
    "scissor_test": (False, "scissor"),
    "stencil_test": (False, "stencil_buffer"),
    "texture_1d": (False, "texture"),
    "texture_2d": (False, "texture"),
    "texture_3d": (False, "texture"),
    "texture_cube_map": (False, "texture"),
    "texture_gen_s": (False, "texture"),
    "texture_gen_t": (False, "texture"),
    "texture_gen_r": (False, "texture"),
    "texture_gen_q": (False, "texture"),
    "auto_normal": (False, "eval"),
    **{f"map{d}_{what}": (False, "eval") for d in (1, 2)
       for what in ("color_4", "index", "normal", "texture_coord_1", "texture_coord_2",
                    "texture_coord_3", "texture_coord_4", "vertex_3", "vertex_4")},
    **{f"clip_plane{i}": (False, "transform") for i in range(6)},
    "vertex_program_point_size": (False, None),
    "vertex_program_two_side": (False, None),
}

Enables = make_dataclass("Enables", [
    (name, bool, field(default=initial, metadata=groups("enable", *([other] if other else []))))
    for name, (initial, other) in _CAPABILITIES.items()])
Enables.__doc__ = "The recorded capabilities, each True while enabled."
Enables.__module__ = __name__
