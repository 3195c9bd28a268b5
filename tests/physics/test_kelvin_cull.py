"""The Kelvin wake's culling bound (``physics/kelvin/cull.py``): conservative, and tight.

A pair of crest lines the bound leaves out of a box must have no live cell
there, so the wake's intervals are those of every pair (the same arrays,
bit for bit). The bound holds the emission model's crest points of each line
by group of theta; here every point of dense theta samples is checked inside
its groups' boxes, on the README's turning destroyer (a track table that
curves and runs past its waypoints) and on a straight track.
"""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.grid import Grid
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.kelvin import KelvinParams, cull
from shipwake_cli.physics.kelvin import wake as kv
from shipwake_cli.physics.kelvin.cull_kernels import range_tables
from shipwake_cli.physics.track import Track

DESTROYER = HullDims(length_m=155.0, beam_m=18.0, draft_m=155.0 / 22.5)
GRID = Grid.from_domain((0.0, 0.0), (1600.0, 1200.0), 2.0)
TURNING = Track.from_waypoints(
    [-90, -60, -30, 0, 30],
    [[-444.6, -288.9], [-200, -446.4], [79.1, -364.6], [200, -100], [79.1, 164.6]],
)  # the README's destroyer, mid-turn (350 m radius at 10 m/s)
TRACKS = {"turning": TURNING, "straight": Track.straight((0.0, 0.0), 30.0, 9.0)}


def _frame(track: Track, t_s: float = 3.0, **params) -> kv._Frame:
    return kv._frame(GRID, track, DESTROYER, t_s, KelvinParams(**params))


@pytest.mark.parametrize("name", sorted(TRACKS))
def test_every_crest_point_lies_in_its_groups_boxes(name):
    f = _frame(TRACKS[name])
    n = len(f.lines)
    theta = np.linspace(-np.pi / 2, np.pi / 2, 2001)[1:-1]
    lows, highs = cull.emission_boxes(f, np.full(n, np.pi / 2))
    x, y, _ = kv._points(f, np.arange(n)[:, None], theta[None, :])
    groups = np.linspace(-np.pi / 2, np.pi / 2, cull._GROUPS + 1)
    covered = np.zeros(len(theta), bool)
    for g in range(cull._GROUPS):  # every group whose grown range holds the point
        inside = (theta >= groups[g] - cull._BIN_WIDTH) & (theta <= groups[g + 1] + cull._BIN_WIDTH)
        lo, hi = lows[:, g, None, :], highs[:, g, None, :]
        px, py = x[:, inside], y[:, inside]
        assert np.all((px >= lo[..., 0]) & (px <= hi[..., 0]))
        assert np.all((py >= lo[..., 1]) & (py <= hi[..., 1]))
        covered |= inside
    assert covered.all()
    # tight where it matters: the first lines' boxes are the size of their crests, not of
    # the track table's blocks (a line 500 m of path behind spans about 250 m)
    line = int(np.searchsorted(f.lines.path_m, 500.0))
    size = np.nanmax(highs[line] - lows[line], axis=0, where=highs[line] >= lows[line], initial=0)
    assert np.all(size < 0.8 * f.lines.path_m[line])


@pytest.mark.parametrize("n", [1, 2, 3, 777])
def test_range_tables_give_each_range_its_least_and_greatest(n):
    rows = np.random.default_rng(n).normal(size=(3, n))
    low, high = range_tables(rows)
    rng = np.random.default_rng(4)
    for _ in range(300):
        i0 = int(rng.integers(0, n))
        i1 = int(rng.integers(i0, n))
        level = int(np.floor(np.log2(i1 - i0 + 1)))
        j = i1 - (1 << level) + 1
        lo = np.minimum(low[level, :, i0], low[level, :, j])
        hi = np.maximum(high[level, :, i0], high[level, :, j])
        np.testing.assert_array_equal(lo, rows[:, i0 : i1 + 1].min(axis=1))
        np.testing.assert_array_equal(hi, rows[:, i0 : i1 + 1].max(axis=1))


def _empty(cells: dict) -> bool:
    return not cells or len(cells["nr"]) == 0


def _same(a: dict, b: dict) -> bool:
    """Two interval dicts alike: both without a live cell, or equal array by array."""
    if _empty(a) or _empty(b):
        return _empty(a) and _empty(b)
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


@pytest.mark.parametrize(
    "params",
    [{"turn_model": "emission"}, {"turn_model": "crest-line"}, {"theta_mapping": "paper"}],
    ids=["emission", "crest-line", "paper"],
)
@pytest.mark.parametrize("t_s", [-40.0, 3.0, 25.0])
def test_culling_changes_no_interval_in_random_boxes(monkeypatch, params, t_s):
    rng = np.random.default_rng(int(t_s) + 100)
    boxes = [(-800.0, 800.0, -600.0, 600.0), (-378.0, -84.0, 362.0, 398.0)]  # grid, cargo's
    for _ in range(10):
        x, y = rng.uniform(-900, 900), rng.uniform(-700, 700)
        boxes.append((x, x + rng.uniform(4, 400), y, y + rng.uniform(4, 400)))
    every = lambda f, first, b: np.ones(len(f.lines) - 1 - first, bool)  # noqa: E731
    live = 0
    for box in boxes:
        for lo, hi in kv._sheets(params.get("theta_mapping") == "paper"):
            culled = kv._intervals(_frame(TURNING, t_s, **params), lo, hi, box)
            with monkeypatch.context() as m:
                m.setattr(kv, "_pairs_reaching", every)
                whole = kv._intervals(_frame(TURNING, t_s, **params), lo, hi, box)
            live += len(whole.get("nr", ()))
            assert _same(culled, whole)
    assert live > 1000


def test_a_box_far_from_the_wake_keeps_few_pairs():
    # the README's cargo ship's droplets, 480 m from the turning destroyer: the track
    # table's blocks kept 187 of its 512 pairs there; the lines' own boxes keep 31
    f = _frame(TURNING, 0.0)
    kept = cull.pairs_reaching(f, 0, (-378.0, -84.0, 362.0, 398.0))
    assert kept.sum() < 0.1 * len(kept)
    # and the whole grid keeps the pairs near it, not the table's hundreds
    assert cull.pairs_reaching(f, 0, (-801.0, 801.0, -601.0, 601.0)).sum() < 0.2 * len(kept)
