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

import threading

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.splat.layout import MARGIN_NODES, MAX_LEVELS, TILE


def _kernels():
    """The compiled kernels, imported on first use (numba's start costs about 0.5 s)."""
    from shipwake_cli.physics.splat import kernels

    return kernels


def _level_nodes(n_cells: int, level: int) -> int:
    """Nodes along one axis of a level: the grid's cells plus the margin."""
    return -(-(n_cells - 1) // (1 << level)) + 1 + 2 * MARGIN_NODES


def _tiles(n: int) -> int:
    return -(-n // TILE)


def pyramid_meta(shape: tuple[int, int]) -> np.ndarray:
    """(MAX_LEVELS + 1, 6) int64: per level ny, nx, node offset, tile offset, tiles x, tiles y.

    The last row holds the totals' offsets (one level past the top).
    """
    meta = np.zeros((MAX_LEVELS + 1, 6), np.int64)
    node = tile = 0
    for lev in range(MAX_LEVELS + 1):
        ny, nx = _level_nodes(shape[0], lev), _level_nodes(shape[1], lev)
        meta[lev] = (ny, nx, node, tile, _tiles(nx), _tiles(ny))
        node += ny * nx
        tile += _tiles(ny) * _tiles(nx)
    return meta


def sample_levels(spacing_m: np.ndarray, cell_m: float) -> np.ndarray:
    """The pyramid level of samples ``spacing_m`` apart: the first with ``cell 2^l >= spacing``."""
    level = np.ceil(np.log2(np.maximum(np.asarray(spacing_m) / cell_m, 1.0)) - 1e-9)
    return np.clip(level, 0, MAX_LEVELS - 1).astype(np.int64)


_FREE: dict[tuple[int, int], list[tuple[np.ndarray, np.ndarray]]] = {}
_FREE_LOCK = threading.Lock()
_FREE_KEPT = 4
"""Deposit buffers kept per grid shape for the next accumulator (zeroed where used)."""


def _buffers(shape: tuple[int, int], meta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    with _FREE_LOCK:
        free = _FREE.get(shape)
        if free:
            return free.pop()
    acc = np.zeros((int(meta[MAX_LEVELS, 2]), 2))
    return acc, np.zeros(int(meta[MAX_LEVELS, 3]), dtype=np.bool_)


def _give_back(shape: tuple[int, int], meta: np.ndarray, acc, deposited, top: int) -> None:
    """Zero what was deposited and keep the buffers for the next accumulator."""
    _kernels().clear(acc, deposited, meta, top)
    with _FREE_LOCK:
        free = _FREE.setdefault(shape, [])
        if len(free) < _FREE_KEPT:
            free.append((acc, deposited))


class SplatAccumulator:
    """Accumulates samples on a grid's pyramid; ``sums()`` collapses it (see module doc).

    Samples may come in any number of ``add`` calls; the sums are taken in the
    order the samples come (float64), so the same samples in the same order
    give the same bits, whatever part of the grid is evaluated. An accumulator
    is collapsed once (``sums``, ``field``, ``add_field_to`` or ``add_field_at``):
    its buffers then go to the next one.
    """

    def __init__(self, grid: Grid, cells: tuple[np.ndarray, np.ndarray] | None = None) -> None:
        """cells : (rows, cols) when only those cells will be evaluated
        (:meth:`add_field_at`): column deposits no one of them reads are skipped."""
        self.grid = grid
        self.meta = pyramid_meta(grid.shape)
        self.acc, self.deposited = _buffers(grid.shape, self.meta)
        self.top = -1
        self.want = np.zeros(0, np.bool_)
        if cells is not None and len(cells[0]):
            rows, cols = (np.ascontiguousarray(a, np.int64) for a in cells)
            k, top = _kernels(), MAX_LEVELS - 1
            self.want = k.dilate_up_left(
                k.need_from_cells(self.meta, top, rows, cols), self.meta, top
            )

    def _release(self) -> None:
        _give_back(self.grid.shape, self.meta, self.acc, self.deposited, self.top)
        self.acc = self.deposited = None  # type: ignore[assignment]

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
        if len(x) == 0:
            return
        level = sample_levels(d, cell)
        row, col = self.grid.fractional_index(x, y)
        self.top = max(self.top, int(level.max()))
        _kernels().deposit_points(
            self.acc, self.deposited, self.meta, float(cell), level,
            np.ascontiguousarray(row, np.float64), np.ascontiguousarray(col, np.float64),
            np.ascontiguousarray(v), np.ascontiguousarray(area, np.float64),
        )  # fmt: skip

    def add_columns(self, columns: np.ndarray, level: np.ndarray, rows: tuple, options) -> None:
        """Add samples generated along columns (the Kelvin wake's; see
        :func:`shipwake_cli.physics.splat.kernels.deposit_columns`).

        columns : (10, M) float64 per-column endpoints; level : (M,) int64
        rows : (nr, first, count), three (M,) int64; options : (paper, drift (2,))
        """
        if len(level) == 0:
            return
        g = self.grid
        grid = np.array([g.origin_m[0], g.origin_m[1], g.cell_m[0], g.cell_m[1], g.cell_size_m])
        self.top = max(self.top, int(level.max()))
        paper, drift = options
        _kernels().deposit_columns(
            self.acc, self.deposited, self.meta, grid, np.ascontiguousarray(columns),
            level, *rows, bool(paper), np.asarray(drift, np.float64), self.want,
        )  # fmt: skip

    def _collapse(self, need: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """Level-0 coefficients and the level-0 tile activity."""
        act = _kernels().activity(self.deposited, self.meta, self.top)
        need = np.zeros(0, np.bool_) if need is None else need
        coeff = _kernels().collapse(self.acc, self.deposited, act, need, self.meta, self.top)
        tiles0 = int(self.meta[0, 4] * self.meta[0, 5])
        return coeff, act[:tiles0]

    def _level1(self) -> tuple[np.ndarray, np.ndarray]:
        """Level-1 coefficients and the whole activity."""
        k = _kernels()
        act = k.activity(self.deposited, self.meta, self.top)
        return k.collapse(self.acc, self.deposited, act, np.zeros(0, np.bool_), self.meta,
                          self.top, 1), act  # fmt: skip

    def sums(self) -> tuple[np.ndarray, np.ndarray]:
        """``sum w v`` and ``sum w`` on the grid: two (ny, nx) float32 arrays."""
        ny, nx = self.grid.shape
        if self.top < 0:
            self._release()
            return np.zeros((ny, nx), np.float32), np.zeros((ny, nx), np.float32)
        c1, act = self._level1()
        out = np.zeros((2, ny, nx), np.float32)
        _kernels().from_level1(c1, self.acc, self.deposited, act, self.meta, np.float32(0.5),
                               out[0], out)  # fmt: skip
        self._release()
        return out[0], out[1]

    def add_field_to(self, out: np.ndarray, coverage: float = 0.5) -> None:
        """``out += normalise(*self.sums(), coverage)`` on the (ny, nx) float32 ``out``."""
        if self.top < 0:
            self._release()
            return
        c1, act = self._level1()
        none = np.zeros((0, 0, 0), np.float32)
        _kernels().from_level1(
            c1, self.acc, self.deposited, act, self.meta, np.float32(coverage), out, none
        )
        self._release()

    def add_field_at(
        self, rows: np.ndarray, cols: np.ndarray, out: np.ndarray, coverage: float = 0.5
    ) -> None:
        """``out[k] += normalise(...)[rows[k], cols[k]]``: the bits :meth:`add_field_to` gives
        there, collapsing only the tiles those cells read."""
        if self.top < 0 or len(rows) == 0:
            self._release()
            return
        rows, cols = (np.ascontiguousarray(a, np.int64) for a in (rows, cols))
        need = _kernels().need_from_cells(self.meta, self.top, rows, cols)
        coeff, act0 = self._collapse(need)
        _kernels().add_normalised_cells(
            coeff, act0, self.meta[0, 4], self.meta[0, 5], np.float32(coverage), rows, cols, out
        )
        self._release()

    def coefficients(self) -> np.ndarray:
        """The collapsed level-0 B-spline coefficients, (2, ny + 4, nx + 4) float32, for
        :func:`add_field_at_points` (the sums anywhere, not only at cell centres)."""
        ny, nx = self.grid.shape
        if self.top < 0:
            self._release()
            return np.zeros((2, ny + 2 * MARGIN_NODES, nx + 2 * MARGIN_NODES), np.float32)
        coeff, _ = self._collapse(None)
        self._release()
        return coeff

    def field(self, coverage: float = 0.5) -> np.ndarray:
        """The normalised field (see :func:`normalise`): (ny, nx) float32."""
        out = np.zeros(self.grid.shape, np.float32)
        self.add_field_to(out, coverage)
        return out


def add_field_at_points(
    grid: Grid,
    coeff: np.ndarray,
    x_m: np.ndarray,
    y_m: np.ndarray,
    out: np.ndarray,
    coverage: float = 0.5,
) -> None:
    """``out += `` the normalised splat of level-0 coefficients ``coeff``
    (:meth:`SplatAccumulator.coefficients`) at world points (zero outside the grid):
    the continuous field whose grid values :meth:`SplatAccumulator.field` gives."""
    row, col = grid.fractional_index(np.asarray(x_m, np.float64), np.asarray(y_m, np.float64))
    _kernels().add_normalised_at_points(
        coeff, np.ascontiguousarray(row), np.ascontiguousarray(col), np.float32(coverage), out
    )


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
