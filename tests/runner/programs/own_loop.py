"""The program runs its own loop around glutMainLoopEvent (or glutCheckLoop with the
argument ``check``) and draws and swaps there, not in a display callback."""
import sys
import time

from OpenGL.GL import *
from OpenGL.GLUT import *

step = glutCheckLoop if sys.argv[1:] == ["check"] else glutMainLoopEvent
frame = 0


def draw():
    global frame
    frame += 1
    glClearColor(0.1 * (frame % 8), 0.2, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glRectf(-0.5, -0.5, -0.5 + 0.25 * frame, 0.5)
    glutSwapBuffers()
    print("frame", frame, "t=%.4f" % time.time())


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(48, 32)
glutCreateWindow(b"own loop")
glutDisplayFunc(lambda: None)
while True:
    step()
    draw()
