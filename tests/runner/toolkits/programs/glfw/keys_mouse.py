"""Callbacks: keys move a square (arrows; get_key for held Shift-free keys), 'c' char changes its
colour, the left button + drag moves it, Esc closes the window."""
import glfw
from OpenGL.GL import *

W, H = 128, 96
state = {"x": 0.0, "y": 0.0, "color": 0, "drag": False, "last": (0.0, 0.0)}
COLORS = [(1, 0.3, 0.2), (0.2, 1, 0.3), (0.3, 0.4, 1)]


def on_key(window, key, scancode, action, mods):
    print("key", key, action, mods)
    if key == glfw.KEY_ESCAPE and action == glfw.PRESS:
        glfw.set_window_should_close(window, True)
    if action == glfw.PRESS:
        if key == glfw.KEY_LEFT:
            state["x"] -= 0.2
        elif key == glfw.KEY_RIGHT:
            state["x"] += 0.2


def on_char(window, codepoint):
    print("char", chr(codepoint))
    if chr(codepoint) == "c":
        state["color"] = (state["color"] + 1) % len(COLORS)


def on_button(window, button, action, mods):
    x, y = glfw.get_cursor_pos(window)
    print("button", button, action, x, y)
    if button == glfw.MOUSE_BUTTON_LEFT:
        state["drag"] = action == glfw.PRESS
        state["last"] = (x, y)


def on_cursor(window, x, y):
    print("cursor", x, y)
    if state["drag"]:
        lx, ly = state["last"]
        state["x"] += (x - lx) * 2 / W
        state["y"] -= (y - ly) * 2 / H
        state["last"] = (x, y)


def main():
    glfw.init()
    window = glfw.create_window(W, H, "keys and mouse", None, None)
    glfw.make_context_current(window)
    glfw.set_key_callback(window, on_key)
    glfw.set_char_callback(window, on_char)
    glfw.set_mouse_button_callback(window, on_button)
    glfw.set_cursor_pos_callback(window, on_cursor)
    while not glfw.window_should_close(window):
        glfw.poll_events()
        if glfw.get_key(window, glfw.KEY_UP) == glfw.PRESS:
            state["y"] += 0.1
        glClearColor(0, 0, 0, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(state["x"], state["y"], 0)
        glColor3f(*COLORS[state["color"]])
        glBegin(GL_QUADS)
        glVertex2f(-0.3, -0.3)
        glVertex2f(0.3, -0.3)
        glColor3f(1, 1, 1)
        glVertex2f(0.3, 0.3)
        glVertex2f(-0.3, 0.3)
        glEnd()
        glfw.swap_buffers(window)
    print("closing")
    glfw.destroy_window(window)
    glfw.terminate()


main()
