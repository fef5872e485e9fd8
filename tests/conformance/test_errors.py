"""GL errors of the lighting/transform/raster commands: softgl vs the GL 2.1 spec vs Mesa.

Each case sets some state, issues one erroneous step and reads state back.
With error checking off on both sides (C semantics: the command is ignored,
the error flag set, glGetError returns and clears it) we compare

* the error code with the one the GL 2.1 spec names (literal below) -- softgl
  must produce it; Mesa must too unless listed in KNOWN_MESA_DEVIATIONS;
* the state read back after the step: equal between softgl and Mesa, and
  equal to the state read before the step (an erroneous command has no effect,
  GL 2.1 section 2.5).

With softgl's default error checking on, the same step must raise
softgl.GL.GLError with the spec's ``.err`` and a ``.baseOperation`` naming the
same command PyOpenGL's GLError names when it runs the step on Mesa with its
own error checking on (measured in a subprocess, see _pyopengl_raises.py).
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest

from .mesa import mesa_run, require_mesa
from .softgl_side import require_softgl, softgl_module, softgl_run

NO_ERROR = 0
INVALID_ENUM = 0x0500
INVALID_VALUE = 0x0501
INVALID_OPERATION = 0x0502
STACK_OVERFLOW = 0x0503
STACK_UNDERFLOW = 0x0504

BAD_ENUM = 0x1234  # not a GL enum any of these commands accepts

Step = Callable[[ModuleType], Any]


@dataclass(frozen=True)
class Case:
    """One error case: ``setup`` (error free), the erroneous ``call``, the spec's
    error for it, and ``queries`` whose values must not change."""

    name: str
    call: Step
    error: int
    setup: tuple[Step, ...] = ()
    queries: tuple[Step, ...] = ()
    spec: str = ""
    mesa_error: int | None = None  # Mesa's code when it deviates from the spec
    compare_value: bool = False  # also compare the call's return value with Mesa's
    notes: str = field(default="", compare=False)


def _begin_end(*inner: Step, mode: str = "GL_TRIANGLES") -> Step:
    """A step issuing ``inner`` between glBegin(mode) and glEnd; returns the inner results."""

    def step(GL: ModuleType) -> list:
        GL.glBegin(getattr(GL, mode))
        out = [f(GL) for f in inner]
        GL.glEnd()
        return out

    return step


def _push_n(n: int, mode: str) -> Step:
    def step(GL: ModuleType) -> None:
        GL.glMatrixMode(getattr(GL, mode))
        for _ in range(n):
            GL.glPushMatrix()

    return step


def _light_q(pname: str) -> Step:
    return lambda GL: GL.glGetLightfv(GL.GL_LIGHT0, getattr(GL, pname))


def _mat_q(pname: str, face: str = "GL_FRONT") -> Step:
    return lambda GL: GL.glGetMaterialfv(getattr(GL, face), getattr(GL, pname))


def _int_q(pname: str) -> Step:
    return lambda GL: GL.glGetIntegerv(getattr(GL, pname))


def _float_q(pname: str) -> Step:
    return lambda GL: GL.glGetFloatv(getattr(GL, pname))


def _enabled_q(cap: str) -> Step:
    return lambda GL: GL.glIsEnabled(getattr(GL, cap))


_SPOT = (_light_q("GL_SPOT_EXPONENT"), _light_q("GL_SPOT_CUTOFF"))
_ATT = (_light_q("GL_CONSTANT_ATTENUATION"), _light_q("GL_LINEAR_ATTENUATION"), _light_q("GL_QUADRATIC_ATTENUATION"))

# Section 2.5: an unaccepted enum -> INVALID_ENUM, an out-of-range value -> INVALID_VALUE,
# a command outside Begin/End only -> INVALID_OPERATION; 2.12.2 stack errors; 2.14.2 ranges.
CASES: list[Case] = [
    # -- glEnable / glDisable / glIsEnabled
    Case("enable_bad_cap", lambda GL: GL.glEnable(BAD_ENUM), INVALID_ENUM, spec="2.5"),
    Case("disable_bad_cap", lambda GL: GL.glDisable(BAD_ENUM), INVALID_ENUM, spec="2.5"),
    Case("isenabled_bad_cap", lambda GL: bool(GL.glIsEnabled(BAD_ENUM)), INVALID_ENUM, spec="6.1.1",
         compare_value=True),
    Case("enable_light8", lambda GL: GL.glEnable(GL.GL_LIGHT0 + 8), INVALID_ENUM, spec="2.14.1 (MAX_LIGHTS = 8)",
         queries=(_int_q("GL_MAX_LIGHTS"),)),
    # -- glLight
    Case("light_bad_light", lambda GL: GL.glLightfv(GL.GL_LIGHT0 + 8, GL.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0]),
         INVALID_ENUM, spec="2.14.2"),
    Case("light_bad_pname", lambda GL: GL.glLightfv(GL.GL_LIGHT0, BAD_ENUM, [1.0, 0.0, 0.0, 1.0]), INVALID_ENUM,
         spec="2.14.2", queries=(_light_q("GL_DIFFUSE"),)),
    Case("lightf_vector_pname", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_DIFFUSE, 0.5), INVALID_ENUM,
         spec="2.14.2 (Light with a single-valued form)", queries=(_light_q("GL_DIFFUSE"),)),
    Case("spot_exponent_above_128", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 128.5), INVALID_VALUE,
         spec="2.14.2", setup=(lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 7.0),), queries=_SPOT),
    Case("spot_exponent_negative", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, -1.0), INVALID_VALUE,
         spec="2.14.2", queries=_SPOT),
    Case("spot_exponent_128_ok", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 128.0), NO_ERROR,
         spec="2.14.2"),
    Case("spot_cutoff_91", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 91.0), INVALID_VALUE,
         spec="2.14.2", setup=(lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 45.0),), queries=_SPOT),
    Case("spot_cutoff_179", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 179.0), INVALID_VALUE,
         spec="2.14.2", queries=_SPOT),
    Case("spot_cutoff_negative", lambda GL: GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, [-0.5]), INVALID_VALUE,
         spec="2.14.2", queries=_SPOT),
    Case("spot_cutoff_180_ok", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 180.0), NO_ERROR,
         spec="2.14.2", setup=(lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 10.0),)),
    Case("spot_cutoff_90_ok", lambda GL: GL.glLighti(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 90), NO_ERROR, spec="2.14.2"),
    Case("constant_attenuation_negative", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, -0.5),
         INVALID_VALUE, spec="2.14.2", queries=_ATT),
    Case("linear_attenuation_negative", lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, -1e-3),
         INVALID_VALUE, spec="2.14.2", queries=_ATT),
    Case("quadratic_attenuation_negative", lambda GL: GL.glLighti(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, -2),
         INVALID_VALUE, spec="2.14.2", queries=_ATT),
    # -- glGetLight
    Case("getlight_bad_light", lambda GL: GL.glGetLightfv(GL.GL_LIGHT0 + 8, GL.GL_DIFFUSE), INVALID_ENUM,
         spec="6.1.3"),
    # PyOpenGL sizes the output from pname and raises KeyError for an unknown one before
    # calling GL, so a bad-pname query passes its own output array.
    Case("getlight_bad_pname", lambda GL: GL.glGetLightfv(GL.GL_LIGHT0, BAD_ENUM, np.zeros(16, np.float32)),
         INVALID_ENUM, spec="6.1.3"),
    # -- glLightModel
    Case("lightmodel_bad_pname", lambda GL: GL.glLightModelf(BAD_ENUM, 1.0), INVALID_ENUM, spec="2.14.2"),
    Case("lightmodelf_vector_pname", lambda GL: GL.glLightModelf(GL.GL_LIGHT_MODEL_AMBIENT, 0.5), INVALID_ENUM,
         spec="2.14.2", queries=(_float_q("GL_LIGHT_MODEL_AMBIENT"),)),
    Case("lightmodel_bad_color_control", lambda GL: GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, BAD_ENUM),
         INVALID_ENUM, spec="2.14.2", queries=(_int_q("GL_LIGHT_MODEL_COLOR_CONTROL"),)),
    # -- glMaterial
    Case("shininess_above_128", lambda GL: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 129.0), INVALID_VALUE,
         spec="2.14.2", setup=(lambda GL: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 12.0),),
         queries=(_mat_q("GL_SHININESS"),)),
    Case("shininess_negative", lambda GL: GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, [-1.0]),
         INVALID_VALUE, spec="2.14.2", queries=(_mat_q("GL_SHININESS"), _mat_q("GL_SHININESS", "GL_BACK"))),
    Case("shininess_128_ok", lambda GL: GL.glMateriali(GL.GL_BACK, GL.GL_SHININESS, 128), NO_ERROR, spec="2.14.2"),
    Case("material_bad_face", lambda GL: GL.glMaterialfv(BAD_ENUM, GL.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0]),
         INVALID_ENUM, spec="2.14.2", queries=(_mat_q("GL_DIFFUSE"), _mat_q("GL_DIFFUSE", "GL_BACK"))),
    Case("material_bad_pname", lambda GL: GL.glMaterialfv(GL.GL_FRONT, BAD_ENUM, [1.0, 0.0, 0.0, 1.0]),
         INVALID_ENUM, spec="2.14.2"),
    Case("materialf_vector_pname", lambda GL: GL.glMaterialf(GL.GL_FRONT, GL.GL_DIFFUSE, 0.5), INVALID_ENUM,
         spec="2.14.2", queries=(_mat_q("GL_DIFFUSE"),)),
    Case("material_inside_begin_end_ok",
         _begin_end(lambda GL: GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.25, 0.5, 0.75, 1.0])), NO_ERROR,
         spec="2.6.3 (Material is allowed between Begin/End)"),
    # -- glGetMaterial
    Case("getmaterial_front_and_back", lambda GL: GL.glGetMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE),
         INVALID_ENUM, spec="6.1.3 (face is FRONT or BACK)"),
    Case("getmaterial_bad_pname", lambda GL: GL.glGetMaterialfv(GL.GL_FRONT, BAD_ENUM, np.zeros(16, np.float32)),
         INVALID_ENUM, spec="6.1.3"),
    # -- glColorMaterial / glShadeModel / glMatrixMode
    Case("colormaterial_bad_face", lambda GL: GL.glColorMaterial(BAD_ENUM, GL.GL_DIFFUSE), INVALID_ENUM,
         spec="2.14.3", queries=(_int_q("GL_COLOR_MATERIAL_FACE"), _int_q("GL_COLOR_MATERIAL_PARAMETER"))),
    Case("colormaterial_bad_mode", lambda GL: GL.glColorMaterial(GL.GL_FRONT, GL.GL_SHININESS), INVALID_ENUM,
         spec="2.14.3", queries=(_int_q("GL_COLOR_MATERIAL_FACE"), _int_q("GL_COLOR_MATERIAL_PARAMETER"))),
    Case("shademodel_bad", lambda GL: GL.glShadeModel(BAD_ENUM), INVALID_ENUM, spec="2.14.7",
         setup=(lambda GL: GL.glShadeModel(GL.GL_FLAT),), queries=(_int_q("GL_SHADE_MODEL"),)),
    Case("matrixmode_bad", lambda GL: GL.glMatrixMode(BAD_ENUM), INVALID_ENUM, spec="2.11.2",
         setup=(lambda GL: GL.glMatrixMode(GL.GL_PROJECTION),), queries=(_int_q("GL_MATRIX_MODE"),)),
    # -- matrix stacks: Mesa's modelview and projection stacks are 32 deep (spec minimum 32 and 2)
    Case("modelview_overflow", lambda GL: GL.glPushMatrix(), STACK_OVERFLOW, spec="2.11.2",
         setup=(_push_n(31, "GL_MODELVIEW"),),
         queries=(_int_q("GL_MODELVIEW_STACK_DEPTH"), _int_q("GL_MAX_MODELVIEW_STACK_DEPTH"))),
    Case("projection_overflow", lambda GL: GL.glPushMatrix(), STACK_OVERFLOW, spec="2.11.2",
         setup=(_push_n(31, "GL_PROJECTION"),),
         queries=(_int_q("GL_PROJECTION_STACK_DEPTH"), _int_q("GL_MAX_PROJECTION_STACK_DEPTH"))),
    Case("modelview_underflow", lambda GL: GL.glPopMatrix(), STACK_UNDERFLOW, spec="2.11.2",
         setup=(lambda GL: GL.glTranslatef(1.0, 2.0, 3.0),),
         queries=(_int_q("GL_MODELVIEW_STACK_DEPTH"), _float_q("GL_MODELVIEW_MATRIX"))),
    Case("projection_underflow", lambda GL: GL.glPopMatrix(), STACK_UNDERFLOW, spec="2.11.2",
         setup=(lambda GL: GL.glMatrixMode(GL.GL_PROJECTION),), queries=(_int_q("GL_PROJECTION_STACK_DEPTH"),)),
    # -- glViewport / glDepthFunc / glCullFace / glFrontFace
    Case("viewport_negative_width", lambda GL: GL.glViewport(0, 0, -1, 10), INVALID_VALUE, spec="2.11.1",
         setup=(lambda GL: GL.glViewport(3, 4, 50, 40),), queries=(_int_q("GL_VIEWPORT"),)),
    Case("viewport_negative_height", lambda GL: GL.glViewport(0, 0, 10, -5), INVALID_VALUE, spec="2.11.1",
         queries=(_int_q("GL_VIEWPORT"),)),
    Case("depthfunc_bad", lambda GL: GL.glDepthFunc(BAD_ENUM), INVALID_ENUM, spec="4.1.6",
         setup=(lambda GL: GL.glDepthFunc(GL.GL_GEQUAL),), queries=(_int_q("GL_DEPTH_FUNC"),)),
    Case("cullface_bad", lambda GL: GL.glCullFace(BAD_ENUM), INVALID_ENUM, spec="3.5.1",
         setup=(lambda GL: GL.glCullFace(GL.GL_FRONT),), queries=(_int_q("GL_CULL_FACE_MODE"),)),
    Case("frontface_bad", lambda GL: GL.glFrontFace(BAD_ENUM), INVALID_ENUM, spec="3.5.1",
         setup=(lambda GL: GL.glFrontFace(GL.GL_CW),), queries=(_int_q("GL_FRONT_FACE"),)),
    # -- glBegin / glEnd and what is allowed between them (section 2.6.3)
    # The failed glBegin leaves no Begin/End open, so the glEnd adds INVALID_OPERATION, which a
    # single error flag (Mesa's) does not record while INVALID_ENUM is pending.
    Case("begin_bad_mode", lambda GL: (GL.glBegin(BAD_ENUM), GL.glEnd()), INVALID_ENUM, spec="2.6.1"),
    Case("end_without_begin", lambda GL: GL.glEnd(), INVALID_OPERATION, spec="2.6.3"),
    Case("begin_inside_begin", _begin_end(lambda GL: GL.glBegin(GL.GL_POINTS)), INVALID_OPERATION, spec="2.6.3"),
    Case("enable_inside_begin_end", _begin_end(lambda GL: GL.glEnable(GL.GL_LIGHTING)), INVALID_OPERATION,
         spec="2.6.3", queries=(_enabled_q("GL_LIGHTING"),)),
    Case("light_inside_begin_end", _begin_end(lambda GL: GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, [0.5, 0.5, 0.5, 1.0])),
         INVALID_OPERATION, spec="2.6.3", queries=(_light_q("GL_DIFFUSE"),)),
    Case("matrixmode_inside_begin_end", _begin_end(lambda GL: GL.glMatrixMode(GL.GL_PROJECTION)), INVALID_OPERATION,
         spec="2.6.3", queries=(_int_q("GL_MATRIX_MODE"),)),
    Case("viewport_inside_begin_end", _begin_end(lambda GL: GL.glViewport(1, 2, 3, 4)), INVALID_OPERATION,
         spec="2.6.3", queries=(_int_q("GL_VIEWPORT"),)),
    Case("geterror_inside_begin_end", _begin_end(lambda GL: int(GL.glGetError())), INVALID_OPERATION,
         spec="2.6.3 (GetError is not among the commands allowed; it returns 0 there)", compare_value=True),
    Case("rect_inside_begin_end",
         _begin_end(lambda GL: GL.glRectf(0.0, 0.0, 1.0, 1.0), lambda GL: GL.glEnable(GL.GL_LIGHTING)),
         INVALID_OPERATION, spec="2.6.3 (Rect is not allowed between Begin/End; the primitive stays open)",
         queries=(_enabled_q("GL_LIGHTING"),)),
    # -- glPointSize / glLineWidth: the GLfloat received must be > 0 (5e-324 and 1e-46 are 0)
    Case("point_size_zero_as_float", lambda GL: GL.glPointSize(5e-324), INVALID_VALUE, spec="3.3",
         setup=(lambda GL: GL.glPointSize(3.0),), queries=(_float_q("GL_POINT_SIZE"),)),
    Case("line_width_zero_as_float", lambda GL: GL.glLineWidth(1e-46), INVALID_VALUE, spec="3.4.2",
         setup=(lambda GL: GL.glLineWidth(2.0),), queries=(_float_q("GL_LINE_WIDTH"),)),
    # -- NaN and inf (section 2.1.1: unspecified results, no crash). softgl tests the ranges as
    # Mesa does (x < low || x > high, x <= 0), on the GLfloat received, so NaN passes them, as
    # does an infinite attenuation or size (docs/CONFORMANCE.md, "Where softgl copies Mesa").
    *[Case(f"{cmd}_{pname[3:].lower()}_{label}", call, error, spec="2.1.1, 2.14.2")
      for pname in ("GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                    "GL_QUADRATIC_ATTENUATION")
      for label, value, error in (
          ("nan", math.nan, NO_ERROR), ("minus_inf", -math.inf, INVALID_VALUE),
          ("inf", math.inf, NO_ERROR if pname.endswith("ATTENUATION") else INVALID_VALUE),
          ("1e39", 1e39, NO_ERROR if pname.endswith("ATTENUATION") else INVALID_VALUE),
          ("minus_denormal", -1e-46, NO_ERROR))   # -0 as a GLfloat
      for cmd, call in (("lightf", lambda GL, p=pname, v=value: GL.glLightf(GL.GL_LIGHT0, getattr(GL, p), v)),
                        ("lightfv", lambda GL, p=pname, v=value: GL.glLightfv(GL.GL_LIGHT0, getattr(GL, p), [v])))],
    Case("spot_exponent_above_128_as_double_only", lambda GL: GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT,
                                                                          [128.000000001]), NO_ERROR, spec="2.14.2"),
    Case("lighti_spot_cutoff_91", lambda GL: GL.glLighti(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 91), INVALID_VALUE,
         spec="2.14.2"),
    Case("lightiv_spot_cutoff_180", lambda GL: GL.glLightiv(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, [180]), NO_ERROR,
         spec="2.14.2"),
    Case("lightiv_attenuation_int_max", lambda GL: GL.glLightiv(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, [2 ** 31 - 1]),
         NO_ERROR, spec="2.14.2"),
    *[Case(f"{cmd}_shininess_{label}", call, error, spec="2.1.1, 2.14.2")
      for label, value, error in (("nan", math.nan, NO_ERROR), ("inf", math.inf, INVALID_VALUE),
                                  ("minus_inf", -math.inf, INVALID_VALUE), ("1e39", 1e39, INVALID_VALUE))
      for cmd, call in (("materialf", lambda GL, v=value: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, v)),
                        ("materialfv", lambda GL, v=value: GL.glMaterialfv(GL.GL_BACK, GL.GL_SHININESS, [v])))],
    Case("materialiv_shininess_129", lambda GL: GL.glMaterialiv(GL.GL_FRONT, GL.GL_SHININESS, [129]), INVALID_VALUE,
         spec="2.14.2", queries=(_mat_q("GL_SHININESS"),)),
    *[Case(f"{cmd}_{label}", call, error, spec="2.1.1, 3.3, 3.4")
      for label, value, error in (("nan", math.nan, NO_ERROR), ("inf", math.inf, NO_ERROR), ("1e39", 1e39, NO_ERROR),
                                  ("minus_inf", -math.inf, INVALID_VALUE), ("minus_zero", -0.0, INVALID_VALUE))
      for cmd, call in (("point_size", lambda GL, v=value: GL.glPointSize(v)),
                        ("line_width", lambda GL, v=value: GL.glLineWidth(v)))],
    # -- glOrtho / glFrustum: tested on the GLfloats Mesa converts the arguments to
    Case("ortho_both_minus_inf_as_float", lambda GL: GL.glOrtho(-1e39, -math.inf, -1, 1, -1, 1), INVALID_VALUE,
         spec="2.11.2 (l = r as GLfloats)", queries=(_float_q("GL_MODELVIEW_MATRIX"),)),
    Case("ortho_near_far_equal_as_float", lambda GL: GL.glOrtho(-1, 1, -1, 1, 0.0, 5e-324), INVALID_VALUE,
         spec="2.11.2 (n = f as GLfloats)", queries=(_float_q("GL_MODELVIEW_MATRIX"),)),
    Case("ortho_close_doubles_distinct_floats", lambda GL: GL.glOrtho(-1, 1, -1, 1, 1.0, 1.0 + 2 ** -20), NO_ERROR,
         spec="2.11.2"),
    Case("frustum_far_zero_as_float", lambda GL: GL.glFrustum(-1, 1, -1, 1, 1, 5e-324), INVALID_VALUE,
         spec="2.11.2 (f > 0 as a GLfloat)", queries=(_float_q("GL_MODELVIEW_MATRIX"),)),
    Case("frustum_left_right_overflow", lambda GL: GL.glFrustum(1e39, 2e39, -1, 1, 1, 2), INVALID_VALUE,
         spec="2.11.2 (both inf as GLfloats)", queries=(_float_q("GL_MODELVIEW_MATRIX"),)),
    Case("frustum_nan_near", lambda GL: GL.glFrustum(-1, 1, -1, 1, math.nan, 2), NO_ERROR, spec="2.1.1"),
    # -- a query GL refuses returns PyOpenGL's zero-filled output array of the pname's size
    *[Case(f"{fn}_{pname[3:].lower()}_inside_begin_end",
           _begin_end(lambda GL, f=fn, p=pname: getattr(GL, f)(getattr(GL, p))), INVALID_OPERATION,
           spec="2.6.3", compare_value=True,
           setup=(lambda GL: GL.glClearColor(0.5, 0.5, 0.5, 0.5), lambda GL: GL.glEnable(GL.GL_LIGHTING)))
      for fn in ("glGetFloatv", "glGetIntegerv", "glGetBooleanv", "glGetDoublev")
      for pname in ("GL_COLOR_CLEAR_VALUE", "GL_MODELVIEW_MATRIX", "GL_DEPTH_RANGE", "GL_LIGHTING", "GL_MATRIX_MODE")],
    *[Case(f"{fn}_{pname[3:].lower()}_{where}", call, error, spec="6.1.3", compare_value=True,
           setup=(lambda GL: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 3.0),
                  lambda GL: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 7.0)))
      for fn, target, bad, pnames in (
          ("glGetLightfv", "GL_LIGHT0", 0x4008, ("GL_AMBIENT", "GL_SPOT_EXPONENT", "GL_SPOT_DIRECTION")),
          ("glGetLightiv", "GL_LIGHT0", 0x4008, ("GL_POSITION", "GL_SPOT_CUTOFF")),
          ("glGetMaterialfv", "GL_FRONT", 0x0408, ("GL_DIFFUSE", "GL_SHININESS", "GL_COLOR_INDEXES")),
          ("glGetMaterialiv", "GL_FRONT", 0x0408, ("GL_EMISSION", "GL_SHININESS")))
      for pname in pnames
      for where, call, error in (
          ("inside_begin_end", _begin_end(lambda GL, f=fn, t=target, p=pname: getattr(GL, f)(getattr(GL, t), getattr(GL, p))),
           INVALID_OPERATION),
          ("bad_target", lambda GL, f=fn, t=bad, p=pname: getattr(GL, f)(t, getattr(GL, p)), INVALID_ENUM))],
    Case("isenabled_inside_begin_end", _begin_end(lambda GL: bool(GL.glIsEnabled(GL.GL_LIGHTING))), INVALID_OPERATION,
         spec="2.6.3", compare_value=True, setup=(lambda GL: GL.glEnable(GL.GL_LIGHTING),)),
    Case("islist_inside_begin_end", _begin_end(lambda GL: int(GL.glIsList(1))), INVALID_OPERATION, spec="2.6.3",
         compare_value=True, setup=(lambda GL: GL.glNewList(1, GL.GL_COMPILE), lambda GL: GL.glEndList())),
    Case("genlists_inside_begin_end", _begin_end(lambda GL: int(GL.glGenLists(1))), INVALID_OPERATION, spec="2.6.3",
         compare_value=True),
    Case("genlists_negative", lambda GL: int(GL.glGenLists(-1)), INVALID_VALUE, spec="5.4", compare_value=True),
    # -- one call, two faults: section 2.5 does not say which is recorded; softgl reports Mesa's
    Case("drawarrays_bad_mode_negative_count", lambda GL: GL.glDrawArrays(BAD_ENUM, 0, -1), INVALID_VALUE,
         spec="2.5, 2.8 (Mesa's order)"),
    Case("drawelements_bad_mode_negative_count",
         lambda GL: GL.glDrawElements(BAD_ENUM, -1, GL.GL_UNSIGNED_INT, [0]), INVALID_VALUE,
         spec="2.5, 2.8 (Mesa's order)", compare_value=True),
    Case("drawelements_bad_type_negative_count",
         lambda GL: GL.glDrawElements(GL.GL_TRIANGLES, -1, GL.GL_FLOAT, [0]), INVALID_VALUE,
         spec="2.5, 2.8 (Mesa's order)"),
    Case("light_bad_light_bad_value", lambda GL: GL.glLightf(GL.GL_LIGHT0 + 8, GL.GL_SPOT_EXPONENT, -1.0), INVALID_ENUM,
         spec="2.5"),
    Case("material_bad_face_bad_value", lambda GL: GL.glMaterialf(BAD_ENUM, GL.GL_SHININESS, 200.0), INVALID_ENUM,
         spec="2.5"),
    Case("newlist_zero_bad_mode", lambda GL: GL.glNewList(0, BAD_ENUM), INVALID_VALUE, spec="2.5, 5.4"),
    Case("vertexpointer_bad_size_bad_stride", lambda GL: GL.glVertexPointer(5, GL.GL_FLOAT, -1, np.zeros(12, np.float32)),
         INVALID_VALUE, spec="2.5, 2.8", compare_value=True),
    Case("frustum_zero_width_negative_near", lambda GL: GL.glFrustum(1, 1, -1, 1, -1, 2), INVALID_VALUE,
         spec="2.11.2"),
    Case("feedbackbuffer_negative_bad_type",
         lambda GL: GL.glFeedbackBuffer(-1, BAD_ENUM, np.zeros(4, np.float32)), INVALID_VALUE, spec="2.5, 5.3",
         compare_value=True),
    # -- what a refused call returns: what PyOpenGL returns (the array it passed to GL)
    *[Case(f"{name}_refused_returns_the_array", call, error, spec="2.8", compare_value=True)
      for name, call, error in (
          ("vertexpointer_list", lambda GL: GL.glVertexPointer(5, GL.GL_FLOAT, 0, [0.5] * 12), INVALID_VALUE),
          ("vertexpointer_float64", lambda GL: GL.glVertexPointer(3, GL.GL_FLOAT, -4, np.full(12, 0.25)), INVALID_VALUE),
          ("colorpointer_list", lambda GL: GL.glColorPointer(2, GL.GL_FLOAT, 0, [1.0] * 8), INVALID_VALUE),
          ("normalpointer_int_list", lambda GL: GL.glNormalPointer(GL.GL_INT, -1, [1, 2, 3]), INVALID_VALUE),
          ("texcoordpointer_array", lambda GL: GL.glTexCoordPointer(5, GL.GL_FLOAT, 0, np.ones(8, np.float32)),
           INVALID_VALUE),
          ("interleaved_bad_format", lambda GL: GL.glInterleavedArrays(BAD_ENUM, 0, np.ones(6, np.float32)), INVALID_ENUM),
          ("feedbackbuffer_bad_type", lambda GL: GL.glFeedbackBuffer(6, BAD_ENUM), INVALID_ENUM),
          ("getlightfv_bad_light_own_array",
           lambda GL: GL.glGetLightfv(GL.GL_LIGHT0 + 8, GL.GL_DIFFUSE, np.full(4, 7.0, np.float32)), INVALID_ENUM),
          ("getfloatv_inside_begin_end_own_array",
           _begin_end(lambda GL: GL.glGetFloatv(GL.GL_CURRENT_COLOR, np.full(4, 7.0, np.float32))), INVALID_OPERATION))],
    *[Case(f"{name}_accepted_returns_the_array", call, NO_ERROR, spec="2.8", compare_value=True)
      for name, call in (
          ("vertexpointer_list", lambda GL: GL.glVertexPointer(3, GL.GL_FLOAT, 0, [0.5] * 12)),
          ("vertexpointer_float64", lambda GL: GL.glVertexPointer(3, GL.GL_FLOAT, 0, np.full(12, 0.25))),
          ("normalpointer_array", lambda GL: GL.glNormalPointer(GL.GL_FLOAT, 0, np.ones(9, np.float32))))],
    # -- capabilities and queries of GL 3.x and later, and glEnable of a client array: not GL 2.1
    # (Mesa's compatibility profile accepts them, see KNOWN_MESA_DEVIATIONS)
    *[Case(f"enable_{cap[3:].lower()}", lambda GL, c=cap: GL.glEnable(getattr(GL, c)), INVALID_ENUM,
           spec="2.8 (arrays are enabled by EnableClientState)" if cap == "GL_VERTEX_ARRAY" else "6.1.1 (not a GL 2.1 capability)",
           queries=(lambda GL, c=cap: bool(GL.glIsEnabled(getattr(GL, c))),) if cap == "GL_VERTEX_ARRAY" else ())
      for cap in ("GL_VERTEX_ARRAY", "GL_PRIMITIVE_RESTART", "GL_DEPTH_CLAMP", "GL_FRAMEBUFFER_SRGB",
                  "GL_TEXTURE_CUBE_MAP_SEAMLESS")],
    *[Case(f"get_{pname[3:].lower()}", lambda GL, p=pname: GL.glGetIntegerv(getattr(GL, p)), INVALID_ENUM,
           spec="6.1.1 (not a GL 2.1 query)") for pname in ("GL_MAJOR_VERSION", "GL_NUM_EXTENSIONS")],
    Case("isenabled_vertex_array_ok", lambda GL: bool(GL.glIsEnabled(GL.GL_VERTEX_ARRAY)), NO_ERROR,
         spec="6.1.1 (table 6.8)", compare_value=True),
    # -- after a glBegin/glEnd compiled with GL_COMPILE_AND_EXECUTE (see KNOWN_MESA_DEVIATIONS)
    *[Case(f"compile_and_execute_{name}", call, error, spec="2.14.2, 5.4",
           setup=(lambda GL: GL.glNewList(64, GL.GL_COMPILE_AND_EXECUTE),
                  _begin_end(lambda GL: GL.glVertex3f(0.0, 0.0, 0.0),
                             lambda GL: GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0]),
                             mode="GL_QUAD_STRIP")))
      for name, call, error in (
          ("material_bad_face", lambda GL: GL.glMaterialf(BAD_ENUM, GL.GL_SHININESS, 5.0), INVALID_ENUM),
          ("negative_shininess", lambda GL: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, -5.0), INVALID_VALUE))],
    # -- glClear / glDrawArrays
    Case("clear_bad_bits", lambda GL: GL.glClear(0x00000001), INVALID_VALUE, spec="4.2.3"),
    Case("drawarrays_negative_count", lambda GL: GL.glDrawArrays(GL.GL_TRIANGLES, 0, -1), INVALID_VALUE,
         spec="2.8"),
    Case("drawarrays_bad_mode", lambda GL: GL.glDrawArrays(BAD_ENUM, 0, 3), INVALID_ENUM, spec="2.8"),
]

KNOWN_MESA_DEVIATIONS: list[tuple[str, int, int, str, str]] = [
    # The scalar forms take only single-valued parameters (GL 2.1 section 2.14.2; the
    # glLight/glLightModel/glMaterial reference pages list the accepted pnames per form).
    # Mesa forwards the scalar to the vector form instead and raises nothing:
    ("lightf_vector_pname", INVALID_ENUM, NO_ERROR, "glLightf",
     "Mesa sets GL_DIFFUSE to (0.5, 0, 0, 0) (pads the scalar with zeros)"),
    ("lightmodelf_vector_pname", INVALID_ENUM, NO_ERROR, "glLightModelf",
     "Mesa sets GL_LIGHT_MODEL_AMBIENT to (0.5, 0, 0, 0)"),
    ("materialf_vector_pname", INVALID_ENUM, NO_ERROR, "glMaterialf",
     "Mesa sets GL_DIFFUSE from the scalar plus 3 floats of whatever follows it in memory"),
    # After a compiled-and-executed glBegin/glEnd with a glMaterial in it, Mesa's glMaterial skips
    # its face check and calls
    # a bad shininess an INVALID_OPERATION (as if still between glBegin and glEnd); outside a list
    # or before the primitive it gives the spec's errors.
    ("compile_and_execute_material_bad_face", INVALID_ENUM, NO_ERROR, "glMaterialf",
     "Mesa records and executes the call without an error"),
    ("compile_and_execute_negative_shininess", INVALID_VALUE, INVALID_OPERATION, "glMaterialf",
     "Mesa reports INVALID_OPERATION"),
    # GL 2.1 enables client arrays with glEnableClientState only; Mesa's glEnable takes them too.
    ("enable_vertex_array", INVALID_ENUM, NO_ERROR, "glEnable", "Mesa enables the vertex array"),
    # Mesa implements a later GL (its compatibility profile), softgl GL 2.1, which has no such enums.
    *[(f"enable_{cap}", INVALID_ENUM, NO_ERROR, "glEnable", "a GL 3.x capability")
      for cap in ("primitive_restart", "depth_clamp", "framebuffer_srgb", "texture_cube_map_seamless")],
    *[(f"get_{pname}", INVALID_ENUM, NO_ERROR, "glGetIntegerv", "a GL 3.0 query")
      for pname in ("major_version", "num_extensions")],
]
"""(case, spec error, Mesa 22.3 llvmpipe error, command, note) where Mesa does not follow GL
2.1; softgl follows the spec there, so its state is not compared with Mesa's."""

