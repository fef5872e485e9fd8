"""glPushAttrib / glPopAttrib (GL 2.1 section 6.1.14) against Mesa: what each group restores,
and the stack errors."""
import numpy as np

from tests.conformance.compare import assert_images_match
from tests.conformance.mesa import mesa_run, render_mesa, require_mesa
from tests.conformance.scenes import camera, draw_sphere, light, lit, material
from tests.conformance.softgl_side import render_softgl, softgl_module, softgl_run


def _steps():
    return [
        lambda GL: GL.glPushAttrib(GL.GL_LIGHTING_BIT | GL.GL_ENABLE_BIT),
        lambda GL: (GL.glEnable(GL.GL_LIGHTING), GL.glEnable(GL.GL_LIGHT3), GL.glShadeModel(GL.GL_FLAT),
                    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0)),
                    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0)),
                    GL.glEnable(GL.GL_DEPTH_TEST), GL.glDepthFunc(GL.GL_GREATER)),
        lambda GL: GL.glGetIntegerv(GL.GL_ATTRIB_STACK_DEPTH),
        lambda GL: GL.glPopAttrib(),
        lambda GL: GL.glIsEnabled(GL.GL_LIGHTING),
        lambda GL: GL.glIsEnabled(GL.GL_LIGHT3),
        lambda GL: GL.glIsEnabled(GL.GL_DEPTH_TEST),          # enable bit: restored
        lambda GL: GL.glGetIntegerv(GL.GL_DEPTH_FUNC),        # depth bit not pushed: GREATER stays
        lambda GL: GL.glGetIntegerv(GL.GL_SHADE_MODEL),
        lambda GL: GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE),
        lambda GL: GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR),
        lambda GL: (GL.glPushAttrib(GL.GL_VIEWPORT_BIT | GL.GL_POLYGON_BIT | GL.GL_COLOR_BUFFER_BIT | GL.GL_CURRENT_BIT),
                    GL.glViewport(1, 2, 3, 4), GL.glCullFace(GL.GL_FRONT), GL.glClearColor(1, 0, 0, 1),
                    GL.glColor3f(0.5, 0.25, 0.125), GL.glPopAttrib(), GL.glGetIntegerv(GL.GL_VIEWPORT))[-1],
        lambda GL: GL.glGetIntegerv(GL.GL_CULL_FACE_MODE),
        lambda GL: GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE),
        lambda GL: GL.glGetFloatv(GL.GL_CURRENT_COLOR),
        lambda GL: GL.glPopAttrib(),                          # underflow
        lambda GL: [GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS) for _ in range(16)] and GL.glGetError(),
        lambda GL: GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS),    # overflow at 17
        lambda GL: GL.glGetIntegerv(GL.GL_MAX_ATTRIB_STACK_DEPTH),
    ]


def test_push_pop_attrib_matches_mesa():
    require_mesa()
    ours, mesa = softgl_run(_steps()), mesa_run(_steps())
    # Known Mesa deviations: the material (lighting group, GL 2.1 table 6.11) and the current
    # colour (current group) are restored by the pop in the spec; Mesa 22 keeps the values set
    # after the push (it also holds them as current vertex attributes, which the pop leaves).
    spec = {10: [0.0, 0.0, 0.0, 1.0], 14: [1.0, 1.0, 1.0, 1.0]}
    mesa_kept = {10: [0.5, 0.5, 0.5, 1.0], 14: [0.5, 0.25, 0.125, 1.0]}
    for i, expected in spec.items():
        assert np.asarray(ours[i].value).tolist() == expected
        assert np.asarray(mesa[i].value).tolist() == mesa_kept[i]
    for i, (a, b) in enumerate(zip(ours, mesa)):
        assert a.error == b.error, (i, a.error, b.error)
        if b.value is not None and i not in spec:
            np.testing.assert_allclose(np.asarray(a.value, float), np.asarray(b.value, float), rtol=1e-6, err_msg=str(i))
    # The spec's codes: STACK_UNDERFLOW 0x504, STACK_OVERFLOW 0x503.
    assert ours[15].error == 0x504 and ours[17].error == 0x503


