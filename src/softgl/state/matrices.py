"""Matrix stacks (GL 2.1 section 2.11.2). Matrices are float64 (4, 4), row-major as written in the
spec (column vectors: eye = modelview @ object), i.e. the transpose of GL's memory order."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class MatrixStack:
    max_depth: int
    stack: list[np.ndarray] = field(default_factory=lambda: [np.eye(4)])

    @property
    def top(self) -> np.ndarray:
        return self.stack[-1]

    @top.setter
    def top(self, m: np.ndarray) -> None:
        self.stack[-1] = np.array(m, dtype=np.float64)

    @property
    def depth(self) -> int:
        return len(self.stack)

    def push(self) -> None:
        self.stack.append(self.stack[-1].copy())

    def pop(self) -> None:
        self.stack.pop()

    def multiply(self, m: np.ndarray) -> None:
        # GL post-multiplies: the new transform applies to vertices first. NaN / inf entries
        # are legal (they propagate), so no floating-point warnings.
        with np.errstate(all="ignore"):
            self.stack[-1] = self.stack[-1] @ m


def translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x: float, y: float, z: float) -> np.ndarray:
    return np.diag([x, y, z, 1.0])


def rotation(angle_degrees: float, x: float, y: float, z: float) -> np.ndarray:
    """GL 2.1 section 2.11.2, glRotate: rotation about the unit vector u = (x, y, z)/|(x, y, z)|,
    R = u u^T + cos(theta) (I - u u^T) + sin(theta) S(u), S the cross-product matrix."""
    norm = math.sqrt(x * x + y * y + z * z)
    if norm == 0.0:
        return np.eye(4)  # Mesa leaves the matrix unchanged for a zero axis.
    with np.errstate(all="ignore"):
        u = (x / norm, y / norm, z / norm)
        theta = np.radians(angle_degrees)
        c, s = float(np.cos(theta)), float(np.sin(theta))
    skew = ((0.0, -u[2], u[1]), (u[2], 0.0, -u[0]), (-u[1], u[0], 0.0))
    # Element by element, the same operations in the same order as the matrix expression.
    rows = [[u[i] * u[j] + c * ((1.0 if i == j else 0.0) - u[i] * u[j]) + s * skew[i][j]
             for j in range(3)] + [0.0] for i in range(3)]
    return np.array(rows + [[0.0, 0.0, 0.0, 1.0]])


def frustum(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """GL 2.1 section 2.11.2, glFrustum."""
    return np.array([
        [2 * near / (right - left), 0.0, (right + left) / (right - left), 0.0],
        [0.0, 2 * near / (top - bottom), (top + bottom) / (top - bottom), 0.0],
        [0.0, 0.0, -(far + near) / (far - near), -2 * far * near / (far - near)],
        [0.0, 0.0, -1.0, 0.0],
    ])


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """GL 2.1 section 2.11.2, glOrtho."""
    return np.array([
        [2 / (right - left), 0.0, 0.0, -(right + left) / (right - left)],
        [0.0, 2 / (top - bottom), 0.0, -(top + bottom) / (top - bottom)],
        [0.0, 0.0, -2 / (far - near), -(far + near) / (far - near)],
        [0.0, 0.0, 0.0, 1.0],
    ])
