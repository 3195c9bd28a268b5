"""World -> USD stage geometry: axis conversion, the ocean grid mesh, hull proxies.

Plain numpy, no pxr: the USD writer hands these arrays to ``Vt``. The world
is right-handed and Z-up (x east, y north, z up, metres). A Y-up stage gets
(x, y, z) -> (x, z, -y): a rotation by -90 degrees about x (determinant +1),
so winding, normals and port/starboard survive; (x, z, y) would mirror them.
A Z-up stage keeps world coordinates as they are.
"""

from __future__ import annotations

import math

import numpy as np

from shipwake_cli.frame import SurfaceFields
from shipwake_cli.grid import Grid
from shipwake_cli.physics.motion import attitude_quaternion

UP_AXES = ("Y", "Z")

_WORLD_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
"""Rows map world (x, y, z) to Y-up stage (x, z, -y)."""


def _check_up_axis(up_axis: str) -> None:
    """Refuse an up axis that is not one of :data:`UP_AXES`."""
    if up_axis not in UP_AXES:
        raise ValueError(f"up_axis must be one of {UP_AXES}, got {up_axis!r}")


def world_to_stage_matrix(up_axis: str) -> np.ndarray:
    """(3, 3) rotation taking world vectors to stage vectors."""
    if up_axis == "Y":
        return _WORLD_TO_Y_UP.copy()
    _check_up_axis(up_axis)
    return np.eye(3)


def to_stage(vectors: np.ndarray, up_axis: str) -> np.ndarray:
    """World points or vectors (..., 3) in stage axes, float32 (..., 3)."""
    v = np.asarray(vectors, dtype=np.float32)
    _check_up_axis(up_axis)
    if up_axis == "Z":
        return np.ascontiguousarray(v)
    out = np.empty(v.shape, np.float32)
    out[..., 0] = v[..., 0]
    out[..., 1] = v[..., 2]
    out[..., 2] = -v[..., 1]
    return out


def heading_quat(heading_rad: float, up_axis: str) -> tuple[float, float, float, float]:
    """(real, i, j, k) of the rotation by ``heading_rad`` about the stage's up axis.

    In the world a ship turns about +z; the Y-up conversion is a rotation that
    takes +z to +Y, so the same turn is about +Y there, by the same angle.
    """
    half = 0.5 * float(heading_rad)
    c, s = math.cos(half), math.sin(half)
    return (c, 0.0, s, 0.0) if up_axis == "Y" else (c, 0.0, 0.0, s)


def attitude_quat(
    yaw_rad: float, pitch_rad: float, roll_rad: float, up_axis: str
) -> tuple[float, float, float, float]:
    """(real, i, j, k) in stage axes of the world attitude ``Rz(yaw) Ry(pitch) Rx(roll)``.

    The Y-up conversion M is a rotation, so the stage's rotation is ``M R M^T``:
    the same quaternion with its axis turned by M, (i, j, k) -> (i, k, -j).
    With pitch and roll zero this is :func:`heading_quat` of ``yaw_rad``.
    """
    _check_up_axis(up_axis)
    w, x, y, z = attitude_quaternion(yaw_rad, pitch_rad, roll_rad)
    return (w, x, z, 0.0 - y) if up_axis == "Y" else (w, x, y, z)


def grid_topology(shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """faceVertexCounts and faceVertexIndices of the quads between pixel centres.

    Vertex ``i * nx + j`` is pixel (row i, column j). Each quad runs
    (i, j) -> (i+1, j) -> (i+1, j+1) -> (i, j+1): south, east, north, which is
    counter-clockwise seen from above (rows run south), so normals point up.
    """
    ny, nx = shape
    if ny < 2 or nx < 2:
        raise ValueError(f"the ocean mesh needs at least 2 x 2 pixels, got {nx} x {ny}")
    idx = np.arange(ny * nx, dtype=np.int32).reshape(ny, nx)
    quads = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]], axis=-1)
    counts = np.full((ny - 1) * (nx - 1), 4, np.int32)
    return counts, np.ascontiguousarray(quads.reshape(-1))


def grid_st(shape: tuple[int, int]) -> np.ndarray:
    """(ny * nx, 2) float32 UVs: pixel centres of the domain image, v up (north).

    Vertex (i, j) gets u = (j + 0.5) / nx, v = 1 - (i + 0.5) / ny, so sampling
    an EXR of the world grid (row 0 = north = top) at st returns the vertex's
    own pixel; (0, 0) is the south-west corner of the domain's outer edge.
    """
    ny, nx = shape
    u = (np.arange(nx, dtype=np.float64) + 0.5) / nx
    v = 1.0 - (np.arange(ny, dtype=np.float64) + 0.5) / ny
    uu, vv = np.meshgrid(u, v)
    return np.ascontiguousarray(np.stack([uu, vv], axis=-1).reshape(-1, 2), dtype=np.float32)


def surface_points_world(grid: Grid, surface: SurfaceFields) -> np.ndarray:
    """(ny, nx, 3) float64 world positions of the displaced ocean vertices."""
    return np.stack(_surface_components(grid, surface), axis=-1)


