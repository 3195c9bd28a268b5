"""The USD writer through the round-trip base: single stage and clips, Y-up and Z-up."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pxr import Usd, UsdGeom

from shipwake_cli import check_usd
from shipwake_cli.io import usd_clips
from shipwake_cli.io.context import RunContext
from shipwake_cli.io.usd_assemble import assemble
from shipwake_cli.io.writers import WRITERS
from tests.io.roundtrip import WriterRoundTrip, make_scenario, synthetic_frame

# Independent expectation of the Y-up conversion (conventions.md): (x, y, z) -> (x, z, -y).
TO_STAGE = {"Y": lambda p: np.stack([p[..., 0], p[..., 2], -p[..., 1]], -1), "Z": lambda p: p}


def world_vertices(frame):
    x, y = frame.grid.mesh_m()
    s = frame.surface
    return np.stack([x + s.dx, y + s.dy, s.height], -1).reshape(-1, 3)


def rot_z(h):
    c, s = np.cos(h), np.sin(h)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


class UsdRoundTrip(WriterRoundTrip):
    kind = "usd"
    up = "Y"
    clips = False
    spray_as = "instancer"

    @property
    def outputs(self):  # type: ignore[override]
        return (
            "exr: {enabled: false}\n"
            f"usd: {{path: scene.usdc, up_axis: {self.up}, clips: {str(self.clips).lower()}, "
            f"spray_as: {self.spray_as}}}\n"
        )

    def read_back(self, ctx, frame):
        return usd_clips.open_fresh(ctx.outdir / "scene.usdc")

    def compare(self, original, stage, ctx):
        t = Usd.TimeCode(original.frame)
        to_stage = TO_STAGE[self.up]
        mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/World/Ocean"))
        points = np.asarray(mesh.GetPointsAttr().Get(t))
        np.testing.assert_allclose(points, to_stage(world_vertices(original)), atol=2e-4)
        extent = np.asarray(mesh.GetExtentAttr().Get(t))
        np.testing.assert_allclose(extent, [points.min(0), points.max(0)], atol=1e-5)
        normals = np.asarray(mesh.GetNormalsAttr().Get(t))
        np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)
        up = np.array([0, 1, 0] if self.up == "Y" else [0, 0, 1])
        assert (normals @ up).min() > 0.5  # the synthetic sea is gentle
        pv = UsdGeom.PrimvarsAPI(mesh)
        for name in ("wake", "foam"):
            got = np.asarray(pv.GetPrimvar(name).Get(t))
            np.testing.assert_array_equal(got, getattr(original.surface, name).reshape(-1))
        self._compare_ships(original, stage, t)
        self._compare_spray(original, stage, t)

    def _compare_ships(self, original, stage, t):
        to_stage = TO_STAGE[self.up]
        for ship in original.ships:
            xform = UsdGeom.Xformable(stage.GetPrimAtPath(f"/World/Ships/{ship.name}"))
            local = np.asarray(
                UsdGeom.Mesh(stage.GetPrimAtPath(f"/World/Ships/{ship.name}/{ship.name}_hull"))
                .GetPointsAttr()
                .Get(t)
            )
            m = np.asarray(xform.ComputeLocalToWorldTransform(t))  # row-vector convention
            placed = np.c_[local, np.ones(len(local))] @ m
            # the hull in the ship frame: stage axes back to world axes (C^3 = C^-1)
            ship_frame = to_stage(to_stage(to_stage(local)))
            expected = ship_frame @ rot_z(ship.heading_rad).T + [*ship.position_m, 0.0]
            np.testing.assert_allclose(placed[:, :3], to_stage(expected), atol=1e-3)

    def _compare_spray(self, original, stage, t):
        to_stage = TO_STAGE[self.up]
        for spray in original.spray:
            prim = stage.GetPrimAtPath(f"/World/Spray/{spray.ship}")
            if self.spray_as == "points":
                pts = UsdGeom.Points(prim)
                pos, vel = pts.GetPointsAttr().Get(t), pts.GetVelocitiesAttr().Get(t)
                np.testing.assert_allclose(
                    np.asarray(pts.GetWidthsAttr().Get(t)), 2 * spray.radii_m
                )
            else:
                inst = UsdGeom.PointInstancer(prim)
                pos, vel = inst.GetPositionsAttr().Get(t), inst.GetVelocitiesAttr().Get(t)
                scales = np.asarray(inst.GetScalesAttr().Get(t))
                np.testing.assert_allclose(scales, np.repeat(spray.radii_m[:, None], 3, 1))
                orient = inst.GetOrientationsAttr().Get(t)
                assert len(orient) == len(spray) and all(q.GetReal() == 1 for q in orient)
                assert list(inst.GetProtoIndicesAttr().Get(t)) == [0] * len(spray)
                ids = np.asarray(inst.GetIdsAttr().Get(t))
                np.testing.assert_array_equal(ids, spray.ids)
            np.testing.assert_allclose(np.asarray(pos), to_stage(spray.positions_m), atol=1e-5)
            np.testing.assert_allclose(np.asarray(vel), to_stage(spray.velocities_mps), atol=1e-5)

    def test_stage_metadata(self, written):
        ctx, _, _ = written
        stage = self.read_back(ctx, 1)
        assert UsdGeom.GetStageUpAxis(stage) == self.up
        assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
        assert stage.GetDefaultPrim().GetPath() == "/World"
        assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (1, self.frames)
        assert stage.GetTimeCodesPerSecond() == stage.GetFramesPerSecond() == 24
        data = stage.GetRootLayer().customLayerData["shipwake"]
        assert data["scenario_hash"] == ctx.scenario.scenario_hash
        assert data["seed"] == 3 and data["version"] == ctx.version

    def test_topology_authored_once(self, written):
        ctx, _, _ = written
        stage = self.read_back(ctx, 1)
        mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/World/Ocean"))
        assert mesh.GetFaceVertexIndicesAttr().GetNumTimeSamples() == 0
        assert mesh.GetSubdivisionSchemeAttr().Get() == "none"
        assert mesh.GetPointsAttr().GetNumTimeSamples() == self.frames

    def test_stage_passes_check(self, written):
        ctx, _, _ = written
        assert check_usd.check_stage(self.read_back(ctx, 1)) == []


class TestSingleStageYUp(UsdRoundTrip):
    pass


class TestSingleStageZUpPoints(UsdRoundTrip):
    up = "Z"
    spray_as = "points"


class TestClipsYUp(UsdRoundTrip):
    clips = True

    def test_flatten_keeps_every_sample(self, written):
        ctx, frames, _ = written
        report = assemble(ctx.outdir, flatten=True)
        assert report.stages == {"scene.usdc": list(frames)}
        assert not (ctx.outdir / "scene.topology.usdc").exists()
        stage = self.read_back(ctx, 1)
        assert not stage.GetRootLayer().subLayerPaths
        for frame in frames.values():
            self.compare(frame, stage, ctx)
        assert check_usd.check_stage(stage) == []


def test_proxy_hull_has_the_ships_dimensions_and_faces_outward():
    from shipwake_cli.hulls import proxy_hull
    from shipwake_cli.physics.hull import HullDims

    hull = proxy_hull(HullDims(40.0, 8.0, 3.0)).mesh
    v = hull.vertices_m.astype(float)
    assert np.ptp(v[:, 0]) == pytest.approx(40.0) and np.ptp(v[:, 1]) == pytest.approx(8.0)
    assert v[:, 2].min() == pytest.approx(-3.0)
    tri = v[hull.faces]
    volume = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6
    assert volume > 0  # counter-clockwise seen from outside


def test_single_stage_bytes_are_deterministic(tmp_path):
    outputs = "exr: {enabled: false}\nusd: {path: scene.usdc}\n"
    digests = []
    for run in ("a", "b"):
        scenario = make_scenario(tmp_path, outputs, frames=2)
        ctx = RunContext(scenario, tmp_path / run, (1, 2))
        writer = WRITERS["usd"](ctx)
        for f in ctx.frames:
            writer.write_frame(synthetic_frame(scenario, f))
        digests.append(writer.finish()[0].sha256)
    assert digests[0] == digests[1]


def test_killed_export_leaves_the_old_stage(tmp_path, monkeypatch):
    outputs = "exr: {enabled: false}\nusd: {path: scene.usdc}\n"
    scenario = make_scenario(tmp_path, outputs, frames=1)
    outdir = tmp_path / "out"
    outdir.mkdir()
    (outdir / "scene.usdc").write_bytes(b"previous")
    writer = WRITERS["usd"](RunContext(scenario, outdir, (1,)))
    writer.write_frame(synthetic_frame(scenario, 1))
    from pxr import Sdf

    def half_written(self, path, *args, **kwargs):
        Path(path).write_bytes(b"PXR-USDC partial")
        raise KeyboardInterrupt

    monkeypatch.setattr(Sdf.Layer, "Export", half_written)
    with pytest.raises(KeyboardInterrupt):
        writer.finish()
    assert (outdir / "scene.usdc").read_bytes() == b"previous"
    assert [p.name for p in outdir.iterdir()] == ["scene.usdc"]


def test_single_stage_resume_keeps_a_finished_stage(tmp_path):
    outputs = "exr: {enabled: false}\nusd: {path: scene.usdc}\n"
    scenario = make_scenario(tmp_path, outputs, frames=2)
    ctx = RunContext(scenario, tmp_path / "out", (1, 2))
    writer = WRITERS["usd"](ctx)
    for f in ctx.frames:
        writer.write_frame(synthetic_frame(scenario, f))
    writer.finish()
    again = WRITERS["usd"](ctx)
    assert again.needs_all_frames() and again.frame_is_done(1) and again.frame_is_done(2)
    again.write_frame(synthetic_frame(scenario, 2))  # another writer's frame passes by
    assert again.finish() == []
