"""An arcball: the left button grabs a point on a virtual sphere, dragging rotates the cube by
the arc between the grabbed point and the current one (Shoemake's arcball, as a quaternion);
the idle callback posts a redisplay every pass."""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

width, height = 80, 64
rotation = (1.0, 0.0, 0.0, 0.0)  # w, x, y, z
grab = None
grab_rotation = rotation
frame = 0


def sphere_point(x, y):
    sx = (2.0 * x - width) / width
    sy = (height - 2.0 * y) / height
    d = sx * sx + sy * sy
    if d > 1.0:
        n = math.sqrt(d)
        return sx / n, sy / n, 0.0
    return sx, sy, math.sqrt(1.0 - d)


def multiply(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def mouse(button, state, x, y):
    global grab, grab_rotation
    print("mouse", button, state, x, y)
    if button == GLUT_LEFT_BUTTON:
        grab = sphere_point(x, y) if state == GLUT_DOWN else None
        grab_rotation = rotation


def motion(x, y):
    global rotation
    print("motion", x, y)
    if grab is not None:
        p, q = grab, sphere_point(x, y)
        cross = (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])
        dot = p[0] * q[0] + p[1] * q[1] + p[2] * q[2]
        rotation = multiply((dot, *cross), grab_rotation)


def display():
    global frame
    frame += 1
    w, x, y, z = rotation
    angle = 2.0 * math.degrees(math.acos(max(-1.0, min(1.0, w / math.sqrt(w * w + x * x + y * y + z * z)))))
    print("display", frame, "angle=%.3f" % angle)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    if abs(angle) > 1e-9:
        glRotatef(angle, x, y, z)
    glutSolidCube(1.5)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(width, height)
glutCreateWindow(b"arcball")
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(lambda: glutPostRedisplay())
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutMainLoop()
