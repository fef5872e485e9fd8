"""Per-vertex lighting: the GL 2.1 section 2.14.1 equation, vectorised over all vertices of a draw.

    c = e_cm + a_cm * a_cs
        + sum_i att_i * spot_i * [ a_cm * a_cli + (n . VP_pli) d_cm * d_cli
                                   + f_i (n . h_i)^s_rm s_cm * s_cli ]

with x . y = max(dot(x, y), 0), f_i = 1 where n . VP_pli > 0 else 0, h_i the unit half vector
VP_pli + VP_e (local viewer) or VP_pli + (0, 0, 1) (infinite viewer), and the alpha of the result
the material's diffuse alpha. With GL_SEPARATE_SPECULAR_COLOR the specular sum goes to the
secondary colour instead (section 2.14.1, "the secondary color"). Colours are clamped to [0, 1]
(section 2.14.6). Everything is in eye coordinates.

softgl's GL_REFLECTION_SOFTGL specular model replaces (n . h)^s by the lecture's classic Phong
term (R . V)^s, R = 2 (n . L) n - L the mirror direction of L and V = VP_e (local viewer) or
(0, 0, 1); everything else is unchanged.
"""
from __future__ import annotations

import numpy as np

from ..state.lights import Light, LightModel
from ..state.material import ColorMaterial, Material
from .records import MaterialArrays


def _unit3(x, y, z):
    """Normalise vectors given as component arrays; zero vectors stay zero."""
    return _unit3_length(x, y, z)[:3]


def _unit3_length(x, y, z):
    """(x, y, z) normalised, and its length."""
    length = np.sqrt(x * x + y * y + z * z)
    inv = np.divide(1.0, length, out=np.zeros_like(length), where=length > 0.0)
    return x * inv, y * inv, z * inv, length


def material_arrays(material: Material, tracked: tuple[str, ...], colors: np.ndarray | None) -> MaterialArrays:
    """A face's material as broadcastable arrays; fields in `tracked` follow the per-vertex
    colours (N, 4) (colour material, section 2.14.3)."""
    fields = {name: getattr(material, name)[None, :] for name in ("ambient", "diffuse", "specular", "emission")}
    for name in tracked:
        fields[name] = colors
    return MaterialArrays(shininess=np.array([material.shininess]), **fields)


