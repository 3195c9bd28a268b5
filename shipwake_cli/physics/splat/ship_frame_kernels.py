"""Compiled evaluation of ship-frame splat lattices (:mod:`shipwake_cli.physics.splat.ship_frame`).

A lattice holds the level-0 cubic B-spline coefficients of some splat layers
(each a ``(sum w v, sum w)`` pair, :class:`~shipwake_cli.physics.splat.SplatAccumulator`)
on a grid in a ship's frame, interleaved per node: ``coeff[u, v, 2 l + {0, 1}]``.
A world cell is moved into that frame, the splines of every layer are
evaluated there (16 nodes, float32 sums in a fixed order) and each layer is
normalised as the grid's splat is (:func:`~shipwake_cli.physics.splat.kernels._normalised`);
the layers' values add. Every cell's value is one fixed sequence of float
operations on its row, column and the pose, whichever other cells are
evaluated with it (the whole grid, some rows, or scattered cells).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from shipwake_cli.physics.splat.kernels import _normalised
from shipwake_cli.physics.splat.layout import MARGIN_NODES as MARGIN

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}
_F = np.float32
_SIXTH = _F(1.0 / 6.0)

ACTIVE_TILE = 16
"""Lattice nodes per side of the activity tiles (a cell reading only zero weights is skipped)."""


@njit(**_JIT)
def activity(coeff, layers):
    """Tiles of ``ACTIVE_TILE`` nodes whose 4 x 4 stencils (from a node of the tile, one
    node up and left to two down and right) read a non-zero weight of some layer."""
    ny, nx = coeff.shape[0], coeff.shape[1]
    ty, tx = -(-ny // ACTIVE_TILE), -(-nx // ACTIVE_TILE)
    nonzero = np.zeros((ty, tx), np.bool_)
    for u in range(ny):
        for v in range(nx):
            for lay in range(layers):
                if coeff[u, v, 2 * lay + 1] != 0.0:
                    nonzero[u // ACTIVE_TILE, v // ACTIVE_TILE] = True
                    break
    act = np.zeros((ty, tx), np.bool_)
    for a in range(ty):
        for b in range(tx):
            if nonzero[a, b]:  # nodes of tile (a, b) are read from cells of its neighbours
                for da in range(-1, 2):
                    for db in range(-1, 2):
                        if 0 <= a + da < ty and 0 <= b + db < tx:
                            act[a + da, b + db] = True
    return act


@njit(**_JIT, inline="always")
def _weights(t):
    """Cubic B-spline weights of the four nodes around fraction ``t`` (float32)."""
    s = _F(1.0) - t
    t2 = t * t
    t3 = t2 * t
    return (
        s * s * s * _SIXTH,
        (_F(3.0) * t3 - _F(6.0) * t2 + _F(4.0)) * _SIXTH,
        (_F(-3.0) * t3 + _F(3.0) * t2 + _F(3.0) * t + _F(1.0)) * _SIXTH,
        t3 * _SIXTH,
    )


@njit(**_JIT)
def node_map(lat, pose, grid):
    """The affine map from a world cell (r, c) to fractional coefficient indices (u, v)
    of the lattice: ``u = (m[0] + m[1] r) + m[2] c``, ``v = (m[3] + m[4] r) + m[5] c``.

    lat, grid : (origin x, origin y, cell x, cell y) of the lattice and the world grid;
    pose : (origin x, origin y, cos, sin) of the ship.
    """
    cos, sin = pose[2], pose[3]
    wx0, wy0 = grid[0] - pose[0], grid[1] - pose[1]
    m = np.empty(6)
    # ship frame: qx = cos wx + sin wy, qy = cos wy - sin wx
    m[0] = (cos * wy0 - sin * wx0 - lat[1]) / lat[3] + MARGIN
    m[1] = cos * grid[3] / lat[3]
    m[2] = -sin * grid[2] / lat[3]
    m[3] = (cos * wx0 + sin * wy0 - lat[0]) / lat[2] + MARGIN
    m[4] = sin * grid[3] / lat[2]
    m[5] = cos * grid[2] / lat[2]
    return m


@njit(**_JIT)
def _stencil(coeff, layers, iu, iv, tu, tv, coverage, clip):
    """The layers' normalised sum from the 4 x 4 nodes around node (iu, iv) at fractions
    (tu, tv) beyond it."""
    wu = _weights(tu)
    wv = _weights(tv)
    total = _F(0.0)
    for lay in range(layers):
        vs = _F(0.0)
        ws = _F(0.0)
        for a in range(4):
            rv = _F(0.0)
            rw = _F(0.0)
            for b in range(4):
                rv += wv[b] * coeff[iu - 1 + a, iv - 1 + b, 2 * lay]
                rw += wv[b] * coeff[iu - 1 + a, iv - 1 + b, 2 * lay + 1]
            vs += wu[a] * rv
            ws += wu[a] * rw
        value = _normalised(vs, ws, coverage)
        if clip:
            value = min(max(value, _F(0.0)), _F(1.0))
        total += value
    return total


@njit(**_JIT, inline="always")
def _node(act, u_end, v_end, u, v):
    """Whether fractional coefficient indices (u, v) lie on the lattice (``u < u_end``:
    the lattice's rows less two) with a stencil that reads something (``int`` is then
    ``floor``: u, v >= 1)."""
    if not (u >= 1.0 and v >= 1.0 and u < u_end and v < v_end):
        return False
    return act[int(u) // ACTIVE_TILE, int(v) // ACTIVE_TILE]


@njit(**_JIT, inline="always")
def _value(coeff, layers, u, v, coverage, clip):
    iu, iv = int(u), int(v)
    return _stencil(coeff, layers, iu, iv, _F(u - iu), _F(v - iv), coverage, clip)


@njit(**_JIT)
def add_rows(coeff, act, layers, m, coverage, clip, r0, r1, out):
    """``out[r, c] +=`` the lattice's value at the centre of cell (r, c), rows r0 .. r1 - 1
    (m : :func:`node_map`); only cells with a non-zero value are written. Each row's
    cells on the lattice are found first, then evaluated."""
    nx = out.shape[1]
    u_end, v_end = coeff.shape[0] - 2.0, coeff.shape[1] - 2.0  # read once (not per cell)
    found = np.empty(nx, np.int64)
    at_u, at_v = np.empty(nx), np.empty(nx)
    for r in range(r0, r1):
        u_r = m[0] + m[1] * r
        v_r = m[3] + m[4] * r
        n = 0
        for c in range(nx):
            u = u_r + m[2] * c
            v = v_r + m[5] * c
            if _node(act, u_end, v_end, u, v):
                found[n], at_u[n], at_v[n] = c, u, v
                n += 1
        for k in range(n):
            value = _value(coeff, layers, at_u[k], at_v[k], coverage, clip)
            if value != 0.0:
                out[r, found[k]] += value


@njit(**_JIT)
def add_cells(coeff, act, layers, m, coverage, clip, rows, cols, out):
    """``out[k] +=`` the lattice's value at the centre of cell (rows[k], cols[k]): the bits
    :func:`add_rows` adds there."""
    u_end, v_end = coeff.shape[0] - 2.0, coeff.shape[1] - 2.0
    for k in range(rows.shape[0]):
        u = (m[0] + m[1] * rows[k]) + m[2] * cols[k]
        v = (m[3] + m[4] * rows[k]) + m[5] * cols[k]
        if _node(act, u_end, v_end, u, v):
            value = _value(coeff, layers, u, v, coverage, clip)
            if value != 0.0:
                out[k] += value
