"""A display callback that never returns: it draws and swaps in an endless loop (the
program never gets back to glutMainLoop), the angle from time.time()."""
import sys
import time

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    start = time.time()
    while True:
        t = time.time() - start
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glRotatef(60.0 * t, 0.0, 0.0, 1.0)
        glBegin(GL_TRIANGLES)
        glColor3f(1.0, 0.5, 0.0)
        glVertex2f(-0.6, -0.5)
        glVertex2f(0.7, -0.4)
        glVertex2f(0.0, 0.7)
        glEnd()
        glutSwapBuffers()
        print("swapped t=%.4f" % t)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutCreateWindow(b"endless")
glutDisplayFunc(display)
glutMainLoop()