def _scene(GL, GLU):
    camera(GL, GLU, 96, 72)
    lit(GL, (0.1, 0.1, 0.1, 1))
    light(GL, 0, (1.0, 1.0, 1.0, 0.0))
    material(GL, diffuse=(0.8, 0.3, 0.2, 1))
    GL.glPushAttrib(GL.GL_LIGHTING_BIT)
    material(GL, diffuse=(0.2, 0.3, 0.9, 1))
    GL.glTranslatef(-0.9, 0.0, 0.0)
    draw_sphere(GL, 0.6, 12, 8)
    GL.glPopAttrib()                       # back to the red material
    GL.glTranslatef(1.8, 0.0, 0.0)
    draw_sphere(GL, 0.6, 12, 8)


def test_attrib_stack_in_a_scene_renders_like_mesa():
    require_mesa()
    assert_images_match(render_softgl(_scene, 96, 72), render_mesa(_scene, 96, 72), "push_attrib")


def test_client_attrib_line_width_point_size_match_mesa():
    require_mesa()
    import numpy as _np
    verts = _np.zeros((3, 3), _np.float32)
    steps = [
        lambda GL: (GL.glLineWidth(3.0), GL.glPointSize(2.5), GL.glGetFloatv(GL.GL_LINE_WIDTH))[-1],
        lambda GL: GL.glGetFloatv(GL.GL_POINT_SIZE),
        lambda GL: GL.glLineWidth(0.0),                            # INVALID_VALUE
        lambda GL: GL.glPointSize(-1.0),                           # INVALID_VALUE
        lambda GL: (GL.glPushAttrib(GL.GL_LINE_BIT | GL.GL_POINT_BIT), GL.glLineWidth(5.0), GL.glPointSize(4.0),
                    GL.glPopAttrib(), GL.glGetFloatv(GL.GL_LINE_WIDTH))[-1],
        lambda GL: GL.glGetFloatv(GL.GL_POINT_SIZE),
        lambda GL: (GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT), GL.glEnableClientState(GL.GL_VERTEX_ARRAY),
                    GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts), GL.glGetIntegerv(GL.GL_CLIENT_ATTRIB_STACK_DEPTH))[-1],
        lambda GL: GL.glIsEnabled(GL.GL_VERTEX_ARRAY),
        lambda GL: (GL.glPopClientAttrib(), GL.glIsEnabled(GL.GL_VERTEX_ARRAY))[-1],
        lambda GL: GL.glPopClientAttrib(),                         # STACK_UNDERFLOW
    ]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    for i, (a, b) in enumerate(zip(ours, mesa)):
        assert a.error == b.error, (i, a.error, b.error)
        if b.value is not None:
            np.testing.assert_allclose(np.asarray(a.value, float), np.asarray(b.value, float), err_msg=str(i))
    assert [r.error for r in ours][2:4] == [0x501, 0x501] and ours[-1].error == 0x504


# --- every group against every piece of state ------------------------------------------------
#
# Each state item is (a, b): `a` sets a non-default value before the push, `b` another one after
# it; after the pop every query softgl answers is compared with Mesa's after the same sequence.
# A pushed group must bring back the `a` values of its state, every other state keeps `b`.

import pytest  # noqa: E402

from softgl.compat import gl_get, gl_pixels  # noqa: E402,F401  (gl_pixels registers its queries)
from softgl.compat.enums import CONSTANTS as _C, NAME_OF_VALUE  # noqa: E402
from softgl.compat.gl_raster import _RECORDED_CAPS  # noqa: E402
from softgl.compat.gl_vertex import CLIENT_STATES  # noqa: E402

# The imaging subset's capabilities: without ARB_imaging, GL_INVALID_ENUM (Mesa and softgl).
_IMAGING = ["GL_COLOR_TABLE", "GL_POST_CONVOLUTION_COLOR_TABLE", "GL_POST_COLOR_MATRIX_COLOR_TABLE",
            "GL_CONVOLUTION_1D", "GL_CONVOLUTION_2D", "GL_SEPARABLE_2D", "GL_HISTOGRAM", "GL_MINMAX"]
_APPLIED_CAPS = ["GL_LIGHTING", *[f"GL_LIGHT{i}" for i in range(8)], "GL_DEPTH_TEST", "GL_CULL_FACE",
                 "GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_COLOR_MATERIAL"]
