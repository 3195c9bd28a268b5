"""The ambient-sea stage: scenario ``ocean:`` -> FFT tile and swell -> fields on the world grid.

The swell (``ocean.swell``) is added on the world grid, exactly at every
point (:mod:`shipwake_cli.physics.ocean.swell`); the periodic tile of the Blender
layout's Ocean-modifier cache (:meth:`OceanStage.tile_fields`) stays the tile alone.
"""

from __future__ import annotations

from collections import OrderedDict
from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np

from shipwake_cli.frame import OceanTileFields
from shipwake_cli.grid import Grid
from shipwake_cli.physics.ocean import (
    HeightRows,
    OceanFields,
    OceanParams,
    OceanTile,
    SwellComponent,
    TileFields,
    TileNodes,
    WaveModes,
    grid_nodes,
    grid_wavenumber_cut,
    ocean_height_on_grid,
    ocean_on_grid,
    sample_periodic_at,
    sea_height_on_grid,
    sea_on_grid,
    swell_height_at,
    swell_modes,
    tap_rows,
)
from shipwake_cli.physics.threads import usable_cores
from shipwake_cli.scenario.model import OceanSpec


def ocean_params(spec: OceanSpec, seed: int) -> OceanParams:
    """The physics parameters of the scenario's ``ocean:`` section."""
    return OceanParams(
        spectrum=spec.spectrum,
        wind_speed_mps=spec.wind_speed,
        wind_direction_deg=spec.wind_direction,
        tile_size_m=spec.tile_size,
        tile_cells=spec.tile_cells,
        choppiness=spec.choppiness,
        depth_m=spec.depth,
        fetch_m=spec.fetch,
        seed=seed,
        gamma=spec.gamma,
        sigma_a=spec.sigma_a,
        sigma_b=spec.sigma_b,
        spreading=spec.spreading,
        spreading_s=spec.spreading_s,
        phillips_amplitude=spec.phillips_amplitude,
        phillips_small_wave_ratio=spec.phillips_small_wave_ratio,
        phillips_upwind_factor=spec.phillips_upwind_factor,
        min_wavelength_m=spec.min_wavelength,
        max_wavelength_m=spec.max_wavelength,
        foam_threshold=spec.foam_threshold,
        foam_fade=spec.foam_fade,
        loop_period_s=spec.loop_period,
    )


def ocean_swell(spec: OceanSpec) -> WaveModes:
    """The scenario's ``ocean.swell`` as modes, in the ocean's depth and loop period."""
    components = [SwellComponent(w.amplitude, w.period, w.direction, w.phase) for w in spec.swell]
    return swell_modes(components, spec.depth, spec.loop_period)


_AHEAD = 6
"""Height transforms computed ahead of the spray's look-back on background threads."""
_PREFETCH: ThreadPoolExecutor | None = None


def _prefetcher() -> ThreadPoolExecutor:
    """A thread per core: a frame computed alone waits for its look-back's transforms, one
    single-threaded transform per thread (a transform's bits do not depend on its threads)."""
    global _PREFETCH
    if _PREFETCH is None:
        _PREFETCH = ThreadPoolExecutor(usable_cores(), thread_name_prefix="shipwake-ocean")
    return _PREFETCH


