"""Hull meshes: load a ship's hull with trimesh and measure it at the waterline.

Conventions (the ship frame, the same for the wave model, the spray emitters
and the USD writer):

* x forward (the bow toward +x), y to port, z up; right-handed; metres.
* The waterline is the plane z = 0; the hull's draught is below it.
* The origin is the ship's reference point, the point that follows the track.
  By default (``recentre=True``) the loader puts it at the middle of the
  waterline: halfway between the waterline's bow and stern ends, and halfway
  across its beam, so the bow is at x = +L/2.

A mesh file carries its own axes. OBJ, STL and PLY carry no convention; they are
read as Z-up with the bow toward +x unless told otherwise. glTF (.glb, .gltf) is
Y-up with the front toward +Z by specification (glTF 2.0, "Coordinate System
and Units"), so its default is ``up_axis="+y"``, ``forward_axis="+z"``; the file's
+X is then port. ``unit_scale`` converts file units to metres (0.01 for a file in
centimetres, 0.3048 in feet), and ``waterline_z_m`` is the waterline's height in
the file's up direction, in metres after scaling.

Waterline length and beam are the extents of the section at z = 0 along x and
y (not the mesh bounds, which include the superstructure and the bulb);
draught is the depth of the lowest point below the waterline. A mesh whose
axes or units make no sense (no waterline crossing, beam greater than length,
draught greater than length, a length outside 0.5 to 600 m, no faces) is
refused with :class:`HullMeshError`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from shipwake_cli import faults
from shipwake_cli.frame import HullMesh
from shipwake_cli.physics.hull import HullDims

AXES = {
    "+x": (1.0, 0.0, 0.0),
    "-x": (-1.0, 0.0, 0.0),
    "+y": (0.0, 1.0, 0.0),
    "-y": (0.0, -1.0, 0.0),
    "+z": (0.0, 0.0, 1.0),
    "-z": (0.0, 0.0, -1.0),
}
"""Axis names accepted for ``up_axis`` and ``forward_axis``."""

SUFFIXES = (".obj", ".stl", ".ply", ".glb", ".gltf")
"""Mesh formats the loader reads."""

LENGTH_RANGE_M = (0.5, 600.0)
"""Plausible waterline lengths; outside this the units are probably wrong."""


class HullMeshError(ValueError):
    """A hull mesh that cannot be read or whose axes or units make no sense."""


@dataclass(frozen=True, eq=False)
class LoadedHull:
    """A hull in the ship frame (x forward, y to port, z up, metres, waterline z = 0).

    vertices_m : (V, 3) float64 vertex positions, metres
    faces : (F, 3) int64 triangle vertex indices
    dims : waterline length, beam and draught measured on the mesh
    waterline_m : (K, 2) the longest waterline loop, (x, y) metres, closed (first = last)
    source : the file it came from, or "proxy"
    """

    vertices_m: np.ndarray
    faces: np.ndarray
    dims: HullDims
    waterline_m: np.ndarray
    source: str

    @property
    def mesh(self) -> LoadedHull:
        """The hull as the writers and the preview take it (float32 vertices, int32 faces)."""
        return HullMesh(self.vertices_m.astype(np.float32), self.faces.astype(np.int32))

    @property
    def bow_x_m(self) -> float:
        """x of the waterline's forward end, metres."""
        return float(self.waterline_m[:, 0].max())

    @property
    def stern_x_m(self) -> float:
        """x of the waterline's aft end, metres."""
        return float(self.waterline_m[:, 0].min())


def default_axes(path: str | Path) -> tuple[str, str]:
    """(up_axis, forward_axis) a file is read with by default."""
    if Path(path).suffix.lower() in (".glb", ".gltf"):
        return "+y", "+z"
    return "+z", "+x"


def axis_matrix(up_axis: str, forward_axis: str) -> np.ndarray:
    """The rotation taking file coordinates to the ship frame: rows = ship x, y, z."""
    for name in (up_axis, forward_axis):
        if name not in AXES:
            raise HullMeshError(f"unknown axis {name!r}: use one of {', '.join(AXES)}")
    up, fwd = np.array(AXES[up_axis]), np.array(AXES[forward_axis])
    if abs(float(up @ fwd)) > 0.5:
        raise HullMeshError(f"up_axis {up_axis} and forward_axis {forward_axis} are parallel")
    return np.stack([fwd, np.cross(up, fwd), up])