_CAPS = _APPLIED_CAPS + sorted(NAME_OF_VALUE[c] for c in _RECORDED_CAPS)
_CLIENT_CAPS = sorted(NAME_OF_VALUE[c] for c in CLIENT_STATES)
_INITIALLY_ENABLED = {"GL_DITHER", "GL_MULTISAMPLE"}
# Queries not compared with Mesa: softgl's extension; implementation limits (not state); the
# raster texture coordinates (softgl has no texture coordinate generation, docs/CONFORMANCE.md).
_NOT_COMPARED = {"GL_SPECULAR_MODEL_SOFTGL", "GL_MAX_CLIP_PLANES", "GL_MAX_TEXTURE_SIZE",
                 "GL_MAX_ELEMENTS_VERTICES", "GL_MAX_ELEMENTS_INDICES", "GL_CURRENT_RASTER_TEXTURE_COORDS",
                 # Lit under GL_SINGLE_COLOR: softgl (0, 0, 0, 0), Mesa (0, 0, 0, 1); lighting, not the stack.
                 "GL_CURRENT_RASTER_SECONDARY_COLOR"}
# PyOpenGL has no output size for these: the query is given the array to fill.
_SIZED = {"GL_CURRENT_SECONDARY_COLOR": 4, "GL_CURRENT_RASTER_SECONDARY_COLOR": 4}

# Client arrays (never drawn from): large enough for every size and stride used below.
_DOUBLES = np.zeros(64, np.float64)
_FLOATS = np.zeros(64, np.float32)
_BYTES = np.zeros(64, np.uint8)


def _matrices(angle):
    def set_(GL):
        for mode in (GL.GL_MODELVIEW, GL.GL_PROJECTION, GL.GL_TEXTURE):
            GL.glMatrixMode(mode)
            GL.glPushMatrix()
            GL.glRotatef(angle, 0.0, 0.0, 1.0)
    return set_


def _caps(toggled: bool):
    def set_(GL):
        for name in _CAPS:
            on = toggled != (name in _INITIALLY_ENABLED)
            (GL.glEnable if on else GL.glDisable)(getattr(GL, name))
        for name in _CLIENT_CAPS:
            (GL.glEnableClientState if toggled else GL.glDisableClientState)(getattr(GL, name))
    return set_


def _lights(k):
    def set_(GL):
        for i in range(8):
            light = GL.GL_LIGHT0 + i
            GL.glLightfv(light, GL.GL_AMBIENT, (0.1 * k, 0.2, 0.3, 0.4))
            GL.glLightfv(light, GL.GL_DIFFUSE, (0.5, 0.1 * k, 0.7, 0.8))
            GL.glLightfv(light, GL.GL_SPECULAR, (0.9, 0.1, 0.1 * k, 0.3))
            GL.glLightfv(light, GL.GL_POSITION, (1.0, 2.0 * k, 3.0, 1.0))
            GL.glLightfv(light, GL.GL_SPOT_DIRECTION, (0.0, k, -1.0))
            GL.glLightf(light, GL.GL_SPOT_EXPONENT, 2.0 * k + i)
            GL.glLightf(light, GL.GL_SPOT_CUTOFF, 10.0 * k)
            GL.glLightf(light, GL.GL_CONSTANT_ATTENUATION, 2.0 * k)
            GL.glLightf(light, GL.GL_LINEAR_ATTENUATION, 0.5 * k)
            GL.glLightf(light, GL.GL_QUADRATIC_ATTENUATION, 0.25 * k)
    return set_


def _materials(k):
    def set_(GL):
        for face, j in ((GL.GL_FRONT, 1), (GL.GL_BACK, 2)):
            GL.glMaterialfv(face, GL.GL_AMBIENT, (0.1 * k, 0.1 * j, 0.3, 1.0))
            GL.glMaterialfv(face, GL.GL_DIFFUSE, (0.2, 0.1 * k, 0.1 * j, 1.0))
            GL.glMaterialfv(face, GL.GL_SPECULAR, (0.1 * j, 0.3, 0.1 * k, 1.0))
            GL.glMaterialfv(face, GL.GL_EMISSION, (0.1 * k, 0.2, 0.1 * j, 1.0))
            GL.glMaterialf(face, GL.GL_SHININESS, 10.0 * k + j)
            GL.glMaterialfv(face, GL.GL_COLOR_INDEXES, (k, k + j, k + 2 * j))
    return set_


