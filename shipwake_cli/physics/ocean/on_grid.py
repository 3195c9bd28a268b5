"""The sea on a world grid: the periodic tile (:mod:`~shipwake_cli.physics.ocean.tile`) on
any grid, seamless across tiles.

On a grid of the tile's own cell the spectrum is shifted onto the grid's points
(exact, "Shifted samples" in the tile's notes) and the tile's values gathered;
on any other the tile is interpolated with a periodic Catmull-Rom kernel,
anti-aliased. :func:`ocean_on_grid` is the tile's fields the grid reads
(``_tile_surface``), then :func:`ocean_from_surface` (the grid's fields).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.ocean.periodic import TileNodes, sample_periodic, take_nodes, tile_nodes
from shipwake_cli.physics.ocean.tile import (
    OceanTile,
    TileFields,
    _flat_fields,
    _j_minus,
    foam_from_j_minus,
)
from shipwake_cli.physics.threads import in_parallel, row_blocks


@dataclass(frozen=True, eq=False)
class OceanFields:
    """The ambient sea on a world grid: (ny, nx) float32 arrays.

    The surface point of world pixel (i, j) is ``(x_j + dx_m, y_i + dy_m, height_m)``.
    height_m, dx_m, dy_m : displacement, m; foam : coverage 0..1
    """

    height_m: np.ndarray
    dx_m: np.ndarray
    dy_m: np.ndarray
    foam: np.ndarray


def grid_wavenumber_cut(tile: OceanTile, grid: Grid, antialias: bool = True) -> float | None:
    """The |k| from which :func:`ocean_on_grid` drops modes for ``grid`` (None: none dropped)."""
    world_cell = max(abs(grid.cell_m[0]), abs(grid.cell_m[1]))
    if antialias and world_cell > tile.cell_m * (1.0 + 1e-9):
        return np.pi / world_cell
    return None


SURFACE_ROWS = (0, 3, 4, 5, 6, 7)
"""The :func:`_multipliers` rows the world grid needs: height, dx, dy, jxx, jyy, jxy."""


def grid_nodes(tile: OceanTile, grid: Grid, antialias: bool = True) -> TileNodes | None:
    """Where ``grid`` meets the tile's lattice (shifted), when its cell is the tile's and
    no mode is cut for it: its fields are then the shifted tile's, gathered (exact)."""
    if grid_wavenumber_cut(tile, grid, antialias) is not None:
        return None
    return tile_nodes(tile.cell_m, tile.cells, grid.x_m(), grid.y_m())


def tile_rows_on_grid(
    tile: OceanTile,
    grid: Grid,
    t_s: float,
    rows: tuple[int, ...],
    *,
    antialias: bool = True,
    spectrum: np.ndarray | None = None,
    workers: int = -1,
) -> np.ndarray:
    """Rows of :func:`_multipliers` (0 the height) of the tile on the world grid at ``t_s``:
    (len(rows), ny, nx) float32. On a grid of the tile's cell (:func:`grid_nodes`) the
    spectrum is shifted onto the grid's points and the tile gathered; on any other, the
    tile is sampled by periodic Catmull-Rom, anti-aliased."""
    h_t = tile.spectrum_at(t_s) if spectrum is None else spectrum
    nodes = grid_nodes(tile, grid, antialias)
    if nodes is not None:
        out = tile.transform(t_s, rows, None, workers, tile.shifted(h_t, nodes.shift_m))
        return take_nodes(out, nodes)
    k_cut = grid_wavenumber_cut(tile, grid, antialias)
    out = tile.transform(t_s, rows, k_cut, workers, h_t)
    return sample_periodic(out, tile.cell_m, grid.x_m(), grid.y_m())


def ocean_on_grid(
    tile: OceanTile,
    grid: Grid,
    t_s: float,
    *,
    antialias: bool = True,
    fields: TileFields | None = None,
    spectrum: np.ndarray | None = None,
    workers: int = -1,
    keep_height: Callable[[np.ndarray], None] | None = None,
) -> OceanFields:
    """The ambient sea at time ``t_s`` (s) on a world grid, seamless across tiles.

    On a grid of the tile's own cell the spectrum is shifted onto the grid's
    points, exactly (see "Shifted samples"), and the tile's values gathered;
    on any other the tile (pixel (0, 0) at world (0, 0), period L) is
    interpolated with a periodic Catmull-Rom kernel, so any world cell size and
    origin work. With ``antialias`` and a world cell coarser than the tile's,
    modes the grid cannot carry (|k| >= pi / world cell) are left out first,
    instead of aliasing into false long waves. Foam is computed from J- there.

    fields : the tile's fields at ``t_s`` if the caller has them (the same result
        without transforming again): on a grid of the tile's cell
        ``tile.fields(t_s, shift_m=grid_nodes(tile, grid).shift_m)``, else
        ``tile.fields(t_s, grid_wavenumber_cut(tile, grid, antialias))``
    spectrum : ``tile.spectrum_at(t_s)`` if the caller has it
    workers : FFT threads (see :meth:`OceanTile.fields`)
    keep_height : called with the (shifted) tile's height the grid reads, (N, N)
        float32: the bits of ``tile.transform(t_s, (0,), grid_wavenumber_cut(tile,
        grid, antialias), ...)[0]`` of the spectrum shifted by ``grid_nodes(tile, grid,
        antialias).shift_m`` (if any), which the spray's landing test reads
    """
    if tile.h0 is None:
        zero = np.zeros(grid.shape, dtype=np.float32)
        return OceanFields(zero, zero.copy(), zero.copy(), zero.copy())
    nodes = grid_nodes(tile, grid, antialias)
    k_cut = None if nodes is not None else grid_wavenumber_cut(tile, grid, antialias)
    surface = _tile_surface(tile, t_s, nodes, k_cut, fields, spectrum, workers)
    if keep_height is not None:
        keep_height(surface.height_m)
    return ocean_from_surface(tile, grid, surface, nodes)