def _read(path: Path) -> trimesh.Trimesh:
    if path.suffix.lower() not in SUFFIXES:
        raise HullMeshError(f"{path}: unsupported hull format (use {', '.join(SUFFIXES)})")
    if not path.is_file():
        raise HullMeshError(f"{path}: no such file")
    try:
        mesh = trimesh.load(str(path), force="mesh")
    except OSError as exc:
        raise HullMeshError(f"{path}: cannot read: {faults.cause_of(exc)}") from exc
    except Exception as exc:  # trimesh raises many types on bad input
        kind = path.suffix.lower().lstrip(".").upper()
        why = faults.library_messages(exc)[0].splitlines()[0]
        raise HullMeshError(f"{path}: not a readable {kind} mesh (trimesh: {why})") from exc
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise HullMeshError(f"{path}: the file holds no triangles")
    return mesh


def _section_points(mesh: trimesh.Trimesh) -> list[np.ndarray]:
    """The waterline loops (each (k, 3)) of a mesh already in the ship frame."""
    span = float(np.ptp(mesh.vertices, axis=0).max())
    for z in (0.0, -1e-7 * span, 1e-7 * span):
        section = mesh.section(plane_origin=[0.0, 0.0, z], plane_normal=[0.0, 0.0, 1.0])
        if section is not None and len(section.vertices):
            return [np.asarray(d) for d in section.discrete]
    return []


def measure(
    mesh: trimesh.Trimesh, source: str = "mesh", plausible: bool = True
) -> tuple[HullDims, np.ndarray]:
    """Waterline length, beam and draught of a ship-frame mesh, and its longest loop.

    Raises :class:`HullMeshError` where the numbers make no sense; with
    ``plausible`` also where they suggest wrong units or axes (a mesh read from
    a file; not a proxy built from the scenario's own numbers, which may be a
    pressure patch as wide as it is long).
    """
    v = np.asarray(mesh.vertices)
    if len(mesh.faces) == 0 or not np.all(np.isfinite(v)):
        raise HullMeshError(f"{source}: degenerate mesh (no faces or non-finite vertices)")
    zmin, zmax = float(v[:, 2].min()), float(v[:, 2].max())
    loops = _section_points(mesh) if zmin < 0.0 < zmax else []
    if not loops:
        where = "above" if zmin >= 0.0 else "below" if zmax <= 0.0 else "around"
        raise HullMeshError(
            f"{source}: the hull does not cross the waterline z = 0 (it lies {where} it, "
            f"z from {zmin:.3g} to {zmax:.3g} m): check up_axis, waterline_z and unit_scale"
        )
    pts = np.concatenate(loops)
    length = float(np.ptp(pts[:, 0]))
    beam = float(np.ptp(pts[:, 1]))
    draft = -zmin
    if plausible:
        _check_dims(source, length, beam, draft)
    loop = max(loops, key=lambda p: float(np.ptp(p[:, 0])))
    return HullDims(length, beam, draft), loop[:, :2]


def _check_dims(source: str, length: float, beam: float, draft: float) -> None:
    lo, hi = LENGTH_RANGE_M
    if not lo <= length <= hi:
        raise HullMeshError(
            f"{source}: waterline length {length:.4g} m is outside {lo:g} to {hi:g} m: "
            "set unit_scale (e.g. 0.01 for centimetres, 0.001 for millimetres)"
        )
    if beam <= 0.0 or beam > length:
        raise HullMeshError(
            f"{source}: waterline beam {beam:.4g} m exceeds its length {length:.4g} m: "
            "forward_axis probably points across the hull"
        )
    if draft > length:
        raise HullMeshError(
            f"{source}: draught {draft:.4g} m exceeds the waterline length {length:.4g} m: "
            "up_axis probably points along the hull"
        )