def _pixel_store(k):
    def set_(GL):
        for direction in ("PACK", "UNPACK"):
            for name in ("ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "IMAGE_HEIGHT", "SKIP_IMAGES"):
                GL.glPixelStorei(getattr(GL, f"GL_{direction}_{name}"), 3 * k)
            GL.glPixelStorei(getattr(GL, f"GL_{direction}_ALIGNMENT"), 2 if k == 1 else 8)
            GL.glPixelStorei(getattr(GL, f"GL_{direction}_SWAP_BYTES"), k == 1)
            GL.glPixelStorei(getattr(GL, f"GL_{direction}_LSB_FIRST"), k == 1)
    return set_


def _hints(GL, mode):
    for name in ("PERSPECTIVE_CORRECTION", "POINT_SMOOTH", "LINE_SMOOTH", "POLYGON_SMOOTH", "FOG",
                 "GENERATE_MIPMAP", "TEXTURE_COMPRESSION", "FRAGMENT_SHADER_DERIVATIVE"):
        GL.glHint(getattr(GL, f"GL_{name}_HINT"), mode)


# (a, b) pairs in the order they run; the matrices before the matrix mode they leave behind.
_STATE = [
    (_matrices(30.0), _matrices(60.0)),
    (lambda GL: GL.glMatrixMode(GL.GL_PROJECTION), lambda GL: GL.glMatrixMode(GL.GL_TEXTURE)),
    (lambda GL: GL.glViewport(1, 2, 30, 40), lambda GL: GL.glViewport(3, 4, 50, 20)),
    (lambda GL: GL.glDepthRange(0.2, 0.8), lambda GL: GL.glDepthRange(0.4, 0.6)),
    (lambda GL: GL.glShadeModel(GL.GL_FLAT), lambda GL: GL.glShadeModel(GL.GL_SMOOTH)),
    (lambda GL: GL.glColorMaterial(GL.GL_FRONT, GL.GL_SPECULAR), lambda GL: GL.glColorMaterial(GL.GL_BACK, GL.GL_EMISSION)),
    (lambda GL: (GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.2, 0.3, 0.4)),
                 GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, 1), GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1),
                 GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)),
     lambda GL: (GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.6, 0.7, 0.8)),
                 GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, 0), GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 0),
                 GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SINGLE_COLOR))),
    (_lights(1), _lights(2)),
    (_materials(1), _materials(2)),
    (lambda GL: (GL.glColor4f(0.1, 0.2, 0.3, 0.4),
                 GL.glNormal3f(0.0, 1.0, 0.0), GL.glEdgeFlag(False), GL.glRasterPos3f(0.1, 0.2, 0.3)),
     lambda GL: (GL.glColor4f(0.6, 0.7, 0.8, 0.9),
                 GL.glNormal3f(1.0, 0.0, 0.0), GL.glEdgeFlag(True), GL.glRasterPos3f(-0.2, 0.1, 0.0))),
    (lambda GL: (GL.glDepthFunc(GL.GL_GREATER), GL.glDepthMask(False), GL.glClearDepth(0.25)),
     lambda GL: (GL.glDepthFunc(GL.GL_EQUAL), GL.glDepthMask(True), GL.glClearDepth(0.75))),
    (lambda GL: (GL.glClearColor(0.1, 0.2, 0.3, 0.4), GL.glColorMask(1, 0, 1, 0), GL.glDrawBuffer(GL.GL_BACK)),
     lambda GL: (GL.glClearColor(0.5, 0.6, 0.7, 0.8), GL.glColorMask(0, 1, 0, 1), GL.glDrawBuffer(GL.GL_FRONT_AND_BACK))),
    (lambda GL: GL.glReadBuffer(GL.GL_BACK), lambda GL: GL.glReadBuffer(GL.GL_FRONT_LEFT)),
    (lambda GL: (GL.glCullFace(GL.GL_FRONT), GL.glFrontFace(GL.GL_CW), GL.glPolygonMode(GL.GL_FRONT, GL.GL_LINE),
                 GL.glPolygonMode(GL.GL_BACK, GL.GL_POINT)),
     lambda GL: (GL.glCullFace(GL.GL_FRONT_AND_BACK), GL.glFrontFace(GL.GL_CCW),
                 GL.glPolygonMode(GL.GL_FRONT, GL.GL_POINT), GL.glPolygonMode(GL.GL_BACK, GL.GL_LINE))),
    (lambda GL: (GL.glLineWidth(2.0), GL.glPointSize(3.0)), lambda GL: (GL.glLineWidth(4.0), GL.glPointSize(5.0))),
    (lambda GL: _hints(GL, GL.GL_NICEST), lambda GL: _hints(GL, GL.GL_FASTEST)),
    (lambda GL: GL.glListBase(5), lambda GL: GL.glListBase(9)),
    (_pixel_store(1), _pixel_store(2)),
    (lambda GL: (GL.glVertexPointer(2, GL.GL_DOUBLE, 24, _DOUBLES), GL.glNormalPointer(GL.GL_DOUBLE, 32, _DOUBLES),
                 GL.glColorPointer(3, GL.GL_UNSIGNED_BYTE, 4, _BYTES), GL.glTexCoordPointer(2, GL.GL_DOUBLE, 24, _DOUBLES)),
     lambda GL: (GL.glVertexPointer(3, GL.GL_FLOAT, 16, _FLOATS), GL.glNormalPointer(GL.GL_FLOAT, 16, _FLOATS),
                 GL.glColorPointer(4, GL.GL_FLOAT, 20, _FLOATS), GL.glTexCoordPointer(3, GL.GL_FLOAT, 16, _FLOATS))),
    (lambda GL: GL.glClearStencil(3), lambda GL: GL.glClearStencil(5)),
    (_caps(True), _caps(False)),
]


