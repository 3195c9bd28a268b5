"""One ship's Kelvin wake at any time, its crest geometry computed once where the track allows.

On a straight track at constant speed the Kelvin pattern stands still in the
ship's frame (method.md section 5: line ``n`` is always ``4 n`` wavelengths of
path back, with the same age, so the same heights). :class:`KelvinShip`
then computes the pattern's columns (crest points, heights, areas and sample
counts between neighbouring crest lines, :mod:`shipwake_cli.physics.kelvin`)
once, in the ship's frame, for the part of the plane the grid covers during
an epoch of :data:`EPOCH_S` seconds, and at each time only moves their end
points to where the ship is and splats them. The epoch of a time is fixed
(``floor(t / EPOCH_S)``), so a frame's wake is the same function of the frame
whatever was computed before. Any other track (turning, changing speed, or
starting from rest) computes the columns at every time, as
:func:`~shipwake_cli.physics.kelvin.kelvin_wake_m` does.

Both give a frame's cells the same bits whether the whole grid or some cells
alone are evaluated (:meth:`KelvinShip.add_at_cells`), which the spray's
landing test relies on.
"""

from __future__ import annotations

import os
import threading
from collections import OrderedDict
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics import kelvin as kv
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.splat import SplatAccumulator, add_field_at_points
from shipwake_cli.physics.track import Track

_THREADS: ThreadPoolExecutor | None = None
_THREAD_PREFIX = "shipwake-splat"


def in_parallel(fn: Callable[[T], R], items: Sequence[T]) -> list[R]:
    """``[fn(x) for x in items]`` on up to as many threads as this process has cores
    (one after the other when called from one of those threads)."""
    global _THREADS
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    nested = threading.current_thread().name.startswith(_THREAD_PREFIX)
    if len(items) < 2 or (cores or 1) < 2 or nested:
        return [fn(x) for x in items]
    if _THREADS is None:
        _THREADS = ThreadPoolExecutor(min(cores or 1, 4), thread_name_prefix=_THREAD_PREFIX)
    return list(_THREADS.map(fn, items))


EPOCH_S = 16.0
"""Seconds of ship motion one ship-frame pattern serves."""

_PATTERNS_KEPT = 3
T = TypeVar("T")
R = TypeVar("R")
_XY = ("xa", "xb", "ya", "yb")


def is_stationary(track: Track) -> bool:
    """A straight track at constant speed for all time (two waypoints, under way before)."""
    return track.steady