def load_hull(
    path: str | Path,
    *,
    up_axis: str | None = None,
    forward_axis: str | None = None,
    unit_scale: float = 1.0,
    waterline_z_m: float = 0.0,
    recentre: bool = True,
) -> LoadedHull:
    """Read a hull mesh into the ship frame and measure it (see the module doc).

    path : .obj, .stl, .ply, .glb or .gltf
    up_axis, forward_axis : the file's up and bow directions ("+x" ... "-z");
        None: the format's default (:func:`default_axes`)
    unit_scale : metres per file unit, > 0
    waterline_z_m : height of the waterline in the file's up direction, metres
    recentre : move the origin to the middle of the waterline
    """
    path = Path(path)
    if not (np.isfinite(unit_scale) and unit_scale > 0.0):
        raise HullMeshError(f"{path}: unit_scale must be a positive number, got {unit_scale}")
    default_up, default_fwd = default_axes(path)
    rot = axis_matrix(up_axis or default_up, forward_axis or default_fwd)
    mesh = _read(path)
    vertices = np.asarray(mesh.vertices, dtype=np.float64) @ rot.T * unit_scale
    vertices[:, 2] -= waterline_z_m
    ship = trimesh.Trimesh(vertices, np.asarray(mesh.faces), process=False)
    dims, loop = measure(ship, str(path))
    if recentre:
        centre = 0.5 * (loop.min(axis=0) + loop.max(axis=0))
        vertices[:, :2] -= centre
        loop = loop - centre
    faces = np.asarray(mesh.faces, dtype=np.int64)
    return LoadedHull(vertices, faces, dims, _closed(loop), str(path))


def _closed(loop: np.ndarray) -> np.ndarray:
    if len(loop) and not np.allclose(loop[0], loop[-1]):
        return np.concatenate([loop, loop[:1]])
    return loop


def _proxy_points(dims: HullDims, freeboard_m: float, stations: int, levels: int) -> np.ndarray:
    """Points of the proxy hull: pointed bow, full stern, elliptic sections, wall sides."""
    u = np.linspace(-1.0, 1.0, stations)
    half = 0.5 * dims.beam_m * np.where(u >= 0.0, 1.0 - u * u, np.sqrt(1.0 - u**6))
    phi = np.linspace(0.0, 0.5 * np.pi, levels)
    z = np.concatenate([-dims.draft_m * np.cos(phi), [freeboard_m]])
    width = np.concatenate([np.sin(phi), [1.0]])
    x = np.broadcast_to(0.5 * dims.length_m * u[:, None], (stations, len(z)))
    y = half[:, None] * width[None, :]
    zz = np.broadcast_to(z[None, :], x.shape)
    pts = np.stack([x, y, zz], axis=-1).reshape(-1, 3)
    return np.concatenate([pts, pts * [1.0, -1.0, 1.0]])


def proxy_hull(
    dims: HullDims, freeboard_m: float | None = None, stations: int = 33, levels: int = 9
) -> LoadedHull:
    """A closed, convex stand-in hull with exactly the given length, beam and draught.

    Waterline: a parabolic bow (half-width (B/2)(1 - u^2), u = 2x/L forward) and a
    full stern ((B/2) sqrt(1 - u^6) aft); sections are half-ellipses down to the
    draught; the sides rise vertically to ``freeboard_m`` (default 0.8 draught,
    at least 0.3 m) and are closed by a flat deck. Origin mid-waterline.
    """
    freeboard = max(0.8 * dims.draft_m, 0.3) if freeboard_m is None else freeboard_m
    if not freeboard > 0.0:
        raise ValueError(f"proxy_hull: freeboard_m must be > 0, got {freeboard_m}")
    mesh = trimesh.convex.convex_hull(_proxy_points(dims, freeboard, stations, levels))
    _, loop = measure(mesh, "proxy hull", plausible=False)
    return LoadedHull(
        np.asarray(mesh.vertices, dtype=np.float64),
        np.asarray(mesh.faces, dtype=np.int64),
        dims,
        _closed(loop),
        "proxy",
    )
