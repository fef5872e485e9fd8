"""A ring of display-listed quads around a vertex-array star (glVertexPointer / glColorPointer /
glDrawArrays from numpy arrays), turning by time.time() each frame; pygame.display.update()."""
import math
import time

import numpy as np
import pygame
from pygame.locals import DOUBLEBUF, OPENGL, QUIT

from OpenGL.GL import *

SIZE = (144, 144)


def make_ring():
    ring = glGenLists(1)
    glNewList(ring, GL_COMPILE)
    glBegin(GL_QUADS)
    for i in range(12):
        a0, a1 = 2 * math.pi * i / 12, 2 * math.pi * (i + 0.6) / 12
        glColor3f(0.3 + 0.05 * i, 0.8 - 0.05 * i, 0.5)
        glVertex2f(0.7 * math.cos(a0), 0.7 * math.sin(a0))
        glVertex2f(0.9 * math.cos(a0), 0.9 * math.sin(a0))
        glVertex2f(0.9 * math.cos(a1), 0.9 * math.sin(a1))
        glVertex2f(0.7 * math.cos(a1), 0.7 * math.sin(a1))
    glEnd()
    glEndList()
    return ring


def star_arrays():
    pts = [(0.0, 0.0)]
    cols = [(1.0, 1.0, 1.0)]
    for i in range(11):
        r = 0.55 if i % 2 == 0 else 0.25
        a = 2 * math.pi * i / 10
        pts.append((r * math.cos(a), r * math.sin(a)))
        cols.append((1.0, 0.2 + 0.06 * i, 0.1))
    return np.array(pts, np.float32), np.array(cols, np.float32)


def main():
    pygame.init()
    pygame.display.set_mode(SIZE, DOUBLEBUF | OPENGL)
    ring = make_ring()
    verts, cols = star_arrays()
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, verts)
    glColorPointer(3, GL_FLOAT, 0, cols)
    start = time.time()
    frames = 0
    while True:
        if any(e.type == QUIT for e in pygame.event.get()):
            break
        t = time.time() - start
        glClearColor(0.05, 0.05, 0.1, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glRotatef(40 * t, 0, 0, 1)
        glCallList(ring)
        glLoadIdentity()
        glRotatef(-90 * t, 0, 0, 1)
        glDrawArrays(GL_TRIANGLE_FAN, 0, len(verts))
        pygame.display.update()
        frames += 1
        print(f"frame {frames} t={t:.4f}")
    glDeleteLists(ring, 1)
    pygame.quit()


main()
