"""Normals of a displaced water surface.

A surface given as a vector displacement of a horizontal parameter plane,
``P(x, y) = (x + dx, y + dy, height)``, has the tangents
``T_x = dP/dx = (1 + d dx/dx, d dy/dx, d height/dx)`` and
``T_y = dP/dy = (d dx/dy, 1 + d dy/dy, d height/dy)``; its upward normal is
``T_x x T_y`` normalised. Without horizontal displacement this is
``(-dh/dx, -dh/dy, 1) / |.|``. Where the horizontal map folds (its Jacobian,
the normal's z before normalising, is negative) the normal points down, as
the folded sheet does.

The final surface is the ambient ocean plus the ship waves, so normals are
computed on the sum with :func:`surface_normals`, on the world grid.
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.threads import in_parallel, row_blocks


def normals_from_tangents(
    tangent_x: tuple[np.ndarray, np.ndarray, np.ndarray],
    tangent_y: tuple[np.ndarray, np.ndarray, np.ndarray],
) -> np.ndarray:
    """Unit normals ``T_x x T_y / |T_x x T_y|``: (..., 3) float32 from two (x, y, z) tangents
    (a tangent without a length, or NaN, gives z = 1). Six (N, M) float32 arrays are
    taken by a compiled pass, row blocks on threads, with the bits of
    :func:`normals_numpy`."""
    parts = [*tangent_x, *tangent_y]
    shape = np.shape(parts[0])
    if len(shape) != 2 or any(
        not (isinstance(p, np.ndarray) and p.dtype == np.float32 and p.shape == shape)
        for p in parts
    ):
        return normals_numpy(tangent_x, tangent_y)
    from shipwake_cli.physics.ocean.surface_kernels import unit_normals

    out = np.empty((*shape, 3), np.float32)
    in_parallel(lambda b: unit_normals(*parts, *b, out), row_blocks(shape[0]))
    return out


def normals_numpy(
    tangent_x: tuple[np.ndarray, np.ndarray, np.ndarray],
    tangent_y: tuple[np.ndarray, np.ndarray, np.ndarray],
) -> np.ndarray:
    """:func:`normals_from_tangents` by numpy's operations on any broadcastable tangents."""
    ax, ay, az = (np.asarray(c, dtype=np.float32) for c in tangent_x)
    bx, by, bz = (np.asarray(c, dtype=np.float32) for c in tangent_y)
    shape = np.broadcast_shapes(ax.shape, ay.shape, az.shape, bx.shape, by.shape, bz.shape)
    normal = np.empty((*shape, 3), np.float32)
    nx, ny, nz = normal[..., 0], normal[..., 1], normal[..., 2]
    np.multiply(ay, bz, out=nx)
    nx -= az * by
    np.multiply(az, bx, out=ny)
    ny -= ax * bz
    np.multiply(ax, by, out=nz)
    nz -= ay * bx
    length = nx * nx
    length += ny * ny
    length += nz * nz
    np.sqrt(length, out=length)
    ok = length > 0
    if ok.all():
        normal /= length[..., None]
        return normal
    normal /= np.where(ok, length, np.float32(1.0))[..., None]
    normal[..., 2] = np.where(ok, normal[..., 2], np.float32(1.0))
    return normal


def _grid_gradient(field: np.ndarray, grid: Grid) -> tuple[np.ndarray, np.ndarray]:
    """(d/dx, d/dy) of a (ny, nx) field on the grid: central inside, one-sided at edges."""
    f = np.asarray(field, dtype=np.float32)
    ddx = np.zeros_like(f)
    ddy = np.zeros_like(f)
    if f.shape[1] > 1:
        ddx = np.gradient(f, grid.cell_m[0], axis=1)
    if f.shape[0] > 1:
        ddy = np.gradient(f, grid.cell_m[1], axis=0)
    return ddx, ddy


def surface_normals(
    grid: Grid, height_m: np.ndarray, dx_m: np.ndarray, dy_m: np.ndarray
) -> np.ndarray:
    """Vertex normals of the displaced surface on the world grid, world Z-up.

    grid : the world grid the fields live on (x east, y north, row 0 north)
    height_m, dx_m, dy_m : (ny, nx) vertical and horizontal displacement of
        each grid point, metres; the surface point of pixel (i, j) is
        ``(x_j + dx, y_i + dy, height)``
    Returns (ny, nx, 3) float32 unit vectors (x, y, z). Derivatives are
    second-order central differences (one-sided on the border).
    """
    hx, hy = _grid_gradient(height_m, grid)
    dxx, dxy = _grid_gradient(dx_m, grid)
    dyx, dyy = _grid_gradient(dy_m, grid)
    return normals_from_tangents((1.0 + dxx, dyx, hx), (dxy, 1.0 + dyy, hy))
