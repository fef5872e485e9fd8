"""A lit cube turning in pyglet.clock.schedule_interval's update, drawn in on_draw (immediate mode)."""
import pyglet

pyglet.options["debug_gl"] = False  # glGetError after every call breaks glBegin/glEnd
from pyglet.gl import *
from pyglet.gl.gl_compat import *

config = Config(double_buffer=True, depth_size=24, major_version=2, minor_version=1)
window = pyglet.window.Window(160, 120, caption="spin lit", config=config)
angle = 0.0

FACES = [((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
         ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
         ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
         ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
         ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
         ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]


@window.event
def on_resize(width, height):
    print("resize", width, height)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.1 * width / height, 0.1 * width / height, -0.1, 0.1, 0.2, 20)
    glMatrixMode(GL_MODELVIEW)
    return pyglet.event.EVENT_HANDLED


@window.event
def on_draw():
    glClearColor(0.15, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (GLfloat * 4)(1, 2, 3, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (GLfloat * 4)(0.3, 0.6, 0.9, 1))
    glLoadIdentity()
    glTranslatef(0, 0, -5)
    glRotatef(angle, 1, 1, 0)
    glBegin(GL_QUADS)
    for normal, corners in FACES:
        glNormal3f(*normal)
        for c in corners:
            glVertex3f(*c)
    glEnd()


def update(dt):
    global angle
    angle += 90 * dt
    print(f"update dt={dt:.4f} angle={angle:.2f}")


pyglet.clock.schedule_interval(update, 1 / 60)
pyglet.app.run()
print("app done")