_BY_NAME = {c.name: c for c in CASES}
_DEVIATION = {d[0]: d for d in KNOWN_MESA_DEVIATIONS}
CASES = [c if c.name not in _DEVIATION else
         Case(**{**c.__dict__, "mesa_error": _DEVIATION[c.name][2]}) for c in CASES]
for _name, _spec, _mesa, _op, _note in KNOWN_MESA_DEVIATIONS:
    assert _BY_NAME[_name].error == _spec


def _steps(case: Case) -> list[Step]:
    """setup, queries (before), the call, queries (after)."""
    return [*case.setup, *case.queries, case.call, *case.queries]


def _normalise(value: Any) -> Any:
    if value is None or isinstance(value, (bool, str)):
        return value
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        return value


def _same(a: Any, b: Any) -> bool:
    a, b = _normalise(a), _normalise(b)
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
        return a.shape == b.shape and bool(np.allclose(a, b, rtol=0, atol=1e-6))
    return a == b


def _check_side(case: Case, results, expected_error: int, who: str, check_state: bool = True) -> None:
    n_setup, n_q = len(case.setup), len(case.queries)
    errors = [r.error for r in results]
    assert errors[:n_setup + n_q] == [NO_ERROR] * (n_setup + n_q), f"{who}: setup/queries raised errors {errors}"
    assert errors[n_setup + n_q] == expected_error, (
        f"{who} {case.name}: error {errors[n_setup + n_q]:#06x}, expected {expected_error:#06x} (GL 2.1 {case.spec})")
    assert errors[n_setup + n_q + 1:] == [NO_ERROR] * n_q, f"{who}: queries after the call raised {errors}"
    if not check_state:
        return
    before = [r.value for r in results[n_setup:n_setup + n_q]]
    after = [r.value for r in results[n_setup + n_q + 1:]]
    for k, (b, a) in enumerate(zip(before, after)):
        assert _same(b, a), f"{who} {case.name}: query {k} changed by the erroneous call: {b!r} -> {a!r}"


