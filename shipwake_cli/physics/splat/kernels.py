"""Compiled kernels of the splat (its ``pyramid`` module): deposit, collapse, evaluate.

The pyramid's levels live in one flat buffer: level ``l`` is the
``(ny_l, nx_l)`` block starting at ``node_off[l]``, its tiles of
``TILE x TILE`` nodes the ``(ty_l, tx_l)`` block of the tile buffers at
``tile_off[l]``. Every value a kernel writes is computed by one fixed
sequence of float operations from the inputs that reach it, whichever other
tiles or cells are computed alongside: a collapse restricted to the tiles
some cells need (``need``) gives those cells the same bits as the whole grid.

Deposits are summed in float64 in the order the samples come; coefficients
and the evaluated sums are float32, as the numpy version of the splat had them.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from shipwake_cli.physics.splat.layout import MARGIN_NODES as MARGIN
from shipwake_cli.physics.splat.layout import TILE

_F = np.float32
_E0, _E1, _E2 = _F(0.125), _F(0.75), _F(0.125)
_O0, _O1 = _F(0.5), _F(0.5)
_FOUR, _SIXTH_DIV = _F(4.0), _F(6.0)
_TWO, _THREE, _ZERO, _ONE = _F(2.0), _F(3.0), _F(0.0), _F(1.0)

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


_ANCHOR = 64
"""Rows between direct evaluations of the cosine profile (rotated in between)."""


@njit(**_JIT)
def _mark(tiles, toff, tx, iu, iv):
    """Mark the tiles of nodes (iu .. iu + 1, iv .. iv + 1)."""
    r0, c0 = iu // TILE, iv // TILE
    r1, c1 = (iu + 1) // TILE, (iv + 1) // TILE
    tiles[toff + r0 * tx + c0] = True
    if r1 != r0 or c1 != c0:
        tiles[toff + r0 * tx + c1] = True
        tiles[toff + r1 * tx + c0] = True
        tiles[toff + r1 * tx + c1] = True


@njit(**_JIT, inline="always")
def _locate(row, col, inv, ny, nx):
    """The level's node left of and above fractional cell (row, col) (``inv`` = 2^-level),
    the fractions beyond it, and whether its 2 x 2 nodes lie on the level."""
    u = row * inv + MARGIN
    v = col * inv + MARGIN
    u0 = math.floor(u)
    v0 = math.floor(v)
    if not (u0 >= 0 and u0 < ny - 1 and v0 >= 0 and v0 < nx - 1):
        return False, 0, 0, 0.0, 0.0
    return True, int(u0), int(v0), u - u0, v - v0


@njit(**_JIT, inline="always")
def _scatter(acc, n, nx, fu, fv, wv, w):
    """Node ``n`` and its right, lower and diagonal neighbours get the tent weights of
    (fu, fv) times (w v, w)."""
    t00 = (1 - fu) * (1 - fv)
    t01 = (1 - fu) * fv
    t10 = fu * (1 - fv)
    t11 = fu * fv
    acc[n, 0] += t00 * wv
    acc[n, 1] += t00 * w
    acc[n + 1, 0] += t01 * wv
    acc[n + 1, 1] += t01 * w
    acc[n + nx, 0] += t10 * wv
    acc[n + nx, 1] += t10 * w
    acc[n + nx + 1, 0] += t11 * wv
    acc[n + nx + 1, 1] += t11 * w


@njit(**_JIT)
def _deposit_one(acc, tiles, meta, level, row, col, wv, w):
    """Bilinear deposit of one sample's (w v, w) onto level ``level``; marks its tile."""
    ny, nx, off, toff, tx = (
        meta[level, 0],
        meta[level, 1],
        meta[level, 2],
        meta[level, 3],
        meta[level, 4],
    )
    ok, iu, iv, fu, fv = _locate(row, col, 1.0 / (1 << level), ny, nx)
    if not ok:
        return
    n = off + iu * nx + iv
    _scatter(acc, n, nx, fu, fv, wv, w)
    _mark(tiles, toff, tx, iu, iv)