def _sized_query(GL, pname, size):
    out = np.zeros(size, np.float32)
    value = GL.glGetFloatv(pname, out)
    # PyOpenGL fills `out` and returns as many values as its own size table says (here 1).
    return value if np.size(value) == size else out


def _queries():
    """(label, query) for every glGet pname softgl answers, every capability, every light and
    material parameter."""
    queries = [(NAME_OF_VALUE[p], lambda GL, p=p: GL.glGetFloatv(p)) for p in sorted(gl_get.GETTERS)
               if NAME_OF_VALUE[p] not in _NOT_COMPARED | set(_SIZED)]
    queries += [(name, lambda GL, n=name, k=k: _sized_query(GL, getattr(GL, n), k))
                for name, k in _SIZED.items() if name not in _NOT_COMPARED]
    queries += [(name, lambda GL, n=name: GL.glIsEnabled(getattr(GL, n))) for name in _CAPS + _CLIENT_CAPS]
    for i in range(8):
        for pname in ("AMBIENT", "DIFFUSE", "SPECULAR", "POSITION", "SPOT_DIRECTION", "SPOT_EXPONENT",
                      "SPOT_CUTOFF", "CONSTANT_ATTENUATION", "LINEAR_ATTENUATION", "QUADRATIC_ATTENUATION"):
            queries.append((f"light{i} {pname}",
                            lambda GL, i=i, p=pname: GL.glGetLightfv(GL.GL_LIGHT0 + i, getattr(GL, f"GL_{p}"))))
    for face in ("FRONT", "BACK"):
        for pname in ("AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION", "SHININESS", "COLOR_INDEXES"):
            queries.append((f"{face} material {pname}",
                            lambda GL, f=face, p=pname: GL.glGetMaterialfv(getattr(GL, f"GL_{f}"), getattr(GL, f"GL_{p}"))))
    return queries


_QUERIES = _queries()


def _sequence(push, pop, mask):
    return ([a for a, _ in _STATE] + [lambda GL: push(GL)(mask)] + [b for _, b in _STATE]
            + [lambda GL: pop(GL)()] + [q for _, q in _QUERIES])


def _server(mask):
    return _sequence(lambda GL: GL.glPushAttrib, lambda GL: GL.glPopAttrib, mask)


def _client(mask):
    return _sequence(lambda GL: GL.glPushClientAttrib, lambda GL: GL.glPopClientAttrib, mask)


def _compare(ours, mesa, deviations):
    """Errors of every step and values of every query equal (float32 round-off allowed), except
    where Mesa deviates from the spec: there softgl has the spec's value and Mesa the one given."""
    assert [r.error for r in ours] == [r.error for r in mesa]
    mismatched = []
    first = len(ours) - len(_QUERIES)
    for (label, _), a, b in zip(_QUERIES, ours[first:], mesa[first:]):
        va, vb = np.asarray(a.value, float), np.asarray(b.value, float)
        if label in deviations:
            spec, mesa_value = deviations[label]
            assert (va.tolist(), vb.tolist()) == (spec, mesa_value), label
        elif va.shape != vb.shape or not np.allclose(va, vb, rtol=1e-5, atol=1e-6):
            mismatched.append((label, va.tolist(), vb.tolist()))
    assert not mismatched, mismatched


# Where Mesa 22.3 does not restore what the spec's tables put in a group (docs/CONFORMANCE.md):
# label -> (the spec's value: the one set before the push, Mesa's: the one set after it).
_NICEST, _FASTEST = 0x1102, 0x1101
_LIGHT_ENABLES = {f"GL_LIGHT{i}": (1.0, 0.0) for i in range(8)}     # table 6.10: lighting/enable
_COLOR_SUM = {"GL_COLOR_SUM": (1.0, 0.0)}                            # table 6.13: fog/enable
_HINTS = {name: (_NICEST, _FASTEST) for name in                      # table 6.34: hint
          ("GL_GENERATE_MIPMAP_HINT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT")}
