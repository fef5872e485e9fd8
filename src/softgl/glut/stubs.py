"""GLUT functions softgl does not implement: they exist (PyOpenGL's names) and raise
``NotImplementedError("softgl: glutXxx is not implemented")``."""
from __future__ import annotations

from .state import _not_implemented

_NOT_IMPLEMENTED = (
    "glutCopyColormap", "glutCreateSubWindow", "glutEnterGameMode", "glutLeaveGameMode",
    "glutGameModeGet", "glutGameModeString", "glutEstablishOverlay", "glutRemoveOverlay", "glutShowOverlay",
    "glutHideOverlay", "glutUseLayer", "glutPostOverlayRedisplay", "glutPostWindowOverlayRedisplay",
    "glutForceJoystickFunc", "glutGetColor", "glutSetColor", "glutGetModeValues", "glutGetProcAddress",
    "glutInitDisplayString", "glutSetupVideoResizing", "glutStopVideoResizing", "glutVideoPan",
    "glutVideoResize", "glutVideoResizeGet",
)
for _name in _NOT_IMPLEMENTED:
    globals()[_name] = _not_implemented(_name)
del _name
