"""The NeHe tutorials' structure: the idle callback is the display function itself (it draws
and swaps every pass); the arrow keys turn the square."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

angle = 0.0
frame = 0


def draw():
    global frame
    frame += 1
    print("draw", frame, angle)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(angle, 0.0, 0.0, 1.0)
    glColor3f(0.9, 0.8, 0.2)
    glRectf(-0.5, -0.3, 0.6, 0.4)
    glutSwapBuffers()


def special(key, x, y):
    global angle
    print("special", key, x, y)
    angle += 25.0 if key == GLUT_KEY_LEFT else -25.0


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(50, 40)
glutCreateWindow(b"idle draws")
glutDisplayFunc(draw)
glutIdleFunc(draw)
glutSpecialFunc(special)
glutMainLoop()
