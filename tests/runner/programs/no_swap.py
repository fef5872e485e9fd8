"""A double-buffered window whose display callback never swaps: nothing is ever presented."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(40, 30)
glutCreateWindow(b"no swap")
glutDisplayFunc(display)
glutMainLoop()
