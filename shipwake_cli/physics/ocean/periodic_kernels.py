"""Compiled separable four-tap sampling for :mod:`shipwake_cli.physics.ocean.periodic`.

The same float32 operations in the same order as the numpy version
(``((v0 w0 + v1 w1) + v2 w2) + v3 w3`` along x, then along y), so the same bits.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def taps_2d(field, cols, wx, rows, wy, out):
    """``out[i, j]`` = four taps along y (rows[i], wy[i]) of four taps along x
    (cols[j], wx[j]) of the (N, N) float32 ``field``; only the tile rows used are
    sampled along x."""
    n = field.shape[0]
    nx = cols.shape[0]
    used = np.zeros(n, np.bool_)
    for i in range(rows.shape[0]):
        for t in range(4):
            used[rows[i, t]] = True
    along = np.empty((n, nx), np.float32)
    for r in range(n):
        if not used[r]:
            continue
        for j in range(nx):
            a = field[r, cols[j, 0]] * wx[j, 0]
            a += field[r, cols[j, 1]] * wx[j, 1]
            a += field[r, cols[j, 2]] * wx[j, 2]
            a += field[r, cols[j, 3]] * wx[j, 3]
            along[r, j] = a
    for i in range(rows.shape[0]):
        r0, r1, r2, r3 = rows[i, 0], rows[i, 1], rows[i, 2], rows[i, 3]
        w0, w1, w2, w3 = wy[i, 0], wy[i, 1], wy[i, 2], wy[i, 3]
        for j in range(nx):
            o = along[r0, j] * w0
            o += along[r1, j] * w1
            o += along[r2, j] * w2
            o += along[r3, j] * w3
            out[i, j] = o
