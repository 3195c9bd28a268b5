"""One ship's Kelvin wake at any time, its crest geometry computed once where the track allows.

On a straight track at constant speed the Kelvin pattern stands still in the
ship's frame (method.md section 5: line ``n`` is always ``4 n`` wavelengths of
path back, with the same age, so the same heights). :class:`KelvinShip`
then computes the pattern's columns (crest points, heights, areas and sample
counts between neighbouring crest lines, :mod:`shipwake_cli.physics.kelvin`)
once, in the ship's frame, for the part of the plane the grid covers during
an epoch of :data:`~shipwake_cli.physics.splat.ship_frame.EPOCH_S` seconds, splats
them there on a lattice of the grid's cell, and at each time evaluates that
lattice at the grid's cells wherever the ship is
(:mod:`shipwake_cli.physics.splat.ship_frame`). The epoch of a time is fixed
(``floor(t / EPOCH_S + 1/2)``), so a frame's wake is the same function of the frame
whatever was computed before. Any other track (turning, changing speed, or
starting from rest) computes the columns at every time and splats them on the
grid, as :func:`~shipwake_cli.physics.kelvin.kelvin_wake_m` does.

Both give a frame's cells the same bits whether the whole grid or some cells
alone are evaluated (:meth:`KelvinShip.add_at_cells`), which the spray's
landing test relies on.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.kelvin import wake as kv
from shipwake_cli.physics.splat import (
    EpochLattices,
    FrameLattice,
    SplatAccumulator,
    box_in_frame,
    lattice_over,
)
from shipwake_cli.physics.threads import in_parallel
from shipwake_cli.physics.track import Track

_FRAMES_KEPT = 256
"""Times of a turning ship whose crest lines are kept (more than the spray's look-back at
the defaults, 97 frames, for every ship's droplets in turn; a few MB)."""
_TIMES_KEPT = 3
"""Times of a turning ship whose whole-grid columns are kept (the cells of a frame reuse them)."""


def is_stationary(track: Track) -> bool:
    """A straight track at constant speed for all time (two waypoints, under way before)."""
    return track.steady


class _Pattern:
    """The columns of every sheet in the ship's frame, with each column's padded box."""

    def __init__(self, f: kv._Frame, region: tuple) -> None:
        self.sheets: list[dict | None] = []
        self.boxes: list[np.ndarray | None] = []
        drift = float(np.hypot(*f.params.drift_mps))
        for lo, hi in kv._sheets(f.paper):
            cells = kv._intervals(f, lo, hi, region)
            col = kv._columns(f, cells) if cells and len(cells["nr"]) else None
            if col is None or len(col["nr"]) == 0:
                self.sheets.append(None)
                self.boxes.append(None)
                continue
            pad = 6.0 * np.maximum(col["scale"], f.cell_m)
            pad = pad + drift * np.maximum(col["agea"], col["ageb"]) + f.cell_m
            box = np.stack(
                [
                    np.minimum(col["xa"], col["xb"]) - pad,
                    np.maximum(col["xa"], col["xb"]) + pad,
                    np.minimum(col["ya"], col["yb"]) - pad,
                    np.maximum(col["ya"], col["yb"]) + pad,
                ]
            )
            self.sheets.append(col)
            self.boxes.append(box)


class KelvinShip:
    """One ship's Kelvin wake on a grid, at any time (a pure function of the time)."""

    def __init__(self, track: Track, hull: HullDims, params: kv.KelvinParams, grid: Grid) -> None:
        self.track, self.hull, self.params, self.grid = track, hull, params, grid
        self.stationary = is_stationary(track)
        self._times: OrderedDict[float, tuple[kv._Frame, _Pattern]] = OrderedDict()
        self._frames: OrderedDict[float, kv._Frame] = OrderedDict()
        if self.stationary:
            speed = float(np.linalg.norm(track.tangents_mps[0]))
            canonical = Track.straight((0.0, 0.0), 0.0, speed, extend_back=True)
            self._frame = kv.frame_for_cell(grid.cell_size_m, canonical, hull, 0.0, params)
            self._lattices = EpochLattices(track, grid, self._lattice)

    def _grid_box(self) -> tuple[float, float, float, float]:
        xmin, xmax, ymin, ymax = self.grid.bounds_m()
        pad = 0.5 * self.grid.cell_size_m
        return (xmin - pad, xmax + pad, ymin - pad, ymax + pad)

    def _lattice(self, region: tuple) -> FrameLattice | None:
        """Both sheets of the ship-frame pattern splatted on a lattice over ``region``."""
        f, lattice = self._frame, lattice_over(region, self.grid.cell_size_m)
        cell = f.cell_m
        xmin, xmax, ymin, ymax = lattice.bounds_m()
        bounds = (xmin - cell, xmax + cell, ymin - cell, ymax + cell)
        cols = [kv._sheet_columns(f, lo, hi, bounds) for lo, hi in kv._sheets(f.paper)]
        if all(col is None for col in cols):
            return None

        def splat(col: dict | None) -> Callable[[SplatAccumulator], None]:
            return lambda acc: kv.splat_columns(acc, f, col)

        return FrameLattice.build(lattice, [splat(col) for col in cols])

    def _placed(self, t_s: float, bounds: tuple) -> tuple[kv._Frame, list[dict | None]]:
        """Each sheet's columns in world coordinates, clipped to ``bounds`` (rows set), on a
        track that is not straight: the columns of the whole grid at ``t_s`` once the grid
        was evaluated at that time (the cells of the same frame then reuse them), else
        those of ``bounds`` alone; either way the columns reaching ``bounds`` in the order
        the whole grid has them, so the same bits."""
        cached = self._times.get(t_s)
        if cached is None:
            f = self._crest_frame(t_s)
            if bounds != self._grid_box():
                return f, [kv._sheet_columns(f, lo, hi, bounds) for lo, hi in kv._sheets(f.paper)]
            cached = (f, _Pattern(f, bounds))
            self._times[t_s] = cached
            while len(self._times) > _TIMES_KEPT:
                self._times.popitem(last=False)
        f, pattern = cached
        return f, self._select(f, pattern, np.zeros(2), 0.0, bounds)

    def _crest_frame(self, t_s: float) -> kv._Frame:
        """The crest lines at ``t_s`` of a track that is not straight, kept for the
        :data:`_FRAMES_KEPT` latest times: each ship's droplets test the look-back's
        frames in turn, so every ship's waves are asked at those times once per ship."""
        f = self._frames.pop(t_s, None)
        if f is None:
            cell = self.grid.cell_size_m
            f = kv.frame_for_cell(cell, self.track, self.hull, t_s, self.params)
        self._frames[t_s] = f
        while len(self._frames) > _FRAMES_KEPT:
            self._frames.popitem(last=False)
        return f

    @staticmethod
    def _select(
        f: kv._Frame, pattern: _Pattern, origin: np.ndarray, heading: float, bounds: tuple
    ) -> list[dict | None]:
        """The pattern's columns near ``bounds`` moved to (origin, heading), rows set."""
        query = box_in_frame(bounds, origin, heading)
        qx0, qx1 = query[:, 0].min(), query[:, 0].max()
        qy0, qy1 = query[:, 1].min(), query[:, 1].max()
        c, s = np.cos(heading), np.sin(heading)
        moved = heading != 0.0 or origin[0] != 0.0 or origin[1] != 0.0
        out: list[dict | None] = []
        for col, box in zip(pattern.sheets, pattern.boxes, strict=True):
            if col is None or box is None:
                out.append(None)
                continue
            near = (box[1] >= qx0) & (box[0] <= qx1) & (box[3] >= qy0) & (box[2] <= qy1)
            placed = {k: v[near] for k, v in col.items()}
            for end in ("a", "b") if moved else ():
                x, y = placed["x" + end], placed["y" + end]
                placed["x" + end] = origin[0] + (c * x - s * y)
                placed["y" + end] = origin[1] + (s * x + c * y)
            placed["first"], placed["count"] = kv._row_range(f, placed, bounds)
            keep = placed["count"] > 0
            out.append({k: v[keep] for k, v in placed.items()} if keep.any() else None)
        return out

    def add_to(self, out: np.ndarray, t_s: float) -> None:
        """``out += `` this ship's waves on the whole grid at ``t_s`` ((ny, nx) float32, m).

        The sheets are splatted on threads side by side (the kernels release the
        GIL), each into its own field, added in order: ``(0 + a) + b``, as one after
        the other into one field.
        """
        if self.stationary:
            self._lattices.add_to(out, t_s)
            return
        f, sheets = self._placed(t_s, self._grid_box())

        def one(col: dict) -> np.ndarray:
            field = np.zeros(self.grid.shape, np.float32)
            acc = SplatAccumulator(self.grid)
            kv.splat_columns(acc, f, col)
            acc.add_field_to(field)
            return field

        fields = in_parallel(one, [c for c in sheets if c is not None])
        ship = fields[0] if fields else np.zeros(self.grid.shape, np.float32)
        for field in fields[1:]:
            ship += field
        out += ship

    def add_at_cells(self, out: np.ndarray, t_s: float, rows: np.ndarray, cols: np.ndarray) -> None:
        """``out += `` the waves at cells (rows, cols): the bits :meth:`add_to` gives there."""
        if self.stationary:
            self._lattices.add_at_cells(out, t_s, rows, cols)
            return
        ship = np.zeros(len(rows), np.float32)
        f, sheets = self._placed(t_s, kv.cell_bounds_m(self.grid, rows, cols))
        for col in sheets:
            if col is not None:
                acc = SplatAccumulator(self.grid, (rows, cols))
                kv.splat_columns(acc, f, col)
                acc.add_field_at(rows, cols, ship)
        out += ship
