"""Swell on the world grid: regular waves evaluated exactly at every point, added to the tile.

A swell's wavelength is rarely a divisor of the ocean tile's edge, so it is
not put on the tile's lattice: each component (:class:`~shipwake_cli.physics.
wave_modes.SwellComponent`) is evaluated in closed form at every world grid
point, with the tile's choppy displacement convention (method.md pitfall 3,
:mod:`shipwake_cli.physics.ocean`): for ``a cos(theta)``,
``theta = k . x - w t + phase``,

    height = a cos(theta)
    d = -lambda a sin(theta) k / |k|                     (choppy displacement)
    d dx/dx = -lambda a cos(theta) kx^2 / |k|,  d dy/dy likewise with ky,
    d dx/dy = d dy/dx = -lambda a cos(theta) kx ky / |k|

The Jacobian entries are added to the tile's before its smaller eigenvalue
J- (and so the foam) is taken. The swell therefore goes wherever the world
grid goes (EXR maps, the USD ocean mesh, the spray's look-back), but not into
the periodic tile itself (the Blender Ocean-modifier cache), which must
repeat on the tile.
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.ocean.on_grid import (
    SURFACE_ROWS,
    OceanFields,
    ocean_height_on_grid,
    ocean_on_grid,
    tile_rows_on_grid,
)
from shipwake_cli.physics.ocean.tile import OceanTile, _j_minus, foam_from_j_minus
from shipwake_cli.physics.ocean.wave_modes import WaveModes


def _phasors(modes: WaveModes, x_m: np.ndarray, y_m: np.ndarray, t_s: float) -> np.ndarray:
    """``A_j exp(i (k_j . x - w_j t))`` on the separable grid: (n, ny, nx) complex128."""
    along_x = np.exp(1j * np.outer(modes.kx_rad_m, x_m))
    time = np.exp(-1j * modes.omega_rad_s * float(t_s)) * modes.amplitude_m
    along_y = np.exp(1j * np.outer(modes.ky_rad_m, y_m)) * time[:, None]
    return along_y[:, :, None] * along_x[:, None, :]


def swell_on_grid(
    modes: WaveModes, x_m: np.ndarray, y_m: np.ndarray, t_s: float, choppiness: float
) -> np.ndarray:
    """Height, dx, dy, d dx/dx, d dy/dy, d dx/dy of the swell: (6, ny, nx) float64.

    x_m : (nx,), y_m : (ny,) world coordinates of the grid, m
    """
    ny, nx = len(y_m), len(x_m)
    out = np.zeros((6, ny, nx))
    k = modes.k_rad_m
    for j in range(len(modes)):  # a handful of swell components, each a whole grid
        wave = _phasors(_one(modes, j), x_m, y_m, t_s)[0]
        c, s = wave.real, wave.imag
        ux, uy = modes.kx_rad_m[j] / k[j], modes.ky_rad_m[j] / k[j]
        lam_k = choppiness * k[j]
        out[0] += c
        out[1] -= choppiness * ux * s
        out[2] -= choppiness * uy * s
        out[3] -= lam_k * ux * ux * c
        out[4] -= lam_k * uy * uy * c
        out[5] -= lam_k * ux * uy * c
    return out


def swell_height_at(modes: WaveModes, x_m: np.ndarray, y_m: np.ndarray, t_s: float) -> np.ndarray:
    """The swell's height at the points (x_m[i], y_m[i]): (n,) float64.

    The same bits as :func:`swell_on_grid`'s height at those grid points (each
    mode's phasor is the same product, and the modes add in the same order),
    so a look-back that evaluates the sea at a few cells lands on the grid's sea.
    """
    out = np.zeros(len(x_m))
    for j in range(len(modes)):
        time = (
            np.exp(-1j * modes.omega_rad_s[j : j + 1] * float(t_s)) * modes.amplitude_m[j : j + 1]
        )
        along_y = np.exp(1j * (modes.ky_rad_m[j] * y_m)) * time[0]
        out += (along_y * np.exp(1j * (modes.kx_rad_m[j] * x_m))).real
    return out


def _one(modes: WaveModes, j: int) -> WaveModes:
    sl = slice(j, j + 1)
    return WaveModes(
        modes.kx_rad_m[sl], modes.ky_rad_m[sl], modes.omega_rad_s[sl], modes.amplitude_m[sl]
    )


def sea_on_grid(
    tile: OceanTile,
    swell: WaveModes,
    grid: Grid,
    t_s: float,
    *,
    antialias: bool = True,
    spectrum: np.ndarray | None = None,
    workers: int = -1,
) -> OceanFields:
    """The ambient sea with its swell on a world grid (the tile alone without swell).

    The tile is sampled as :func:`~shipwake_cli.physics.ocean.ocean_on_grid`
    samples it (:func:`~shipwake_cli.physics.ocean.tile_rows_on_grid`), its
    Jacobian entries rather than its J-, so that the swell's can be added
    before J- is taken.
    """
    if len(swell) == 0:
        return ocean_on_grid(
            tile, grid, t_s, antialias=antialias, spectrum=spectrum, workers=workers
        )
    p = tile.params
    x, y = grid.x_m(), grid.y_m()
    total = swell_on_grid(swell, x, y, t_s, p.choppiness)
    if tile.h0 is not None:
        rows = SURFACE_ROWS if p.choppiness > 0 else (0,)
        sampled = tile_rows_on_grid(
            tile, grid, t_s, rows, antialias=antialias, spectrum=spectrum, workers=workers
        )
        for i in range(len(rows)):
            total[i] += sampled[i]
    j_minus = _j_minus(1.0 + total[3], 1.0 + total[4], total[5])
    f32 = total[:3].astype(np.float32)
    foam = foam_from_j_minus(j_minus.astype(np.float32), p.foam_threshold, p.foam_fade)
    return OceanFields(f32[0], f32[1], f32[2], foam)


def sea_height_on_grid(
    tile: OceanTile,
    swell: WaveModes,
    grid: Grid,
    t_s: float,
    *,
    antialias: bool = True,
    workers: int = -1,
) -> np.ndarray:
    """The height of :func:`sea_on_grid` alone, (ny, nx) float32."""
    height = ocean_height_on_grid(tile, grid, t_s, antialias=antialias, workers=workers)
    if len(swell) == 0:
        return height
    waves = swell_on_grid(swell, grid.x_m(), grid.y_m(), t_s, 0.0)[0]
    return (height + waves).astype(np.float32)
