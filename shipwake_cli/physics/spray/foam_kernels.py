"""Compiled accumulation of :func:`~shipwake_cli.physics.spray.foam.splat_area_m2`.

The numpy definition gathers every (row offset, column offset, landing) term into
one list and sums it with ``np.bincount``, which adds the terms into their cells
in that order; :func:`add_terms` adds the same float64 terms, ``((area w_row)
w_col) / norm``, in the same order, so the same bits, without the hundred
whole-list passes of the (2 m + 2)^2 offsets.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def add_terms(r0, c0, offsets, w_rows, w_cols, area, norm, ny, nx, out):
    """``out[r * nx + c] +=`` each landing's tent weights at rows ``r0 + offsets`` and
    columns ``c0 + offsets`` inside the (ny, nx) grid, row offset outermost, landing
    innermost (float64; w_rows, w_cols : (offsets, landings))."""
    for a in range(offsets.shape[0]):
        for b in range(offsets.shape[0]):
            for k in range(r0.shape[0]):
                r, c = r0[k] + offsets[a], c0[k] + offsets[b]
                w_row, w_col = w_rows[a, k], w_cols[b, k]
                if r < 0 or r >= ny or c < 0 or c >= nx or not (w_row * w_col > 0.0):
                    continue
                out[r * nx + c] += area[k] * w_row * w_col / norm[k]
