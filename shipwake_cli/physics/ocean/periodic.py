"""Periodic Catmull-Rom sampling of tile fields on a separable world grid (for the ocean).

Kept apart from :mod:`shipwake_cli.physics.ocean` so the sampling kernel and
its blocked evaluation can be read (and timed) on their own.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipwake_cli.physics.threads import in_parallel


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

    def one(f: int) -> None:  # each field on its own (a field's bits do not depend on it)
        taps_2d(np.ascontiguousarray(stack[f]), cols, wx, rows, wy, out[f])

    in_parallel(one, range(stack.shape[0]))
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


def tap_rows(cell_m: float, n: int, y_m: np.ndarray) -> np.ndarray:
    """The rows of an (N, N) tile :func:`sample_periodic_at` reads at world ``y_m``: (m, 4)."""
    return _cubic_taps(np.asarray(y_m) / cell_m, n)[0]


@dataclass(frozen=True, eq=False)
class TileNodes:
    """A world grid of the tile's own cell: every cell centre is a node of the tile's
    lattice shifted by ``shift_m`` (m, each in [0, cell)); ``rows[i]`` and ``cols[j]``
    are the tile row and column of grid row i and column j ((ny,), (nx,) int64)."""

    shift_m: tuple[float, float]
    rows: np.ndarray
    cols: np.ndarray


def tile_nodes(
    cell_m: float, n: int, x_m: np.ndarray, y_m: np.ndarray, tol: float = 1e-6
) -> TileNodes | None:
    """Where the separable world grid ``x_m`` x ``y_m`` meets an (N, N) tile of ``cell_m``;
    None unless its steps are the tile's cell (to 1e-9) and its points a lattice of it
    (to ``tol`` cells)."""
    axes = []
    for v in (np.asarray(x_m, np.float64), np.asarray(y_m, np.float64)):
        if len(v) > 1 and not np.allclose(np.abs(np.diff(v)), cell_m, rtol=1e-9, atol=0.0):
            return None
        shift = float(v[0] - cell_m * np.floor(v[0] / cell_m))
        u = (v - shift) / cell_m
        k = np.round(u)
        if np.abs(u - k).max() > tol:
            return None
        if shift > cell_m * (1.0 - tol) or shift < cell_m * tol:  # on the nodes themselves
            shift = 0.0
        axes.append((shift, k.astype(np.int64) % n))
    return TileNodes((axes[0][0], axes[1][0]), axes[1][1], axes[0][1])


def _runs(index: np.ndarray) -> list[tuple[int, int, slice]]:
    """``index`` as runs of consecutive indices: (first position, last + 1, slice of the
    source) each, ascending or descending."""
    out, start = [], 0
    while start < len(index):
        step = int(index[start + 1] - index[start]) if start + 1 < len(index) else 1
        step = step if step in (1, -1) else 1
        end = start + 1
        while end < len(index) and index[end] - index[end - 1] == step:
            end += 1
        a = int(index[start])
        b = int(index[end - 1]) + step
        out.append((start, end, slice(a, b if b >= 0 else None, step)))
        start = end
    return out


def take_nodes(stack: np.ndarray, nodes: TileNodes) -> np.ndarray:
    """``stack[:, rows][:, :, cols]`` of (F, N, N) tile fields: (F, ny, nx), block copies."""
    out = np.empty((stack.shape[0], len(nodes.rows), len(nodes.cols)), stack.dtype)
    col_runs = _runs(nodes.cols)
    for i0, i1, rs in _runs(nodes.rows):
        for j0, j1, cs in col_runs:
            out[:, i0:i1, j0:j1] = stack[:, rs, cs]
    return out
