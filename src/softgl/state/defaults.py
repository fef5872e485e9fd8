"""Every initial value the GL 2.1 specification gives for the state softgl models.

GL 2.1 section 6.2, tables 6.5 (current values), 6.9-6.11 (lighting), 6.8 (transformation),
6.12 (rasterisation) and 6.17-6.18 (framebuffer control). Kept in one place so that a reader can
check them against the tables and so that every state group starts from the same numbers.
"""
from __future__ import annotations

MAX_LIGHTS = 8
# The spec's minimums are 32 (modelview) and 2 (projection); Mesa gives 32 for both.
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_VIEWPORT_DIMS = (16384, 16384)
DEPTH_BITS = 24
MAX_SHININESS = 128.0
MAX_SPOT_EXPONENT = 128.0

# Table 6.5: current vertex attributes.
CURRENT_COLOR = (1.0, 1.0, 1.0, 1.0)
CURRENT_SECONDARY_COLOR = (0.0, 0.0, 0.0, 1.0)
CURRENT_NORMAL = (0.0, 0.0, 1.0)

# Table 6.10: per-light state. Light 0 is white; lights 1..7 are black.
LIGHT_AMBIENT = (0.0, 0.0, 0.0, 1.0)
LIGHT0_DIFFUSE = (1.0, 1.0, 1.0, 1.0)
LIGHT0_SPECULAR = (1.0, 1.0, 1.0, 1.0)
LIGHTN_DIFFUSE = (0.0, 0.0, 0.0, 1.0)
LIGHTN_SPECULAR = (0.0, 0.0, 0.0, 1.0)
LIGHT_POSITION = (0.0, 0.0, 1.0, 0.0)
SPOT_DIRECTION = (0.0, 0.0, -1.0)
SPOT_EXPONENT = 0.0
SPOT_CUTOFF = 180.0
CONSTANT_ATTENUATION = 1.0
LINEAR_ATTENUATION = 0.0
QUADRATIC_ATTENUATION = 0.0

# Table 6.9: light model.
LIGHT_MODEL_AMBIENT = (0.2, 0.2, 0.2, 1.0)
LIGHT_MODEL_LOCAL_VIEWER = False
LIGHT_MODEL_TWO_SIDE = False
LIGHT_MODEL_SEPARATE_SPECULAR = False   # GL_SINGLE_COLOR
LIGHT_MODEL_SPECULAR_MODEL = "half_vector"   # softgl extension; OpenGL's only model

# Table 6.11: material, the same for front and back.
MATERIAL_AMBIENT = (0.2, 0.2, 0.2, 1.0)
MATERIAL_DIFFUSE = (0.8, 0.8, 0.8, 1.0)
MATERIAL_SPECULAR = (0.0, 0.0, 0.0, 1.0)
MATERIAL_EMISSION = (0.0, 0.0, 0.0, 1.0)
MATERIAL_SHININESS = 0.0
MATERIAL_COLOR_INDEXES = (0.0, 1.0, 1.0)

# Table 6.9: colour material tracks ambient and diffuse of both faces once enabled.
COLOR_MATERIAL_FACE = "front_and_back"
COLOR_MATERIAL_MODE = "ambient_and_diffuse"

# Tables 6.12, 6.17, 6.18.
SHADE_MODEL = "smooth"
FRONT_FACE_CCW = True
CULL_FACE_MODE = "back"
DEPTH_FUNC = "less"
DEPTH_RANGE = (0.0, 1.0)
ALIASED_WIDTH_RANGE = (1.0, 255.0)  # aliased line widths and point sizes, as llvmpipe's
DEPTH_CLEAR_VALUE = 1.0
COLOR_CLEAR_VALUE = (0.0, 0.0, 0.0, 0.0)
COLOR_WRITEMASK = (True, True, True, True)
DEPTH_WRITEMASK = True