MESA_DEVIATIONS = {
    "GL_ENABLE_BIT": {**_LIGHT_ENABLES, **_COLOR_SUM},
    "GL_FOG_BIT": _COLOR_SUM,
    "GL_HINT_BIT": _HINTS,
    "GL_ALL_ATTRIB_BITS": {**_COLOR_SUM, **_HINTS},
}


SERVER_BITS = ["GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_POLYGON_STIPPLE_BIT",
               "GL_PIXEL_MODE_BIT", "GL_LIGHTING_BIT", "GL_FOG_BIT", "GL_DEPTH_BUFFER_BIT", "GL_ACCUM_BUFFER_BIT",
               "GL_STENCIL_BUFFER_BIT", "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_ENABLE_BIT",
               "GL_COLOR_BUFFER_BIT", "GL_HINT_BIT", "GL_EVAL_BIT", "GL_LIST_BIT", "GL_TEXTURE_BIT",
               "GL_SCISSOR_BIT", "GL_MULTISAMPLE_BIT", "GL_ALL_ATTRIB_BITS"]
CLIENT_BITS = ["GL_CLIENT_PIXEL_STORE_BIT", "GL_CLIENT_VERTEX_ARRAY_BIT", "GL_CLIENT_ALL_ATTRIB_BITS"]


@pytest.mark.parametrize("bit", SERVER_BITS + ["none"])
def test_every_group_restores_what_mesa_restores(bit):
    require_mesa()
    mask = 0 if bit == "none" else int(_C[bit])
    ours, mesa = softgl_run(_server(mask)), mesa_run(_server(mask))
    _compare(ours, mesa, MESA_DEVIATIONS.get(bit, {}))


@pytest.mark.parametrize("bit", CLIENT_BITS + ["none"])
def test_every_client_group_restores_what_mesa_restores(bit):
    require_mesa()
    mask = 0 if bit == "none" else int(_C[bit])
    ours, mesa = softgl_run(_client(mask)), mesa_run(_client(mask))
    _compare(ours, mesa, {})


# State the sequence above cannot change: implementation limits and buffer sizes, stack depths
# after balanced pushes, display list compilation, render mode and feedback buffer, the colour
# index, the validity of a raster position that stays inside the view volume.
def _is_limit(label: str) -> bool:
    return (label.startswith(("GL_MAX_", "GL_ALIASED_", "GL_SMOOTH_")) or label.endswith("_BITS")
            or label in ("GL_RGBA_MODE", "GL_INDEX_MODE", "GL_DOUBLEBUFFER", "GL_AUX_BUFFERS", "GL_STEREO",
                         "GL_SAMPLE_BUFFERS", "GL_SAMPLES"))


_UNCHANGED = {
    "GL_ATTRIB_STACK_DEPTH", "GL_CLIENT_ATTRIB_STACK_DEPTH", "GL_LIST_INDEX", "GL_LIST_MODE", "GL_RENDER_MODE",
    "GL_FEEDBACK_BUFFER_SIZE", "GL_FEEDBACK_BUFFER_TYPE", "GL_CURRENT_RASTER_INDEX", "GL_CURRENT_SECONDARY_COLOR",
    "GL_CURRENT_RASTER_POSITION_VALID",
}


def test_the_sequence_changes_every_query_it_can():
    """Guards the test above: each query's value after the `a` setters differs from a fresh
    context's, and after the `b` setters from that (all measured on Mesa), so a query softgl
    adds without setters here fails until this module sets its state."""
    require_mesa()
    queries = [q for _, q in _QUERIES]
    fresh = mesa_run(queries)
    after_a = mesa_run([a for a, _ in _STATE] + queries)[-len(_QUERIES):]
    after_b = mesa_run(_server(0))[-len(_QUERIES):]
    for before, after in ((fresh, after_a), (after_a, after_b)):
        same = {label for (label, _), x, y in zip(_QUERIES, before, after) if not _is_limit(label)
                and np.array_equal(np.asarray(x.value, float), np.asarray(y.value, float))}
        assert same == _UNCHANGED


