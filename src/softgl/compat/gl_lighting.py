"""glLight*, glLightModel*, glMaterial*, glColorMaterial, glShadeModel and their glGet*
(GL 2.1 sections 2.14.1-2.14.3, 2.14.7 and 6.1.8). Validate, transform what the spec says is
transformed at call time, store."""
from __future__ import annotations

import numpy as np

from ..state import defaults as D
from ..state.material import apply_color
from .convert import float_to_int, float_to_int_color, padded, vector
from .core import command, invalid_enum, invalid_value, lookup
from .enums import CONSTANTS as C
from .enums import table

LIGHTS = {int(C["GL_LIGHT0"]) + i: i for i in range(D.MAX_LIGHTS)}
FACES = table(FRONT="front", BACK="back", FRONT_AND_BACK="front_and_back")
GET_FACES = table(FRONT="front", BACK="back")
LIGHT_VECTOR_PARAMS = table(AMBIENT="ambient", DIFFUSE="diffuse", SPECULAR="specular",
                            POSITION="position", SPOT_DIRECTION="spot_direction")
LIGHT_SCALAR_PARAMS = table(SPOT_EXPONENT="spot_exponent", SPOT_CUTOFF="spot_cutoff",
                            CONSTANT_ATTENUATION="constant_attenuation",
                            LINEAR_ATTENUATION="linear_attenuation",
                            QUADRATIC_ATTENUATION="quadratic_attenuation")
LIGHT_COLORS = ("ambient", "diffuse", "specular")
MATERIAL_VECTOR_PARAMS = table(AMBIENT="ambient", DIFFUSE="diffuse", SPECULAR="specular",
                               EMISSION="emission", AMBIENT_AND_DIFFUSE="ambient_and_diffuse",
                               COLOR_INDEXES="color_indexes")
MATERIAL_GET_PARAMS = table(AMBIENT="ambient", DIFFUSE="diffuse", SPECULAR="specular",
                            EMISSION="emission", SHININESS="shininess", COLOR_INDEXES="color_indexes")
COLOR_MATERIAL_MODES = table(AMBIENT="ambient", DIFFUSE="diffuse", SPECULAR="specular",
                             EMISSION="emission", AMBIENT_AND_DIFFUSE="ambient_and_diffuse")
SHADE_MODELS = table(FLAT="flat", SMOOTH="smooth", PHONG_SOFTGL="phong")
COLOR_CONTROLS = table(SINGLE_COLOR=False, SEPARATE_SPECULAR_COLOR=True)
SPECULAR_MODELS = table(HALF_VECTOR_SOFTGL="half_vector", REFLECTION_SOFTGL="reflection")
GL_SHININESS = int(C["GL_SHININESS"])


def _glfloats(values: np.ndarray) -> np.ndarray:
    """The values as the GLfloats GL keeps (and range-checks): 1e39 is inf, 5e-324 is 0."""
    with np.errstate(over="ignore"):
        return np.asarray(values, np.float64).astype(np.float32).astype(np.float64)


def _check_scalar_light_param(name: str, value: float) -> float:
    # Section 2.14.2: ranges of the scalar parameters, tested as Mesa tests them (value < low
    # or value > high), so NaN passes and an infinite attenuation too: section 2.1.1 leaves
    # NaN and inf input unspecified, and softgl copies Mesa (docs/CONFORMANCE.md).
    if name == "spot_exponent" and (value < 0.0 or value > D.MAX_SPOT_EXPONENT):
        raise invalid_value("GL_SPOT_EXPONENT must be in [0, 128]")
    if name == "spot_cutoff" and (value < 0.0 or value > 90.0) and value != 180.0:
        raise invalid_value("GL_SPOT_CUTOFF must be in [0, 90] or 180")
    if name.endswith("_attenuation") and value < 0.0:
        raise invalid_value("attenuation factors must be non-negative")
    return float(value)