def _mesa_expected(case: Case) -> int:
    return case.mesa_error if case.mesa_error is not None else case.error


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_error_mesa_follows_spec(case: Case) -> None:
    """Mesa gives the spec's error (or its recorded deviation) and leaves state alone."""
    require_mesa()
    _check_side(case, mesa_run(_steps(case)), _mesa_expected(case), "Mesa", check_state=case.name not in _DEVIATION)


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_error_softgl_follows_spec_and_mesa_state(case: Case) -> None:
    require_softgl()
    ours = softgl_run(_steps(case))
    _check_side(case, ours, case.error, "softgl")
    if case.name in _DEVIATION:
        return  # Mesa's state after its deviation is not the spec's
    require_mesa()
    mesa = mesa_run(_steps(case))
    n_setup, n_q = len(case.setup), len(case.queries)
    for k in range(n_setup, len(ours)):
        if k == n_setup + n_q and not case.compare_value:
            continue
        o, m = ours[k].value, mesa[k].value
        assert _same(o, m), f"{case.name}: step {k} returned {o!r} (softgl) vs {m!r} (Mesa)"


# ------------------------------------------------ error checking on: raises --


@pytest.fixture(scope="module")
def pyopengl_raised() -> dict[str, Any]:
    """What PyOpenGL (error checking on) raises on Mesa for each case's call."""
    require_mesa()
    tests_dir = Path(__file__).resolve().parent.parent
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    proc = subprocess.run([sys.executable, "-m", "conformance._pyopengl_raises"], cwd=tests_dir, env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout)


