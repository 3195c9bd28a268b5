"""Periodic Catmull-Rom sampling of tile fields on a separable world grid (for the ocean).

Kept apart from :mod:`shipwake_cli.physics.ocean` so the sampling kernel and
its blocked evaluation can be read (and timed) on their own.
"""

from __future__ import annotations

import numpy as np


def _cubic_taps(u: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Periodic Catmull-Rom taps at continuous indices u: indices (m, 4) and weights (m, 4).

    Interpolating: at integer u the weights are exactly (0, 1, 0, 0).
    """
    u = np.mod(np.asarray(u, dtype=np.float64), n)
    nearest = np.round(u)
    u = np.where(np.abs(u - nearest) < 1e-9, nearest, u)
    base = np.floor(u)
    t = u - base
    t2, t3 = t * t, t * t * t
    weights = 0.5 * np.stack(
        [-t3 + 2 * t2 - t, 3 * t3 - 5 * t2 + 2, -3 * t3 + 4 * t2 + t, t3 - t2], axis=-1
    )
    index = (base.astype(np.int64)[:, None] + np.arange(-1, 3)[None, :]) % n
    return index, weights.astype(np.float32)


def sample_periodic(
    stack: np.ndarray, cell_m: float, x_m: np.ndarray, y_m: np.ndarray
) -> np.ndarray:
    """Sample periodic tile fields on the separable world grid ``x_m`` x ``y_m``.

    stack : (F, N, N) float32 tile fields indexed [iy, ix] (tile at world origin)
    cell_m : tile cell, m; x_m : (nx,) and y_m : (ny,) world coordinates, m
    Returns (F, ny, nx) float32 by separable periodic Catmull-Rom interpolation:
    along x, then along y, each value the float32 sum
    ``((v0 w0 + v1 w1) + v2 w2) + v3 w3`` of its four taps.
    """
    n = stack.shape[-1]
    cols, wx = _cubic_taps(np.asarray(x_m) / cell_m, n)
    rows, wy = _cubic_taps(np.asarray(y_m) / cell_m, n)
    if _on_nodes(wx) and _on_nodes(wy):
        # every point on a tile node: the taps are (0, 1, 0, 0), whose float32 sum is
        # the node's value exactly; the fields are gathered instead
        return stack[:, rows[:, 1]][:, :, cols[:, 1]].astype(np.float32, copy=False)
    out = np.empty((stack.shape[0], len(rows), len(cols)), np.float32)
    from shipwake_cli.physics.ocean.periodic_kernels import taps_2d  # numba starts on first use

    for f in range(stack.shape[0]):
        taps_2d(np.ascontiguousarray(stack[f]), cols, wx, rows, wy, out[f])
    return out


def _on_nodes(weights: np.ndarray) -> bool:
    """Whether every point's taps are (0, 1, 0, 0): the points sit on tile nodes."""
    return bool(np.all(weights[:, 1] == 1.0) and not np.any(weights[:, [0, 2, 3]]))


_TAP_BLOCK = 32
"""Rows per block in :func:`_taps_along` (about 32 rows of a few thousand float32 fit in L2)."""


def _taps_along(field: np.ndarray, index: np.ndarray, weights: np.ndarray, axis: int) -> np.ndarray:
    """Four-tap weighted sum of a (rows, cols) float32 field along ``axis``, block by block."""
    shape = list(field.shape)
    shape[axis] = len(index)
    out = np.empty(shape, np.float32)
    tmp = np.empty((_TAP_BLOCK, shape[1]), np.float32)
    for r0 in range(0, shape[0], _TAP_BLOCK):
        r1 = min(shape[0], r0 + _TAP_BLOCK)
        o, b = out[r0:r1], tmp[: r1 - r0]
        if axis == 1:
            src, taps, w = field[r0:r1], index, weights
        else:
            src, taps, w = field, index[r0:r1], weights[r0:r1, :, None]
        np.take(src, taps[:, 0], axis=axis, out=o)
        o *= w[:, 0]
        for tap in range(1, 4):
            np.take(src, taps[:, tap], axis=axis, out=b)
            b *= w[:, tap]
            o += b
    return out


def sample_periodic_at(field: np.ndarray, cell_m: float, x_m: np.ndarray, y_m: np.ndarray):
    """``sample_periodic(field[None], cell_m, x, y)[0]`` at the points (x_m[k], y_m[k]) alone.

    field : (N, N) float32 tile field; x_m, y_m : (n,) world coordinates of grid
    points, m. Returns (n,) float32 with the bits :func:`sample_periodic` gives
    those grid points: the same taps, weights and float32 sums in the same order.
    """
    n = field.shape[-1]
    cols, wx = _cubic_taps(np.asarray(x_m) / cell_m, n)
    rows, wy = _cubic_taps(np.asarray(y_m) / cell_m, n)
    out = None
    for t in range(4):
        src = rows[:, t]
        along_x = field[src, cols[:, 0]] * wx[:, 0]
        for tap in range(1, 4):
            along_x += field[src, cols[:, tap]] * wx[:, tap]
        term = along_x * wy[:, t]
        out = term if out is None else out + term
    return out if out is not None else np.zeros(0, np.float32)