def _box_in_frame(bounds: tuple, origin: np.ndarray, heading: float) -> np.ndarray:
    """Corners (4, 2) of a world box in the frame at ``origin`` turned by ``heading``."""
    xmin, xmax, ymin, ymax = bounds
    corners = np.array([[xmin, ymin], [xmax, ymin], [xmin, ymax], [xmax, ymax]]) - origin
    c, s = np.cos(heading), np.sin(heading)
    return np.stack(
        [c * corners[:, 0] + s * corners[:, 1], -s * corners[:, 0] + c * corners[:, 1]], 1
    )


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
        self._patterns: OrderedDict[int, _Pattern] = OrderedDict()
        self._landing: list[tuple[tuple, tuple[Grid, list[np.ndarray]] | None]] = []
        self._poses: dict[float, tuple[np.ndarray, float]] = {}
        self._times: OrderedDict[float, tuple[kv._Frame, _Pattern]] = OrderedDict()
        if self.stationary:
            speed = float(np.linalg.norm(track.tangents_mps[0]))
            canonical = Track.straight((0.0, 0.0), 0.0, speed, extend_back=True)
            self._frame = kv.frame_for_cell(grid.cell_size_m, canonical, hull, 0.0, params)
            self._canonical = canonical

    def _grid_box(self) -> tuple[float, float, float, float]:
        xmin, xmax, ymin, ymax = self.grid.bounds_m()
        pad = 0.5 * self.grid.cell_size_m
        return (xmin - pad, xmax + pad, ymin - pad, ymax + pad)

    def _pose(self, t_s: float) -> tuple[np.ndarray, float]:
        pose = self._poses.get(t_s)
        if pose is None:
            pose = (self.track.position_m(t_s), float(self.track.heading_rad(t_s)))
            if len(self._poses) > 8:
                self._poses.clear()
            self._poses[t_s] = pose
        return pose

    def _pattern(self, t_s: float) -> _Pattern:
        epoch = int(np.floor(t_s / EPOCH_S))
        if epoch not in self._patterns:
            box = self._grid_box()
            ends = [self._pose(epoch * EPOCH_S), self._pose((epoch + 1) * EPOCH_S)]
            pts = np.concatenate([_box_in_frame(box, p, h) for p, h in ends])
            region = (pts[:, 0].min(), pts[:, 0].max(), pts[:, 1].min(), pts[:, 1].max())
            self._patterns[epoch] = _Pattern(self._frame, region)
            while len(self._patterns) > _PATTERNS_KEPT:
                self._patterns.popitem(last=False)
        self._patterns.move_to_end(epoch)
        return self._patterns[epoch]

    def _placed(self, t_s: float, bounds: tuple) -> tuple[kv._Frame, list[dict | None]]:
        """Each sheet's columns in world coordinates, clipped to ``bounds`` (rows set).

        On a straight track: the epoch's ship-frame pattern moved to the ship. On any
        other track: the columns of the whole grid at ``t_s`` once the grid was
        evaluated at that time (the cells of the same frame then reuse them), else
        those of ``bounds`` alone. Either way the columns reaching ``bounds`` in the
        order the whole grid has them, so the same bits.
        """
        if self.stationary:
            pattern, f = self._pattern(t_s), self._frame
            origin, heading = self._pose(t_s)
        else:
            cached = self._times.get(t_s)
            whole = bounds == self._grid_box()
            if cached is None:
                f = kv.frame_for_cell(
                    self.grid.cell_size_m, self.track, self.hull, t_s, self.params
                )
                if not whole:
                    return f, [
                        kv._sheet_columns(f, lo, hi, bounds) for lo, hi in kv._sheets(f.paper)
                    ]
                cached = (f, _Pattern(f, bounds))
                self._times[t_s] = cached
                while len(self._times) > _PATTERNS_KEPT:
                    self._times.popitem(last=False)
            f, pattern = cached
            origin, heading = np.zeros(2), 0.0
        return f, self._select(f, pattern, origin, heading, bounds)

    @staticmethod
    def _select(
        f: kv._Frame, pattern: _Pattern, origin: np.ndarray, heading: float, bounds: tuple
    ) -> list[dict | None]:
        """The pattern's columns near ``bounds`` moved to (origin, heading), rows set."""
        query = _box_in_frame(bounds, origin, heading)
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
        ship = np.zeros(len(rows), np.float32)
        f, sheets = self._placed(t_s, kv.cell_bounds_m(self.grid, rows, cols))
        for col in sheets:
            if col is not None:
                acc = SplatAccumulator(self.grid, (rows, cols))
                kv.splat_columns(acc, f, col)
                acc.add_field_at(rows, cols, ship)
        out += ship

    def hull_box(self, reach_m: float) -> tuple[float, float, float, float]:
        """The box ``reach_m`` around the hull in the ship's frame (where its droplets fly)."""
        cell = self.grid.cell_size_m
        hx = self.hull.half_length_m + reach_m + 4 * cell
        hy = 0.5 * self.hull.beam_m + reach_m + 4 * cell
        return (-hx, hx, -hy, hy)

    def moves_with(self, other: KelvinShip) -> bool:
        """Both on straight tracks at the same constant velocity: fixed relative to each other."""
        return (
            self.stationary
            and other.stationary
            and np.array_equal(self.track.tangents_mps[0], other.track.tangents_mps[0])
        )

    def box_of(self, other: KelvinShip, reach_m: float) -> tuple[float, float, float, float]:
        """``other``'s hull box in this ship's frame (both moving together)."""
        origin, heading = self._pose(0.0)
        there, _ = other._pose(0.0)
        ((dx, dy),) = _box_in_frame((there[0],) * 2 + (there[1],) * 2, origin, heading)[:1]
        xmin, xmax, ymin, ymax = other.hull_box(reach_m)
        return (dx + xmin, dx + xmax, dy + ymin, dy + ymax)

    def set_landing_boxes(self, boxes: list[tuple[float, float, float, float]]) -> None:
        """Boxes in the ship's frame where droplets fly (its own hull's first, then those of
        ships moving with it): the landing waves there come from splats in this frame."""
        self._landing = [(box, None) for box in boxes]

    def _window(self, k: int) -> tuple[Grid, list[np.ndarray]] | None:
        """Landing box ``k``'s waves: each sheet's level-0 splat coefficients on a grid of
        the world grid's cell in the ship's frame (ship at the origin heading +x); None
        where no crest reaches the box."""
        box, window = self._landing[k]
        if window is None:
            cell = self.grid.cell_size_m
            xmin, xmax, ymin, ymax = box
            grid = Grid.from_domain(
                (0.5 * (xmin + xmax), 0.5 * (ymin + ymax)), (xmax - xmin, ymax - ymin), cell
            )
            f = kv.frame_for_cell(cell, self._canonical, self.hull, 0.0, self.params)
            gx0, gx1, gy0, gy1 = grid.bounds_m()
            bounds = (gx0 - cell, gx1 + cell, gy0 - cell, gy1 + cell)
            cols = [kv._sheet_columns(f, lo, hi, bounds) for lo, hi in kv._sheets(f.paper)]
            sheets = []
            for col in cols:
                if col is not None:
                    acc = SplatAccumulator(grid)
                    kv.splat_columns(acc, f, col)
                    sheets.append(acc.coefficients())
            window = (grid, sheets)
            self._landing[k] = (box, window)
        return window if window[1] else None

    def add_landing_at_cells(
        self, out: np.ndarray, t_s: float, rows: np.ndarray, cols: np.ndarray
    ) -> None:
        """``out += `` the waves a droplet lands on at cells (rows, cols).

        On a straight track at constant speed the waves in the landing boxes
        (:meth:`set_landing_boxes`) are splatted once in the ship's frame
        (:meth:`_window`) and that splat is evaluated at the cells (the same waves,
        on the lattice of the ship's frame); elsewhere, and on any other track, they
        are the grid's values (:meth:`add_at_cells`). A function of the cell and the
        time alone.
        """
        boxes = self._landing
        if not self.stationary or not boxes:
            self.add_at_cells(out, t_s, rows, cols)
            return
        g = self.grid
        origin, heading = self._pose(t_s)
        wx = g.origin_m[0] + g.cell_m[0] * cols - origin[0]
        wy = g.origin_m[1] + g.cell_m[1] * rows - origin[1]
        c, s = np.cos(heading), np.sin(heading)
        qx, qy = c * wx + s * wy, -s * wx + c * wy
        values = np.zeros(len(rows), np.float32)
        left = np.ones(len(rows), dtype=bool)
        q_box = (qx.min(), qx.max(), qy.min(), qy.max())
        for k, (box, _) in enumerate(boxes):
            xmin, xmax, ymin, ymax = box
            if q_box[1] < xmin or q_box[0] > xmax or q_box[3] < ymin or q_box[2] > ymax:
                continue
            inside = left & (qx >= xmin) & (qx <= xmax) & (qy >= ymin) & (qy <= ymax)
            if not inside.any():
                continue
            left &= ~inside
            window = self._window(k)
            if window is None:  # no crest there: the waves are zero
                continue
            part = np.zeros(int(inside.sum()), np.float32)
            for coeff in window[1]:
                add_field_at_points(window[0], coeff, qx[inside], qy[inside], part)
            values[inside] = part
        if left.any():
            rest = np.zeros(int(left.sum()), np.float32)
            self.add_at_cells(rest, t_s, rows[left], cols[left])
            values[left] = rest
        out += values
