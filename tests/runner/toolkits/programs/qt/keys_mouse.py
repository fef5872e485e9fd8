"""Keys and mouse on a QOpenGLWidget: arrows move a quad, 'c' recolours it, a left-button drag
moves it, update() after each input (no timer)."""
import sys

from PyQt5.QtCore import Qt
from PyQt5.QtWidgets import QApplication, QOpenGLWidget

from OpenGL.GL import *


class Pad(QOpenGLWidget):
    def __init__(self):
        super().__init__()
        self.x, self.y, self.color, self.last = 0.0, 0.0, 0, None
        self.setFocusPolicy(Qt.StrongFocus)

    def initializeGL(self):
        glClearColor(0.05, 0.05, 0.05, 1)

    def paintGL(self):
        print("paint", round(self.x, 3), round(self.y, 3), self.color)
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(self.x, self.y, 0)
        glBegin(GL_QUADS)
        glColor3f(1, 0.2 + 0.3 * self.color, 0.2)
        glVertex2f(-0.3, -0.3)
        glVertex2f(0.3, -0.3)
        glColor3f(0.2, 0.4, 1)
        glVertex2f(0.3, 0.3)
        glVertex2f(-0.3, 0.3)
        glEnd()

    def keyPressEvent(self, event):
        print("key", event.key(), repr(event.text()))
        if event.key() == Qt.Key_Left:
            self.x -= 0.2
        elif event.key() == Qt.Key_Right:
            self.x += 0.2
        elif event.text() == "c":
            self.color = (self.color + 1) % 3
        elif event.key() == Qt.Key_Escape:
            self.close()
        self.update()

    def mousePressEvent(self, event):
        print("press", event.x(), event.y(), event.button() == Qt.LeftButton)
        self.last = (event.x(), event.y())

    def mouseMoveEvent(self, event):
        print("move", event.x(), event.y(), bool(event.buttons() & Qt.LeftButton))
        if self.last is not None and event.buttons() & Qt.LeftButton:
            self.x += (event.x() - self.last[0]) * 2 / self.width()
            self.y -= (event.y() - self.last[1]) * 2 / self.height()
            self.last = (event.x(), event.y())
            self.update()

    def mouseReleaseEvent(self, event):
        print("release", event.x(), event.y())
        self.last = None
        self.update()


app = QApplication(sys.argv)
pad = Pad()
pad.resize(128, 96)
pad.show()
app.exec_()
print("done")
