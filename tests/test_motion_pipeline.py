"""Ship motions and swell through the pipeline: the written USD, the motion tables, the EXRs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from shipwake_cli.check import check_outdir
from shipwake_cli.io import exr
from shipwake_cli.io.motion_table import COLUMNS, decode_table
from shipwake_cli.physics.constants import G
from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.scenario.loader import load_scenario
from tests.conftest import run_cli, small_scenario, tree, write_scenario


def head_swell(up_axis: str = "Z", fps: int = 12, frames: int = 480, **ship) -> dict:
    """The encounter check: a 150 x 20 x 6 m ship at 10 m/s into a 14 s, 1 m head swell."""
    return {
        "version": 1,
        "time": {"fps": fps, "frames": frames},
        "domain": {"size": [16.0, 16.0], "cell": 8.0},
        "ocean": {
            "spectrum": "none",
            "swell": [{"amplitude": 1.0, "period": 14.0, "direction": 180.0}],
        },
        "ships": [
            {
                "name": "box",
                "type": "custom",
                "length": 150.0,
                "beam": 20.0,
                "draft": 6.0,
                "track": {"start": [0.0, 0.0], "heading": 0.0, "speed": 10.0},
                **ship,
            }
        ],
        "wake": {"model": "none"},
        "spray": {"enabled": False},
        "outputs": {"usd": {"path": "scene.usdc", "up_axis": up_axis}, "motion": {}},
    }


def ship_samples(stage_path: Path, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Time codes and (n, 4, 4) local-to-world matrices of /World/Ships/<name>, row vectors."""
    from pxr import Usd, UsdGeom

    stage = Usd.Stage.Open(str(stage_path))
    prim = stage.GetPrimAtPath(f"/World/Ships/{name}")
    xform = UsdGeom.Xformable(prim)
    codes = np.array(xform.GetTimeSamples())
    mats = [np.array(xform.ComputeLocalToWorldTransform(Usd.TimeCode(c))) for c in codes]
    return codes, np.array(mats)


UP = {"Z": np.eye(3), "Y": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])}
"""World (x, y, z) -> stage, as the USD writer maps it."""


def world_points(mats: np.ndarray, points_ship: np.ndarray, up_axis: str) -> np.ndarray:
    """(n_times, n_points, 3) world positions of ship-frame points under the written transforms."""
    m = UP[up_axis]
    stage_points = points_ship @ m.T
    moved = np.einsum("pj,tjk->tpk", stage_points, mats[:, :3, :3]) + mats[:, None, 3, :3]
    return moved @ m


@pytest.mark.parametrize("up_axis", ["Z", "Y"])
def test_encounter_period_of_the_heave_in_the_written_usd(tmp_path: Path, up_axis: str):
    """Head swell T = 14 s at U = 10 m/s: w_e = w + k U, up-crossing period 9.61 s +- 1 %."""
    scenario = write_scenario(tmp_path / "s.yaml", head_swell(up_axis))
    result = run_cli("run", scenario, "-o", tmp_path / "out", "-q")
    assert result.returncode == 0, result.stderr
    codes, mats = ship_samples(tmp_path / "out" / "scene.usdc", "box")
    t = (codes - codes[0]) / 12.0
    z = world_points(mats, np.zeros((1, 3)), up_axis)[:, 0, 2]
    up = np.flatnonzero((z[:-1] < 0) & (z[1:] >= 0))
    crossings = t[up] - z[up] * (t[up + 1] - t[up]) / (z[up + 1] - z[up])
    period = float(np.mean(np.diff(crossings)))
    omega = 2 * math.pi / 14.0
    expected = 2 * math.pi / (omega + omega**2 / G * 10.0)
    assert expected == pytest.approx(9.61, abs=0.005)
    assert len(crossings) >= 3
    assert period == pytest.approx(9.61, rel=0.01)


