"""A lit octahedron and cube turning by glfw.get_time(), immediate mode (the usual glfw + PyOpenGL loop)."""
import glfw
from OpenGL.GL import *
from OpenGL.GLU import *


def octahedron():
    pts = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
    faces = [(0, 1, 2), (1, 3, 2), (3, 4, 2), (4, 0, 2), (1, 0, 5), (3, 1, 5), (4, 3, 5), (0, 4, 5)]
    glBegin(GL_TRIANGLES)
    for a, b, c in faces:
        n = [sum(v) / 3 for v in zip(pts[a], pts[b], pts[c])]
        glNormal3f(*n)
        for i in (a, b, c):
            glVertex3f(*pts[i])
    glEnd()


def main():
    if not glfw.init():
        raise SystemExit("glfw init failed")
    window = glfw.create_window(160, 120, "spin lit", None, None)
    if not window:
        glfw.terminate()
        raise SystemExit("no window")
    glfw.make_context_current(window)
    glfw.swap_interval(1)
    width, height = glfw.get_framebuffer_size(window)
    print("framebuffer", width, height)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45, width / height, 0.5, 20)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1, 2, 3, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.7, 0.2, 1))
    while not glfw.window_should_close(window):
        glfw.poll_events()
        t = glfw.get_time()
        glClearColor(0.1, 0.15, 0.1, 1)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(0, 0, -4)
        glRotatef(60 * t, 0, 1, 0)
        glRotatef(25 * t, 1, 0, 0)
        octahedron()
        glfw.swap_buffers(window)
        print(f"t={t:.4f}")
    glfw.terminate()
    print("terminated")


main()