def test_issue_9_sequences_match_mesa():
    """The three sequences of issue 9 (section 5), each checked against Mesa and the spec."""
    require_mesa()
    steps = [
        lambda GL: (GL.glDisable(GL.GL_DITHER), GL.glPushAttrib(GL.GL_ENABLE_BIT), GL.glEnable(GL.GL_DITHER),
                    GL.glPopAttrib(), GL.glIsEnabled(GL.GL_DITHER))[-1],
        lambda GL: (GL.glPushClientAttrib(GL.GL_CLIENT_PIXEL_STORE_BIT), GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1),
                    GL.glPopClientAttrib(), GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT))[-1],
        lambda GL: (GL.glRasterPos2f(0.5, 0.5), GL.glPushAttrib(GL.GL_CURRENT_BIT), GL.glRasterPos2f(-0.5, -0.5),
                    GL.glPopAttrib(), GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION))[-1],
    ]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0, 0, 0]
    # Spec: dithering disabled again, alignment back to its initial 4, the raster position of
    # (0.5, 0.5) in the 64 x 64 viewport: window (48, 48), z 0.5, w 1.
    expected = [0, 4, [48.0, 48.0, 0.5, 1.0]]
    for a, b, value in zip(ours, mesa, expected):
        assert np.asarray(a.value).tolist() == np.asarray(b.value).tolist() == value


def test_imaging_capabilities_are_invalid_enums_as_in_mesa():
    require_mesa()
    steps = [lambda GL, n=name: (GL.glEnable(getattr(GL, n)), GL.glIsEnabled(getattr(GL, n)))[-1] for name in _IMAGING]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    # Section 3.6.2: the imaging subset's enums are errors where ARB_imaging is not offered.
    assert [r.error for r in ours] == [r.error for r in mesa] == [0x500] * len(_IMAGING)
    assert [r.value for r in ours] == [r.value for r in mesa] == [0] * len(_IMAGING)


def test_attrib_stacks_between_begin_end_and_in_display_lists_match_mesa():
    require_mesa()
    steps = [
        # Section 2.6.3: none of the four may run between glBegin and glEnd.
        lambda GL: (GL.glBegin(GL.GL_TRIANGLES), GL.glPushAttrib(GL.GL_ENABLE_BIT), GL.glEnd())[-1],
        lambda GL: (GL.glBegin(GL.GL_TRIANGLES), GL.glPushClientAttrib(GL.GL_CLIENT_ALL_ATTRIB_BITS), GL.glEnd())[-1],
        lambda GL: [GL.glGetIntegerv(GL.GL_ATTRIB_STACK_DEPTH), GL.glGetIntegerv(GL.GL_CLIENT_ATTRIB_STACK_DEPTH)],
        lambda GL: (GL.glPushClientAttrib(GL.GL_CLIENT_ALL_ATTRIB_BITS), GL.glBegin(GL.GL_TRIANGLES),
                    GL.glPopClientAttrib(), GL.glEnd())[-1],
        lambda GL: (GL.glPopClientAttrib(), GL.glGetIntegerv(GL.GL_CLIENT_ATTRIB_STACK_DEPTH))[-1],
        # Section 5.4: glPushAttrib / glPopAttrib are compiled, the client ones execute at once.
        lambda GL: (GL.glNewList(1, GL.GL_COMPILE), GL.glPushAttrib(GL.GL_ENABLE_BIT), GL.glEnable(GL.GL_BLEND),
                    GL.glPopAttrib(), GL.glPushClientAttrib(GL.GL_CLIENT_PIXEL_STORE_BIT),
                    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 2), GL.glEndList(),
                    GL.glGetIntegerv(GL.GL_CLIENT_ATTRIB_STACK_DEPTH), GL.glGetIntegerv(GL.GL_ATTRIB_STACK_DEPTH))[-2:],
        lambda GL: (GL.glPopClientAttrib(), GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT))[-1],
        lambda GL: (GL.glEnable(GL.GL_FOG), GL.glCallList(1), GL.glIsEnabled(GL.GL_BLEND), GL.glIsEnabled(GL.GL_FOG))[-2:],
    ]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0x502, 0x502, 0, 0x502, 0, 0, 0, 0]
    values = [np.asarray(r.value).tolist() for r in ours]
    assert values == [np.asarray(r.value).tolist() for r in mesa]
    assert values[2:] == [[0, 0], None, 0, [1, 0], 4, [0, 1]]


