"""The ocean mesh's stage points and vertex normals in one compiled pass.

:func:`mesh_arrays` gives the values :func:`~shipwake_cli.io.usd_geometry.ocean_stage_arrays`
defines by its numpy operations (the displaced vertices; the cross product of
central-difference tangents, one-sided at the edges; its length; float32 stage
axes), the same float64 operations in the same order at each vertex, so the same
bits (``tests/io/test_usd_geometry.py`` compares them), without the dozen
whole-grid float64 temporaries: it runs on the USD writer's thread beside the
next frame's computation.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


@njit(**_JIT, inline="always")
def _diff(c, i0, j0, i1, j1, half):
    """``(c[i1, j1] - c[i0, j0])``, halved for a central difference."""
    d = c[i1, j1] - c[i0, j0]
    return d / 2.0 if half else d


@njit(**_JIT, inline="always")
def _along(c, i, j, axis, n):
    """``np.gradient(c, axis=axis)[i, j]`` (unit spacing): central inside, one-sided at the ends."""
    k = j if axis == 1 else i
    if k == 0:
        lo, hi, half = 0, 1, False
    elif k == n - 1:
        lo, hi, half = n - 2, n - 1, False
    else:
        lo, hi, half = k - 1, k + 1, True
    if axis == 1:
        return _diff(c, i, lo, i, hi, half)
    return _diff(c, lo, j, hi, j, half)


@njit(**_JIT)
def mesh_arrays(x_m, y_m, dx, dy, height, up_y, points, normals):
    """points, normals ``[i * nx + j]`` (float32 stage axes) of the vertex of row i, column j.

    x_m (nx,), y_m (ny,) : the grid's cell centres (float64); dx, dy, height :
    (ny, nx) float32 fields; up_y : stage Y up (x, z, -y) instead of Z up. A normal
    without a length (or NaN) is (0, 0, 1).
    """
    ny, nx = height.shape
    x = np.empty((ny, nx))
    y = np.empty((ny, nx))
    z = np.empty((ny, nx))
    for i in range(ny):
        for j in range(nx):
            x[i, j] = x_m[j] + np.float64(dx[i, j])
            y[i, j] = y_m[i] + np.float64(dy[i, j])
            z[i, j] = np.float64(height[i, j])
    for i in range(ny):
        for j in range(nx):
            ax, ay, az = _along(x, i, j, 1, nx), _along(y, i, j, 1, nx), _along(z, i, j, 1, nx)
            bx, by, bz = -_along(x, i, j, 0, ny), -_along(y, i, j, 0, ny), -_along(z, i, j, 0, ny)
            n0 = ay * bz - az * by
            n1 = az * bx - ax * bz
            n2 = ax * by - ay * bx
            length = math.sqrt((n0 * n0 + n1 * n1) + n2 * n2)
            if length > 0.0:
                n0, n1, n2 = n0 / length, n1 / length, n2 / length
            else:
                n0, n1, n2 = 0.0, 0.0, 1.0
            v = i * nx + j
            _put(points, v, x[i, j], y[i, j], z[i, j], up_y)
            _put(normals, v, n0, n1, n2, up_y)


@njit(**_JIT, inline="always")
def _put(out, v, wx, wy, wz, up_y):
    """World (wx, wy, wz) as float32 stage axes into ``out[v]``."""
    out[v, 0] = np.float32(wx)
    if up_y:
        out[v, 1] = np.float32(wz)
        out[v, 2] = np.float32(-wy)
    else:
        out[v, 1] = np.float32(wy)
        out[v, 2] = np.float32(wz)
