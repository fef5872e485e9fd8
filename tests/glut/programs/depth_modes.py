"""Depth test enabled in windows with and without GLUT_DEPTH (environment DEPTH_MODES: words
"nodepth", "alpha", "stencil" (with a depth buffer: freeglut's visuals on Mesa pair them)): a near quad, then far triangles, lines and points drawn over it.
Prints the framebuffer's bits (without a depth buffer the depth test always passes)."""
import os
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

MODES = os.environ.get("DEPTH_MODES", "").split()
WITH_DEPTH = "nodepth" not in MODES
ALPHA = "alpha" in MODES
STENCIL = "stencil" in MODES


def display():
    glClearColor(0.1, 0.1, 0.1, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glColor3f(1.0, 0.0, 0.0)
    glBegin(GL_QUADS)
    for x, y in ((-0.8, -0.7), (0.3, -0.7), (0.3, 0.6), (-0.8, 0.6)):
        glVertex3f(x, y, -0.5)    # near (window z 0.25)
    glEnd()
    glBegin(GL_TRIANGLES)
    glColor3f(0.0, 0.2, 1.0)
    glVertex3f(-0.2, -0.9, 0.5)   # far
    glColor3f(0.0, 1.0, 0.4)
    glVertex3f(0.9, -0.5, 0.6)
    glVertex3f(0.1, 0.9, 0.4)
    glEnd()
    glColor3f(1.0, 1.0, 0.0)
    glBegin(GL_LINES)
    glVertex3f(-0.9, 0.0, 0.9)
    glVertex3f(0.9, 0.1, 0.9)
    glEnd()
    names = ("GL_RED_BITS", "GL_ALPHA_BITS", "GL_STENCIL_BITS", "GL_DOUBLEBUFFER")
    # freeglut's GLUT_DEPTH-only visual on Mesa has 32 depth bits, softgl's 24: presence only
    print("bits", [int(glGetIntegerv(globals()[n])) for n in names], "depth", bool(glGetIntegerv(GL_DEPTH_BITS)),
          "alpha", glutGet(GLUT_WINDOW_ALPHA_SIZE), "stencil", glutGet(GLUT_WINDOW_STENCIL_SIZE),
          "depth", bool(glutGet(GLUT_WINDOW_DEPTH_SIZE)))
    if STENCIL:
        glClearStencil(0x1A5)
        glClear(GL_STENCIL_BUFFER_BIT)
        print("stencil", glReadPixels(3, 3, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE))
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | (GLUT_DEPTH if WITH_DEPTH else 0) | (GLUT_ALPHA if ALPHA else 0)
                    | (GLUT_STENCIL if STENCIL else 0))
glutInitWindowSize(48, 40)
glutCreateWindow(b"depth modes")
glutDisplayFunc(display)
glutMainLoop()