def _set_light(ctx, light, pname, values: np.ndarray, scalar_only: bool) -> None:
    values = _glfloats(values)
    index = lookup(LIGHTS, light, "light must be GL_LIGHT0..GL_LIGHT7")
    target = ctx.state.lights[index]
    pname = int(pname) if isinstance(pname, (int, np.integer)) else pname
    if pname in LIGHT_SCALAR_PARAMS:
        name = LIGHT_SCALAR_PARAMS[pname]
        setattr(target, name, _check_scalar_light_param(name, float(values[0])))
        return
    if scalar_only or pname not in LIGHT_VECTOR_PARAMS:
        raise invalid_enum("bad light parameter")
    name = LIGHT_VECTOR_PARAMS[pname]
    modelview = ctx.state.modelview.top
    if name == "position":
        # Section 2.14.1: the position is transformed by the modelview matrix when specified
        # (inf / NaN are legal and propagate, silently).
        with np.errstate(all="ignore"):
            target.position = modelview @ values[:4]
    elif name == "spot_direction":
        # ... and the spot direction by its upper-left 3x3.
        with np.errstate(all="ignore"):
            target.spot_direction = modelview[:3, :3] @ values[:3]
    else:
        setattr(target, name, values[:4].copy())


def _int_light_values(pname, params) -> np.ndarray:
    """glLightiv: colours map the int range to [-1, 1] (table 2.9); positions are taken as is."""
    v = padded(params, _light_value_count(pname))
    if int(pname) in (C["GL_AMBIENT"], C["GL_DIFFUSE"], C["GL_SPECULAR"]):
        return (2.0 * v + 1.0) / 4294967295.0
    return v


def _light_value_count(pname) -> int:
    name = LIGHT_VECTOR_PARAMS.get(int(pname)) if isinstance(pname, (int, np.integer)) else None
    return {None: 1, "spot_direction": 3}.get(name, 4)


@command
def glLightf(ctx, light, pname, param):
    _set_light(ctx, light, pname, np.array([float(param)]), scalar_only=True)


@command
def glLighti(ctx, light, pname, param):
    _set_light(ctx, light, pname, np.array([float(int(param))]), scalar_only=True)


@command
def glLightfv(ctx, light, pname, params):
    _set_light(ctx, light, pname, padded(params, _light_value_count(pname)), scalar_only=False)


@command
def glLightiv(ctx, light, pname, params):
    values = _int_light_values(pname, params)
    _set_light(ctx, light, pname, values, scalar_only=False)


def _get_light(ctx, light, pname) -> np.ndarray:
    index = lookup(LIGHTS, light, "light must be GL_LIGHT0..GL_LIGHT7")
    target = ctx.state.lights[index]
    names = {**LIGHT_VECTOR_PARAMS, **LIGHT_SCALAR_PARAMS}
    name = lookup(names, pname, "bad light parameter")
    return np.atleast_1d(np.asarray(getattr(target, name), dtype=np.float64)), name


def _result(values: np.ndarray, dtype):
    with np.errstate(over="ignore", invalid="ignore"):   # beyond GLfloat's range: inf
        out = values.astype(dtype)
    return out[0] if out.size == 1 else out


def _zeros(sizes: dict, dtype):
    """What PyOpenGL returns when GL refuses a glGetLight / glGetMaterial (a bad light or face,
    between glBegin and glEnd): its zero-filled output of the pname's size (None for a pname
    softgl does not know: PyOpenGL raises KeyError for one it does not know)."""
    def result(args):
        if len(args) > 2 and args[2] is not None:
            return args[2]   # the caller's own output array, untouched
        try:
            return _result(np.zeros(sizes[int(args[1])]), dtype)
        except (KeyError, IndexError, TypeError):
            return None
    return result


_LIGHT_SIZES = {**{p: 3 if n == "spot_direction" else 4 for p, n in LIGHT_VECTOR_PARAMS.items()},
                **{p: 1 for p in LIGHT_SCALAR_PARAMS}}
_MATERIAL_SIZES = {p: {"shininess": 1, "color_indexes": 3}.get(n, 4) for p, n in MATERIAL_GET_PARAMS.items()}


