"""The spray's landing surface from the cells around the droplets: the whole grid's bits.

A frame computed alone checks its droplets against the surfaces of the frames
before it by evaluating the ocean and the ship waves at the cells around the
droplets only (pipeline/surface.py LandingSurface); those values must be the
bits the whole grid has there, or a frame alone would differ from a full run.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.frames import split_chunks
from shipwake_cli.pipeline.surface import LandingSurface
from shipwake_cli.scenario.loader import load_scenario

SCENARIO = """\
version: 1
seed: 5
time: {{fps: 24, frames: 40, start_frame: 1}}
domain: {{size: [300.0, 200.0], cell: {cell}}}
ocean: {{spectrum: pierson-moskowitz, wind_speed: 8.0, tile_size: 200.0, tile_cells: 64{swell}}}
ships:
  - name: destroyer
    type: destroyer
    track: {{start: [-80.0, 0.0], heading: 20.0, speed: 10.0}}
  - name: turning
    type: destroyer
    track:
      waypoints:
        - {{t: -40.0, x: -300.0, y: -200.0}}
        - {{t: 0.0, x: 60.0, y: -60.0}}
        - {{t: 30.0, x: 200.0, y: 150.0}}
wake: {{model: kelvin, kelvin: {{{kelvin}}}}}
spray: {{bow_rate: 4.0, side_rate: 2.0, stern_rate: 2.0}}
"""


SWELL = ", swell: [{amplitude: 0.7, period: 9.0, direction: 150.0, phase: 40.0}]"


def scenario(tmp_path: Path, kelvin: str = "", swell: str = "", cell: float = 2.0):
    path = tmp_path / "s.yaml"
    path.write_text(SCENARIO.format(kelvin=kelvin, swell=swell, cell=cell))
    return load_scenario(path)


def test_chunks_split_contiguous_and_even():
    parts = split_chunks(tuple(range(-95, 1)), 3)
    assert [len(p) for p in parts] == [32, 32, 32]
    assert [k for p in parts for k in p] == list(range(-95, 1))


@pytest.mark.parametrize(
    ("kelvin", "swell", "cell"),
    [
        ("", "", 2.0),
        ("", "", 3.125),
        ("theta_mapping: paper, drift: [0.3, -0.2]", "", 2.0),
        ("", SWELL, 2.0),
    ],
    ids=["exact", "tile-cell", "paper", "swell"],
)
def test_cells_alone_have_the_grid_bits(tmp_path, kelvin, swell, cell):
    """Cells read from a look-back time's column pass and the rows they need, and from the
    height a frame's own fields kept (tile-cell: the grid's cells are the tile's nodes)."""
    comp = FrameComputer(scenario(tmp_path, kelvin, swell, cell))
    assert comp.ocean.keeps_frame_heights
    rng = np.random.default_rng(1)
    ny, nx = comp.grid.shape
    for frame in (-30, 1, 17):
        t = comp.scenario.time.time_s(frame)
        rows, cols = rng.integers(0, ny, 500), rng.integers(0, nx, 500)
        rows[:50], cols[:50] = ny - 1, nx - 1  # the edges too
        ocean = comp.ocean.height_on_grid(comp.grid, t)
        if frame > 0:  # a frame's own fields first: its height is kept and read
            np.testing.assert_array_equal(comp.ocean.on_grid(comp.grid, t).height_m, ocean)
        cells = comp.ocean.height_at_cells(comp.grid, t, rows[:100], cols[:100])
        more = comp.ocean.height_at_cells(comp.grid, t, rows, cols)  # rows added on demand
        np.testing.assert_array_equal(cells, more[:100])
        np.testing.assert_array_equal(more.view(np.uint32), ocean[rows, cols].view(np.uint32))
        waves = comp.wake.waves_m(comp.grid, t)
        cells = comp.wake.waves_at_cells_m(comp.grid, t, rows, cols)
        np.testing.assert_array_equal(cells.view(np.uint32), waves[rows, cols].view(np.uint32))
        assert np.abs(waves).max() > 0.1


def test_look_back_heights_started_on_expectation_have_the_grid_bits(tmp_path):
    """The transforms of the look-back's times start as soon as they are expected (before
    any droplet asks), and give the cells the bits of the whole grid's height."""
    comp = FrameComputer(scenario(tmp_path))
    times = [comp.scenario.time.time_s(k) for k in range(-12, 0)]
    comp.ocean.expect_heights(comp.grid, times)
    assert len(comp.ocean._pending) > 0
    rng = np.random.default_rng(3)
    ny, nx = comp.grid.shape
    for t in times:
        rows, cols = rng.integers(0, ny, 300), rng.integers(0, nx, 300)
        cells = comp.ocean.height_at_cells(comp.grid, t, rows, cols)
        whole = comp.ocean.height_on_grid(comp.grid, t)
        np.testing.assert_array_equal(cells.view(np.uint32), whole[rows, cols].view(np.uint32))


