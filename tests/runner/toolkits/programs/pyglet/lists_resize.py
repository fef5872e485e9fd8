"""A resizable window: a display-listed star in on_draw, 'r' grows the window with set_size
(on_resize follows), a schedule()'d function turns it by dt."""
import math

import pyglet

pyglet.options["debug_gl"] = False  # glGetError after every call breaks glBegin/glEnd
from pyglet.gl import *
from pyglet.gl.gl_compat import *

window = pyglet.window.Window(100, 80, resizable=True, caption="lists resize",
                              config=Config(double_buffer=True, major_version=2, minor_version=1))
state = {"angle": 0.0}
star = glGenLists(1)
glNewList(star, GL_COMPILE)
glBegin(GL_TRIANGLE_FAN)
glColor3f(1, 1, 1)
glVertex2f(0, 0)
for i in range(11):
    r = 0.9 if i % 2 == 0 else 0.4
    a = math.pi * i / 5
    glColor3f(0.5 + 0.5 * math.cos(a), 0.5, 0.5 + 0.5 * math.sin(a))
    glVertex2f(r * math.cos(a), r * math.sin(a))
glEnd()
glEndList()


@window.event
def on_resize(width, height):
    print("resize", width, height)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-width / height, width / height, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    return True


@window.event
def on_key_press(symbol, modifiers):
    if symbol == pyglet.window.key.R:
        window.set_size(window.width + 40, window.height + 20)


@window.event
def on_draw():
    window.clear()
    glLoadIdentity()
    glRotatef(state["angle"], 0, 0, 1)
    glCallList(star)


def turn(dt):
    state["angle"] += 100 * dt


pyglet.clock.schedule(turn)
pyglet.app.run()
