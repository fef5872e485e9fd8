"""Draws one frame, says so, and keeps polling until it is told to go (a line on stdin)."""
import select
import sys

import glfw
from OpenGL.GL import *

glfw.init()
window = glfw.create_window(64, 48, "softgl-glfw-shown", None, None)
glfw.make_context_current(window)
glClearColor(0.6, 0.4, 0.2, 1)
glClear(GL_COLOR_BUFFER_BIT)
glBegin(GL_TRIANGLES)
glColor3f(0, 0.5, 1)
glVertex2f(-0.8, -0.8)
glColor3f(1, 1, 0)
glVertex2f(0.8, -0.6)
glColor3f(1, 0, 0.5)
glVertex2f(0.1, 0.9)
glEnd()
glfw.swap_buffers(window)
print("shown", flush=True)
while not select.select([sys.stdin], [], [], 0.01)[0]:
    glfw.poll_events()
glfw.terminate()
