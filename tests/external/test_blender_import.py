"""Blender (bpy 5.0.1) reads shipwake's USD and EXR: an independent consumer.

* USD: ``bpy.ops.wm.usd_import`` makes the ocean a mesh with a Mesh Sequence
  Cache whose vertices land where shipwake put them in Blender's Z-up world,
  the ships as transform-cached objects at their positions and headings, and
  the spray as point clouds (instanced for a PointInstancer).
* EXR, blender layout: Blender's own Ocean bake of a field and shipwake's
  tile maps of the same field agree pixel for pixel; the docs' Displace setup
  puts the world plane's vertices at (x + dx, y + dy, height).
"""

from __future__ import annotations

import numpy as np
import OpenEXR
import pytest

from shipwake_cli.frame import OceanTileFields
from shipwake_cli.io.blender_exr import tile_maps
from shipwake_cli.io.context import RunContext
from shipwake_cli.io.writers import WRITERS
from tests.external.conftest import run_bpy
from tests.io.roundtrip import make_scenario, synthetic_frame

pytestmark = pytest.mark.external
FRAMES = (1, 3)


def write(tmp_path, outputs: str):
    scenario = make_scenario(tmp_path, outputs, frames=3)
    ctx = RunContext(scenario, tmp_path, (1, 2, 3))
    writer = WRITERS["usd" if "usd: {path" in outputs else "exr"](ctx)
    frames = {f: synthetic_frame(scenario, f) for f in ctx.frames}
    for f in ctx.frames:
        writer.write_frame(frames[f])
    writer.finish()
    return frames


def world_vertices(frame) -> np.ndarray:
    x, y = frame.grid.mesh_m()
    s = frame.surface
    return np.stack([x + s.dx, y + s.dy, s.height], -1).reshape(-1, 3)


@pytest.mark.parametrize(("spray_as", "up"), [("instancer", "Y"), ("points", "Z")])
def test_usd_import(tmp_path, spray_as, up):
    frames = write(
        tmp_path,
        f"exr: {{enabled: false}}\nusd: {{path: s.usdc, spray_as: {spray_as}, up_axis: {up}}}\n",
    )
    doc = run_bpy("import", tmp_path / "s.usdc", *FRAMES)
    assert doc["frame_range"] == [1, 3] and doc["fps"] == 24
    objects = doc["objects"]
    assert "MESH_SEQUENCE_CACHE" in objects["Ocean"]["modifiers"]
    for f in FRAMES:
        got = doc["frames"][str(f)]
        np.testing.assert_allclose(got["ocean"], world_vertices(frames[f]), atol=1e-3)
        for ship in frames[f].ships:
            m = np.array(got["ships"][f"{ship.name}_hull"])
            np.testing.assert_allclose(m[:2, 3], ship.position_m, atol=1e-4)
            forward = [np.cos(ship.heading_rad), np.sin(ship.heading_rad), 0.0]
            np.testing.assert_allclose(m[:3, 0], forward, atol=1e-5)
        for spray in frames[f].spray:
            assert objects[spray.ship]["type"] == "POINTCLOUD"
            count = got["instances"] if spray_as == "instancer" else got["points"]
            assert count[spray.ship] == len(spray)
    assert doc["frames"]["1"]["ocean"] != doc["frames"]["3"]["ocean"]


def test_world_maps_drive_the_documented_displace_setup(tmp_path):
    frames = write(tmp_path, "exr: {layout: blender}\nusd: {enabled: false}\n")
    doc = run_bpy("displace", tmp_path / "blender", *FRAMES)
    for f in FRAMES:
        got = np.array(doc[str(f)])
        np.testing.assert_allclose(got, world_vertices(frames[f]), atol=2e-3)  # half floats


def read_rgba(path):
    with OpenEXR.File(str(path), separate_channels=True) as exr:
        return {k: np.array(v.pixels, np.float32) for k, v in exr.channels().items()}


def test_tile_maps_match_blenders_own_bake(tmp_path):
    size, resolution = 40.0, 4  # n = 16: even, as tile_cells always is
    doc = run_bpy("bake", tmp_path, size, resolution)
    n = doc["n"]
    h, dx, dy = (np.array(doc[k], np.float32) for k in ("h", "dx", "dy"))
    zero = np.zeros((n, n), np.float32)
    normal = np.dstack([zero, zero, zero + 1])
    ours = tile_maps(OceanTileFields(size, h, dx, dy, zero, normal))["disp"]
    blender = read_rgba(tmp_path / "disp_0001.exr")
    for channel in "RGBA":
        np.testing.assert_allclose(ours[channel].astype(np.float32), blender[channel], atol=2e-3)
    assert np.abs(blender["G"]).max() > 0.05  # a real sea, not a trivially flat match
