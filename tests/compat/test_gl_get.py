"""Integer and float queries after state changes (GL 2.1 section 6.1.2's conversions), exactly
as Mesa answers them, except where Mesa deviates from the spec (written out below)."""
import numpy as np

from tests.conformance.mesa import mesa_run, require_mesa
from tests.conformance.softgl_side import softgl_run

CASES = {
    "material diffuse as int": lambda GL: GL.glGetMaterialiv(GL.GL_FRONT, GL.GL_DIFFUSE),
    "light model ambient as int": lambda GL: GL.glGetIntegerv(GL.GL_LIGHT_MODEL_AMBIENT),
    "current colour as int": lambda GL: (GL.glColor4f(0.5, 0.3, 0.7, 0.9), GL.glGetIntegerv(GL.GL_CURRENT_COLOR))[1],
    "light ambient as int": lambda GL: (GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (0.3, 0.5, 0.7, 0.1)),
                                        GL.glGetLightiv(GL.GL_LIGHT0, GL.GL_AMBIENT))[1],
    "clear colour as int": lambda GL: (GL.glClearColor(0.3, 0.5, 0.7, 0.1), GL.glGetIntegerv(GL.GL_COLOR_CLEAR_VALUE))[1],
    "depth range as int": lambda GL: (GL.glDepthRange(0.3, 0.8), GL.glGetIntegerv(GL.GL_DEPTH_RANGE))[1],
    "clear depth as int": lambda GL: (GL.glClearDepth(0.3), GL.glGetIntegerv(GL.GL_DEPTH_CLEAR_VALUE))[1],
    "shininess as int": lambda GL: (GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 12.5), GL.glGetMaterialiv(GL.GL_FRONT, GL.GL_SHININESS))[1],
    "viewport": lambda GL: (GL.glViewport(3, 4, 50, 40), GL.glGetIntegerv(GL.GL_VIEWPORT))[1],
    "current normal as float": lambda GL: (GL.glNormal3f(0.3, -0.5, 0.7), GL.glGetFloatv(GL.GL_CURRENT_NORMAL))[1],
    "spot cutoff as float": lambda GL: (GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 45.6), GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF))[1],
}
# Mesa's glGetLightiv truncates (a C cast) where section 6.1.2 says "rounded to the nearest
# integer": softgl rounds. Mesa's answers, for the record: 45 and (1, 2, -3, 1).
SPEC_ONLY = {
    "spot cutoff as int": (lambda GL: (GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 45.6),
                                       GL.glGetLightiv(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF))[1], [46]),
    "light position as int": (lambda GL: (GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.5, 2.5, -3.5, 1.0)),
                                          GL.glGetLightiv(GL.GL_LIGHT0, GL.GL_POSITION))[1], [2, 3, -4, 1]),
}


def test_queries_match_mesa_exactly():
    require_mesa()
    steps = list(CASES.values())
    ours, mesa = softgl_run(steps), mesa_run(steps)
    for name, a, b in zip(CASES, ours, mesa):
        assert a.error == b.error == 0, name
        assert np.asarray(a.value).dtype == np.asarray(b.value).dtype, name
        assert np.array_equal(np.asarray(a.value), np.asarray(b.value)), (name, a.value, b.value)


def test_non_colour_floats_round_to_nearest_as_the_spec_says():
    for name, (step, expected) in SPEC_ONLY.items():
        (result,) = softgl_run([step])
        assert np.asarray(result.value).ravel().tolist() == expected, name


def test_doubles_beyond_glfloat_read_back_as_inf_without_warnings():
    """glGetFloatv / glGetLightfv of values softgl keeps in double beyond GLfloat's range: inf, as
    Mesa (which keeps GLfloats) returns, and no numpy overflow warning (found by the fuzzer)."""
    import warnings

    from tests.conformance.mesa import mesa_run, require_mesa
    from tests.conformance.softgl_side import softgl_run

    require_mesa()
    steps = [lambda GL: GL.glScaled(1e20, 1e20, 1.0), lambda GL: GL.glScaled(1e20, 1.0, 1.0),
             lambda GL: GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX),
             lambda GL: GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [1.0, 1.0, 0.0, 1.0]),
             lambda GL: GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_POSITION)]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ours = softgl_run(steps)
    mesa = mesa_run(steps)
    for k in (2, 4):
        assert np.array_equal(np.asarray(ours[k].value, np.float64), np.asarray(mesa[k].value, np.float64),
                              equal_nan=True), (k, ours[k].value, mesa[k].value)
