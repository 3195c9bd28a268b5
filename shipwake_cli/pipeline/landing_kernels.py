"""Compiled passes of :class:`~shipwake_cli.pipeline.surface.LandingSurface`: each
droplet's bilinear taps, the distinct cells they touch, and the blend of the heights
there. Each repeats its numpy definition's operations in its order, so the same bits:

* the taps are :meth:`~shipwake_cli.grid.Grid.bilinear_taps`: the fractional index,
  numpy's ``clip`` (``max`` then ``min`` by comparison, NaN passed through), the
  floor, the last-but-one cell as the highest first tap;
* the cells are :func:`~shipwake_cli.pipeline.surface.distinct_cells` of the four
  taps of every point in its order (rows r0, r0, r1, r1 with columns c0, c1, c0, c1),
  marked in their window;
* the blend is :func:`~shipwake_cli.grid.bilinear` of the float32 heights in
  float64, ``v00 (1 - fc) + v01 fc`` and so on.

The caller takes numpy's definitions where a point is not finite (their cast of a
NaN to an integer is the processor's, not defined in the compiled code).
"""

from __future__ import annotations

import numpy as np
from numba import njit

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


@njit(**_JIT, inline="always")
def _clip(v, lo, hi):
    """numpy's ``clip`` of a float64: ``min(max(v, lo), hi)``, each by comparison."""
    v = v if (np.isnan(v) or v > lo) else lo
    return v if (np.isnan(v) or v < hi) else hi


@njit(**_JIT)
def taps_into(x, y, x0, y0, step_x, step_y, ny, nx, r0, c0, fr, fc):
    """Each point's first tap (r0, c0) and fractions (fr, fc); returns (finite, lowest
    and highest row and column of the four taps)."""
    top_row, top_col = max(ny - 2, 0), max(nx - 2, 0)
    r_lo, r_hi, c_lo, c_hi = ny, -1, nx, -1
    finite = True
    for i in range(x.shape[0]):
        col = (x[i] - x0) / step_x
        row = (y[i] - y0) / step_y
        if not (np.isfinite(col) and np.isfinite(row)):
            finite = False
            continue
        row = _clip(row, 0.0, ny - 1.0)
        col = _clip(col, 0.0, nx - 1.0)
        r = min(np.int64(np.floor(row)), top_row)
        c = min(np.int64(np.floor(col)), top_col)
        r0[i], c0[i] = r, c
        fr[i], fc[i] = row - r, col - c
        r_lo, r_hi = min(r_lo, r), max(r_hi, min(r + 1, ny - 1))
        c_lo, c_hi = min(c_lo, c), max(c_hi, min(c + 1, nx - 1))
    return finite, r_lo, r_hi, c_lo, c_hi


@njit(**_JIT)
def mark_taps(r0, c0, ny, nx, r_lo, c_lo, width, marked):
    """Mark the four taps of every point in the window from (r_lo, c_lo), ``width`` wide."""
    for i in range(r0.shape[0]):
        r1, c1 = min(r0[i] + 1, ny - 1), min(c0[i] + 1, nx - 1)
        for r in (r0[i], r1):
            for c in (c0[i], c1):
                marked[(r - r_lo) * width + (c - c_lo)] = True


@njit(**_JIT)
def blend_into(values, index, r0, c0, fr, fc, ny, nx, r_lo, c_lo, width, out):
    """out[i] = the bilinear blend at point i of ``values`` (float32, one per distinct
    cell), the cell of window position p being ``index[p]``."""
    for i in range(out.shape[0]):
        r1, c1 = min(r0[i] + 1, ny - 1), min(c0[i] + 1, nx - 1)
        a, b = (r0[i] - r_lo) * width, (r1 - r_lo) * width
        v00 = np.float64(values[index[a + c0[i] - c_lo]])
        v01 = np.float64(values[index[a + c1 - c_lo]])
        v10 = np.float64(values[index[b + c0[i] - c_lo]])
        v11 = np.float64(values[index[b + c1 - c_lo]])
        top = v00 * (1.0 - fc[i]) + v01 * fc[i]
        bottom = v10 * (1.0 - fc[i]) + v11 * fc[i]
        out[i] = top * (1.0 - fr[i]) + bottom * fr[i]
