"""Display lists (GL 2.1 section 5.4) against Mesa: images, state, and errors."""
import numpy as np
import pytest

from tests.conformance.compare import assert_images_match
from tests.conformance.mesa import mesa_run, render_mesa, require_mesa
from tests.conformance.scenes import camera, draw_sphere, light, lit, material
from tests.conformance.softgl_side import render_softgl, softgl_run


def _scene_lists(GL, GLU):
    """A lit sphere and a coloured quad in lists, a nested list, COMPILE_AND_EXECUTE, glCallLists
    with a base, and a vertex array dereferenced when compiled (changed afterwards)."""
    camera(GL, GLU, 128, 96)
    lit(GL, (0.1, 0.1, 0.1, 1))
    light(GL, 0, (1.0, 1.0, 2.0, 0.0), specular=(1, 1, 1, 1))
    base = GL.glGenLists(4)
    GL.glNewList(base, GL.GL_COMPILE)
    material(GL, diffuse=(0.8, 0.3, 0.2, 1), specular=(0.5, 0.5, 0.5, 1), shininess=20.0)
    draw_sphere(GL, 0.8, 16, 10)
    GL.glEndList()
    GL.glNewList(base + 1, GL.GL_COMPILE)
    GL.glPushMatrix()
    GL.glTranslatef(-1.2, 0.0, 0.0)
    GL.glCallList(base)                 # nested
    GL.glPopMatrix()
    GL.glEndList()
    verts = np.array([[0.5, -0.8, 0.0], [1.8, -0.8, 0.0], [1.8, 0.6, 0.0], [0.5, 0.6, 0.0]], np.float32)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
    GL.glNewList(base + 2, GL.GL_COMPILE_AND_EXECUTE)   # drawn now and at every call
    GL.glDisable(GL.GL_LIGHTING)
    GL.glColor3f(0.2, 0.6, 0.9)
    GL.glDrawArrays(GL.GL_QUADS, 0, 4)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEndList()
    verts[:] = 0.0                      # the list keeps the vertices it was compiled with
    GL.glTranslatef(0.0, 0.0, 0.3)
    GL.glListBase(base)
    GL.glCallLists([1, 2])
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDeleteLists(base, 4)


def test_display_lists_render_like_mesa():
    require_mesa()
    assert_images_match(render_softgl(_scene_lists, 128, 96), render_mesa(_scene_lists, 128, 96), "display_lists")


def test_list_queries_and_errors_match_mesa():
    require_mesa()
    steps = [
        lambda GL: GL.glGenLists(3),
        lambda GL: GL.glIsList(1),
        lambda GL: GL.glIsList(7),
        lambda GL: GL.glNewList(0, GL.GL_COMPILE),            # INVALID_VALUE
        lambda GL: GL.glNewList(1, GL.GL_RENDER),             # INVALID_ENUM
        lambda GL: GL.glEndList(),                            # INVALID_OPERATION
        lambda GL: GL.glNewList(2, GL.GL_COMPILE),
        lambda GL: GL.glGetIntegerv(GL.GL_LIST_INDEX),
        lambda GL: GL.glGetIntegerv(GL.GL_LIST_MODE),
        lambda GL: GL.glEnable(GL.GL_LIGHTING),               # compiled, not executed
        lambda GL: GL.glNewList(3, GL.GL_COMPILE),            # INVALID_OPERATION
        lambda GL: GL.glEndList(),
        lambda GL: GL.glIsEnabled(GL.GL_LIGHTING),
        lambda GL: GL.glCallList(2),
        lambda GL: GL.glIsEnabled(GL.GL_LIGHTING),
        lambda GL: GL.glDeleteLists(1, -1),                   # INVALID_VALUE
        lambda GL: GL.glGenLists(-1),                         # INVALID_VALUE
        lambda GL: GL.glCallList(99),                         # undefined: nothing
        lambda GL: GL.glGetIntegerv(GL.GL_MAX_LIST_NESTING),
    ]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa]
    values = [(i, a.value, b.value) for i, (a, b) in enumerate(zip(ours, mesa))]
    for i, a, b in values:
        if b is not None and not isinstance(b, str):
            assert a is not None and int(np.asarray(a).ravel()[0]) == int(np.asarray(b).ravel()[0]), (i, a, b)
    # The spec's codes, written out: INVALID_VALUE 0x501, INVALID_ENUM 0x500, INVALID_OPERATION 0x502.
    assert [r.error for r in ours][3:6] == [0x501, 0x500, 0x502]


