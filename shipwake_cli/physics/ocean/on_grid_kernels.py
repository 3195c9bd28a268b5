"""Compiled fields of a world grid whose cells are the tile's nodes, for
:mod:`shipwake_cli.physics.ocean.on_grid`.

Each grid cell reads its tile node and computes J- and foam there with the float32
operations of the numpy definitions (:func:`~shipwake_cli.physics.ocean.tile._j_minus`,
:func:`~shipwake_cli.physics.ocean.tile.foam_from_j_minus`, ``np.clip`` included) in
the same order, so the same bits, in one pass instead of a dozen passes over the tile.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _clip01(f):
    """``np.clip(f, 0, 1)`` of a float32: NaN stays NaN, -0 becomes +0."""
    if np.isnan(f):
        return f
    if f > np.float32(1.0):
        return np.float32(1.0)
    if f > np.float32(0.0):
        return f
    return np.float32(0.0)


@njit(cache=True, nogil=True, error_model="numpy")
def surface_on_nodes(height, dx, dy, jxx, jyy, jxy, excess, rows, cols, ramp, r0, r1, out):
    """Grid rows r0..r1 of height, dx, dy and foam at the tile nodes (rows[i], cols[j]).

    height ... jxy : (N, N) float32 tile fields (jxx and jyy less one when ``excess``);
    ramp : float32 (foam threshold, fade); out : (4, ny, nx) float32, written.
    """
    one, half = np.float32(1.0), np.float32(0.5)
    threshold, fade = ramp[0], ramp[1]
    for i in range(r0, r1):
        r = rows[i]
        for j in range(cols.shape[0]):
            c = cols[j]
            a, b, e = jxx[r, c], jyy[r, c], jxy[r, c]
            if excess:
                a, b = one + a, one + b
            mean = half * (a + b)
            half_diff = half * (a - b)
            j_minus = mean - np.sqrt(half_diff * half_diff + e * e)
            out[0, i, j] = height[r, c]
            out[1, i, j] = dx[r, c]
            out[2, i, j] = dy[r, c]
            out[3, i, j] = _clip01((threshold - j_minus) / fade)
