"""A display-listed grid of lines under an interleaved vertex array (glInterleavedArrays
GL_C3F_V3F + glDrawElements), in perspective, rotating by get_time."""
import numpy as np
import glfw
from OpenGL.GL import *
from OpenGL.GLU import *


def main():
    glfw.init()
    glfw.window_hint(glfw.DEPTH_BITS, 24)
    window = glfw.create_window(150, 110, "lists and arrays", None, None)
    glfw.make_context_current(window)
    w, h = glfw.get_framebuffer_size(window)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(50, w / h, 0.5, 30)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    grid = glGenLists(1)
    glNewList(grid, GL_COMPILE)
    glColor3f(0.4, 0.4, 0.4)
    glBegin(GL_LINES)
    for i in range(-4, 5):
        glVertex3f(i * 0.5, 0, -2)
        glVertex3f(i * 0.5, 0, 2)
        glVertex3f(-2, 0, i * 0.5)
        glVertex3f(2, 0, i * 0.5)
    glEnd()
    glEndList()
    data = np.array([  # r g b x y z
        1, 0, 0, -0.7, 0.0, -0.7,
        0, 1, 0, 0.7, 0.0, -0.7,
        0, 0, 1, 0.7, 0.0, 0.7,
        1, 1, 0, -0.7, 0.0, 0.7,
        1, 1, 1, 0.0, 1.2, 0.0,
    ], np.float32)
    indices = np.array([0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4], np.uint16)
    glInterleavedArrays(GL_C3F_V3F, 0, data)
    while not glfw.window_should_close(window):
        glfw.poll_events()
        t = glfw.get_time()
        glClearColor(0.05, 0.05, 0.08, 1)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glLoadIdentity()
        gluLookAt(0, 2, 4, 0, 0.3, 0, 0, 1, 0)
        glRotatef(45 * t, 0, 1, 0)
        glCallList(grid)
        glDrawElements(GL_TRIANGLES, len(indices), GL_UNSIGNED_SHORT, indices)
        glfw.swap_buffers(window)
    glDeleteLists(grid, 1)
    glfw.terminate()
    print("done")


main()