def _surface_components(
    grid: Grid, surface: SurfaceFields
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World x, y, z of the displaced vertices: three (ny, nx) float64 arrays."""
    x = grid.x_m()[None, :] + surface.dx
    y = grid.y_m()[:, None] + surface.dy
    return x, y, surface.height.astype(np.float64)


def _unit_gradient(a: np.ndarray, axis: int) -> np.ndarray:
    """``np.gradient(a, axis=axis)`` of a 2-D array (unit spacing), written without its overhead.

    Interior ``(a[k+1] - a[k-1]) / 2``, edges one-sided; the same operations
    in the same order, so the same bits.
    """
    b = np.moveaxis(a, axis, 0)
    out = np.empty_like(a)
    o = np.moveaxis(out, axis, 0)
    if b.shape[0] < 2:
        raise ValueError("a gradient needs at least 2 points along the axis")
    np.subtract(b[2:], b[:-2], out=o[1:-1])
    o[1:-1] /= 2.0
    np.subtract(b[1], b[0], out=o[0])
    np.subtract(b[-1], b[-2], out=o[-1])
    return out


def _cross_component(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """``a * b - c * d`` with one temporary."""
    out = a * b
    out -= c * d
    return out


def _normal_components(
    x: np.ndarray, y: np.ndarray, z: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit normals (float64 components) of the displaced grid with vertices (x, y, z)."""
    ax, ay, az = (_unit_gradient(c, 1) for c in (x, y, z))
    bx, by, bz = (-_unit_gradient(c, 0) for c in (x, y, z))
    nx = _cross_component(ay, bz, az, by)
    ny = _cross_component(az, bx, ax, bz)
    nz = _cross_component(ax, by, ay, bx)
    length = nx * nx
    length += ny * ny
    length += nz * nz
    np.sqrt(length, out=length)
    flat = ~(length > 0)
    if not flat.any():
        for c in (nx, ny, nz):
            c /= length
        return nx, ny, nz
    length[flat] = 1.0
    out = []
    for c, fill in ((nx, 0.0), (ny, 0.0), (nz, 1.0)):
        c /= length
        c[flat] = fill
        out.append(c)
    return out[0], out[1], out[2]


def vertex_normals_world(points_world: np.ndarray) -> np.ndarray:
    """(ny, nx, 3) float32 unit normals of a displaced grid (central differences).

    Tangents along columns (east) and against rows (north): their cross
    product points up for an undisturbed sea.
    """
    p = points_world
    parts = _normal_components(p[..., 0], p[..., 1], p[..., 2])
    return np.stack(parts, axis=-1).astype(np.float32)


def _stage_vectors(
    components: tuple[np.ndarray, np.ndarray, np.ndarray], up_axis: str
) -> np.ndarray:
    """(n, 3) float32 stage vectors from world x, y, z component arrays (any equal shapes)."""
    x, y, z = components
    _check_up_axis(up_axis)
    out = np.empty((x.size, 3), np.float32)
    out[:, 0] = x.reshape(-1)
    if up_axis == "Z":
        out[:, 1] = y.reshape(-1)
        out[:, 2] = z.reshape(-1)
    else:
        out[:, 1] = z.reshape(-1)
        np.negative(y.reshape(-1), out=out[:, 2], casting="same_kind")
    return out


def ocean_stage_arrays(
    grid: Grid, surface: SurfaceFields, up_axis: str
) -> tuple[np.ndarray, np.ndarray]:
    """The ocean mesh's points and vertex normals in stage axes: two (ny * nx, 3) float32.

    The bits of :func:`ocean_stage_arrays_numpy` (the same values as
    ``to_stage(surface_points_world(...))`` and ``to_stage(vertex_normals_world(...))``),
    in one compiled pass without its whole-grid float64 temporaries.
    """
    _check_up_axis(up_axis)
    from shipwake_cli.io.usd_geometry_kernels import mesh_arrays  # numba starts on first use

    n = grid.shape[0] * grid.shape[1]
    points, normals = np.empty((n, 3), np.float32), np.empty((n, 3), np.float32)
    fields = (np.ascontiguousarray(getattr(surface, k)) for k in ("dx", "dy", "height"))
    mesh_arrays(grid.x_m(), grid.y_m(), *fields, up_axis == "Y", points, normals)
    return points, normals


def ocean_stage_arrays_numpy(
    grid: Grid, surface: SurfaceFields, up_axis: str
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`ocean_stage_arrays` by numpy operations on whole arrays: its definition (the
    tests compare the compiled pass with it)."""
    x, y, z = _surface_components(grid, surface)
    points = _stage_vectors((x, y, z), up_axis)
    normals = [c.astype(np.float32) for c in _normal_components(x, y, z)]
    return points, _stage_vectors((normals[0], normals[1], normals[2]), up_axis)


def extent_of(points: np.ndarray, pad: np.ndarray | float = 0.0) -> np.ndarray:
    """(2, 3) float32 axis-aligned box of (n, 3) points, widened by ``pad`` per point."""
    if len(points) == 0:
        return np.zeros((2, 3), np.float32)
    if np.ndim(pad) == 0 and float(pad) == 0.0:
        # min and max are exact, so no float64 copy is needed for the same box; each
        # column reduced on its own (a reduction down the rows of (n, 3) strides badly)
        lo = [points[:, i].min() for i in range(points.shape[1])]
        hi = [points[:, i].max() for i in range(points.shape[1])]
        return np.array([lo, hi], dtype=np.float32)
    p = np.asarray(points, np.float64)
    r = np.asarray(pad, np.float64).reshape(-1, 1) if np.ndim(pad) else float(pad)
    lo = (p - r).min(axis=0)
    hi = (p + r).max(axis=0)
    return np.stack([lo, hi]).astype(np.float32)
