"""Draws one picture and swaps, without ever calling glutMainLoop."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(40, 30)
glutCreateWindow(b"once")
glClearColor(0.0, 0.25, 0.5, 1.0)
glClear(GL_COLOR_BUFFER_BIT)
glColor3f(1.0, 1.0, 0.0)
glRectf(-0.5, -0.5, 0.5, 0.5)
glutSwapBuffers()
print("drawn")