def test_list_names_match_mesa():
    # Section 5.4: glGenLists reserves unused names (Mesa: above the highest name used so far,
    # which glDeleteLists does not lower); a reserved name is a list; glDeleteLists forgets a
    # range, whatever in it exists.
    require_mesa()
    steps = [
        lambda GL: GL.glGenLists(3),
        lambda GL: GL.glDeleteLists(2, 1),
        lambda GL: GL.glGenLists(1),
        lambda GL: GL.glGenLists(2),
        lambda GL: [GL.glIsList(n) for n in range(8)],
        lambda GL: GL.glNewList(100, GL.GL_COMPILE),
        lambda GL: GL.glIsList(100),                          # not a list before glEndList
        lambda GL: GL.glEndList(),
        lambda GL: GL.glGenLists(10),
        lambda GL: GL.glDeleteLists(103, 4),                  # splits the reserved 101..110
        lambda GL: [GL.glIsList(n) for n in range(99, 113)],
        lambda GL: GL.glDeleteLists(1, 200),                  # (Mesa visits every name of a range)
        lambda GL: [GL.glIsList(n) for n in (1, 4, 100, 110)],
        lambda GL: GL.glGenLists(1),
        lambda GL: GL.glIsList(111),
        lambda GL: GL.glNewList(2 ** 32 - 2, GL.GL_COMPILE),
        lambda GL: GL.glEndList(),
        lambda GL: GL.glGenLists(5),          # no room above: the first free names from 1
        lambda GL: [GL.glIsList(n) for n in (1, 5, 6, 2 ** 32 - 2)],
    ]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0] * len(steps)
    for i, (a, b) in enumerate(zip(ours, mesa)):
        assert np.array_equal(np.asarray(a.value, dtype=object).astype(float),
                              np.asarray(b.value, dtype=object).astype(float)) if b.value is not None \
            else a.value is None, (i, a.value, b.value)
    assert ours[13].value == 111


def test_list_name_work_does_not_grow_with_ranges_or_names():
    # 20,000 glGenLists(1) and one glDeleteLists over 2^31 - 1 names. Searching from name 1 on
    # every call (quadratic) and visiting every name of the range took minutes (Mesa too visits
    # the range: 90 s); a hang guard, not a timing: the work is proportional to the names that
    # exist.
    import threading

    import softgl
    from softgl import GL

    ctx = softgl.Context(8, 8)
    names = []

    def work():
        ctx.make_current()
        names.extend(GL.glGenLists(1) for _ in range(20000))
        GL.glDeleteLists(1, 2 ** 31 - 1)
        names.append(GL.glIsList(20000))

    worker = threading.Thread(target=work, daemon=True)
    worker.start()
    worker.join(60)
    assert not worker.is_alive(), "list name allocation hangs"
    assert names == [*range(1, 20001), 0]


def _translating_list(x, y, z):
    def compile_(name):
        return [lambda GL: GL.glNewList(name, GL.GL_COMPILE), lambda GL: GL.glTranslatef(x, y, z),
                lambda GL: GL.glEndList()]
    return compile_


@pytest.mark.parametrize("gl_type, width", [("GL_2_BYTES", 2), ("GL_3_BYTES", 3), ("GL_4_BYTES", 4)])
def test_call_lists_multi_byte_names_match_mesa(gl_type, width):
    # Section 5.4: each name is `width` unsigned bytes, the first the most significant. The
    # bytes 1, 2(, 3, 4) name 0x0102(0304); the other byte order names a list that moves y.
    require_mesa()
    big = int.from_bytes(bytes(range(1, width + 1)), "big")
    little = int.from_bytes(bytes(range(1, width + 1)), "little")
    steps = [*_translating_list(1, 0, 0)(big), *_translating_list(0, 1, 0)(little),
             *_translating_list(0, 0, 1)(big + 7),
             lambda GL: GL.glCallLists(1, getattr(GL, gl_type), bytes(range(1, width + 1))),
             lambda GL: GL.glListBase(7),
             lambda GL: GL.glCallLists(2, getattr(GL, gl_type), bytes(range(1, width + 1)) * 2),
             lambda GL: GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0] * len(steps)
    # By hand: list `big` once (x + 1), then list big + 7 twice (z + 2).
    np.testing.assert_array_equal(np.asarray(ours[-1].value).ravel()[12:15], [1, 0, 2])
    np.testing.assert_array_equal(np.asarray(ours[-1].value), np.asarray(mesa[-1].value))


