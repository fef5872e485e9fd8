"""Draws one frame, says so (with its X window id), and keeps the window up until it is told to go
(a line on stdin)."""
import sys

import pygame
from pygame.locals import DOUBLEBUF, OPENGL

from OpenGL.GL import *

pygame.init()
pygame.display.set_mode((64, 48), DOUBLEBUF | OPENGL)
pygame.display.set_caption("softgl-shown")
glClearColor(0.2, 0.4, 0.6, 1)
glClear(GL_COLOR_BUFFER_BIT)
glBegin(GL_TRIANGLES)
glColor3f(1, 0.5, 0)
glVertex2f(-0.8, -0.8)
glColor3f(0, 1, 0.5)
glVertex2f(0.8, -0.6)
glColor3f(0.5, 0, 1)
glVertex2f(0.1, 0.9)
glEnd()
pygame.display.flip()
print("shown", pygame.display.get_wm_info().get("window", 0), flush=True)
sys.stdin.readline()
pygame.quit()
