"""Boxes that hold the emission model's crest points of each line, compiled (numba).

A crest point of wave direction theta on the line of path ``s`` is (eq. 3 by
Kelvin's construction, :func:`~shipwake_cli.physics.kelvin.geometry.emitted_points_m`)

    p(d) + offset e(sigma(d)) + (s / 4) cos^2(theta) e(sigma(d) + theta),
    d = (s / 2) cos(theta),

where ``p`` and ``sigma`` are the track table behind the ship read at path
offset ``d`` (linear between its entries, its end values beyond them). Over a
range of theta, ``d`` spans a range of the table; ``p`` and ``sigma`` lie
within the table's least and greatest values over the entries around it (a
sparse table answers each range in constant time), and each term's box follows
from the range of its angle and of its length. The boxes are bounds, not the
points' own bits: each is widened by a margin for float64 rounding, so the
culling that reads them (:mod:`~shipwake_cli.physics.kelvin.cull`) is
conservative.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


@njit(**_JIT)
def range_tables(rows):
    """The sparse tables of rows (m, K): ``low[l, r, i]`` and ``high[l, r, i]`` are the least
    and greatest of ``rows[r, i : i + 2^l]`` (where that block fits): (levels, m, K) each."""
    m, n = rows.shape
    levels = 1
    while (1 << levels) <= n:
        levels += 1
    low = np.empty((levels, m, n))  # a level's entries past its last block are never read
    high = np.empty((levels, m, n))
    low[0] = rows
    high[0] = rows
    for level in range(1, levels):
        half, width = 1 << (level - 1), n - (1 << level) + 1
        for r in range(m):
            _pairwise(
                low[level - 1, r], high[level - 1, r], half, width, low[level, r], high[level, r]
            )
    return low, high


@njit(**_JIT)
def _pairwise(lo, hi, half, width, lo_out, hi_out):
    """``lo_out[i] = min(lo[i], lo[i + half])`` and ``hi_out[i]`` the max, i < width."""
    for i in range(width):
        a, b = lo[i], lo[i + half]
        lo_out[i] = a if a < b else b
        a, b = hi[i], hi[i + half]
        hi_out[i] = a if a > b else b


@njit(**_JIT, inline="always")
def _cos_range(a, b):
    """The least and greatest cosine over ``[a, b]``, widened by a rounding margin."""
    if not (b - a < 2.0 * math.pi):  # also NaN
        return -1.0, 1.0
    two_pi = 2.0 * math.pi
    ca, cb = math.cos(a), math.cos(b)
    low, high = min(ca, cb) - 1e-12, max(ca, cb) + 1e-12
    if math.floor(b / two_pi) * two_pi >= a - 1e-9:  # a multiple of 2 pi inside
        high = 1.0
    if math.floor((b - math.pi) / two_pi) * two_pi + math.pi >= a - 1e-9:  # pi + 2 pi k
        low = -1.0
    return low, high


@njit(**_JIT, inline="always")
def _times(length_lo, length_hi, c_lo, c_hi):
    """The range of ``length * c`` over ``length`` in [length_lo, length_hi] (>= 0) and
    ``c`` in [c_lo, c_hi]."""
    return min(length_lo * c_lo, length_hi * c_lo), max(length_lo * c_hi, length_hi * c_hi)


@njit(**_JIT, inline="always")
def _entry_range(table_offset, d_lo, d_hi):
    """The table entries around the offsets d_lo..d_hi: the last at or before d_lo and the
    first at or after d_hi (clamped to the table: its end values hold beyond it)."""
    n = table_offset.shape[0]
    i0 = np.searchsorted(table_offset, d_lo * (1.0 - 1e-12) - 1e-9, side="right") - 1
    i1 = np.searchsorted(table_offset, d_hi * (1.0 + 1e-12) + 1e-9, side="left")
    return min(max(i0, 0), n - 1), min(max(i1, 0), n - 1)


@njit(**_JIT)
def line_boxes(path, theta_r, offset_m, table_offset, low, high, groups, bin_width, lows, highs):
    """``lows[l, g]``, ``highs[l, g]`` = the (x, y) box of line l's crest points for theta in
    group g (``groups[g]`` to ``groups[g + 1]``, grown by ``bin_width`` each side) with
    ``|theta| <= theta_r[l]``; +inf and -inf where that is empty, NaN for a negative or
    non-finite path. low, high : :func:`range_tables` of the table's x, y and heading."""
    levels = low.shape[0]
    for line in range(path.shape[0]):
        s = path[line]
        if not (s >= 0.0) or not math.isfinite(s):
            lows[line], highs[line] = math.nan, math.nan
            continue
        for g in range(groups.shape[0] - 1):
            ta = max(groups[g] - bin_width, -theta_r[line])
            tb = min(groups[g + 1] + bin_width, theta_r[line])
            if ta > tb:
                for k in range(2):
                    lows[line, g, k], highs[line, g, k] = math.inf, -math.inf
                continue
            ca, cb = math.cos(ta), math.cos(tb)
            c_lo = min(ca, cb)
            c_hi = 1.0 if ta <= 0.0 <= tb else max(ca, cb)
            i0, i1 = _entry_range(table_offset, 0.5 * s * c_lo, 0.5 * s * c_hi)
            span = i1 - i0 + 1
            level = 0
            while level + 1 < levels and (1 << (level + 1)) <= span:
                level += 1
            j = i1 - (1 << level) + 1
            rho_lo, rho_hi = 0.25 * s * c_lo * c_lo, 0.25 * s * c_hi * c_hi
            sigma_lo = min(low[level, 2, i0], low[level, 2, j])
            sigma_hi = max(high[level, 2, i0], high[level, 2, j])
            for k in range(2):  # x: cosines; y: sines, cos(a - pi / 2)
                shift = 0.5 * math.pi * k
                p_lo = min(low[level, k, i0], low[level, k, j])
                p_hi = max(high[level, k, i0], high[level, k, j])
                h_lo, h_hi = _cos_range(sigma_lo - shift, sigma_hi - shift)
                o_lo, o_hi = (
                    min(offset_m * h_lo, offset_m * h_hi),
                    max(offset_m * h_lo, offset_m * h_hi),
                )
                e_lo, e_hi = _cos_range(sigma_lo + ta - shift, sigma_hi + tb - shift)
                r_lo, r_hi = _times(rho_lo, rho_hi, e_lo, e_hi)
                slack = 1e-9 * (max(abs(p_lo), abs(p_hi)) + abs(offset_m) + rho_hi) + 1e-6
                lows[line, g, k] = p_lo + o_lo + r_lo - slack
                highs[line, g, k] = p_hi + o_hi + r_hi + slack
