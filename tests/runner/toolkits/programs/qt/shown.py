"""Paints one frame, says so once, and quits when a line comes on stdin (a QSocketNotifier)."""
import sys

from PyQt5.QtCore import QSocketNotifier
from PyQt5.QtWidgets import QApplication, QOpenGLWidget

from OpenGL.GL import *


class Shown(QOpenGLWidget):
    said = False

    def paintGL(self):
        glClearColor(0.3, 0.6, 0.3, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0, 0)
        glVertex2f(-0.8, -0.8)
        glColor3f(0, 0, 1)
        glVertex2f(0.8, -0.6)
        glColor3f(1, 1, 1)
        glVertex2f(0.1, 0.9)
        glEnd()
        if not Shown.said:
            Shown.said = True
            print("shown", int(self.winId()), flush=True)


app = QApplication(sys.argv)
w = Shown()
w.setWindowTitle("softgl-qt-shown")
w.resize(64, 48)
w.show()
notifier = QSocketNotifier(sys.stdin.fileno(), QSocketNotifier.Read)
notifier.activated.connect(app.quit)
app.exec_()
