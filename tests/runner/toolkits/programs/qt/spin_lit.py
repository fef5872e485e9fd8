"""A QOpenGLWidget subclass: a lit cube turning by time.time(), redrawn by a QTimer (PyQt5)."""
import sys
import time

from PyQt5.QtCore import QTimer
from PyQt5.QtWidgets import QApplication, QOpenGLWidget

from OpenGL.GL import *
from OpenGL.GLU import *

FACES = [((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
         ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
         ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
         ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
         ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
         ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]


class Cube(QOpenGLWidget):
    def __init__(self):
        super().__init__()
        self.start = time.time()
        self.timer = QTimer(self)
        self.timer.timeout.connect(self.update)
        self.timer.start(10)

    def initializeGL(self):
        print("initializeGL")
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (1, 3, 2, 0))
        glEnable(GL_COLOR_MATERIAL)
        glClearColor(0.1, 0.1, 0.15, 1)

    def resizeGL(self, w, h):
        print("resizeGL", w, h)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(45, w / h, 0.5, 20)
        glMatrixMode(GL_MODELVIEW)

    def paintGL(self):
        t = time.time() - self.start
        print(f"paintGL t={t:.4f}")
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(0, 0, -6)
        glRotatef(80 * t, 1, 1, 0)
        glColor3f(0.8, 0.4, 0.9)
        glBegin(GL_QUADS)
        for normal, corners in FACES:
            glNormal3f(*normal)
            for c in corners:
                glVertex3f(*c)
        glEnd()


app = QApplication(sys.argv)
w = Cube()
w.resize(160, 120)
w.show()
status = app.exec_()
print("exec returned", status)
sys.exit(status)