def test_commands_section_5_4_executes_at_once_match_mesa():
    # Section 5.4: these commands are executed while a list is compiled, never recorded; calling
    # the list afterwards must not repeat them (GL_CLIENT_ATTRIB_STACK_DEPTH, the unpack
    # alignment, the client state and the names show it).
    require_mesa()
    state = [lambda GL: GL.glGetIntegerv(GL.GL_CLIENT_ATTRIB_STACK_DEPTH),
             lambda GL: GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT),
             lambda GL: GL.glIsEnabled(GL.GL_VERTEX_ARRAY), lambda GL: GL.glIsEnabled(GL.GL_NORMAL_ARRAY),
             lambda GL: [GL.glIsList(n) for n in range(1, 8)]]
    steps = [
        lambda GL: GL.glNewList(5, GL.GL_COMPILE),
        lambda GL: GL.glPushClientAttrib(GL.GL_CLIENT_ALL_ATTRIB_BITS),
        lambda GL: GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 2),
        lambda GL: GL.glEnableClientState(GL.GL_VERTEX_ARRAY),
        lambda GL: GL.glPushClientAttrib(GL.GL_CLIENT_ALL_ATTRIB_BITS),
        lambda GL: GL.glEnableClientState(GL.GL_NORMAL_ARRAY),
        lambda GL: GL.glPopClientAttrib(),
        lambda GL: GL.glGenLists(2),
        lambda GL: GL.glDeleteLists(1, 1),
        lambda GL: GL.glFlush(),
        lambda GL: GL.glFinish(),
        *state,
        lambda GL: GL.glEndList(),
        *state,
        lambda GL: GL.glCallList(5),
        *state,
        lambda GL: GL.glPopClientAttrib(),
        lambda GL: GL.glPopClientAttrib(),                    # STACK_UNDERFLOW at once
        *state,
    ]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa]
    assert [r.error for r in ours][-len(state) - 1] == 0x0504
    for i, (a, b) in enumerate(zip(ours, mesa)):
        if b.value is not None:
            assert np.array_equal(np.asarray(a.value, dtype=float), np.asarray(b.value, dtype=float)), \
                (i, a.value, b.value)


@pytest.mark.filterwarnings("error::RuntimeWarning")       # (casting NaN warned)
def test_call_lists_float_names_match_mesa():
    # GL_FLOAT names are truncated (2.75 calls list 2); NaN and infinite ones call nothing.
    require_mesa()
    names = np.array([2.75, np.nan, np.inf, -np.inf, 1.0], np.float32)
    steps = [*_translating_list(1, 0, 0)(1), *_translating_list(0, 1, 0)(2),
             lambda GL: GL.glCallLists(len(names), GL.GL_FLOAT, names.tobytes()),
             lambda GL: GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0] * len(steps)
    np.testing.assert_array_equal(np.asarray(ours[-1].value).ravel()[12:15], [1, 1, 0])
    np.testing.assert_array_equal(np.asarray(ours[-1].value), np.asarray(mesa[-1].value))


def test_list_arguments_wrap_and_error_order_match_mesa():
    # PyOpenGL passes list names as GLuint and counts as GLsizei through ctypes, which wraps:
    # glDeleteLists(-1, 5) deletes names 2^32 - 1 .. (nothing here), glGenLists(2^31) is a
    # negative count. A glNewList while compiling is GL_INVALID_OPERATION even with list 0.
    require_mesa()
    steps = [
        lambda GL: GL.glGenLists(4),
        lambda GL: GL.glDeleteLists(-1, 5),
        lambda GL: [GL.glIsList(n) for n in (1, 2, 3, 4)],
        lambda GL: GL.glGenLists(2 ** 31),                     # INVALID_VALUE
        lambda GL: GL.glIsList(-1),
        lambda GL: GL.glNewList(3, GL.GL_COMPILE),
        lambda GL: GL.glNewList(0, 0x1234),                    # INVALID_OPERATION first
        lambda GL: GL.glEndList(),
        lambda GL: GL.glGenLists(1),
    ]
    ours, mesa = softgl_run(steps), mesa_run(steps)
    assert [r.error for r in ours] == [r.error for r in mesa] == [0, 0, 0, 0x0501, 0, 0, 0x0502, 0, 0]
    for i, (a, b) in enumerate(zip(ours, mesa)):
        if b.value is not None:
            assert np.array_equal(np.asarray(a.value, dtype=float), np.asarray(b.value, dtype=float)), (i, a, b)
    assert ours[2].value == [1, 1, 1, 1] and ours[-1].value == 5


def test_call_list_zero_follows_the_spec_not_mesa():
    # Section 5.4 names no error for glCallList(0) (docs/CONFORMANCE.md: Mesa's INVALID_VALUE).
    require_mesa()
    steps = [lambda GL: GL.glCallList(0), lambda GL: GL.glCallLists([0])]
    assert [r.error for r in softgl_run(steps)] == [0, 0]
    assert [r.error for r in mesa_run(steps)] == [0x0501, 0]
