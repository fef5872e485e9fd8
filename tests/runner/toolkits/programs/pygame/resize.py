"""A RESIZABLE window: 'r' makes it larger through set_mode (the program's own resize),
VIDEORESIZE resizes it too; glViewport and the projection follow the size; a lit teapot-ish
sphere of quads keeps its aspect."""
import math

import pygame
from pygame.locals import *

from OpenGL.GL import *
from OpenGL.GLU import *

FLAGS = DOUBLEBUF | OPENGL | RESIZABLE


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, w / h, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    print("reshape", w, h)


def ball(n=10, m=16):
    for i in range(n):
        t0, t1 = math.pi * i / n - math.pi / 2, math.pi * (i + 1) / n - math.pi / 2
        glBegin(GL_QUAD_STRIP)
        for j in range(m + 1):
            p = 2 * math.pi * j / m
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                glNormal3f(x, y, z)
                glVertex3f(x, y, z)
        glEnd()


def main():
    pygame.init()
    size = (120, 90)
    pygame.display.set_mode(size, FLAGS)
    reshape(*size)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2, 0.6, 1.0, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    angle = 0
    done = False
    while not done:
        for event in pygame.event.get():
            if event.type == QUIT:
                done = True
            elif event.type == KEYDOWN and event.key == K_r:
                size = (size[0] + 40, size[1] + 20)
                pygame.display.set_mode(size, FLAGS)
                reshape(*size)
            elif event.type == VIDEORESIZE and event.size != size:
                size = event.size
                pygame.display.set_mode(size, FLAGS)
                reshape(*size)
        glClearColor(0.3, 0.3, 0.3, 1)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(0, 0, -4)
        glRotatef(angle, 0, 1, 0)
        ball()
        pygame.display.flip()
        angle += 10
    pygame.quit()
    print("done", size, pygame.display.get_init())


main()
