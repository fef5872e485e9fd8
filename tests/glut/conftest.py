"""The private Xvfb of the runner tests, for the GLUT window tests against freeglut."""
from runner.conftest import xvfb_display  # noqa: F401