@dataclass(frozen=True, eq=False)
class TileSurface:
    """The tile's fields a world grid reads at one time: (N, N) float32 each.

    height_m, dx_m, dy_m : displacement, m; jxx, jyy, jxy : the Jacobian's entries,
    its diagonal less one when ``excess`` (as the transforms give them).
    """

    height_m: np.ndarray
    dx_m: np.ndarray
    dy_m: np.ndarray
    jxx: np.ndarray
    jyy: np.ndarray
    jxy: np.ndarray
    excess: bool

    def j_minus(self) -> np.ndarray:
        """J- on the tile (:func:`~shipwake_cli.physics.ocean.tile._j_minus`)."""
        if self.excess:
            return _j_minus(1.0 + self.jxx, 1.0 + self.jyy, self.jxy)
        return _j_minus(self.jxx, self.jyy, self.jxy)


def _tile_surface(tile, t_s, nodes, k_cut, fields, spectrum, workers) -> TileSurface:
    """What :func:`ocean_on_grid` reads its grid's fields from (arguments as there; nodes
    and k_cut : the grid's :func:`grid_nodes` and :func:`grid_wavenumber_cut`): the
    (shifted) tile's fields."""
    if fields is not None:
        f = fields
        return TileSurface(f.height_m, f.dx_m, f.dy_m, f.jxx, f.jyy, f.jxy, False)
    if nodes is not None:
        h_t = tile.spectrum_at(t_s) if spectrum is None else spectrum
        spectrum = tile.shifted(h_t, nodes.shift_m)
    if len(tile._multipliers) == 3:  # no choppiness: flat displacement, J- = 1
        height = tile.transform(t_s, (0,), k_cut, workers, spectrum)[0]
        flat = _flat_fields(tile.cells, tile.cell_m)
        return TileSurface(height, flat.dx_m, flat.dy_m, flat.jxx, flat.jyy, flat.jxy, False)
    out = tile.transform(t_s, SURFACE_ROWS, k_cut, workers, spectrum)
    return TileSurface(*out, True)


def ocean_from_surface(
    tile: OceanTile, grid: Grid, surface: TileSurface, nodes: TileNodes | None
) -> OceanFields:
    """:func:`ocean_on_grid`'s fields from its ``_tile_surface``: on a grid of the
    tile's cell (``nodes``, its :func:`grid_nodes`) gathered with J- and foam in one
    compiled pass (the numpy bits), on any other (``nodes`` None) sampled."""
    p = tile.params
    if nodes is None:
        s = surface
        stack = np.stack([s.height_m, s.dx_m, s.dy_m, s.j_minus()])
        height, dx, dy, j_minus = sample_periodic(stack, tile.cell_m, grid.x_m(), grid.y_m())
        return OceanFields(
            height, dx, dy, foam_from_j_minus(j_minus, p.foam_threshold, p.foam_fade)
        )
    from shipwake_cli.physics.ocean.surface_kernels import surface_on_nodes

    out = np.empty((4, len(nodes.rows), len(nodes.cols)), np.float32)
    ramp = np.array([p.foam_threshold, p.foam_fade], np.float32)
    s = surface
    args = (s.height_m, s.dx_m, s.dy_m, s.jxx, s.jyy, s.jxy, s.excess, nodes.rows, nodes.cols)
    in_parallel(lambda b: surface_on_nodes(*args, ramp, *b, out), row_blocks(len(nodes.rows)))
    return OceanFields(out[0], out[1], out[2], out[3])


def ocean_height_on_grid(
    tile: OceanTile, grid: Grid, t_s: float, *, antialias: bool = True, workers: int = -1
) -> np.ndarray:
    """``ocean_on_grid(...).height_m`` alone, (ny, nx) float32: one inverse FFT, one field."""
    if tile.h0 is None:
        return np.zeros(grid.shape, dtype=np.float32)
    return tile_rows_on_grid(tile, grid, t_s, (0,), antialias=antialias, workers=workers)[0]
