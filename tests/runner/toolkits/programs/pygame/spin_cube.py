"""A lit cube spinning by pygame.time.get_ticks(), drawn in immediate mode (the usual pygame + PyOpenGL tutorial)."""
import pygame
from pygame.locals import DOUBLEBUF, OPENGL, QUIT, K_ESCAPE, KEYDOWN

from OpenGL.GL import *
from OpenGL.GLU import *

FACES = [((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
         ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
         ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
         ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
         ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
         ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]


def cube():
    glBegin(GL_QUADS)
    for normal, corners in FACES:
        glNormal3fv(normal)
        for c in corners:
            glVertex3fv(c)
    glEnd()


def main():
    pygame.init()
    size = (160, 120)
    pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 24)
    pygame.display.set_mode(size, DOUBLEBUF | OPENGL)
    pygame.display.set_caption("spin cube")
    print("depth >= 24:", pygame.display.gl_get_attribute(pygame.GL_DEPTH_SIZE) >= 24,
          "double", pygame.display.gl_get_attribute(pygame.GL_DOUBLEBUFFER))
    glViewport(0, 0, *size)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45, size[0] / size[1], 0.1, 50.0)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
    glClearColor(0.1, 0.1, 0.2, 1.0)
    clock = pygame.time.Clock()
    running = True
    while running:
        for event in pygame.event.get():
            if event.type == QUIT or (event.type == KEYDOWN and event.key == K_ESCAPE):
                running = False
        if not running:
            break
        t = pygame.time.get_ticks()
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(0.0, 0.0, -6.0)
        glRotatef(t * 0.09, 1.0, 1.0, 0.0)
        glRotatef(t * 0.05, 0.0, 0.0, 1.0)
        glColor3f(0.9, 0.5, 0.2)
        cube()
        pygame.display.flip()
        dt = clock.tick(60)
        print("frame at", t, "ms; tick", dt)
    pygame.quit()
    print("bye")


main()