@command(error_result=_zeros(_LIGHT_SIZES, np.float32))
def glGetLightfv(ctx, light, pname, params=None):
    values, _ = _get_light(ctx, light, pname)
    return _result(values, np.float32)


@command(error_result=_zeros(_LIGHT_SIZES, np.int32))
def glGetLightiv(ctx, light, pname, params=None):
    values, name = _get_light(ctx, light, pname)
    if name in LIGHT_COLORS:
        return float_to_int_color(values)
    return _result(float_to_int(values), np.int32)


# --- light model -------------------------------------------------------------------------

def _set_light_model(ctx, pname, values: np.ndarray, scalar_only: bool) -> None:
    model = ctx.state.light_model
    p = int(pname) if isinstance(pname, (int, np.integer)) else -1
    if p == C["GL_LIGHT_MODEL_AMBIENT"] and not scalar_only:
        model.ambient = values[:4].copy()
    elif p == C["GL_LIGHT_MODEL_LOCAL_VIEWER"]:
        model.local_viewer = bool(values[0] != 0.0)
    elif p == C["GL_LIGHT_MODEL_TWO_SIDE"]:
        model.two_side = bool(values[0] != 0.0)
    elif p == C["GL_LIGHT_MODEL_COLOR_CONTROL"]:
        model.separate_specular = lookup(COLOR_CONTROLS, values[0],
                                         "GL_LIGHT_MODEL_COLOR_CONTROL takes GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR")
    elif p == C["GL_SPECULAR_MODEL_SOFTGL"]:
        model.specular_model = lookup(SPECULAR_MODELS, values[0],
                                      "GL_SPECULAR_MODEL_SOFTGL takes GL_HALF_VECTOR_SOFTGL or GL_REFLECTION_SOFTGL")
    else:
        raise invalid_enum("bad light model parameter")


def _light_model_count(pname) -> int:
    return 4 if pname == C["GL_LIGHT_MODEL_AMBIENT"] else 1


@command
def glLightModelf(ctx, pname, param):
    _set_light_model(ctx, pname, np.array([float(param)]), scalar_only=True)


@command
def glLightModeli(ctx, pname, param):
    _set_light_model(ctx, pname, np.array([float(int(param))]), scalar_only=True)


@command
def glLightModelfv(ctx, pname, params):
    _set_light_model(ctx, pname, padded(params, _light_model_count(pname)), scalar_only=False)


@command
def glLightModeliv(ctx, pname, params):
    v = padded(params, _light_model_count(pname))
    if pname == C["GL_LIGHT_MODEL_AMBIENT"]:
        v = (2.0 * v + 1.0) / 4294967295.0
    _set_light_model(ctx, pname, v, scalar_only=False)


# --- materials ---------------------------------------------------------------------------

def _material_faces(ctx, face: str):
    state = ctx.state
    return {"front": (state.front_material,), "back": (state.back_material,),
            "front_and_back": (state.front_material, state.back_material)}[face]


def _tracked_by_color_material(ctx, material, name: str) -> bool:
    cm = ctx.state.color_material
    face = "front" if material is ctx.state.front_material else "back"
    return name in cm.tracked(face)


def _set_material(ctx, face, pname, values: np.ndarray, scalar_only: bool) -> None:
    values = _glfloats(values)
    face = lookup(FACES, face, "face must be GL_FRONT, GL_BACK or GL_FRONT_AND_BACK")
    p = int(pname) if isinstance(pname, (int, np.integer)) else -1
    if p == GL_SHININESS:
        shininess = float(values[0])
        if shininess < 0.0 or shininess > D.MAX_SHININESS:   # as Mesa: NaN passes (see above)
            raise invalid_value("GL_SHININESS must be in [0, 128]")
        names, value = ("shininess",), shininess
    elif scalar_only or p not in MATERIAL_VECTOR_PARAMS:
        raise invalid_enum("bad material parameter")
    else:
        name = MATERIAL_VECTOR_PARAMS[p]
        names = ("ambient", "diffuse") if name == "ambient_and_diffuse" else (name,)
        value = values[:3].copy() if name == "color_indexes" else values[:4].copy()
    if ctx.in_begin_end:
        ctx.recorder.note_material_change(ctx.state)
    for material in _material_faces(ctx, face):
        for name in names:
            # Mesa ignores glMaterial for properties that currently follow glColor.
            if _tracked_by_color_material(ctx, material, name):
                continue
            setattr(material, name, value.copy() if isinstance(value, np.ndarray) else value)


