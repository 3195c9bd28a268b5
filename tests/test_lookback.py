"""The spray's look-back over helper processes: the same surfaces, bit for bit."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from shipwake_cli.pipeline import lookback
from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.frames import split_chunks
from shipwake_cli.scenario.loader import load_scenario

SCENARIO = """\
version: 1
seed: 5
time: {fps: 24, frames: 40, start_frame: 1}
domain: {size: [300.0, 200.0], cell: 2.0}
ocean: {spectrum: pierson-moskowitz, wind_speed: 8.0, tile_size: 200.0, tile_cells: 64}
ships:
  - name: destroyer
    type: destroyer
    track: {start: [-80.0, 0.0], heading: 0.0, speed: 10.0}
wake: {model: kelvin}
spray: {bow_rate: 4.0, side_rate: 2.0, stern_rate: 2.0}
"""


@pytest.fixture
def scenario(tmp_path: Path):
    path = tmp_path / "s.yaml"
    path.write_text(SCENARIO)
    return load_scenario(path)


def test_look_back_parts_contiguous_and_even():
    parts = split_chunks(tuple(range(-95, 1)), 3)
    assert [len(p) for p in parts] == [32, 32, 32]
    assert [k for p in parts for k in p] == list(range(-95, 1))
    assert split_chunks((1, 2, 3), 2) in ([(1,), (2, 3)], [(1, 2), (3,)])


def test_helpers_only_where_they_pay(scenario, monkeypatch):
    monkeypatch.delenv(lookback.PROCESSES_ENV, raising=False)
    monkeypatch.setattr(lookback.os, "sched_getaffinity", lambda pid: {0, 1, 2, 3}, raising=False)
    assert lookback.helper_count(scenario, 96) == 3
    assert lookback.helper_count(scenario, lookback.MIN_FRAMES - 1) == 0
    linear = dataclasses.replace(scenario.wake, model="linear")
    assert lookback.helper_count(dataclasses.replace(scenario, wake=linear), 96) == 0
    assert lookback.helper_count(dataclasses.replace(scenario, ships=()), 96) == 0
    monkeypatch.setattr(lookback.os, "sched_getaffinity", lambda pid: {0}, raising=False)
    assert lookback.helper_count(scenario, 96) == 0
    monkeypatch.setenv(lookback.PROCESSES_ENV, "2")
    assert lookback.helper_count(scenario, 96) == 2
    assert lookback.helper_count(scenario, 96, with_waves=False) == 0  # a preview's ocean alone
    assert lookback.helper_count(dataclasses.replace(scenario, wake=linear), 96) == 0


def test_frame_alone_with_helpers_equals_the_sequential_frame(scenario, monkeypatch):
    seq = FrameComputer(scenario)
    monkeypatch.setenv(lookback.PROCESSES_ENV, "0")
    frames = [seq.compute(f) for f in range(1, 41)]
    monkeypatch.setenv(lookback.PROCESSES_ENV, "2")
    alone = FrameComputer(scenario)
    last = alone.compute(40)
    looked = alone.lookback
    assert alone.heights.computed == 0  # every earlier surface came from the helpers or put()
    assert "wake" in alone.timer.seconds and alone.timer.seconds["wake"] > 0
    a, b = last.spray[0], frames[-1].spray[0]
    assert len(a) > 50
    for name in ("ids", "positions_m", "velocities_mps", "radii_m"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    np.testing.assert_array_equal(last.surface.foam, frames[-1].surface.foam)
    for k in range(40 - looked, 40):
        np.testing.assert_array_equal(alone.heights.height(k), seq.height_field(k))