def test_softgl_extensions_belong_to_the_lighting_group():
    """softgl's GL_SPECULAR_MODEL_SOFTGL is light-model state and GL_PHONG_SOFTGL a shade model:
    both in the lighting group (table 6.9's light model and shade model rows), nowhere else."""
    GL = softgl_module()
    steps = [
        lambda GL: (GL.glLightModeli(GL.GL_SPECULAR_MODEL_SOFTGL, GL.GL_REFLECTION_SOFTGL),
                    GL.glShadeModel(GL.GL_PHONG_SOFTGL), GL.glPushAttrib(GL.GL_LIGHTING_BIT),
                    GL.glLightModeli(GL.GL_SPECULAR_MODEL_SOFTGL, GL.GL_HALF_VECTOR_SOFTGL),
                    GL.glShadeModel(GL.GL_FLAT), GL.glPopAttrib(),
                    GL.glGetIntegerv(GL.GL_SPECULAR_MODEL_SOFTGL), GL.glGetIntegerv(GL.GL_SHADE_MODEL))[-2:],
        lambda GL: (GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS & ~GL.GL_LIGHTING_BIT),
                    GL.glLightModeli(GL.GL_SPECULAR_MODEL_SOFTGL, GL.GL_HALF_VECTOR_SOFTGL),
                    GL.glShadeModel(GL.GL_FLAT), GL.glPopAttrib(),
                    GL.glGetIntegerv(GL.GL_SPECULAR_MODEL_SOFTGL), GL.glGetIntegerv(GL.GL_SHADE_MODEL))[-2:],
    ]
    results = softgl_run(steps)
    assert [r.error for r in results] == [0, 0]
    assert [list(map(int, r.value)) for r in results] == [
        [GL.GL_REFLECTION_SOFTGL, GL.GL_PHONG_SOFTGL], [GL.GL_HALF_VECTOR_SOFTGL, GL.GL_FLAT]]


def test_draw_and_read_buffers_start_at_the_back_buffer_when_there_is_one():
    """Section 4.2.1 / 4.3.2: GL_DRAW_BUFFER and GL_READ_BUFFER start as GL_BACK in a
    double-buffered context (GL_FRONT in a single-buffered one, as Mesa's OSMesa answers in the
    group tests above); the colour-buffer and pixel-mode groups restore them."""
    import softgl
    GL = softgl_module()
    with softgl.Context(8, 8, double_buffered=True):
        initial = [int(GL.glGetIntegerv(GL.GL_DRAW_BUFFER)), int(GL.glGetIntegerv(GL.GL_READ_BUFFER))]
        GL.glPushAttrib(GL.GL_COLOR_BUFFER_BIT | GL.GL_PIXEL_MODE_BIT)
        GL.glDrawBuffer(GL.GL_FRONT)
        GL.glReadBuffer(GL.GL_FRONT)
        changed = [int(GL.glGetIntegerv(GL.GL_DRAW_BUFFER)), int(GL.glGetIntegerv(GL.GL_READ_BUFFER))]
        GL.glPopAttrib()
        restored = [int(GL.glGetIntegerv(GL.GL_DRAW_BUFFER)), int(GL.glGetIntegerv(GL.GL_READ_BUFFER))]
    assert initial == restored == [0x405, 0x405]     # GL_BACK
    assert changed == [0x404, 0x404]                 # GL_FRONT


def test_pop_that_enables_color_material_tracks_the_current_color_as_mesa():
    """A pop of the enable group that turns GL_COLOR_MATERIAL back on acts as glEnable: the
    tracked material takes the current colour (section 2.14.3); with the lighting group the
    material is restored as it was at the push. Both as in Mesa."""
    require_mesa()

    def sequence(bits):
        return lambda GL: (GL.glColor3f(0.2, 0.4, 0.6), GL.glEnable(GL.GL_COLOR_MATERIAL),
                           GL.glPushAttrib(bits(GL)), GL.glDisable(GL.GL_COLOR_MATERIAL), GL.glColor3f(0.9, 0.1, 0.1),
                           GL.glDepthFunc(GL.GL_LESS), GL.glPopAttrib(), GL.glDepthFunc(GL.GL_LESS),
                           GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE), GL.glIsEnabled(GL.GL_COLOR_MATERIAL))[-2:]

    steps = [sequence(lambda GL: GL.GL_ENABLE_BIT), sequence(lambda GL: GL.GL_LIGHTING_BIT)]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    values = [[np.asarray(v, float).round(6).tolist() for v in r.value] for r in ours]
    assert values == [[np.asarray(v, float).round(6).tolist() for v in r.value] for r in mesa]
    assert values == [[[0.9, 0.1, 0.1, 1.0], 1.0], [[0.2, 0.4, 0.6, 1.0], 1.0]]
