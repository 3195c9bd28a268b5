"""A track's compiled position, velocity and speed are its numpy definitions, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.physics.track import Track

TRACKS = {
    # the README destroyer's turn
    "turn": Track.from_waypoints(
        [-90.0, -60.0, -30.0, 0.0, 30.0, 60.0],
        [
            [-444.6, -288.9],
            [-200.0, -446.4],
            [79.1, -364.6],
            [200.0, -100.0],
            [79.1, 164.6],
            [-200.0, 246.4],
        ],
    ),
    "straight": Track.straight((10.0, 20.0), 33.0, 9.0),
    "at rest": Track.straight((0.0, 0.0), 0.0, 0.0),
    "a stop, not under way before": Track.from_waypoints(
        [0.0, 10.0, 20.0, 30.0],
        [[0.0, 0.0], [50.0, 0.0], [50.0, 0.0], [80.0, 40.0]],
        extend_back=False,
    ),
    "collinear": Track.from_waypoints([0.0, 10.0, 20.0], [[0.0, 0.0], [100.0, 0.0], [200.0, 0.0]]),
    "two waypoints, not under way before": Track.from_waypoints(
        [0.0, 7.5], [[3.0, 4.0], [90.0, -20.0]], extend_back=False
    ),
}


def _times(track: Track, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t0, t1 = track.times_s[0], track.times_s[-1]
    return np.concatenate(
        [rng.uniform(t0 - 300.0, t1 + 300.0, 4000), track.times_s, [np.nan, np.inf, -np.inf]]
    )


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.mark.parametrize("name", sorted(TRACKS))
def test_compiled_track_is_the_numpy_definition_bit_for_bit(name):
    track = TRACKS[name]
    t = _times(track, len(name))
    with np.errstate(invalid="ignore"):  # inf times: the definition's own NaN
        position, velocity = track._position_numpy(t), track._velocity_numpy(t)
        speed = np.linalg.norm(velocity, axis=-1)
    assert _same(track.position_m(t), position)
    assert _same(track.velocity_mps(t), velocity)
    assert _same(track.speed_mps(t), speed)


def test_any_shape_of_times_and_one_time():
    track = TRACKS["turn"]
    t = np.linspace(-120.0, 90.0, 60).reshape(6, 10)
    assert track.position_m(t).shape == (6, 10, 2)
    assert track.velocity_mps(t).shape == (6, 10, 2)
    assert track.speed_mps(t).shape == (6, 10)
    one = track.speed_mps(3.0)
    assert isinstance(one, np.float64)
    assert one == np.linalg.norm(track._velocity_numpy(3.0))
    assert np.array_equal(track.position_m(3.0), track._position_numpy(3.0))