def test_frame_alone_equals_the_sequential_frame(tmp_path):
    s = scenario(tmp_path)
    seq = FrameComputer(s)
    frames = [seq.compute(f) for f in range(1, 41)]
    alone = FrameComputer(s)
    last = alone.compute(40)
    assert isinstance(alone.heights, LandingSurface)
    # the look-back read cells, not whole surfaces: far fewer than 97 grids
    assert 0 < alone.heights.cells_evaluated < 10 * alone.grid.shape[0] * alone.grid.shape[1]
    assert alone.heights.computed == alone.lookback + 1
    for a, b in zip(last.spray, frames[-1].spray, strict=True):
        assert len(a) > 50
        for name in ("ids", "positions_m", "velocities_mps", "radii_m"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    np.testing.assert_array_equal(last.surface.foam, frames[-1].surface.foam)
    np.testing.assert_array_equal(last.surface.height, frames[-1].surface.height)


def test_one_ship_alone_on_the_tiles_cell_equals_the_sequential_frame(tmp_path):
    """One ship's droplets (the look-back's heights computed ahead with the rows they read
    last) on a grid of the tile's cell: a frame alone has the full run's bits."""
    text = SCENARIO.format(kelvin="", swell="", cell=3.125)
    text = re.sub(r"  - name: turning.*?(?=^wake:)", "", text, flags=re.S | re.M)
    path = tmp_path / "one.yaml"
    path.write_text(text)
    s = load_scenario(path)
    assert len(s.ships) == 1
    seq = FrameComputer(s)
    frames = [seq.compute(f) for f in range(1, 31)]
    alone = FrameComputer(s)
    last = alone.compute(30)
    assert alone.ocean.readers == 1
    (a,), (b,) = last.spray, frames[-1].spray
    assert len(a) > 50
    for name in ("ids", "positions_m", "velocities_mps", "radii_m"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    np.testing.assert_array_equal(last.surface.foam, frames[-1].surface.foam)
    np.testing.assert_array_equal(last.surface.height, frames[-1].surface.height)


@pytest.mark.parametrize(("count", "spread"), [(1, 1), (10, 3), (2000, 40), (3000, 5000)])
def test_distinct_cells_are_numpys_unique_of_the_flat_index(count, spread):
    from shipwake_cli.pipeline.surface import distinct_cells

    rng = np.random.default_rng(count)
    rows = rng.integers(100, 100 + spread, count)
    cols = rng.integers(50, 50 + spread, count)
    got_rows, got_cols, where = distinct_cells(rows, cols)
    cells, inverse = np.unique(rows * 9000 + cols, return_inverse=True)
    np.testing.assert_array_equal(got_rows * 9000 + got_cols, cells)
    np.testing.assert_array_equal(where, inverse)


def _surface_of(grid):
    """A LandingSurface over a field of float32 heights (with signed zeros), recording the
    cells each call evaluates."""
    rng = np.random.default_rng(3)
    field = rng.normal(0.0, 1.0, grid.shape).astype(np.float32)
    field[::7, ::5] = 0.0
    field[3::11, ::3] = -0.0
    asked = []

    def at_cells(frame, rows, cols):
        asked.append((rows.copy(), cols.copy()))
        return field[rows, cols]

    return LandingSurface(grid, at_cells), asked


def _points(grid, rng, n, spread_m):
    x0, y0 = grid.origin_m
    cx = x0 + 0.5 * grid.nx * grid.cell_m[0]
    cy = y0 + 0.5 * grid.ny * grid.cell_m[1]
    x = cx + rng.uniform(-spread_m, spread_m, n)
    y = cy + rng.uniform(-spread_m, spread_m, n)
    # cell centres exactly, both edges, outside the grid (clamped), a negative zero index
    x[:4] = [x0, x0 + 3 * grid.cell_m[0], x0 + (grid.nx - 1) * grid.cell_m[0], x0 - 50.0]
    y[:4] = [y0, y0 + 5 * grid.cell_m[1], y0 + 1e6, y0 + (grid.ny - 1) * grid.cell_m[1]]
    x[4] = x0 - 0.0
    return x, y


@pytest.mark.parametrize(("n", "spread_m"), [(1, 1.0), (37, 5.0), (5000, 30.0), (800, 1e4)])
def test_compiled_landing_sampler_is_its_numpy_definition_bit_for_bit(n, spread_m):
    from shipwake_cli.grid import Grid

    for grid in (Grid.from_domain((10.0, -4.0), (200.0, 120.0), 0.5),
                 Grid.from_domain((0.0, 0.0), (3.0, 1.0), 1.0)):  # fmt: skip
        rng = np.random.default_rng(n)
        x, y = _points(grid, rng, max(n, 5), spread_m)
        surface, asked = _surface_of(grid)
        definition = surface._sample_numpy
        # cells in a small window (a small grid, or many points near one place, as droplets
        # near their hull): the compiled passes; else the definition, which then sorts
        if grid.nx < 10 or (n >= 1000 and spread_m < 100):
            surface._sample_numpy = None
        got = surface(7, x, y)
        cells_compiled = asked[-1]
        expected = definition(7, x, y)
        assert got.dtype == expected.dtype == np.float64
        np.testing.assert_array_equal(got.view(np.uint64), expected.view(np.uint64))
        for a, b in zip(cells_compiled, asked[-1], strict=True):  # the same cells, in order
            np.testing.assert_array_equal(a, b)
        assert surface.computed == 1


def test_landing_sampler_of_no_points_and_of_points_far_apart():
    """No points, and points whose cells' window is large (the definition sorts them)."""
    from shipwake_cli.grid import Grid

    grid = Grid.from_domain((0.0, 0.0), (400.0, 400.0), 0.5)
    surface, _ = _surface_of(grid)
    assert surface(1, np.zeros(0), np.zeros(0)).shape == (0,)
    x, y = np.array([-190.0, 190.0]), np.array([-190.0, 190.0])
    got, expected = surface(1, x, y), surface._sample_numpy(1, x, y)
    np.testing.assert_array_equal(got.view(np.uint64), expected.view(np.uint64))
