"""Draws its frame in on_draw, says so once, and closes when a line comes on stdin (checked by a
scheduled function)."""
import select
import sys

import pyglet

pyglet.options["debug_gl"] = False
from pyglet.gl import *
from pyglet.gl.gl_compat import *

window = pyglet.window.Window(64, 48, caption="softgl-pyglet-shown",
                              config=Config(double_buffer=True, major_version=2, minor_version=1))
said = False


@window.event
def on_draw():
    global said
    glClearColor(0.2, 0.2, 0.6, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 1, 0)
    glVertex2f(-0.8, -0.8)
    glColor3f(0, 1, 1)
    glVertex2f(0.8, -0.6)
    glColor3f(1, 0, 1)
    glVertex2f(0.1, 0.9)
    glEnd()
    if not said:
        said = True
        print("shown", flush=True)


def check_stdin(dt):
    if select.select([sys.stdin], [], [], 0)[0]:
        window.close()


pyglet.clock.schedule_interval(check_stdin, 0.05)
pyglet.app.run()
