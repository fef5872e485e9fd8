"""'r' grows the window with set_window_size; the framebuffer-size callback sets the viewport
and projection; wait_events redraws only when something happened."""
import glfw
from OpenGL.GL import *


def on_framebuffer_size(window, width, height):
    print("framebuffer size", width, height)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glOrtho(-aspect, aspect, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)


def on_window_size(window, width, height):
    print("window size", width, height)


def on_key(window, key, scancode, action, mods):
    if key == glfw.KEY_R and action == glfw.PRESS:
        w, h = glfw.get_window_size(window)
        glfw.set_window_size(window, w + 40, h + 10)
    if key == glfw.KEY_Q and action == glfw.PRESS:
        glfw.set_window_should_close(window, True)


def draw(window):
    glClearColor(0.2, 0.2, 0.25, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLE_FAN)
    glColor3f(1, 1, 1)
    glVertex2f(0, 0)
    for i, (x, y) in enumerate([(0.8, 0), (0, 0.8), (-0.8, 0), (0, -0.8), (0.8, 0)]):
        glColor3f(i % 2, 0.5, 1 - i % 2)
        glVertex2f(x, y)
    glEnd()
    glfw.swap_buffers(window)


def main():
    glfw.init()
    glfw.window_hint(glfw.RESIZABLE, glfw.TRUE)
    window = glfw.create_window(100, 80, "resize", None, None)
    glfw.make_context_current(window)
    glfw.set_framebuffer_size_callback(window, on_framebuffer_size)
    glfw.set_window_size_callback(window, on_window_size)
    glfw.set_key_callback(window, on_key)
    on_framebuffer_size(window, *glfw.get_framebuffer_size(window))
    while not glfw.window_should_close(window):
        draw(window)
        glfw.wait_events()
    glfw.terminate()
    print("bye")


main()
