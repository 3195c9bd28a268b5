"""Scattered samples onto the world grid: a smooth, normalised multi-level splat.

Each sample ``i`` (value ``v_i``, area ``A_i`` it stands for, spacing ``d_i``
to its neighbours) goes to the level ``l`` of a dyadic pyramid over the grid
whose node spacing ``h_l = cell * 2^l`` is the first at least ``d_i`` (so the
kernel is never narrower than the samples are apart, nor than a cell). There
it is spread bilinearly onto the four nearest nodes, and the nodes carry a
uniform cubic B-spline of spacing ``h_l``. The kernel of one sample is
therefore the tent-smoothed cubic B-spline

    w_i(x) = (A_i / h^2) sum_k tent(x_i / h - k) B3(x / h - k),

separable, C2, reaching 3 h, centred exactly on the sample and integrating to
``A_i``. B3's shifts sum to 1, so where samples tile the plane the accumulated
weight ``W = sum_i w_i`` is close to 1. The pyramid is collapsed exactly from
coarse to fine with the cubic B-spline's two-scale relation (mask
[1, 4, 6, 4, 1] / 8) and evaluated on the grid cells (mask [1, 4, 1] / 6),
so the cost is a few operations per sample and per cell, whatever the kernel
widths.

The field is the weighted mean ``sum_i w_i v_i / W`` (a Shepard interpolation:
it does not depend on where inside a cell a sample falls), faded to zero by
``smoothstep(W / coverage)`` where the samples stop: beyond the edge of the
sampled region the grid stays empty instead of being filled in. A wave of
wavelength ``lambda`` keeps the fraction ``sinc^6(pi h / lambda)`` of its
amplitude (tent and B-spline): 0.96 for ``h = lambda / 16``.
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.grid import Grid

MARGIN_NODES = 2
"""Pyramid nodes beyond the grid on each side (the B-spline reaches 2 nodes)."""

_REFINE_EVEN = (0.125, 0.75, 0.125)
_REFINE_ODD = (0.5, 0.5)
"""Cubic B-spline two-scale relation (mask [1, 4, 6, 4, 1] / 8), split by parity."""

MAX_LEVELS = 12

TILE = 32
"""Nodes per side of the pyramid's tiles: only tiles near samples are computed."""

_CHUNK = 1 << 17
"""Samples deposited per vectorised chunk (keeps temporaries in cache)."""


