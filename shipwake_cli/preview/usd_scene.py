"""Ships and spray read back from a run's USD stage, for previews of an output folder.

Layout read (what the USD writer authors):

* ``/World/Ships/<name>``: an Xformable per ship whose (time-sampled)
  transform puts the ship frame (x forward, y to port, z up) in the world;
  any ``Mesh`` under it is the hull. Without a mesh, the ship's bounding box
  (if it has one) sizes a proxy hull; otherwise a 100 m proxy is drawn.
* ``/World/Spray/<name>``: a ``PointInstancer`` whose ``positions`` (and
  ``ids``, ``velocities`` if authored) are the ship's droplets.

Time code = frame number. The stage's ``upAxis`` and ``metersPerUnit`` are
honoured: a Y-up stage's (X, Y, Z) is the Z-up world's (X, -Z, Y).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from shipwake_cli import faults
from shipwake_cli.errors import RunError
from shipwake_cli.frame import HullMesh, ShipMotion, ShipState, SprayParticles
from shipwake_cli.physics.motion import euler_from_matrix
from shipwake_cli.preview.hulls import proxy_hull

SHIPS_PATH = "/World/Ships"
SPRAY_PATH = "/World/Spray"


def fan_triangles(counts: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """(m, 3) triangles of polygons given as USD faceVertexCounts / faceVertexIndices."""
    counts = np.asarray(counts, np.int64)
    indices = np.asarray(indices, np.int64)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    n_tris = np.maximum(counts - 2, 0)
    first = np.repeat(starts, n_tris)
    k = np.arange(int(n_tris.sum())) - np.repeat(np.cumsum(n_tris) - n_tris, n_tris) + 1
    return np.column_stack([indices[first], indices[first + k], indices[first + k + 1]])


class UsdScene:
    """A run's USD stage, opened once; everything returned is Z-up metres."""

    def __init__(self, path: Path, fps: float) -> None:
        from pxr import Usd, UsdGeom

        self.Usd, self.UsdGeom = Usd, UsdGeom
        self.fps = fps
        with faults.reported(path, "read"):
            self.stage = Usd.Stage.Open(str(path))
        if self.stage is None:
            raise RunError(f"{path}: cannot open this USD stage")
        self.y_up = UsdGeom.GetStageUpAxis(self.stage) == UsdGeom.Tokens.y
        self.metres = float(UsdGeom.GetStageMetersPerUnit(self.stage))
        self.ships = self._children(SHIPS_PATH)
        self.sprays = self._children(SPRAY_PATH)

    def _children(self, path: str) -> list[Any]:
        prim = self.stage.GetPrimAtPath(path)
        return list(prim.GetChildren()) if prim and prim.IsValid() else []

    def to_world(self, xyz: np.ndarray, scale: bool = True) -> np.ndarray:
        """(n, 3) stage coordinates -> Z-up world metres."""
        v = np.asarray(xyz, np.float64).reshape(-1, 3)
        if self.y_up:
            v = np.column_stack([v[:, 0], -v[:, 2], v[:, 1]])
        return v * self.metres if scale else v

    def _matrix(self, prim: Any, frame: float) -> np.ndarray:
        m = self.UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(self.Usd.TimeCode(frame))
        return np.array(m, dtype=np.float64)

    def _place(self, prim: Any, frame: float) -> tuple[np.ndarray, np.ndarray]:
        """World position (metres) and attitude (3, 3, world axes) of a ship at a time code."""
        m = self._matrix(prim, frame)  # row vectors: p' = p @ m
        position = self.to_world(m[3, :3])[0]
        world_axes = np.eye(3)
        if self.y_up:  # the world axes as stage rows: (x, y, z) -> (x, z, -y)
            world_axes = np.column_stack([world_axes[:, 0], world_axes[:, 2], -world_axes[:, 1]])
        carried = self.to_world(world_axes @ m[:3, :3], scale=False)  # rows: R's columns
        return position, carried.T

    def _velocity(self, prim: Any, frame: int) -> np.ndarray:
        """Central difference over one frame, one-sided at the ends of the time samples."""
        samples = self.UsdGeom.Xformable(prim).GetTimeSamples()
        if len(samples) < 2:
            return np.zeros(3)
        t0 = min(max(frame - 0.5, samples[0]), samples[-1])
        t1 = max(min(frame + 0.5, samples[-1]), samples[0])
        if t1 - t0 < 1e-9:
            return np.zeros(3)
        before, _ = self._place(prim, t0)
        after, _ = self._place(prim, t1)
        return (after - before) * self.fps / (t1 - t0)

    def ship_states(self, frame: int) -> tuple[ShipState, ...]:
        """Each ship's pose: heading and yaw in the heading, heave, roll and pitch in the motion."""
        states = []
        for prim in self.ships:
            if not prim.IsA(self.UsdGeom.Xformable):
                continue
            position, attitude = self._place(prim, frame)
            velocity = self._velocity(prim, frame)
            yaw, pitch, roll = euler_from_matrix(attitude)
            states.append(
                ShipState(
                    prim.GetName(),
                    (float(position[0]), float(position[1])),
                    yaw,
                    (float(velocity[0]), float(velocity[1])),
                    ShipMotion(heave_m=float(position[2]), roll_rad=roll, pitch_rad=pitch),
                )
            )
        return tuple(states)

    def spray(self, frame: int) -> tuple[SprayParticles, ...]:
        out = []
        tc = self.Usd.TimeCode(frame)
        for prim in self.sprays:
            instancer = self.UsdGeom.PointInstancer(prim)
            if not instancer:
                continue
            positions = instancer.GetPositionsAttr().Get(tc)
            if positions is None or len(positions) == 0:
                out.append(SprayParticles.empty(prim.GetName()))
                continue
            local = np.asarray(positions, np.float64)
            m = self._matrix(prim, frame)
            world = self.to_world(local @ m[:3, :3] + m[3, :3]).astype(np.float32)
            n = len(world)
            ids = instancer.GetIdsAttr().Get(tc)
            ids = np.asarray(ids, np.int64) if ids is not None and len(ids) == n else np.arange(n)
            zeros = np.zeros((n, 3), np.float32)
            out.append(SprayParticles(prim.GetName(), ids, world, zeros, np.zeros(n, np.float32)))
        return tuple(out)

    def hulls(self) -> dict[str, HullMesh]:
        """Each ship's hull: its meshes, else a proxy sized by its bounding box."""
        hulls = {}
        for prim in self.ships:
            mesh = self._hull_mesh(prim)
            hulls[prim.GetName()] = mesh if mesh is not None else self._hull_box(prim)
        return hulls

    def _hull_mesh(self, ship: Any) -> HullMesh | None:
        UsdGeom = self.UsdGeom
        tc = self.Usd.TimeCode.EarliestTime()
        cache = UsdGeom.XformCache(tc)
        vertices, faces, offset = [], [], 0
        for prim in self.Usd.PrimRange(ship):
            if not prim.IsA(UsdGeom.Mesh):
                continue
            mesh = UsdGeom.Mesh(prim)
            points = mesh.GetPointsAttr().Get(tc)
            counts = mesh.GetFaceVertexCountsAttr().Get(tc)
            indices = mesh.GetFaceVertexIndicesAttr().Get(tc)
            if points is None or counts is None or indices is None or len(points) == 0:
                continue
            rel, _ = cache.ComputeRelativeTransform(prim, ship)
            m = np.array(rel, dtype=np.float64)
            local = np.asarray(points, np.float64) @ m[:3, :3] + m[3, :3]
            vertices.append(self.to_world(local))
            faces.append(fan_triangles(np.asarray(counts), np.asarray(indices)) + offset)
            offset += len(local)
        if not vertices:
            return None
        return HullMesh(
            np.concatenate(vertices).astype(np.float32), np.concatenate(faces).astype(np.int32)
        )

    def _hull_box(self, ship: Any) -> HullMesh:
        UsdGeom = self.UsdGeom
        purposes = [UsdGeom.Tokens.default_, UsdGeom.Tokens.render, UsdGeom.Tokens.proxy]
        cache = UsdGeom.BBoxCache(self.Usd.TimeCode.EarliestTime(), purposes, True)
        box = cache.ComputeUntransformedBound(ship).ComputeAlignedRange()
        if box.IsEmpty():
            return proxy_hull(100.0, 15.0, 5.0, 5.0)
        corners = self.to_world(np.array([box.GetMin(), box.GetMax()]))
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        size = hi - lo
        return proxy_hull(max(size[0], 1.0), max(size[1], 0.5), max(-lo[2], 0.1), max(hi[2], 0.1))