@pytest.mark.parametrize("up_axis", ["Z", "Y"])
def test_usd_transform_and_motion_table_are_the_ships_pose(tmp_path: Path, up_axis: str):
    """Bow, stern and beam points under the written transform are where ShipState.pose puts
    them; the table's x, y, z, roll, pitch, yaw are that pose; `shipwake check` passes."""
    data = small_scenario(
        ocean={
            "spectrum": "none",
            "swell": [{"amplitude": 0.6, "period": 5.0, "direction": 120.0}],
        },
        outputs={"usd": {"up_axis": up_axis}, "motion": {}},
    )
    path = write_scenario(tmp_path / "s.yaml", data)
    assert run_cli("run", path, "-o", tmp_path / "out", "-q").returncode == 0
    scenario = load_scenario(path)
    computer = FrameComputer(scenario)
    _, mats = ship_samples(tmp_path / "out" / "scene.usdc", "boat")
    corners = np.array([[5.5, 0.0, 0.0], [-5.5, 0.0, 0.0], [0.0, 1.6, 0.0], [0.0, 0.0, -0.9]])
    placed = world_points(mats, corners, up_axis)
    header, rows = decode_table((tmp_path / "out" / "motion" / "boat.csv").read_bytes())
    assert tuple(header) == COLUMNS and len(rows) == scenario.time.frames
    for i, frame in enumerate(scenario.time.frame_numbers):
        ship = computer.ship_states(scenario.time.time_s(frame))[0]
        translation, rotation = ship.pose()
        # orient is a float quaternion: USD's axis-angle of a small rotation loses ~3e-6 rad
        np.testing.assert_allclose(placed[i], corners @ rotation.T + translation, atol=5e-5)
        assert abs(ship.motion.heave_m) + abs(ship.motion.roll_rad) > 0
        m = ship.motion
        want = [frame, scenario.time.time_s(frame), *translation]
        want += [math.degrees(a) for a in (m.roll_rad, m.pitch_rad, ship.yaw_rad)]
        np.testing.assert_allclose(rows[i], want, rtol=0, atol=1e-12)
    assert check_outdir(tmp_path / "out").ok


def test_motion_off_keeps_the_ship_level_on_its_track(tmp_path: Path):
    data = head_swell(frames=24, motion={"enabled": False})
    path = write_scenario(tmp_path / "s.yaml", data)
    assert run_cli("run", path, "-o", tmp_path / "out", "-q").returncode == 0
    _, mats = ship_samples(tmp_path / "out" / "scene.usdc", "box")
    np.testing.assert_allclose(mats[:, :3, :3], np.broadcast_to(np.eye(3), mats[:, :3, :3].shape))
    np.testing.assert_allclose(mats[:, 3, 2], 0.0)
    _, rows = decode_table((tmp_path / "out" / "motion" / "box.csv").read_bytes())
    assert np.all(rows[:, 4:] == 0.0)
    assert FrameComputer(load_scenario(path)).parts()["motion"] == "off"


def test_a_frame_alone_is_bit_identical_to_a_full_run(tmp_path: Path):
    """Motion with spray riding the hull, wind sea and swell: frames 4-5 run alone give the same
    USD samples and the same motion table as a full run."""
    data = small_scenario(
        ocean={
            "spectrum": "pierson-moskowitz",
            "wind_speed": 8.0,
            "tile_size": 64.0,
            "tile_cells": 32,
            "swell": [{"amplitude": 0.8, "period": 6.0, "direction": 200.0, "phase": 30.0}],
        },
        outputs={"usd": {"path": "scene.usda"}, "motion": {}},
    )
    path = write_scenario(tmp_path / "s.yaml", data)
    assert run_cli("run", path, "-o", tmp_path / "full", "-q").returncode == 0
    assert run_cli("run", path, "-o", tmp_path / "part", "--frames", "4-5", "-q").returncode == 0
    full, part = tree(tmp_path / "full"), tree(tmp_path / "part")
    assert full["motion/boat.csv"] == part["motion/boat.csv"]
    from pxr import Sdf

    a = Sdf.Layer.FindOrOpen(str(tmp_path / "full" / "scene.usda"))
    b = Sdf.Layer.FindOrOpen(str(tmp_path / "part" / "scene.usda"))
    for attr in ("xformOp:translate", "xformOp:orient"):
        p = Sdf.Path(f"/World/Ships/boat.{attr}")
        for t in (4.0, 5.0):
            assert a.QueryTimeSample(p, t) == b.QueryTimeSample(p, t)
    spray = Sdf.Path("/World/Spray/boat.positions")
    assert a.QueryTimeSample(spray, 5.0) == b.QueryTimeSample(spray, 5.0)


def test_check_catches_a_broken_motion_table(tmp_path: Path):
    path = write_scenario(tmp_path / "s.yaml", head_swell(frames=24))
    out = tmp_path / "out"
    assert run_cli("run", path, "-o", out, "-q").returncode == 0
    table = out / "motion" / "box.csv"
    lines = table.read_text().splitlines()
    table.write_text("\n".join(lines[:-1]) + "\n")
    problems = [str(f) for f in check_outdir(out).failures]
    assert any(p.startswith("motion/box.csv: size") for p in problems), problems
    assert any(p.startswith("motion/box.csv: 23 rows, not one per frame") for p in problems)


