"""A shaded pyramid turned with the arrow keys (held: pygame.key.get_pressed), dragged with the
left mouse button, 'f' toggling flat shading, 'c' cycling the clear colour, Esc to quit."""
import pygame
from pygame.locals import *

from OpenGL.GL import *
from OpenGL.GLU import *

W, H = 128, 96


def pyramid():
    glBegin(GL_TRIANGLES)
    apex = (0.0, 1.0, 0.0)
    base = [(-1, -1, 1), (1, -1, 1), (1, -1, -1), (-1, -1, -1)]
    colors = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]
    for i in range(4):
        glColor3fv(colors[i])
        glVertex3fv(apex)
        glColor3fv(colors[(i + 1) % 4])
        glVertex3fv(base[i])
        glColor3fv(colors[(i + 2) % 4])
        glVertex3fv(base[(i + 1) % 4])
    glEnd()


def main():
    pygame.init()
    pygame.display.set_mode((W, H), DOUBLEBUF | OPENGL)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, W / H, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    yaw, pitch = 20.0, 10.0
    flat = False
    clears = [(0, 0, 0), (0.2, 0.2, 0.3), (0.4, 0.1, 0.1)]
    clear = 0
    dragging = False
    clock = pygame.time.Clock()
    while True:
        for event in pygame.event.get():
            if event.type == QUIT:
                pygame.quit()
                print("quit")
                return
            if event.type == KEYDOWN:
                print("key", event.key, repr(event.unicode))
                if event.key == K_ESCAPE:
                    pygame.quit()
                    print("escape")
                    return
                if event.key == K_f:
                    flat = not flat
                if event.key == K_c:
                    clear = (clear + 1) % len(clears)
            elif event.type == MOUSEBUTTONDOWN and event.button == 1:
                dragging = True
                print("press", event.pos)
            elif event.type == MOUSEBUTTONUP and event.button == 1:
                dragging = False
                print("release", event.pos)
            elif event.type == MOUSEMOTION and dragging:
                dx, dy = event.rel
                yaw += dx * 2.0
                pitch += dy * 2.0
                print("drag", event.pos, event.rel, event.buttons)
        keys = pygame.key.get_pressed()
        if keys[K_LEFT]:
            yaw -= 15
        if keys[K_RIGHT]:
            yaw += 15
        if keys[K_UP]:
            pitch -= 15
        print("mouse", pygame.mouse.get_pos(), pygame.mouse.get_pressed()[0])
        glClearColor(*clears[clear], 1)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glShadeModel(GL_FLAT if flat else GL_SMOOTH)
        glLoadIdentity()
        glTranslatef(0, 0, -5)
        glRotatef(pitch, 1, 0, 0)
        glRotatef(yaw, 0, 1, 0)
        pyramid()
        pygame.display.flip()
        clock.tick(30)


main()
