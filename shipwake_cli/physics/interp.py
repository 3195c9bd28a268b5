"""``np.interp`` of several tables at once: one search per point, numpy's bits.

:func:`interp_rows` gives ``[np.interp(x, xp, row) for row in fp]`` bit for
bit: the same search result (the interval ``xp[j] <= x < xp[j + 1]`` is unique
for ascending ``xp``), and numpy's own arithmetic in its order (C's
``arr_interp``: ``slope * (x - xp[j]) + fp[j]``, the other end where that is
NaN, the table's end values outside it, NaN for NaN). A track's table behind a
ship (:class:`~shipwake_cli.physics.kelvin.geometry.TrackTable`) is read at the
same offsets for x, y and heading; numpy searches it three times.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


def interp_rows(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """``np.interp(x, xp, fp[m])`` for each row m: (m, *x.shape) float64.

    x : any shape; xp : (K,) ascending, K >= 1; fp : (m, K) float64.
    """
    x = np.asarray(x, dtype=np.float64)
    xp = np.ascontiguousarray(xp, dtype=np.float64)
    fp = np.ascontiguousarray(fp, dtype=np.float64)
    if xp.ndim != 1 or fp.ndim != 2 or fp.shape[1] != xp.shape[0] or xp.shape[0] == 0:
        raise ValueError("interp_rows: xp must be (K,) with K >= 1 and fp (m, K)")
    flat = np.ascontiguousarray(x).reshape(-1)
    out = np.empty((fp.shape[0], flat.shape[0]))
    _interp_into(flat, xp, fp, out)
    return out.reshape((fp.shape[0], *x.shape))


@njit(**_JIT)
def _interp_into(x, xp, fp, out):
    """out[m, i] = np.interp(x[i], xp, fp[m]) (numpy 1.26's ``arr_interp``, float64)."""
    n, size, rows = x.shape[0], xp.shape[0], fp.shape[0]
    if size == 1:  # numpy: left, right and the one value are all fp[0]
        for i in range(n):
            for m in range(rows):
                out[m, i] = fp[m, 0]
        return
    j = 0
    for i in range(n):
        v = x[i]
        if v != v:
            for m in range(rows):
                out[m, i] = v
            continue
        j = _interval(v, xp, j)
        for m in range(rows):
            out[m, i] = _between(v, xp, fp[m], j, size)


@njit(**_JIT, inline="always")
def _interval(v, xp, guess):
    """-1 below xp[0], len(xp) above xp[-1], else the last j with xp[j] <= v: galloping
    from the previous point's interval (neighbouring points lie in near intervals), then
    bisection of the bracket. The interval is unique, however it is found."""
    size = xp.shape[0]
    if v > xp[size - 1]:
        return size
    if v < xp[0]:
        return -1
    j = min(max(guess, 0), size - 2)
    if xp[j] <= v:  # the answer is at j or above: gallop up
        lo, step = j, 1
        while lo + step < size and xp[lo + step] <= v:
            lo += step
            step *= 2
        hi = min(lo + step, size)  # xp[lo] <= v < xp[hi] (or hi = size)
    else:  # below j: gallop down
        hi, step = j, 1
        while hi - step > 0 and xp[hi - step] > v:
            hi -= step
            step *= 2
        lo = max(hi - step, 0)  # xp[lo] <= v < xp[hi]
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if xp[mid] <= v:
            lo = mid
        else:
            hi = mid
    return lo


@njit(**_JIT, inline="always")
def _between(v, xp, f, j, size):
    """numpy's value at v of the table f on interval j (:func:`_interval`); the slope is
    numpy's quotient (which it computes ahead for large inputs, the same bits)."""
    if j == -1:
        return f[0]
    if j >= size - 1:
        return f[size - 1]
    if xp[j] == v:
        return f[j]
    slope = (f[j + 1] - f[j]) / (xp[j + 1] - xp[j])
    r = slope * (v - xp[j]) + f[j]
    if r != r:
        r = slope * (v - xp[j + 1]) + f[j + 1]
        if r != r and f[j] == f[j + 1]:
            r = f[j]
    return r
