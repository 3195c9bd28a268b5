"""Compiled surface fields: a world grid's whose cells are the tile's nodes (for
:mod:`shipwake_cli.physics.ocean.on_grid`), the tile's foam, and unit normals from
tangents (:mod:`shipwake_cli.physics.ocean.surface`).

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


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _foam(a, b, e, excess, threshold, fade):
    """Foam from the Jacobian's entries (a, b its diagonal, less one when ``excess``)."""
    one, half = np.float32(1.0), np.float32(0.5)
    if excess:
        a, b = one + a, one + b
    mean = half * (a + b)
    half_diff = half * (a - b)
    j_minus = mean - np.sqrt(half_diff * half_diff + e * e)
    return _clip01((threshold - j_minus) / fade)


@njit(cache=True, nogil=True, error_model="numpy")
def surface_on_nodes(height, dx, dy, jxx, jyy, jxy, excess, rows, cols, ramp, r0, r1, out):
    """Grid rows r0..r1 of height, dx, dy and foam at the tile nodes (rows[i], cols[j]).

    height ... jxy : (N, N) float32 tile fields (jxx and jyy less one when ``excess``);
    ramp : float32 (foam threshold, fade); out : (4, ny, nx) float32, written.
    """
    threshold, fade = ramp[0], ramp[1]
    for i in range(r0, r1):
        r = rows[i]
        for j in range(cols.shape[0]):
            c = cols[j]
            out[0, i, j] = height[r, c]
            out[1, i, j] = dx[r, c]
            out[2, i, j] = dy[r, c]
            out[3, i, j] = _foam(jxx[r, c], jyy[r, c], jxy[r, c], excess, threshold, fade)


@njit(cache=True, nogil=True, error_model="numpy")
def tile_foam(jxx, jyy, jxy, ramp, r0, r1, out):
    """Rows r0..r1 of the tile's foam (:func:`~shipwake_cli.physics.ocean.tile.foam_from_j_minus`
    of J-) from its Jacobian's entries: out (N, N) float32, written."""
    threshold, fade = ramp[0], ramp[1]
    for i in range(r0, r1):
        for j in range(jxx.shape[1]):
            out[i, j] = _foam(jxx[i, j], jyy[i, j], jxy[i, j], False, threshold, fade)


@njit(cache=True, nogil=True, error_model="numpy")
def unit_normals(ax, ay, az, bx, by, bz, r0, r1, out):
    """Rows r0..r1 of :func:`~shipwake_cli.physics.ocean.surface.normals_from_tangents` of
    (N, M) float32 tangents (the same float32 operations in the same order; a normal
    without a length, or NaN, keeps x and y and takes z = 1): out (N, M, 3), written."""
    for i in range(r0, r1):
        for j in range(ax.shape[1]):
            nx = ay[i, j] * bz[i, j] - az[i, j] * by[i, j]
            ny = az[i, j] * bx[i, j] - ax[i, j] * bz[i, j]
            nz = ax[i, j] * by[i, j] - ay[i, j] * bx[i, j]
            length = np.sqrt((nx * nx + ny * ny) + nz * nz)
            if length > np.float32(0.0):
                out[i, j, 0], out[i, j, 1], out[i, j, 2] = nx / length, ny / length, nz / length
            else:
                out[i, j, 0], out[i, j, 1], out[i, j, 2] = nx, ny, np.float32(1.0)
