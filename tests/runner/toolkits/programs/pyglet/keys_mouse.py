"""A Window subclass: arrow keys and on_text move/recolour a triangle, a left-button drag moves it,
Esc closes (pyglet's default on_key_press)."""
import pyglet

pyglet.options["debug_gl"] = False  # glGetError after every call breaks glBegin/glEnd
from pyglet.gl import *
from pyglet.gl.gl_compat import *
from pyglet.window import key, mouse


class Demo(pyglet.window.Window):
    def __init__(self):
        super().__init__(128, 96, caption="keys mouse",
                         config=Config(double_buffer=True, major_version=2, minor_version=1))
        self.x, self.y, self.shade = 64.0, 48.0, 0

    def on_resize(self, width, height):
        glViewport(0, 0, width, height)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(0, width, 0, height, -1, 1)
        glMatrixMode(GL_MODELVIEW)

    def on_key_press(self, symbol, modifiers):
        print("press", key.symbol_string(symbol), modifiers)
        if symbol == key.LEFT:
            self.x -= 10
        elif symbol == key.RIGHT:
            self.x += 10
        elif symbol == key.ESCAPE:
            self.close()

    def on_text(self, text):
        print("text", text)
        if text == "c":
            self.shade = (self.shade + 1) % 3

    def on_mouse_press(self, x, y, button, modifiers):
        print("mouse press", x, y, button == mouse.LEFT)

    def on_mouse_drag(self, x, y, dx, dy, buttons, modifiers):
        print("drag", x, y, dx, dy, buttons)
        if buttons & mouse.LEFT:
            self.x += dx
            self.y += dy

    def on_draw(self):
        glClearColor(0.1, 0.1, 0.1, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(self.x, self.y, 0)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0.3 * self.shade, 0.2)
        glVertex2f(-25, -20)
        glColor3f(0.2, 1, 0.3 * self.shade)
        glVertex2f(25, -20)
        glColor3f(0.3, 0.3, 1)
        glVertex2f(0, 25)
        glEnd()


Demo()
pyglet.app.run()
print("closed")
