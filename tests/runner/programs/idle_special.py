"""Idle-driven (the idle callback posts a redisplay every pass) with keys that change what the
next frame draws without posting anything themselves: the arrow keys turn the wedge, 'c'
changes its colour."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

angle = 0.0
red = True
frame = 0


def display():
    global frame
    frame += 1
    print("display", frame, angle, red)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(angle, 0.0, 0.0, 1.0)
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.2, 0.1) if red else glColor3f(0.1, 0.4, 1.0)
    glVertex2f(0.0, 0.0)
    glVertex2f(0.9, 0.0)
    glVertex2f(0.0, 0.6)
    glEnd()
    glutSwapBuffers()


def idle():
    glutPostRedisplay()


def special(key, x, y):
    global angle
    print("special", key, x, y)
    if key == GLUT_KEY_UP:
        angle += 30.0
    elif key == GLUT_KEY_DOWN:
        angle -= 30.0


def keyboard(key, x, y):
    global red
    print("key", key, x, y)
    if key == b"c":
        red = not red


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(60, 48)
glutCreateWindow(b"idle special")
glutDisplayFunc(display)
glutIdleFunc(idle)
glutSpecialFunc(special)
glutKeyboardFunc(keyboard)
glutMainLoop()
