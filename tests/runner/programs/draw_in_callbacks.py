"""Input callbacks that draw and swap themselves (no glutPostRedisplay), next to an idle
callback that posts a redisplay every pass: the keys step the bar along, a drag moves it."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

position = 0
frame = 0


def draw(why):
    global frame
    frame += 1
    print("frame", frame, why, position)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.2 + 0.1 * (frame % 5), 0.9, 0.3)
    x = -0.9 + 0.2 * position
    glRectf(x, -0.6, x + 0.3, 0.6)
    glutSwapBuffers()


def keyboard(key, x, y):
    global position
    position += 1 if key == b"n" else -1
    draw("key %s" % key.decode())


def motion(x, y):
    global position
    position = x // 8
    draw("motion %d" % x)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 32)
glutCreateWindow(b"draw in callbacks")
glutDisplayFunc(lambda: draw("display"))
glutIdleFunc(glutPostRedisplay)
glutKeyboardFunc(keyboard)
glutMotionFunc(motion)
glutMainLoop()