def shade(eye_positions: np.ndarray, normals: np.ndarray, material: MaterialArrays,
          lights: list[Light], model: LightModel) -> tuple[np.ndarray, np.ndarray]:
    """Light N vertices with one face's material.

    eye_positions (N, 4) and normals (N, 3) in eye coordinates (normals as transformed, not
    necessarily unit: the spec uses them as they are). Returns (primary (N, 4), secondary (N, 4)),
    clamped to [0, 1]; secondary is zero unless model.separate_specular.

    Vectors are handled as separate x, y, z component arrays and colours channel by channel,
    (3, N): the same arithmetic as the equation above, in contiguous 1-D passes.
    """
    count = len(normals)
    nx, ny, nz = (np.ascontiguousarray(normals[:, i]) for i in range(3))
    w = eye_positions[:, 3]
    inv_w = np.divide(1.0, w, out=np.ones_like(w), where=w != 0.0)   # w = 0: use x, y, z as is
    px, py, pz = (eye_positions[:, i] * inv_w for i in range(3))

    # Material colours channel-major: (3, 1) for one material, (3, N) per vertex.
    ambient, diffuse, specular = (np.ascontiguousarray(getattr(material, name)[:, :3].T)
                                  for name in ("ambient", "diffuse", "specular"))
    color = np.empty((3, count))
    color[:] = material.emission[:, :3].T + ambient * model.ambient[:3, None]
    specular_sum = np.zeros((3, count))
    if model.local_viewer:
        ex, ey, ez = _unit3(-px, -py, -pz)
    else:
        ex, ey, ez = 0.0, 0.0, 1.0
    reflection = model.specular_model == "reflection"
    shininess = np.broadcast_to(material.shininess, (count,))

    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for light in lights:
            if not light.enabled:
                continue
            lp = light.position
            if light.is_positional:
                lx, ly, lz = lp[0] / lp[3] - px, lp[1] / lp[3] - py, lp[2] / lp[3] - pz  # VP_pli
                lx, ly, lz, distance = _unit3_length(lx, ly, lz)
                if light.linear_attenuation == 0.0 and light.quadratic_attenuation == 0.0:
                    attenuation = np.float64(1.0) / light.constant_attenuation   # the default: none
                else:
                    attenuation = 1.0 / (light.constant_attenuation + light.linear_attenuation * distance
                                         + light.quadratic_attenuation * distance * distance)
            else:
                length = float(np.sqrt(lp[0] ** 2 + lp[1] ** 2 + lp[2] ** 2))
                inv = 1.0 / length if length > 0.0 else 0.0
                lx, ly, lz = lp[0] * inv, lp[1] * inv, lp[2] * inv
                attenuation = 1.0
            if light.is_spot:
                # P_pli V . s_dli: the direction from the light to the vertex against the spot axis.
                sd = light.unit_spot_direction
                cos_angle = -(lx * sd[0] + ly * sd[1] + lz * sd[2])
                spot = np.where(cos_angle >= light.cos_spot_cutoff,
                                np.maximum(cos_angle, 0.0) ** light.spot_exponent, 0.0)
                factor = attenuation * spot
            else:
                factor = attenuation

            n_dot_l = nx * lx + ny * ly + nz * lz
            diffuse_term = np.maximum(n_dot_l, 0.0)
            if np.ndim(factor) or factor != 1.0:
                diffuse_term *= factor
            color += factor * (ambient * light.ambient[:3, None])
            color += diffuse_term * (diffuse * light.diffuse[:3, None])
            specular_colour = specular * light.specular[:3, None]
            if not specular_colour.any() and np.isfinite(factor).all():
                continue    # the specular term is exactly zero (a black specular colour)
            if reflection:
                twice = 2.0 * n_dot_l                                             # R = 2(n.L)n - L
                cos_specular = (twice * nx - lx) * ex + (twice * ny - ly) * ey + (twice * nz - lz) * ez
            else:
                hx, hy, hz = _unit3(lx + ex, ly + ey, lz + ez)                    # h
                cos_specular = nx * hx + ny * hy + nz * hz
            # f_i: no specular where n . VP_pli <= 0 (the power only computed where f_i = 1);
            # max(n . h, 0)^s with 0^0 = 1.
            power = np.zeros(count)
            np.power(np.maximum(cos_specular, 0.0), shininess, out=power, where=n_dot_l > 0.0)
            if np.ndim(factor) or factor != 1.0:
                power *= factor
            specular_sum += power * specular_colour

    primary = np.empty((count, 4))
    secondary = np.zeros((count, 4))
    if model.separate_specular:
        primary[:, :3] = color.T
        secondary[:, :3] = specular_sum.T
    else:
        color += specular_sum
        primary[:, :3] = color.T
    primary[:, 3] = material.diffuse[:, 3]
    return clamp_colors(primary), clamp_colors(secondary)


def clamp_colors(colors: np.ndarray) -> np.ndarray:
    """Section 2.14.6: clamp to [0, 1]; NaN (from degenerate input) becomes 0."""
    out = np.fmax(colors, 0.0)          # fmax/fmin take the number over a NaN
    return np.fmin(out, 1.0, out=out)


def light_batch(eye_positions: np.ndarray, normals: np.ndarray, colors: np.ndarray,
                lights: list[Light], model: LightModel, front: Material, back: Material,
                color_material: ColorMaterial,
                per_vertex: tuple[MaterialArrays, MaterialArrays] | None = None):
    """Front (and with two-sided lighting, back) colours for a batch.

    The back face uses the back material and the negated normal (section 2.14.1, two-sided
    lighting). Returns (front_primary, front_secondary, back_primary, back_secondary), the back
    pair None when model.two_side is off.
    """
    if per_vertex is not None:
        front_arrays, back_arrays = per_vertex
        front_arrays = front_arrays._replace(**{f: colors for f in color_material.tracked("front")})
        back_arrays = back_arrays._replace(**{f: colors for f in color_material.tracked("back")})
    else:
        front_arrays = material_arrays(front, color_material.tracked("front"), colors)
        back_arrays = material_arrays(back, color_material.tracked("back"), colors)
    fp, fs = shade(eye_positions, normals, front_arrays, lights, model)
    if not model.two_side:
        return fp, fs, None, None
    bp, bs = shade(eye_positions, -normals, back_arrays, lights, model)
    return fp, fs, bp, bs