def _material_value_count(pname) -> int:
    if pname == GL_SHININESS:
        return 1
    return 3 if pname == C["GL_COLOR_INDEXES"] else 4


@command(inside_begin_end=True)
def glMaterialf(ctx, face, pname, param):
    _set_material(ctx, face, pname, np.array([float(param)]), scalar_only=True)


@command(inside_begin_end=True)
def glMateriali(ctx, face, pname, param):
    _set_material(ctx, face, pname, np.array([float(int(param))]), scalar_only=True)


@command(inside_begin_end=True)
def glMaterialfv(ctx, face, pname, params):
    _set_material(ctx, face, pname, padded(params, _material_value_count(pname)), scalar_only=False)


@command(inside_begin_end=True)
def glMaterialiv(ctx, face, pname, params):
    v = padded(params, _material_value_count(pname))
    if pname not in (GL_SHININESS, C["GL_COLOR_INDEXES"]):
        v = (2.0 * v + 1.0) / 4294967295.0
    _set_material(ctx, face, pname, v, scalar_only=False)


def _get_material(ctx, face, pname):
    face = lookup(GET_FACES, face, "face must be GL_FRONT or GL_BACK")
    name = lookup(MATERIAL_GET_PARAMS, pname, "bad material parameter")
    value = getattr(ctx.state.material(face), name)
    return np.atleast_1d(np.asarray(value, dtype=np.float64)), name


@command(error_result=_zeros(_MATERIAL_SIZES, np.float32))
def glGetMaterialfv(ctx, face, pname, params=None):
    values, _ = _get_material(ctx, face, pname)
    return _result(values, np.float32)


@command(error_result=_zeros(_MATERIAL_SIZES, np.int32))
def glGetMaterialiv(ctx, face, pname, params=None):
    values, name = _get_material(ctx, face, pname)
    if name in ("ambient", "diffuse", "specular", "emission"):
        return float_to_int_color(values)
    return _result(float_to_int(values), np.int32)


# --- colour material and shade model -----------------------------------------------------

def update_color_material(ctx) -> None:
    """Copy the current colour into the tracked material fields (section 2.14.3)."""
    state = ctx.state
    color = np.array(state.current_color, dtype=np.float64)
    for face in ("front", "back"):
        fields = state.color_material.tracked(face)
        if fields:
            apply_color(state.material(face), fields, color)


@command
def glColorMaterial(ctx, face, mode):
    face = lookup(FACES, face, "face must be GL_FRONT, GL_BACK or GL_FRONT_AND_BACK")
    mode = lookup(COLOR_MATERIAL_MODES, mode, "bad colour material mode")
    ctx.state.color_material.face = face
    ctx.state.color_material.mode = mode
    if ctx.state.color_material.enabled:
        update_color_material(ctx)


@command
def glShadeModel(ctx, mode):
    ctx.state.raster.shade_model = lookup(SHADE_MODELS, mode, "mode must be GL_FLAT or GL_SMOOTH")


__all__ = ["glLightf", "glLighti", "glLightfv", "glLightiv", "glGetLightfv", "glGetLightiv",
           "glLightModelf", "glLightModeli", "glLightModelfv", "glLightModeliv",
           "glMaterialf", "glMateriali", "glMaterialfv", "glMaterialiv",
           "glGetMaterialfv", "glGetMaterialiv", "glColorMaterial", "glShadeModel"]