@njit(**_JIT)
def deposit_points(acc, tiles, meta, cell_m, level, row, col, value, area):
    """Deposit samples (fractional grid row and column, value, area) onto their levels."""
    for i in range(row.shape[0]):
        lev = level[i]
        h = cell_m * (1 << lev)
        w = area[i] / (h * h)
        _deposit_one(acc, tiles, meta, lev, row[i], col[i], w * value[i], w)


@njit(**_JIT)
def _paper_height(za, zb, frac):
    """Eq. 7's piecewise-linear profile between crests A (f = 0) and B (f = 1)."""
    q = min(max(frac * 4.0, 0.0), 4.0)
    seg = min(int(q), 3)
    t = q - seg
    if seg == 0:
        left, right = za, 0.5 * za
    elif seg == 1:
        left, right = 0.5 * za, -0.5 * (za + zb)
    elif seg == 2:
        left, right = -0.5 * (za + zb), 0.5 * zb
    else:
        left, right = 0.5 * zb, zb
    return left + t * (right - left)


@njit(**_JIT)
def deposit_columns(acc, tiles, meta, grid, col, level, nr, first, count, paper, drift, want):
    """Kelvin samples generated and deposited column by column (no sample arrays).

    grid : (ox, oy, cx, cy, cell) of the world grid
    col : (10, M) float64 rows xa, xb, ya, yb, za, zb, areaa, areab, agea, ageb per
        column, all finite
    Sample ``i`` of a column sits at ``frac = (i + 0.5) / nr`` from crest A to B; its
    cosine profile ``cos(2 pi frac)`` is evaluated directly every :data:`_ANCHOR` rows
    and rotated in between, so its bits depend on ``i`` alone, not on ``first``.
    want : tiles (all levels, :func:`dilate_up_left` of what is read) whose deposits are
        kept; empty: all. A deposit elsewhere is never read, so skipping it changes nothing.
    """
    restrict = want.shape[0] > 0
    ox, oy, cell = grid[0], grid[1], grid[4]
    icx, icy = 1.0 / grid[2], 1.0 / grid[3]
    moving = drift[0] != 0.0 or drift[1] != 0.0
    for j in range(nr.shape[0]):
        lev = level[j]
        ny, nx, off, toff, tx = meta[lev, 0], meta[lev, 1], meta[lev, 2], meta[lev, 3], meta[lev, 4]
        inv = 1.0 / (1 << lev)
        h = cell * (1 << lev)
        inv_h2 = 1.0 / (h * h)
        xa, xb, ya, yb = col[0, j], col[1, j], col[2, j], col[3, j]
        za, zb, aa, ab = col[4, j], col[5, j], col[6, j], col[7, j]
        ga, gb = col[8, j], col[9, j]
        inv_nr = 1.0 / nr[j]
        step = 2.0 * math.pi * inv_nr
        cs, sn = math.cos(step), math.sin(step)
        c_i = s_i = 0.0
        lo_u, hi_u, lo_v, hi_v = ny, -1, nx, -1
        for i in range(first[j], first[j] + count[j]):
            frac = (i + 0.5) * inv_nr
            if paper:
                height = _paper_height(za, zb, frac)
            else:
                if i == first[j] or i % _ANCHOR == 0:
                    anchor = i - i % _ANCHOR
                    c_i = math.cos((anchor + 0.5) * step)
                    s_i = math.sin((anchor + 0.5) * step)
                    for _ in range(i - anchor):
                        c_i, s_i = c_i * cs - s_i * sn, s_i * cs + c_i * sn
                height = (za + frac * (zb - za)) * c_i
                c_i, s_i = c_i * cs - s_i * sn, s_i * cs + c_i * sn
            area = aa + frac * (ab - aa)
            if not area > 0.0:
                continue
            x = xa + frac * (xb - xa)
            y = ya + frac * (yb - ya)
            if moving:
                age = ga + frac * (gb - ga)
                x = x + drift[0] * age
                y = y + drift[1] * age
            ok, iu, iv, fu, fv = _locate((y - oy) * icy, (x - ox) * icx, inv, ny, nx)
            if not ok:
                continue
            if restrict and not want[toff + (iu // TILE) * tx + iv // TILE]:
                continue
            n = off + iu * nx + iv
            w = area * inv_h2
            _scatter(acc, n, nx, fu, fv, w * height, w)
            lo_u, hi_u = min(lo_u, iu), max(hi_u, iu)
            lo_v, hi_v = min(lo_v, iv), max(hi_v, iv)
        # the tiles of the column's box of nodes (a superset of those it touched: the
        # extra tiles are computed as zeros, which changes no value)
        for ti in range(lo_u // TILE, (hi_u + 1) // TILE + 1):
            for tj in range(lo_v // TILE, (hi_v + 1) // TILE + 1):
                tiles[toff + ti * tx + tj] = True


@njit(**_JIT)
def _tile_touches(mask, toff, ty, tx, r0, r1, c0, c1):
    """Whether tile rows {r0, r1} x columns {c0, c1} (clipped) hold an active tile."""
    r0, r1 = min(r0, ty - 1), min(r1, ty - 1)
    c0, c1 = min(c0, tx - 1), min(c1, tx - 1)
    return (
        mask[toff + r0 * tx + c0]
        or mask[toff + r0 * tx + c1]
        or mask[toff + r1 * tx + c0]
        or mask[toff + r1 * tx + c1]
    )


@njit(**_JIT)
def activity(deposited, meta, top):
    """Tiles holding anything after the collapse: deposited, or refined from an active tile."""
    act = deposited.copy()
    half = TILE // 2
    for lev in range(top - 1, -1, -1):
        toff, ty, tx = meta[lev, 3], meta[lev, 5], meta[lev, 4]
        coff, cty, ctx = meta[lev + 1, 3], meta[lev + 1, 5], meta[lev + 1, 4]
        for ti in range(ty):
            r0, r1 = ti // 2, (ti * half + half + 1) // TILE
            for tj in range(tx):
                c0, c1 = tj // 2, (tj * half + half + 1) // TILE
                if _tile_touches(act, coff, cty, ctx, r0, r1, c0, c1):
                    act[toff + ti * tx + tj] = True
    return act


@njit(**_JIT)
def need_from_cells(meta, top, rows, cols):
    """Tiles of every level that the evaluation of cells (rows, cols) reads."""
    need = np.zeros(meta[top, 3] + meta[top, 4] * meta[top, 5], np.bool_)
    tx0, ty0 = meta[0, 4], meta[0, 5]
    for k in range(rows.shape[0]):
        for ti in range((rows[k] + 1) // TILE, min((rows[k] + 3) // TILE, ty0 - 1) + 1):
            for tj in range((cols[k] + 1) // TILE, min((cols[k] + 3) // TILE, tx0 - 1) + 1):
                need[meta[0, 3] + ti * tx0 + tj] = True
    half = TILE // 2
    for lev in range(top):
        toff, ty, tx = meta[lev, 3], meta[lev, 5], meta[lev, 4]
        coff, cty, ctx = meta[lev + 1, 3], meta[lev + 1, 5], meta[lev + 1, 4]
        for ti in range(ty):
            for tj in range(tx):
                if need[toff + ti * tx + tj]:
                    for r in (ti // 2, min((ti * half + half + 1) // TILE, cty - 1)):
                        for c in (tj // 2, min((tj * half + half + 1) // TILE, ctx - 1)):
                            need[coff + r * ctx + c] = True
    return need


@njit(**_JIT)
def _refine_tile(coarse, cny, cnx, fine, fny, fnx, ti, tj, tmp):
    """Fine tile (ti, tj) from the coarse level: rows first, then columns (float32)."""
    half = TILE // 2
    c_lo = tj * half
    n_cols = half + 2
    for ch in range(2):
        for a in range(TILE):
            fr = ti * TILE + a
            if fr >= fny:
                break
            k = fr // 2
            for b in range(n_cols):
                cc = c_lo + b
                if cc >= cnx:
                    tmp[a, b] = _ZERO
                    continue
                v1 = coarse[ch, k + 1, cc] if k + 1 < cny else _ZERO
                v2 = coarse[ch, k + 2, cc] if k + 2 < cny else _ZERO
                if fr % 2 == 0:
                    v0 = coarse[ch, k, cc] if k < cny else _ZERO
                    tmp[a, b] = _E0 * v0 + _E1 * v1 + _E2 * v2
                else:
                    tmp[a, b] = _O0 * v1 + _O1 * v2
        for a in range(TILE):
            fr = ti * TILE + a
            if fr >= fny:
                break
            for b in range(TILE):
                fc = tj * TILE + b
                if fc >= fnx:
                    break
                k = fc // 2 - c_lo
                if fc % 2 == 0:
                    fine[ch, fr, fc] = _E0 * tmp[a, k] + _E1 * tmp[a, k + 1] + _E2 * tmp[a, k + 2]
                else:
                    fine[ch, fr, fc] = _O0 * tmp[a, k + 1] + _O1 * tmp[a, k + 2]


@njit(**_JIT)
def _add_deposits(acc, meta, lev, level_arr, ti, tj):
    ny, nx, off = meta[lev, 0], meta[lev, 1], meta[lev, 2]
    for a in range(ti * TILE, min(ti * TILE + TILE, ny)):
        for b in range(tj * TILE, min(tj * TILE + TILE, nx)):
            n = off + a * nx + b
            for ch in range(2):
                level_arr[ch, a, b] += _F(acc[n, ch])


@njit(**_JIT)
def collapse(acc, deposited, act, need, meta, top, stop=0):
    """Level-``stop`` coefficients (2, ny, nx) float32 of the tiles ``need`` marks (all if
    empty); with ``top < stop`` the level's zeros."""
    if top < stop:
        return np.zeros((2, meta[stop, 0], meta[stop, 1]), np.float32)
    everything = need.shape[0] == 0
    tmp = np.empty((TILE, TILE // 2 + 2), np.float32)
    cur = np.zeros((2, meta[top, 0], meta[top, 1]), np.float32)
    for ti in range(meta[top, 5]):
        for tj in range(meta[top, 4]):
            t = meta[top, 3] + ti * meta[top, 4] + tj
            if deposited[t] and (everything or need[t]):
                _add_deposits(acc, meta, top, cur, ti, tj)
    for lev in range(top - 1, stop - 1, -1):
        fine = np.zeros((2, meta[lev, 0], meta[lev, 1]), np.float32)
        toff, ty, tx = meta[lev, 3], meta[lev, 5], meta[lev, 4]
        for ti in range(ty):
            for tj in range(tx):
                t = toff + ti * tx + tj
                if not act[t] or not (everything or need[t]):
                    continue
                _refine_tile(
                    cur, meta[lev + 1, 0], meta[lev + 1, 1], fine, meta[lev, 0], meta[lev, 1],
                    ti, tj, tmp,
                )  # fmt: skip
                if deposited[t]:
                    _add_deposits(acc, meta, lev, fine, ti, tj)
        cur = fine
    return cur


@njit(**_JIT)
def _cell_sums(coeff, r, c):
    """The level-0 B-spline's (sum w v, sum w) at cell (r, c): mask [1, 4, 1] / 6 both ways."""
    vs = _ZERO
    ws = _ZERO
    for ch in range(2):
        a = (
            coeff[ch, r + 1, c + 1] + _FOUR * coeff[ch, r + 2, c + 1] + coeff[ch, r + 3, c + 1]
        ) / _SIXTH_DIV
        b = (
            coeff[ch, r + 1, c + 2] + _FOUR * coeff[ch, r + 2, c + 2] + coeff[ch, r + 3, c + 2]
        ) / _SIXTH_DIV
        d = (
            coeff[ch, r + 1, c + 3] + _FOUR * coeff[ch, r + 2, c + 3] + coeff[ch, r + 3, c + 3]
        ) / _SIXTH_DIV
        s = (a + _FOUR * b + d) / _SIXTH_DIV
        if ch == 0:
            vs = s
        else:
            ws = s
    return vs, ws


@njit(**_JIT)
def _normalised(vs, ws, coverage):
    """The weighted mean faded by smoothstep(W / coverage), float32 (see splat.normalise)."""
    mean = vs / ws if ws > 1e-12 else _ZERO
    c = min(max(ws / coverage, _ZERO), _ONE)
    return mean * c * c * (_THREE - _TWO * c)


@njit(**_JIT)
def _cell_active(act0, tx0, ty0, r, c):
    """Whether cell (r, c)'s tile holds cells reading an active node tile (as the grid's)."""
    ti, tj = r // TILE, c // TILE
    for a in range(ti, min(ti + 1, ty0 - 1) + 1):
        for b in range(tj, min(tj + 1, tx0 - 1) + 1):
            if act0[a * tx0 + b]:
                return True
    return False


@njit(**_JIT)
def _cell_tiles(act0, tx0, ty0, ny, nx):
    """Cell tiles whose cells read an active node tile (cell r reads nodes r + 1 .. r + 3)."""
    out = np.zeros((-(-ny // TILE), -(-nx // TILE)), np.bool_)
    for ti in range(out.shape[0]):
        for tj in range(out.shape[1]):
            for a in range(ti, min(ti + 1, ty0 - 1) + 1):
                for b in range(tj, min(tj + 1, tx0 - 1) + 1):
                    if act0[a * tx0 + b]:
                        out[ti, tj] = True
    return out


@njit(**_JIT)
def add_normalised_cells(coeff, act0, tx0, ty0, coverage, rows, cols, out):
    """``out[k] += normalise(sums)`` at cells (rows[k], cols[k]): the grid's bits there."""
    for k in range(rows.shape[0]):
        if _cell_active(act0, tx0, ty0, rows[k], cols[k]):
            vs, ws = _cell_sums(coeff, rows[k], cols[k])
            out[k] += _normalised(vs, ws, coverage)


@njit(**_JIT)
def _refine_weights(n):
    """Per fine index f: the coarse base ``f // 2`` and weights of coarse f // 2 + (0, 1, 2).

    Odd indices weigh (0, 1/2, 1/2): ``0 * c0 + x`` is ``x`` exactly (the refinement of
    :func:`_refine_tile`, without its branch).
    """
    w = np.empty((n, 3), np.float32)
    for f in range(n):
        if f % 2 == 0:
            w[f, 0], w[f, 1], w[f, 2] = _E0, _E1, _E2
        else:
            w[f, 0], w[f, 1], w[f, 2] = _ZERO, _O0, _O1
    return w


@njit(**_JIT)
def _level0_block(c1, acc, deposited, meta, r0, c0, nrow, ncol, wr, wc, tmp, block):
    """Level-0 nodes [r0, r0 + nrow) x [c0, c0 + ncol) refined from the (zero-padded)
    level-1 coefficients plus their deposits: the values of :func:`_refine_tile` and
    :func:`_add_deposits`, node by node."""
    k_lo = c0 // 2
    n_cc = (c0 + ncol - 1) // 2 + 3 - k_lo
    nx0, off0, toff0, tx0 = meta[0, 1], meta[0, 2], meta[0, 3], meta[0, 4]
    for ch in range(2):
        for a in range(nrow):
            fr = r0 + a
            k = fr // 2
            w0, w1, w2 = wr[fr, 0], wr[fr, 1], wr[fr, 2]
            for b in range(n_cc):
                cc = k_lo + b
                tmp[a, b] = w0 * c1[ch, k, cc] + w1 * c1[ch, k + 1, cc] + w2 * c1[ch, k + 2, cc]
        for a in range(nrow):
            for b in range(ncol):
                fc = c0 + b
                k = fc // 2 - k_lo
                block[ch, a, b] = (
                    wc[fc, 0] * tmp[a, k] + wc[fc, 1] * tmp[a, k + 1] + wc[fc, 2] * tmp[a, k + 2]
                )
    for ti in range(r0 // TILE, (r0 + nrow - 1) // TILE + 1):
        for tj in range(c0 // TILE, (c0 + ncol - 1) // TILE + 1):
            if not deposited[toff0 + ti * tx0 + tj]:
                continue
            for fr in range(max(r0, ti * TILE), min(r0 + nrow, ti * TILE + TILE)):
                for fc in range(max(c0, tj * TILE), min(c0 + ncol, tj * TILE + TILE)):
                    n = off0 + fr * nx0 + fc
                    block[0, fr - r0, fc - c0] += _F(acc[n, 0])
                    block[1, fr - r0, fc - c0] += _F(acc[n, 1])


@njit(**_JIT)
def _tile_from_level1(c1p, acc, deposited, meta, ti, tj, n_r, n_c, w, tmp, nodes, rows, block):
    """Cell tile (ti, tj)'s (sum w v, sum w) into ``block`` from the padded level-1
    coefficients ``c1p``; ``w`` the refinement weights of rows and columns."""
    r0, c0 = ti * TILE + 1, tj * TILE + 1
    _level0_block(c1p, acc, deposited, meta, r0, c0, n_r + 2, n_c + 2, w[0], w[1], tmp, nodes)
    for ch in range(2):
        for a in range(n_r):
            for k in range(n_c + 2):
                rows[a, k] = (
                    nodes[ch, a, k] + _FOUR * nodes[ch, a + 1, k] + nodes[ch, a + 2, k]
                ) / _SIXTH_DIV
        for a in range(n_r):
            for b in range(n_c):
                block[ch, a, b] = (
                    rows[a, b] + _FOUR * rows[a, b + 1] + rows[a, b + 2]
                ) / _SIXTH_DIV


@njit(**_JIT)
def _padded(c1):
    """Level-1 coefficients with three zero rows and columns beyond the end."""
    out = np.zeros((2, c1.shape[1] + 3, c1.shape[2] + 3), np.float32)
    out[:, : c1.shape[1], : c1.shape[2]] = c1
    return out


@njit(**_JIT)
def _workspace():
    return (
        np.empty((TILE + 2, TILE // 2 + 4), np.float32),
        np.empty((2, TILE + 2, TILE + 2), np.float32),
        np.empty((TILE, TILE + 2), np.float32),
        np.empty((2, TILE, TILE), np.float32),
    )


@njit(**_JIT)
def from_level1(c1, acc, deposited, act0, meta, coverage, field, sums):
    """The whole grid from the level-1 coefficients, level 0 made tile by tile and
    evaluated at once (never stored whole): ``field += normalise(sums)`` on the (ny, nx)
    ``field``, or with a (2, ny, nx) ``sums`` the sums written there instead. The bits
    of :func:`collapse` to level 0 followed by :func:`_cell_sums` at every cell."""
    ny, nx = field.shape
    write_sums = sums.shape[0] == 2
    tiles = _cell_tiles(act0, meta[0, 4], meta[0, 5], ny, nx)
    tmp, nodes, rows, block = _workspace()
    c1p = _padded(c1)
    w = (_refine_weights(meta[0, 0]), _refine_weights(meta[0, 1]))
    for ti in range(tiles.shape[0]):
        for tj in range(tiles.shape[1]):
            if not tiles[ti, tj]:
                continue
            n_r, n_c = min(TILE, ny - ti * TILE), min(TILE, nx - tj * TILE)
            _tile_from_level1(
                c1p, acc, deposited, meta, ti, tj, n_r, n_c, w, tmp, nodes, rows, block
            )
            for a in range(n_r):
                for b in range(n_c):
                    r, c = ti * TILE + a, tj * TILE + b
                    if write_sums:
                        sums[0, r, c] = block[0, a, b]
                        sums[1, r, c] = block[1, a, b]
                    else:
                        field[r, c] += _normalised(block[0, a, b], block[1, a, b], coverage)


@njit(**_JIT)
def clear(acc, deposited, meta, top):
    """Zero the deposits of every deposited tile up to level ``top`` and unmark the tiles."""
    for lev in range(top + 1):
        ny, nx, off, toff, tx, ty = (
            meta[lev, 0],
            meta[lev, 1],
            meta[lev, 2],
            meta[lev, 3],
            meta[lev, 4],
            meta[lev, 5],
        )
        for ti in range(ty):
            for tj in range(tx):
                t = toff + ti * tx + tj
                if not deposited[t]:
                    continue
                deposited[t] = False
                for a in range(ti * TILE, min(ti * TILE + TILE, ny)):
                    for b in range(tj * TILE, min(tj * TILE + TILE, nx)):
                        acc[off + a * nx + b, 0] = 0.0
                        acc[off + a * nx + b, 1] = 0.0


@njit(**_JIT)
def dilate_up_left(need, meta, top):
    """``need`` grown by one tile up and left on every level: the tiles whose deposits
    (which reach one node down and right) can land in a needed tile."""
    out = need.copy()
    for lev in range(top + 1):
        toff, tx, ty = meta[lev, 3], meta[lev, 4], meta[lev, 5]
        for ti in range(ty):
            for tj in range(tx):
                t = toff + ti * tx + tj
                if need[t]:
                    if ti > 0:
                        out[t - tx] = True
                    if tj > 0:
                        out[t - 1] = True
                    if ti > 0 and tj > 0:
                        out[t - tx - 1] = True
    return out


@njit(**_JIT)
def add_normalised_at_points(coeff, row, col, coverage, out):
    """``out[k] += normalise(sums)`` at fractional cells (row[k], col[k]): the level-0
    cubic B-spline evaluated exactly there (16 nodes), the sums in float64, then
    rounded to float32 and normalised as on the grid. At a cell centre the node
    weights are [1, 4, 1] / 6, the grid's evaluation."""
    ny0, nx0 = coeff.shape[1], coeff.shape[2]
    for k in range(row.shape[0]):
        u = row[k] + MARGIN
        v = col[k] + MARGIN
        iu = int(np.floor(u))
        iv = int(np.floor(v))
        if iu < 1 or iv < 1 or iu + 2 >= ny0 or iv + 2 >= nx0:
            continue
        tu, tv = u - iu, v - iv
        wu = (
            (1 - tu) ** 3 / 6.0,
            (3 * tu**3 - 6 * tu**2 + 4) / 6.0,
            (-3 * tu**3 + 3 * tu**2 + 3 * tu + 1) / 6.0,
            tu**3 / 6.0,
        )
        wv = (
            (1 - tv) ** 3 / 6.0,
            (3 * tv**3 - 6 * tv**2 + 4) / 6.0,
            (-3 * tv**3 + 3 * tv**2 + 3 * tv + 1) / 6.0,
            tv**3 / 6.0,
        )
        vs = 0.0
        ws = 0.0
        for a in range(4):
            for b in range(4):
                w = wu[a] * wv[b]
                vs += w * coeff[0, iu - 1 + a, iv - 1 + b]
                ws += w * coeff[1, iu - 1 + a, iv - 1 + b]
        out[k] += _normalised(_F(vs), _F(ws), coverage)