def _level_nodes(n_cells: int, level: int) -> int:
    """Nodes along one axis of a level: the grid's cells plus the margin."""
    return -(-(n_cells - 1) // (1 << level)) + 1 + 2 * MARGIN_NODES


def _refine_axis(coarse: np.ndarray, n_fine: int, axis: int) -> np.ndarray:
    """Coefficients of the same cubic B-spline function on the next finer level.

    Coarse node j sits on fine node 2 j - MARGIN_NODES; with MARGIN_NODES = 2 the
    even fine node 2k takes coarse nodes k, k+1, k+2 and the odd node 2k+1 takes
    k+1, k+2.
    """
    c = np.moveaxis(coarse, axis, 0)
    n_even, n_odd = (n_fine + 1) // 2, n_fine // 2
    pad = max(0, n_even + 3 - c.shape[0])
    if pad:
        c = np.concatenate([c, np.zeros((pad, *c.shape[1:]), dtype=c.dtype)])
    fine = np.empty((n_fine, *c.shape[1:]), dtype=c.dtype)
    e0, e1, e2 = _REFINE_EVEN
    fine[0::2] = e0 * c[0:n_even] + e1 * c[1 : n_even + 1] + e2 * c[2 : n_even + 2]
    o0, o1 = _REFINE_ODD
    fine[1::2] = o0 * c[1 : n_odd + 1] + o1 * c[2 : n_odd + 2]
    return np.moveaxis(fine, 0, axis)


def _tiles(n: int) -> int:
    return -(-n // TILE)


def _windows(c: np.ndarray, rows: np.ndarray, cols: np.ndarray, size: int) -> np.ndarray:
    """(B, 2, size, size) windows of (2, Ny, Nx) ``c`` at node (rows, cols); zeros outside."""
    pad_r = max(0, int(rows.max()) + size - c.shape[1]) if len(rows) else 0
    pad_c = max(0, int(cols.max()) + size - c.shape[2]) if len(cols) else 0
    if pad_r or pad_c:
        c = np.pad(c, ((0, 0), (0, pad_r), (0, pad_c)))
    view = np.lib.stride_tricks.sliding_window_view(c, (size, size), axis=(1, 2))
    return np.moveaxis(view[:, rows, cols], 0, 1)


def _covering(mask: np.ndarray, first: np.ndarray, last: np.ndarray, axis: int) -> np.ndarray:
    """Whether tiles ``first`` or ``last`` (clipped) along ``axis`` of ``mask`` are active."""
    n = mask.shape[axis]
    a = np.take(mask, np.minimum(first, n - 1), axis=axis)
    b = np.take(mask, np.minimum(last, n - 1), axis=axis)
    return a | b


def _refine(
    coarse: np.ndarray, mask: np.ndarray, shape: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    """Refine (2, Ny, Nx) coefficients onto the next level's (2, ny, nx), tile by tile.

    Only tiles whose coarse window touches an active coarse tile are computed;
    the rest of the plane is zero, as it is in the coarse level.
    """
    nty, ntx = _tiles(shape[0]), _tiles(shape[1])
    half = TILE // 2
    i, j = np.arange(nty), np.arange(ntx)
    rows = _covering(mask, i // 2, (i * half + half + 1) // TILE, axis=0)
    act = _covering(rows, j // 2, (j * half + half + 1) // TILE, axis=1)
    ti, tj = np.nonzero(act)
    fine = np.zeros((2, nty * TILE, ntx * TILE), dtype=np.float32)
    if len(ti):
        win = _windows(coarse, ti * half, tj * half, half + 2)
        tile = _refine_axis(_refine_axis(win, TILE, -2), TILE, -1)
        fine.reshape(2, nty, TILE, ntx, TILE)[:, ti, :, tj, :] = tile
    fine[:, shape[0] :, :] = 0.0
    fine[:, :, shape[1] :] = 0.0
    return fine, act


def _evaluate(coeff: np.ndarray, mask: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """The level-0 B-spline at the grid's cell centres (mask [1, 4, 1] / 6): (2, ny, nx)."""
    nty, ntx = _tiles(shape[0]), _tiles(shape[1])
    i, j = np.arange(nty), np.arange(ntx)
    rows = _covering(mask, i, i + 1, axis=0)
    act = _covering(rows, j, j + 1, axis=1)
    ti, tj = np.nonzero(act)
    out = np.zeros((2, nty * TILE, ntx * TILE), dtype=np.float32)
    if len(ti):
        m = MARGIN_NODES - 1
        w = _windows(coeff, ti * TILE + m, tj * TILE + m, TILE + 2)
        r = (w[..., :-2, :] + 4.0 * w[..., 1:-1, :] + w[..., 2:, :]) / 6.0
        r = (r[..., :-2] + 4.0 * r[..., 1:-1] + r[..., 2:]) / 6.0
        out.reshape(2, nty, TILE, ntx, TILE)[:, ti, :, tj, :] = r
    return out[:, : shape[0], : shape[1]]


def _deposit(
    acc: np.ndarray,
    mask: np.ndarray,
    shape_l: tuple[int, int],
    level: int,
    row: np.ndarray,
    col: np.ndarray,
    weights: tuple[np.ndarray, np.ndarray],
) -> None:
    """Bilinear deposit of samples onto a level's nodes, into acc (2, Ny * Nx);
    marks the tiles it touches in ``mask``."""
    ny_l, nx_l = shape_l
    corner = np.array([0, 1, nx_l, nx_l + 1])
    touched = np.zeros_like(mask)
    for lo in range(0, len(row), _CHUNK):
        sl = slice(lo, lo + _CHUNK)
        u = row[sl] / (1 << level) + MARGIN_NODES
        v = col[sl] / (1 << level) + MARGIN_NODES
        u0, v0 = np.floor(u), np.floor(v)
        ok = (u0 >= 0) & (u0 < ny_l - 1) & (v0 >= 0) & (v0 < nx_l - 1)
        fu, fv = (u - u0)[ok], (v - v0)[ok]
        ui, vi = u0[ok].astype(np.int64), v0[ok].astype(np.int64)
        touched[ui // TILE, vi // TILE] = True
        node = ui * nx_l + vi
        if len(node) == 0:
            continue
        # when the chunk touches a small part of the level, bincount over that
        # span only: the same per-node sums (a bin never sums to -0, so the
        # untouched nodes' += 0 changed nothing)
        base = int(node.min())
        span = int(node.max()) + nx_l + 2 - base
        if 2 * span > acc.shape[1]:
            base, span = 0, acc.shape[1]
        flat = ((node - base)[:, None] + corner).ravel()
        tent = np.stack([(1 - fu) * (1 - fv), (1 - fu) * fv, fu * (1 - fv), fu * fv], axis=1)
        for k, w in enumerate(weights):
            part = np.bincount(flat, (tent * w[sl][ok, None]).ravel(), minlength=span)
            acc[k, base : base + span] += part
    # a corner one node on may lie in the next tile down or right
    touched[1:, :] |= touched[:-1, :].copy()
    touched[:, 1:] |= touched[:, :-1].copy()
    mask |= touched


class SplatAccumulator:
    """Accumulates samples on a grid's pyramid; ``sums()`` collapses it (see module doc).

    Samples may come in any number of ``add`` calls; the result does not depend
    on how they are split (up to float rounding).
    """

    def __init__(self, grid: Grid) -> None:
        self.grid = grid
        self._levels: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def _level_shape(self, level: int) -> tuple[int, int]:
        return _level_nodes(self.grid.ny, level), _level_nodes(self.grid.nx, level)

    def add(
        self,
        x_m: np.ndarray,
        y_m: np.ndarray,
        values: np.ndarray,
        spacing_m: np.ndarray | float,
        area_m2: np.ndarray | float | None = None,
    ) -> None:
        """Add samples.

        x_m, y_m : (N,) world positions of the samples, metres
        values : (N,) sample values (any unit)
        spacing_m : (N,) or scalar distance to the neighbouring samples, metres
        area_m2 : (N,) or scalar area each sample stands for, m^2 (default spacing^2)
        """
        cell = self.grid.cell_size_m
        x, y, v = (np.asarray(a, dtype=np.float64).ravel() for a in (x_m, y_m, values))
        d = np.broadcast_to(np.asarray(spacing_m, dtype=np.float64), x.shape)
        area = d * d if area_m2 is None else np.broadcast_to(np.asarray(area_m2, float), x.shape)
        keep = np.isfinite(x) & np.isfinite(y) & np.isfinite(v) & (area > 0)
        x, y, v, d, area = x[keep], y[keep], v[keep], d[keep], area[keep]
        level = np.ceil(np.log2(np.maximum(d / cell, 1.0)) - 1e-9)
        level = np.clip(level, 0, MAX_LEVELS - 1).astype(np.int64)
        row, col = self.grid.fractional_index(x, y)
        for lev in np.unique(level):
            lev = int(lev)
            shape_l = self._level_shape(lev)
            if lev not in self._levels:
                self._levels[lev] = (
                    np.zeros((2, shape_l[0] * shape_l[1])),
                    np.zeros((_tiles(shape_l[0]), _tiles(shape_l[1])), dtype=bool),
                )
            sel = level == lev
            w = area[sel] / (cell * (1 << lev)) ** 2
            acc, mask = self._levels[lev]
            _deposit(acc, mask, shape_l, lev, row[sel], col[sel], (w * v[sel], w))

    def sums(self) -> tuple[np.ndarray, np.ndarray]:
        """``sum w v`` and ``sum w`` on the grid: two (ny, nx) float32 arrays."""
        shape = self.grid.shape
        if not self._levels:
            return np.zeros(shape, dtype=np.float32), np.zeros(shape, dtype=np.float32)
        cur: np.ndarray | None = None
        act = np.zeros((0, 0), dtype=bool)
        for lev in range(max(self._levels), -1, -1):
            shape_l = self._level_shape(lev)
            if cur is not None:
                cur, act = _refine(cur, act, shape_l)
            if lev in self._levels:
                acc, mask = self._levels[lev]
                dep = acc.reshape(2, *shape_l).astype(np.float32)
                if cur is None:
                    cur = np.zeros((2, mask.shape[0] * TILE, mask.shape[1] * TILE), np.float32)
                    act = np.zeros_like(mask)
                cur[:, : shape_l[0], : shape_l[1]] += dep
                act = act | mask
        assert cur is not None
        out = _evaluate(cur, act, shape)
        return out[0], out[1]

    def field(self, coverage: float = 0.5) -> np.ndarray:
        """The normalised field (see :func:`normalise`): (ny, nx) float32."""
        return normalise(*self.sums(), coverage)


def splat_sums(
    grid: Grid,
    x_m: np.ndarray,
    y_m: np.ndarray,
    values: np.ndarray,
    spacing_m: np.ndarray | float,
    area_m2: np.ndarray | float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Accumulated ``sum w v`` and ``sum w`` of samples on the grid: (ny, nx) float32.

    See :meth:`SplatAccumulator.add` for the arguments.
    """
    acc = SplatAccumulator(grid)
    acc.add(x_m, y_m, values, spacing_m, area_m2)
    return acc.sums()


def normalise(value_sum: np.ndarray, weight_sum: np.ndarray, coverage: float = 0.5) -> np.ndarray:
    """The weighted mean, faded out where the weight falls below ``coverage``: float32."""
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.where(weight_sum > 1e-12, value_sum / weight_sum, 0.0)
    c = np.clip(weight_sum / coverage, 0.0, 1.0)
    return (mean * c * c * (3.0 - 2.0 * c)).astype(np.float32)


def splat_field(
    grid: Grid,
    x_m: np.ndarray,
    y_m: np.ndarray,
    values: np.ndarray,
    spacing_m: np.ndarray | float,
    area_m2: np.ndarray | float | None = None,
    coverage: float = 0.5,
) -> np.ndarray:
    """Samples splatted and normalised onto the grid: (ny, nx) float32 (see module doc)."""
    value_sum, weight_sum = splat_sums(grid, x_m, y_m, values, spacing_m, area_m2)
    return normalise(value_sum, weight_sum, coverage)
