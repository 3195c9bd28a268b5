"""The wave models in the pipeline: the wake channel, height = ocean + wake, hull meshes."""

from pathlib import Path

import numpy as np
import pytest
import trimesh

from shipwake_cli.io.context import RunContext
from shipwake_cli.physics.kelvin import open_sea_height_m
from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.run import plan_run
from shipwake_cli.scenario.loader import load_scenario
from tests.conftest import write_scenario


def _scenario(
    tmp_path: Path, wake: dict, ships: list | None = None, name: str = "s.yaml", cell: float = 4.0
):
    data = {
        "version": 1,
        "time": {"fps": 5, "frames": 4},
        "domain": {"center": [0.0, 0.0], "size": [520.0, 240.0], "cell": cell},
        "ocean": {"spectrum": "none"},
        "ships": ships
        or [
            {
                "name": "d",
                "type": "destroyer",
                "proportions": "paper",
                "track": {"start": [0.0, 0.0], "heading": 0.0, "speed": 10.0},
            }
        ],
        "wake": wake,
        "spray": {"enabled": False},
        "outputs": {"exr": {}},
    }
    return load_scenario(write_scenario(tmp_path / name, data))


def test_kelvin_wake_fills_the_wake_channel_behind_the_ship_only(tmp_path: Path):
    scenario = _scenario(tmp_path, {"model": "kelvin", "stern_foam": {"enabled": False}}, cell=2.0)
    frame = FrameComputer(scenario).compute(3)
    wake, height = frame.surface.wake, frame.surface.height
    np.testing.assert_array_equal(height, wake)  # calm sea: the height is the wake
    x = frame.grid.x_m()
    bow = frame.ships[0].position_m[0] + 155.0 / 2
    ahead = x > bow + 0.5 * 155.0
    assert np.abs(wake[:, ahead]).max() == 0.0
    # the first crest line carries eq. 5's H (paper proportions: d/L = 1/22.5)
    h = float(open_sea_height_m(np.array(10.0), 1 / 22.5, 0.15))
    assert np.abs(wake).max() == pytest.approx(h, rel=0.15)


def test_two_ships_waves_add(tmp_path: Path):
    one = {
        "name": "a",
        "type": "cargo",
        "track": {"start": [0.0, 40.0], "heading": 0.0, "speed": 8.0},
    }
    two = {
        "name": "b",
        "type": "cargo",
        "track": {"start": [-60.0, -50.0], "heading": 10.0, "speed": 6.0},
    }
    wake = {"model": "kelvin", "stern_foam": {"enabled": False}}
    both = FrameComputer(_scenario(tmp_path, wake, [one, two], "ab.yaml")).compute(2)
    a = FrameComputer(_scenario(tmp_path, wake, [one], "a.yaml")).compute(2)
    b = FrameComputer(_scenario(tmp_path, wake, [two], "b.yaml")).compute(2)
    np.testing.assert_allclose(both.surface.wake, a.surface.wake + b.surface.wake, atol=1e-6)


def test_stern_foam_lies_on_the_track(tmp_path: Path):
    scenario = _scenario(tmp_path, {"model": "none"})
    frame = FrameComputer(scenario).compute(2)
    foam = frame.surface.foam
    assert foam.max() > 0.5
    rows = np.flatnonzero(foam.max(axis=1) > 0.05)
    assert np.all(np.abs(frame.grid.y_m()[rows]) < 40.0)
    assert not frame.surface.wake.any()


def test_linear_frames_alone_match_the_run_within_its_tolerance(tmp_path: Path):
    ships = [
        {
            "name": "d",
            "type": "destroyer",
            "track": {
                "waypoints": [
                    {"t": -30.0, "x": -300.0, "y": -60.0},
                    {"t": 0.0, "x": 0.0, "y": 0.0},
                    {"t": 20.0, "x": 180.0, "y": 60.0},
                ]
            },
        }
    ]
    scenario = _scenario(tmp_path, {"model": "linear", "stern_foam": {"enabled": False}}, ships)
    seq = FrameComputer(scenario)
    frames = [seq.compute(f) for f in (1, 2, 3, 4)]
    alone = FrameComputer(scenario).compute(4)
    peak = np.abs(frames[-1].surface.wake).max()
    assert peak > 0.01
    assert frames[-1].simulated["wake"] == "simulated"
    err = np.abs(alone.surface.wake - frames[-1].surface.wake).max()
    assert err <= 1e-4 * peak


def _box_hull(path: Path, length: float, beam: float, draft: float) -> Path:
    box = trimesh.creation.box(extents=(length, beam, 2 * draft))
    box.export(path)
    return path


def test_a_hull_mesh_sets_the_dimensions_and_reaches_the_writers(tmp_path: Path):
    _box_hull(tmp_path / "hull.stl", 60.0, 9.0, 3.0)
    ships = [
        {
            "name": "h",
            "type": "custom",
            "hull": "hull.stl",
            "track": {"start": [0.0, 0.0], "heading": 0.0, "speed": 5.0},
        }
    ]
    scenario = _scenario(tmp_path, {"model": "kelvin"}, ships)
    ship = scenario.ships[0]
    assert (ship.length, ship.beam, ship.draft) == pytest.approx((60.0, 9.0, 3.0))
    plan = plan_run(scenario, tmp_path / "out", (1,), "new")
    ctx: RunContext = plan.writers[0].ctx
    assert ctx.hulls["h"].vertices_m.shape == (8, 3)


def test_a_hull_with_nonsense_axes_is_refused_with_its_position(tmp_path: Path):
    from shipwake_cli.errors import ScenarioError

    _box_hull(tmp_path / "tall.stl", 9.0, 4.0, 30.0)  # draught > length: z is not up
    ships = [
        {
            "name": "h",
            "type": "custom",
            "hull": "tall.stl",
            "track": {"start": [0.0, 0.0], "heading": 0.0, "speed": 5.0},
        }
    ]
    with pytest.raises(ScenarioError) as info:
        _scenario(tmp_path, {"model": "kelvin"}, ships)
    assert "ships[0].hull" in str(info.value)
    assert "up_axis" in str(info.value)
