"""A display list compiled in initializeGL, called in paintGL with a rotation from a frame counter
(QTimer-driven update), an orthographic projection kept by resizeGL."""
import math
import sys

from PyQt5.QtCore import QTimer
from PyQt5.QtWidgets import QApplication, QOpenGLWidget

from OpenGL.GL import *


class Rings(QOpenGLWidget):
    def __init__(self):
        super().__init__()
        self.frame = 0
        timer = QTimer(self)
        timer.timeout.connect(self.update)
        timer.start(5)

    def initializeGL(self):
        self.ring = glGenLists(1)
        glNewList(self.ring, GL_COMPILE)
        glBegin(GL_QUAD_STRIP)
        for i in range(25):
            a = 2 * math.pi * i / 24
            glColor3f(0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a), 0.6)
            glVertex2f(0.5 * math.cos(a), 0.5 * math.sin(a))
            glVertex2f(0.8 * math.cos(a), 0.8 * math.sin(a))
        glEnd()
        glEndList()

    def resizeGL(self, w, h):
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(-w / h, w / h, -1, 1, -1, 1)
        glMatrixMode(GL_MODELVIEW)

    def paintGL(self):
        self.frame += 1
        glClearColor(0.2, 0.1, 0.1, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glRotatef(7.5 * self.frame, 0, 0, 1)
        glScalef(1, 0.6, 1)
        glCallList(self.ring)
        print("frame", self.frame)


app = QApplication(sys.argv)
w = Rings()
w.resize(140, 100)
w.show()
app.exec_()