def _raising_cases() -> list[Case]:
    return [c for c in CASES if c.error != NO_ERROR]


@pytest.mark.parametrize("case", _raising_cases(), ids=[c.name for c in _raising_cases()])
def test_error_checking_on_raises_like_pyopengl(case: Case, pyopengl_raised: dict[str, Any]) -> None:
    """softgl.GL raises GLError where PyOpenGL does, naming the same command.

    PyOpenGL suspends its checks between glBegin and glEnd, so an error made
    there surfaces as a GLError from glEnd (baseOperation glEnd)."""
    GL = softgl_module()
    import softgl

    mirror = pyopengl_raised[case.name]
    if case.name in _DEVIATION:
        mesa_error = _DEVIATION[case.name][2]
        # Mesa raises its own error or none; the spec names the command
        assert mirror is None if mesa_error == NO_ERROR else mirror["err"] == mesa_error, mirror
        op = _DEVIATION[case.name][3]
    else:
        assert mirror is not None and mirror["type"] == "GLError", f"PyOpenGL: {mirror}"
        op = mirror["baseOperation"]
    ctx = softgl.Context(64, 64)
    assert softgl.ERROR_CHECKING is True
    for step in case.setup:
        step(GL)
    with pytest.raises(GL.GLError) as info:
        case.call(GL)
    exc = info.value
    assert exc.err == case.error, f"softgl err {exc.err:#06x}, spec {case.error:#06x}"
    assert getattr(exc.baseOperation, "__name__", None) == op, (
        f"softgl baseOperation {exc.baseOperation!r}, PyOpenGL {op}")
    del ctx


