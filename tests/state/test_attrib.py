"""softgl.state.attrib: every piece of GLState names its attribute groups, and save / restore
cover exactly the fields of GL 2.1 table 6.x's groups."""
from dataclasses import fields, is_dataclass

import numpy as np

from softgl.state import attrib
from softgl.state.context import GLState


def _undeclared(record, path=()):
    """Paths of values reachable from record that no field declaration covers."""
    missing = []
    for f in fields(record):
        value = getattr(record, f.name)
        if attrib.declared(f):
            continue
        if is_dataclass(value):
            missing += _undeclared(value, path + (f.name,))
        elif isinstance(value, list) and value and all(is_dataclass(v) for v in value):
            for i, item in enumerate(value):
                missing += _undeclared(item, path + (f.name, i))
        else:
            missing.append(".".join(map(str, path + (f.name,))))
    return missing


def test_every_piece_of_state_declares_its_groups():
    # State added without saying which groups save it (possibly none) would be silently
    # skipped by glPushAttrib: the issue 9 bugs (dither, pixel store, raster position).
    assert _undeclared(GLState()) == []


def _saved_paths(group):
    return sorted(".".join(map(str, path + (name,)))
                  for path, values in attrib.save(GLState(), frozenset({group})) for name, _ in values)


def test_groups_hold_the_fields_of_the_spec_tables():
    # GL 2.1 tables 6.17/6.18 (depth buffer), 6.8 (viewport), 6.12 (line), 6.5 (current).
    assert _saved_paths("depth_buffer") == ["raster.clear_depth", "raster.depth_func", "raster.depth_mask",
                                            "raster.depth_test"]
    assert _saved_paths("viewport") == ["raster.depth_range", "raster.viewport"]
    assert _saved_paths("line") == ["enables.line_smooth", "enables.line_stipple", "raster.line_width"]
    assert _saved_paths("current") == ["current_color", "current_edge_flag", "current_normal",
                                       "current_secondary_color", "raster_pos"]
    assert _saved_paths("client_pixel_store") == ["pixel_store"]
    assert _saved_paths("list") == ["list_base"]
    # Table 6.10: each light's parameters and its enable.
    lighting = _saved_paths("lighting")
    assert "lights.3.spot_cutoff" in lighting and "lights.7.enabled" in lighting
    assert "lights.0.enabled" in _saved_paths("enable")
    assert "lights.0.diffuse" not in _saved_paths("enable")


def test_restore_puts_back_copies_and_client_pointers():
    state = GLState()
    data = np.zeros((4, 3))
    state.client.vertex.data = data
    state.lights[2].diffuse[:] = (0.5, 0.5, 0.5, 1.0)
    saved = attrib.save(state, frozenset({"lighting", "client_vertex_array"}))
    state.lights[2].diffuse[:] = (1.0, 0.0, 0.0, 1.0)   # changed in place after the push
    state.client.vertex.data = None
    attrib.restore(state, saved)
    assert state.lights[2].diffuse.tolist() == [0.5, 0.5, 0.5, 1.0]
    # GL saves the array pointer, not the application's data (section 6.1.14).
    assert state.client.vertex.data is data