def test_swell_with_spectrum_none_is_exact_at_every_pixel(tmp_path: Path):
    """The EXR height at each pixel centre is a cos(k . x - w t + phase) (half a millimetre:
    float32), the swell's wavelength unrelated to the tile's."""
    swell = {"amplitude": 1.3, "period": 7.3, "direction": 25.0, "phase": 70.0}
    data = small_scenario(
        ocean={"spectrum": "none", "tile_size": 64.0, "tile_cells": 32, "swell": [swell]},
        ships=[],
    )
    path = write_scenario(tmp_path / "s.yaml", data)
    assert run_cli("run", path, "-o", tmp_path / "out", "-q").returncode == 0
    scenario = load_scenario(path)
    grid = scenario.domain.grid()
    x, y = grid.mesh_m()
    omega = 2 * math.pi / 7.3
    k = omega**2 / G
    d = math.radians(25.0)
    for frame in (1, 6):
        t = scenario.time.time_s(frame)
        image = exr.from_bytes((tmp_path / "out" / "exr" / f"ocean.{frame:04d}.exr").read_bytes())
        want = 1.3 * np.cos(k * (x * math.cos(d) + y * math.sin(d)) - omega * t + math.radians(70))
        np.testing.assert_allclose(image.channels["height"], want, atol=5e-6)
        dx = image.channels["dx"]
        assert np.abs(dx).max() == pytest.approx(1.3 * math.cos(d), rel=0.01)


def test_swell_is_in_the_blender_world_maps_not_in_the_tile_cache(tmp_path: Path):
    data = small_scenario(
        ocean={
            "spectrum": "none",
            "tile_size": 64.0,
            "tile_cells": 32,
            "swell": [{"amplitude": 1.0, "period": 6.0, "direction": 0.0}],
        },
        outputs={"exr": {"layout": "blender"}, "usd": {"enabled": False}},
    )
    path = write_scenario(tmp_path / "s.yaml", data)
    assert run_cli("run", path, "-o", tmp_path / "out", "-q").returncode == 0
    tile = exr.from_bytes((tmp_path / "out" / "blender/ocean/disp_0003.exr").read_bytes())
    world = exr.from_bytes((tmp_path / "out" / "blender/world/disp_0003.exr").read_bytes())
    assert np.abs(tile.channels["G"].astype(float)).max() == 0.0
    assert np.abs(world.channels["G"].astype(float)).max() > 0.9


def test_a_run_of_only_motion_tables_computes_no_surface(tmp_path: Path):
    """outputs naming only motion: the tables, and no ocean, wake or spray is computed."""
    data = head_swell(frames=24)
    data["outputs"] = {"motion": {}}
    path = write_scenario(tmp_path / "s.yaml", data)
    result = run_cli("run", path, "-o", tmp_path / "out", "--json")
    assert result.returncode == 0, result.stderr
    import json

    report = json.loads(result.stdout)
    assert [f["path"] for f in report["files"]] == ["motion/box.csv"]
    assert not {"ocean", "wake", "spray"} & set(report["seconds"])
    _, rows = decode_table((tmp_path / "out" / "motion" / "box.csv").read_bytes())
    assert rows.shape == (24, len(COLUMNS))
    assert check_outdir(tmp_path / "out").ok


TURN = [{"t": -5, "x": -60, "y": -20}, {"t": 0, "x": -30, "y": 0}, {"t": 5, "x": -20, "y": 25}]


def test_motions_started_ahead_are_the_motions_asked(tmp_path: Path):
    """A turning ship's motions started on the motion thread (a frame's look-back, or the
    frame times after the one asked) are the bits the same stage computes when asked."""
    data = small_scenario(
        ships=[
            {
                "name": "boat",
                "type": "speedboat",
                "track": {"waypoints": TURN},
            }
        ]
    )
    scenario = load_scenario(write_scenario(tmp_path / "s.yaml", data))
    times = [k / 10.0 for k in range(-20, 6)]
    ahead = FrameComputer(scenario).motion
    ahead.prefetch("boat", times)
    asked = FrameComputer(scenario).motion
    for t in reversed(times):  # the stage asked computes each on the spot (nothing ahead)
        v, r = asked.at("boat", t)
        va, ra = ahead.at("boat", t)
        assert np.any(v != 0.0)
        np.testing.assert_array_equal(v, va)
        np.testing.assert_array_equal(r, ra)


def test_a_steady_ships_blocks_started_ahead_are_the_motions_asked(tmp_path: Path):
    """A straight track's blocks of frame times started on the motion thread by a frame's
    look-back are the bits the same stage computes when asked."""
    data = small_scenario(
        ships=[
            {
                "name": "boat",
                "type": "speedboat",
                "track": {"start": [-30, 0], "heading": 0.0, "speed": 6.0},
            }
        ]
    )
    scenario = load_scenario(write_scenario(tmp_path / "s.yaml", data))
    times = [k / scenario.time.fps for k in range(-40, 6)]
    ahead = FrameComputer(scenario).motion
    ahead.prefetch("boat", times)
    assert ahead._blocks_ahead  # under way before anything asks
    asked = FrameComputer(scenario).motion
    for t in reversed(times):
        v, r = asked.at("boat", t)
        va, ra = ahead.at("boat", t)
        assert np.any(v != 0.0)
        np.testing.assert_array_equal(v, va)
        np.testing.assert_array_equal(r, ra)
    assert not ahead._blocks_ahead  # every block started ahead was used