def test_pyopengl_raises_for_every_error_case(pyopengl_raised: dict[str, Any]) -> None:
    """Sanity of the mirror itself: PyOpenGL raised for each erroneous call and for no valid one."""
    for case in CASES:
        got = pyopengl_raised[case.name]
        if case.error == NO_ERROR:
            assert got is None, f"{case.name}: PyOpenGL raised {got}"
        else:
            if case.mesa_error == NO_ERROR:
                assert got is None, f"{case.name}: {got}"
            else:
                assert got is not None and got["err"] == _mesa_expected(case), f"{case.name}: {got}"


def test_nan_and_inf_state_mesa_accepts_draws_without_crashing():
    """Section 2.1.1: NaN / inf input gives unspecified results but must not crash. The values
    the range checks let through (as Mesa's do) reach lighting, points, lines and projection."""
    import softgl
    from softgl import GL, GLUT

    with softgl.Context(32, 32) as ctx:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        for pname in ("GL_SPOT_CUTOFF", "GL_SPOT_EXPONENT", "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"):
            GL.glLightf(GL.GL_LIGHT0, getattr(GL, pname), math.nan)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.0, 0.0, 1.0, 1.0])
        GL.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, math.inf)
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, math.nan)
        for size in (math.nan, math.inf):
            GL.glPointSize(size)
            GL.glLineWidth(size)
            GLUT.glutSolidSphere(0.5, 8, 8)
            for mode in (GL.GL_POINTS, GL.GL_LINES):
                GL.glBegin(mode)
                GL.glVertex2f(0.0, 0.0)
                GL.glVertex2f(0.5, 0.5)
                GL.glEnd()
        GL.glFrustum(-1, 1, -1, 1, math.nan, 2)
        GLUT.glutSolidSphere(0.5, 8, 8)
        GL.glFinish()
        assert GL.glGetError() == NO_ERROR
        assert np.asarray(ctx.image()).shape == (32, 32, 3)
