"""Splats in a ship's frame, evaluated on the world grid wherever the ship is.

On a straight track at constant speed a ship's waves and stern foam stand
still in its frame (x forward, y to port, origin at the reference point). A
:class:`FrameLattice` holds their splat (:mod:`shipwake_cli.physics.splat`)
made once on a lattice of the world grid's cell in that frame, as level-0
cubic B-spline coefficients, and gives the field at any world cell for any
pose of the ship: the cell is moved into the ship's frame and the splines
evaluated there (:mod:`shipwake_cli.physics.splat.ship_frame_kernels`). A cell's
value is the same bits whether the whole grid, some rows or some cells alone
are evaluated, and the pattern is drawn the same way whatever the ship's
heading (the splat's smoothing is that of the ship's lattice, not the grid's).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.splat.pyramid import SplatAccumulator
from shipwake_cli.physics.threads import in_parallel, row_blocks


def _kernels():
    from shipwake_cli.physics.splat import ship_frame_kernels

    return ship_frame_kernels


@dataclass(frozen=True, eq=False)
class FrameLattice:
    """Splat layers on a lattice in a ship's frame.

    lattice : the lattice (ship-frame coordinates, the world grid's cell)
    coeff : (ny + 4, nx + 4, 2 * layers) float32 level-0 coefficients, per node the
        layers' (sum w v, sum w) in turn
    active : (ty, tx) bool tiles of nodes whose stencils read anything
    layers : how many layers add up to the field
    clip : each layer's value clipped to [0, 1] (coverages: stern foam)
    """

    lattice: Grid
    coeff: np.ndarray
    active: np.ndarray
    layers: int
    clip: bool = False

    @classmethod
    def build(
        cls, lattice: Grid, splats: Sequence[Callable[[SplatAccumulator], None]], clip: bool = False
    ) -> FrameLattice:
        """Each layer's samples (``splat(acc)`` deposits them) splatted on ``lattice``, the
        layers on threads side by side (each into its own accumulator: the same bits)."""

        def one(splat: Callable[[SplatAccumulator], None]) -> np.ndarray:
            acc = SplatAccumulator(lattice)
            splat(acc)
            return acc.coefficients()

        parts = in_parallel(one, list(splats))
        coeff = np.ascontiguousarray(np.concatenate(parts, axis=0).transpose(1, 2, 0))
        return cls(lattice, coeff, _kernels().activity(coeff, len(parts)), len(parts), clip)

    def _args(self, pose: tuple[np.ndarray, float], grid: Grid) -> tuple:
        origin, heading = pose
        lat = self.lattice
        frame = np.array([lat.origin_m[0], lat.origin_m[1], lat.cell_m[0], lat.cell_m[1]])
        where = np.array([origin[0], origin[1], np.cos(heading), np.sin(heading)])
        world = np.array([grid.origin_m[0], grid.origin_m[1], grid.cell_m[0], grid.cell_m[1]])
        m = _kernels().node_map(frame, where, world)
        return self.coeff, self.active, self.layers, m, np.float32(0.5), self.clip

    def add_rows(
        self, out: np.ndarray, grid: Grid, pose: tuple[np.ndarray, float], r0: int, r1: int
    ) -> None:
        """``out[r0:r1] +=`` the field at the centres of those rows of ``grid``'s cells.

        pose : (origin (2,), heading rad) of the ship; out : (ny, nx) float32
        """
        _kernels().add_rows(*self._args(pose, grid), r0, r1, out)

    def add_cells(
        self,
        out: np.ndarray,
        grid: Grid,
        pose: tuple[np.ndarray, float],
        rows: np.ndarray,
        cols: np.ndarray,
    ) -> None:
        """``out[k] +=`` the field at cell (rows[k], cols[k]): the bits :meth:`add_rows` adds."""
        rows, cols = (np.ascontiguousarray(a, np.int64) for a in (rows, cols))
        _kernels().add_cells(*self._args(pose, grid), rows, cols, out)


def lattice_over(region: tuple[float, float, float, float], cell_m: float) -> Grid:
    """A lattice of ``cell_m`` covering a ship-frame box (xmin, xmax, ymin, ymax) and a
    cell beyond it on every side."""
    xmin, xmax, ymin, ymax = region
    size = (xmax - xmin + 2.0 * cell_m, ymax - ymin + 2.0 * cell_m)
    return Grid.from_domain((0.5 * (xmin + xmax), 0.5 * (ymin + ymax)), size, cell_m)


EPOCH_S = 16.0
"""Seconds of ship motion one lattice serves. The epoch of a time is
``floor(t / EPOCH_S + 1/2)``: epochs are centred on t = 0, so a shot from t = 0 and the
spray's look-back before it (seconds) are served by one lattice, not two."""


def epoch_of(t_s: float) -> int:
    """The epoch serving time ``t_s`` (see :data:`EPOCH_S`)."""
    return int(np.floor(t_s / EPOCH_S + 0.5))


EPOCHS_KEPT = 2
"""Lattices kept per ship: a frame's and the look-back's before it."""

PAD_CELLS = 32
"""Cells of lattice beyond the part of the plane the grid covers in an epoch: the deposits
of samples beyond a lattice's edge are lost within a few nodes of their level of it."""


def box_in_frame(bounds: tuple, origin: np.ndarray, heading: float) -> np.ndarray:
    """Corners (4, 2) of a world box (xmin, xmax, ymin, ymax) in the frame at ``origin``
    turned by ``heading``."""
    xmin, xmax, ymin, ymax = bounds
    corners = np.array([[xmin, ymin], [xmax, ymin], [xmin, ymax], [xmax, ymax]]) - origin
    c, s = np.cos(heading), np.sin(heading)
    return np.stack(
        [c * corners[:, 0] + s * corners[:, 1], -s * corners[:, 0] + c * corners[:, 1]], 1
    )


class EpochLattices:
    """One ship's lattices, one per epoch, each over the part of the ship's frame the grid
    covers during that epoch (a function of the epoch alone).

    track : a straight track at constant speed; build : ship-frame box (xmin, xmax,
    ymin, ymax) -> the lattice over it (None: nothing there)
    """

    def __init__(self, track, grid: Grid, build: Callable[[tuple], FrameLattice | None]) -> None:
        self.track, self.grid, self._build = track, grid, build
        self._kept: dict[int, FrameLattice | None] = {}

    def pose(self, t_s: float) -> tuple[np.ndarray, float]:
        """The ship's (origin (2,), heading rad) at ``t_s``."""
        return self.track.position_m(t_s), float(self.track.heading_rad(t_s))

    def region(self, epoch: int) -> tuple[float, float, float, float]:
        """The ship-frame box the grid's cells cover during ``epoch``, padded."""
        pad = (PAD_CELLS + 0.5) * self.grid.cell_size_m
        xmin, xmax, ymin, ymax = self.grid.bounds_m()
        box = (xmin - pad, xmax + pad, ymin - pad, ymax + pad)
        ends = [self.pose((epoch - 0.5) * EPOCH_S), self.pose((epoch + 0.5) * EPOCH_S)]
        pts = np.concatenate([box_in_frame(box, p, h) for p, h in ends])
        return (pts[:, 0].min(), pts[:, 0].max(), pts[:, 1].min(), pts[:, 1].max())

    def at(self, t_s: float) -> FrameLattice | None:
        """The lattice serving time ``t_s``."""
        epoch = epoch_of(t_s)
        if epoch not in self._kept:
            while len(self._kept) >= EPOCHS_KEPT:
                self._kept.pop(next(iter(self._kept)))
            self._kept[epoch] = self._build(self.region(epoch))
        return self._kept[epoch]

    def add_to(self, out: np.ndarray, t_s: float) -> None:
        """``out +=`` the field on the whole grid at ``t_s``, row blocks on threads."""
        lattice = self.at(t_s)
        if lattice is None:
            return
        pose = self.pose(t_s)
        blocks = row_blocks(self.grid.ny)
        in_parallel(lambda b: lattice.add_rows(out, self.grid, pose, *b), blocks)

    def add_at_cells(self, out: np.ndarray, t_s: float, rows: np.ndarray, cols: np.ndarray):
        """``out[k] +=`` the field at cells (rows, cols): the bits :meth:`add_to` adds there."""
        lattice = self.at(t_s)
        if lattice is not None and len(rows):
            lattice.add_cells(out, self.grid, self.pose(t_s), rows, cols)
