"""Where spray droplets fall back: their landings and the foam they splash into the sea.

A landing is a droplet that ended by falling onto the water (not one whose
lifetime ran out in the air). Each leaves a round foam patch of radius
``foam_splash_radius_m`` whose strength fades linearly to zero over
``foam_fade_s``. Patches are thrown at random, so the covered fraction of a
cell whose patches add up to an area ``A`` is ``1 - exp(-A / cell_area)``
(overlapping random patches), which stays in [0, 1). Each patch's area is
spread over the cells around its centre with a tent kernel of half-width
``max(cell, splash radius)`` whose weights sum to one, so the total area does
not depend on where in a cell a droplet lands.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipwake_cli.grid import Grid


@dataclass(frozen=True, eq=False)
class Landings:
    """Droplets of one ship that fell back onto the water.

    ids : (n,) int64 droplet ids; x_m, y_m : (n,) float64 world position of the splash, metres
    time_s : (n,) float64 time of the splash, seconds
    radii_m : (n,) float32 droplet radii, metres
    """

    ship: str
    ids: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    time_s: np.ndarray
    radii_m: np.ndarray

    @classmethod
    def empty(cls, ship: str) -> Landings:
        z = np.zeros(0, np.float64)
        return cls(ship, np.zeros(0, np.int64), z, z.copy(), z.copy(), np.zeros(0, np.float32))

    def __len__(self) -> int:
        return int(self.time_s.shape[0])


def splash_weight(age_s: np.ndarray, fade_s: float) -> np.ndarray:
    """Strength of a splash ``age_s`` after it landed: 1 at landing, 0 from ``fade_s`` on."""
    age = np.asarray(age_s, dtype=np.float64)
    if fade_s <= 0.0:
        return np.zeros_like(age)
    return np.where((age >= 0.0) & (age < fade_s), 1.0 - age / fade_s, 0.0)


def splat_area_m2(
    grid: Grid, x_m: np.ndarray, y_m: np.ndarray, area_m2: np.ndarray, half_width_m: float
) -> np.ndarray:
    """Sum areas onto the grid with a normalised tent kernel: (ny, nx) float64, m^2 per cell.

    Area falling outside the grid is dropped.
    """
    out = np.zeros(grid.ny * grid.nx, np.float64)
    if len(x_m) == 0:
        return out.reshape(grid.shape)
    r0, c0, offsets, wr, wc, norm = _tents(grid, x_m, y_m, half_width_m)
    from shipwake_cli.physics.spray.foam_kernels import add_terms

    area = np.ascontiguousarray(area_m2, np.float64)
    add_terms(r0, c0, offsets, np.array(wr), np.array(wc), area, norm, grid.ny, grid.nx, out)
    return out.reshape(grid.shape)


def _tents(grid: Grid, x_m: np.ndarray, y_m: np.ndarray, half_width_m: float) -> tuple:
    """Each point's tent weights along rows and columns at its cell's offsets, and their
    normalisation: r0, c0 (n,), offsets (k,), weights per offset, norm (n,)."""
    row, col = grid.fractional_index(x_m, y_m)
    hw = max(1.0, half_width_m / grid.cell_size_m)
    m = int(np.ceil(hw))
    r0 = np.floor(row).astype(np.int64)
    c0 = np.floor(col).astype(np.int64)
    offsets = np.arange(-m, m + 2)
    wr = [np.clip(1.0 - np.abs(row - (r0 + d)) / hw, 0.0, None) for d in offsets]
    wc = [np.clip(1.0 - np.abs(col - (c0 + d)) / hw, 0.0, None) for d in offsets]
    return r0, c0, offsets, wr, wc, sum(wr) * sum(wc)


def splat_area_m2_numpy(
    grid: Grid, x_m: np.ndarray, y_m: np.ndarray, area_m2: np.ndarray, half_width_m: float
) -> np.ndarray:
    """:func:`splat_area_m2` by numpy's operations (its definition: the terms in order,
    summed by ``np.bincount``)."""
    out = np.zeros(grid.ny * grid.nx, np.float64)
    if len(x_m) == 0:
        return out.reshape(grid.shape)
    r0, c0, offsets, wr, wc, norm = _tents(grid, x_m, y_m, half_width_m)
    flat, weights = [], []
    for dr, w_row in zip(offsets, wr, strict=True):
        r = r0 + dr
        for dc, w_col in zip(offsets, wc, strict=True):
            c = c0 + dc
            inside = (r >= 0) & (r < grid.ny) & (c >= 0) & (c < grid.nx) & (w_row * w_col > 0)
            flat.append(r[inside] * grid.nx + c[inside])
            weights.append((area_m2 * w_row * w_col / norm)[inside])
    out = np.bincount(np.concatenate(flat), np.concatenate(weights), minlength=out.size)
    return out.reshape(grid.shape)


def landing_foam(
    grid: Grid,
    landings: Landings,
    t_s: float,
    splash_radius_m: float,
    fade_s: float,
) -> np.ndarray:
    """Foam coverage from spray landings at time ``t_s``: (ny, nx) float32 in [0, 1).

    Each landing of age ``t_s - time_s`` in ``[0, fade_s)`` adds a patch of
    area ``pi r^2 (1 - age / fade_s)``; the coverage is ``1 - exp(-area / cell area)``.
    """
    weight = splash_weight(t_s - landings.time_s, fade_s)
    keep = weight > 0.0
    area = np.pi * splash_radius_m**2 * weight[keep]
    covered = splat_area_m2(grid, landings.x_m[keep], landings.y_m[keep], area, splash_radius_m)
    cell_area = grid.cell_size_m**2
    return (-np.expm1(-covered / cell_area)).astype(np.float32)


def add_landing_foam(
    foam: np.ndarray,
    grid: Grid,
    landings: list[Landings],
    t_s: float,
    splash_radius_m: float,
    fade_s: float,
) -> np.ndarray:
    """``foam`` with the landings of every ship added: (ny, nx) float32 in [0, 1].

    The splash areas of all ships add up to one area per cell, whose coverage
    ``1 - exp(-area / cell area)`` equals the union of each ship's coverage
    (``1 - prod(1 - c_i)``); it is computed on the box of cells the splashes
    reach and combined into ``foam`` there (elsewhere it is 0 and ``foam`` is
    left as it is).
    """
    weights = [splash_weight(t_s - lg.time_s, fade_s) for lg in landings]
    keep = [w > 0.0 for w in weights]
    x = np.concatenate([lg.x_m[k] for lg, k in zip(landings, keep, strict=True)] + [np.zeros(0)])
    y = np.concatenate([lg.y_m[k] for lg, k in zip(landings, keep, strict=True)] + [np.zeros(0)])
    if len(x) == 0:
        return foam
    area = (
        np.pi
        * splash_radius_m**2
        * np.concatenate([w[k] for w, k in zip(weights, keep, strict=True)])
    )
    row, col = grid.fractional_index(x, y)
    reach = int(np.ceil(max(1.0, splash_radius_m / grid.cell_size_m))) + 2
    r0 = max(int(np.floor(row.min())) - reach, 0)
    r1 = min(int(np.floor(row.max())) + reach + 1, grid.ny)
    c0 = max(int(np.floor(col.min())) - reach, 0)
    c1 = min(int(np.floor(col.max())) + reach + 1, grid.nx)
    if r0 >= r1 or c0 >= c1:
        return foam
    origin = (grid.origin_m[0] + c0 * grid.cell_m[0], grid.origin_m[1] + r0 * grid.cell_m[1])
    window = Grid(origin, grid.cell_m, (r1 - r0, c1 - c0))
    covered = splat_area_m2(window, x, y, area, splash_radius_m)
    coverage = (-np.expm1(-covered / grid.cell_size_m**2)).astype(np.float32)
    out = np.array(foam, dtype=np.float32, copy=True)
    out[r0:r1, c0:c1] = combine_foam(out[r0:r1, c0:c1], coverage)
    return out


def combine_foam(foam: np.ndarray, extra: np.ndarray) -> np.ndarray:
    """Union of two independent coverages: ``1 - (1 - a)(1 - b)``, float32."""
    return (1.0 - (1.0 - foam) * (1.0 - extra)).astype(np.float32)