class OceanStage:
    """The ambient sea of one scenario: the tile's spectrum is drawn once, evaluated per frame.

    The spectrum of a frame time is computed once and shared by :meth:`on_grid`
    and :meth:`tile_fields` (the last time's is kept).

    fft_workers : threads per inverse FFT (-1: every core); results do not depend on it
    """

    def __init__(self, spec: OceanSpec, seed: int, fft_workers: int = -1) -> None:
        self.params = ocean_params(spec, seed)
        self.tile = OceanTile(self.params)
        self.swell = ocean_swell(spec)
        self.fft_workers = fft_workers
        self._spectrum: tuple[float, np.ndarray] | None = None
        self._heights: OrderedDict[tuple, HeightRows] = OrderedDict()
        self._pending: dict[tuple, Future] = {}
        self._planned: list[tuple] = []
        self._rows_read: np.ndarray | None = None
        self.heights_kept = 2 + _AHEAD
        self._nodes: dict[Grid, TileNodes | None] = {}
        self._centred: tuple[float, TileFields] | None = None
        self.tile_maps = False
        """Whether :meth:`tile_fields` is asked for every frame (the Blender layout)."""
        self.keeps_frame_heights = False
        """Whether :meth:`on_grid` keeps its tile height for :meth:`height_at_cells`."""
        self.readers = 1
        """Ships whose droplets read :meth:`height_at_cells` at the same times, in turn: with
        more than one, the heights computed ahead are whole (their rows are not known)."""

    @property
    def is_flat(self) -> bool:
        return self.params.is_flat and len(self.swell) == 0

    def _spectrum_at(self, t_s: float) -> np.ndarray | None:
        if self.tile.h0 is None:
            return None
        if self._spectrum is None or self._spectrum[0] != t_s:
            self._spectrum = (t_s, self.tile.spectrum_at(t_s))
        return self._spectrum[1]

    def on_grid(self, grid: Grid, t_s: float) -> OceanFields:
        """Height, displacement and foam of the ambient sea on the world grid at ``t_s``.

        Where the grid's cells are the centres of the tile's (its cell, half a cell off
        the tile's nodes) and the tile's own maps are wanted too (:attr:`tile_maps`), one
        transform of the shifted tile serves both (:meth:`tile_fields`).
        """
        spectrum = self._spectrum_at(t_s)
        if len(self.swell):
            return sea_on_grid(
                self.tile, self.swell, grid, t_s, spectrum=spectrum, workers=self.fft_workers
            )
        fields = None
        nodes = self._grid_nodes(grid)
        if self.tile_maps and nodes is not None and nodes.shift_m == self._centres():
            fields = self._centred_fields(t_s)
        key = self._height_key(grid, t_s)

        def keep(height: np.ndarray) -> None:  # the landing test of this frame reads it
            self._keep(key, HeightRows.whole(height.copy()))

        return ocean_on_grid(
            self.tile, grid, t_s, spectrum=spectrum, workers=self.fft_workers, fields=fields,
            keep_height=keep if self.keeps_frame_heights else None,
        )  # fmt: skip

    def _centres(self) -> tuple[float, float]:
        half_cell = 0.5 * self.params.cell_m
        return (half_cell, half_cell)

    def _centred_fields(self, t_s: float) -> TileFields:
        """The tile sampled at its cell centres at ``t_s`` (the last time's kept)."""
        if self._centred is None or self._centred[0] != t_s:
            fields = self.tile.fields(
                t_s, workers=self.fft_workers, spectrum=self._spectrum_at(t_s),
                shift_m=self._centres(),
            )  # fmt: skip
            self._centred = (t_s, fields)
        return self._centred[1]

    def height_on_grid(self, grid: Grid, t_s: float) -> np.ndarray:
        """The ambient sea's height alone on the world grid (what the spray looks back at)."""
        if len(self.swell):
            return sea_height_on_grid(self.tile, self.swell, grid, t_s, workers=self.fft_workers)
        return ocean_height_on_grid(self.tile, grid, t_s, workers=self.fft_workers)

    def _grid_nodes(self, grid: Grid) -> TileNodes | None:
        if grid not in self._nodes:
            self._nodes[grid] = grid_nodes(self.tile, grid)
        return self._nodes[grid]

    def _height_key(self, grid: Grid, t_s: float) -> tuple:
        """(time, wavenumber cut, shift) of the tile's height transform ``grid`` reads."""
        nodes = self._grid_nodes(grid)
        shift = None if nodes is None else nodes.shift_m
        return (t_s, grid_wavenumber_cut(self.tile, grid), shift)

    def expect_heights(self, grid: Grid, times_s: list[float]) -> None:
        """The times :meth:`height_at_cells` will be asked for next, in order: their tile
        transforms are computed a few ahead on a background thread (the same bits)."""
        self._planned = [self._height_key(grid, t) for t in times_s]
        self._start_ahead(0)

    def _start_ahead(self, first: int) -> None:
        """Start the planned transforms ``first`` .. ``first + _AHEAD - 1`` not yet had."""
        for ahead in self._planned[first : first + _AHEAD]:
            if ahead not in self._heights and ahead not in self._pending:
                self._pending[ahead] = _prefetcher().submit(
                    self._height_transform, ahead, 1, None, self._rows_ahead()
                )

    def _height_transform(
        self, key: tuple, workers: int, spectrum=None, rows: np.ndarray | None = None
    ) -> HeightRows:
        """The tile's height at ``key``, with ``rows`` (if any) transformed already."""
        t_s, k_cut, shift = key
        if shift is not None and spectrum is None:
            heights = self.tile.shifted_height_rows(t_s, shift, workers)
        elif shift is not None:
            heights = self.tile.height_rows(t_s, None, workers, self.tile.shifted(spectrum, shift))
        else:
            heights = self.tile.height_rows(t_s, k_cut, workers, spectrum)
        if rows is not None:
            heights.rows(rows)
        return heights

    def _height_tile(self, key: tuple) -> HeightRows:
        if key in self._planned:
            self._start_ahead(self._planned.index(key))
        if key not in self._heights:
            pending = self._pending.pop(key, None)
            if pending is not None:
                self._keep(key, pending.result())
            else:
                spectrum = self._spectrum_at(key[0])
                self._keep(key, self._height_transform(key, self.fft_workers, spectrum))
        self._heights.move_to_end(key)
        return self._heights[key]

    def _rows_ahead(self) -> np.ndarray | None:
        """The rows to transform with a height computed ahead: one ship's, those it read last
        (droplets move little from one frame to the next); several ships', all."""
        if self.readers > 1:
            return np.arange(self.tile.cells)
        return self._rows_read

    def _keep(self, key: tuple, heights: HeightRows) -> None:
        self._heights[key] = heights
        self._heights.move_to_end(key)
        while len(self._heights) > self.heights_kept:
            self._heights.popitem(last=False)

    def height_at_cells(
        self, grid: Grid, t_s: float, rows: np.ndarray, cols: np.ndarray
    ) -> np.ndarray:
        """``height_on_grid(grid, t_s)[rows, cols]``, the same bits: (n,) float32.

        The tile's height of the last few times is kept, so several ships' droplets
        at one time share it: its transform down the columns, and the rows the
        droplets read (:class:`~shipwake_cli.physics.ocean.HeightRows`); the frame
        :meth:`on_grid` computed last is read from its own height.
        """
        x, y = grid.x_m()[cols], grid.y_m()[rows]
        if self.tile.h0 is None:
            height = np.zeros(len(rows), np.float32)
        else:
            key = self._height_key(grid, t_s)
            tile = self._height_tile(key)
            nodes = self._grid_nodes(grid)
            if nodes is not None:  # the grid's cells are the shifted tile's nodes
                self._rows_read = nodes.rows[rows]
                height = tile.at(self._rows_read, nodes.cols[cols])
            else:
                self._rows_read = tap_rows(self.tile.cell_m, self.tile.cells, y)
                height = sample_periodic_at(tile.rows(self._rows_read), self.tile.cell_m, x, y)
        if len(self.swell):
            return (height + swell_height_at(self.swell, x, y, t_s)).astype(np.float32)
        return height

    def tile_fields(self, t_s: float) -> OceanTileFields:
        """The whole periodic tile at ``t_s``, sampled at its cell centres (for the
        Blender-layout bake: :class:`~shipwake_cli.frame.OceanTileFields`).

        Pixel [i, j] holds the sea at x = (j + 1/2) L/N, y = (i + 1/2) L/N: the
        spectrum is shifted by half a cell (exactly, see ``physics/ocean/tile.py``),
        because Blender's cache reader centres each pixel in its cell.
        """
        p = self.params
        f = self._centred_fields(t_s)
        return OceanTileFields(
            tile_size_m=p.tile_size_m,
            height_m=f.height_m,
            dx_m=f.dx_m,
            dy_m=f.dy_m,
            foam=f.foam(p.foam_threshold, p.foam_fade),
            normal=f.normals(),
        )
