"""Spray: emitter geometry (method.md section 9), eq. 10-11 motion, landings, ids, rates, cap.

Expectations come from the formulas of the paper and method.md (a = k L/2,
b = a eps, delta = (1 - eps) pi/2, eq. 11 with g = 9.81, apex <= U^2/(2g)),
from analytic surfaces, and from an independent ODE integration for drag.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from shipwake_cli.grid import Grid
from shipwake_cli.physics import spray as sp
from shipwake_cli.physics.spray import Landings
from shipwake_cli.physics.spray import emitters as em
from shipwake_cli.physics.track import Track

G = 9.81  # the expectation's own g, not the module's constant
FPS = 24.0
L, B, T = 155.0, 18.0, 9.3  # a destroyer's waterline length, beam, draught (m)


@dataclass(frozen=True)
class Clock:
    fps: float = FPS
    start_frame: int = 1


CLOCK = Clock()
LIGHT = sp.SprayParams(bow_rate=4.0, side_rate=2.0, stern_rate=2.0)
"""Fewer droplets than the defaults, to keep the tests fast; the physics is the same."""


def flat(frame, x, y):
    return np.zeros_like(np.asarray(x, dtype=np.float64))


@dataclass(frozen=True)
class RoughSea:
    """A travelling deep-water swell plus a hump that moves with the ship (a ship wave)."""

    track: Track
    amplitude_m: float = 1.0
    wavelength_m: float = 30.0

    def __call__(self, frame, x, y):
        t = (frame - CLOCK.start_frame) / CLOCK.fps
        k = 2 * np.pi / self.wavelength_m
        swell = self.amplitude_m * np.sin(k * (0.6 * x - 0.8 * y) - np.sqrt(G * k) * t)
        px, py = self.track.position_m(t)
        hump = 1.5 * np.exp(-((x - px) ** 2 + (y - py) ** 2) / (2 * 40.0**2))
        return swell + hump


def destroyer(speed_mps=10.0, heading_deg=30.0, index=0, track=None):
    track = track or Track.straight((0.0, 0.0), heading_deg, speed_mps)
    return sp.SprayShip("destroyer", index, track, L, B, T)


def run(ship, params, frames, surface=flat, memo=True):
    m = sp.SprayMemo() if memo else None
    return {f: sp.spray_at_frame(ship, params, 5, CLOCK, f, surface, m) for f in frames}


def trajectories(frames_out):
    """id -> (times, positions (n, 3), velocities (n, 3)) from the written particles."""
    paths: dict[int, list] = {}
    for f, (drops, _) in sorted(frames_out.items()):
        t = (f - CLOCK.start_frame) / CLOCK.fps
        for i, p, v in zip(drops.ids, drops.positions_m, drops.velocities_mps, strict=True):
            paths.setdefault(int(i), []).append((t, p, v))
    return {
        i: (np.array([a[0] for a in r]), np.array([a[1] for a in r]), np.array([a[2] for a in r]))
        for i, r in paths.items()
    }


@pytest.fixture(scope="module")
def straight_run():
    ship = destroyer()
    return ship, run(ship, LIGHT, range(1, 61))


@pytest.fixture(scope="module")
def fits(straight_run):
    """Quadratic fit of z(t) and linear fits of x(t), y(t) for every id seen in >= 8 frames."""
    _, out = straight_run
    result = {}
    for i, (t, p, v) in trajectories(out).items():
        if len(t) >= 8:
            cz = np.polyfit(t, p[:, 2].astype(np.float64), 2)
            cx = np.polyfit(t, p[:, 0].astype(np.float64), 1)
            cy = np.polyfit(t, p[:, 1].astype(np.float64), 1)
            result[i] = (t, p, v, cz, cx, cy)
    assert len(result) > 300
    return result


# -- geometry -------------------------------------------------------------------


def test_ellipse_and_bow_half_angle_follow_the_paper():
    a, b = em.waterline_ellipse_m(L, B, k=0.985)
    assert a == pytest.approx(0.985 * L / 2)
    assert b == pytest.approx(a * B / L)
    # paper: eps ~ 1/20 for warships -> delta = 0.95 * 90 deg = 85.5 deg
    assert np.rad2deg(em.bow_half_angle_rad(1 / 20)) == pytest.approx(85.5)
    u = np.linspace(-np.pi, np.pi, 101)
    p = em.ellipse_points_m(a, b, u)
    np.testing.assert_allclose((p[:, 0] / a) ** 2 + (p[:, 1] / b) ** 2, 1.0, atol=1e-12)
    n, t = em.ellipse_outward_normal(a, b, u), em.ellipse_aft_tangent(a, b, u)
    np.testing.assert_allclose(np.sum(n * t, axis=1), 0.0, atol=1e-12)
    assert np.all(np.sum(n * p, axis=1) > 0)  # outward
    assert np.all(t[:, 0] <= 1e-12)  # never forward
    d = em.splay_direction(a, b, u, np.deg2rad(np.full(u.shape, 40.0)))
    np.testing.assert_allclose(np.sum(d * n, axis=1), np.sin(np.deg2rad(40.0)), atol=1e-12)


def test_bow_births_lie_on_the_bow_arc_uniform_in_u():
    ship = destroyer()
    births = sp.emit(ship, LIGHT, 1, FPS, 0.0, 10.0)
    a, b = em.waterline_ellipse_m(L, B)
    delta = em.bow_half_angle_rad(B / L)
    bow = births.emitter == em.BOW
    x, y = births.local_m[bow].T
    np.testing.assert_allclose((x / a) ** 2 + (y / b) ** 2, 1.0, atol=1e-12)
    u = np.arctan2(y / b, x / a)
    assert np.all(np.abs(u) < delta)
    # uniform in u: mean |u| / delta = 1/2, sd 0.29 / sqrt(n)
    assert np.mean(np.abs(u)) / delta == pytest.approx(0.5, abs=4 * 0.29 / np.sqrt(bow.sum()))


def test_side_births_cover_the_rest_of_the_ellipse_uniform_in_arc_length():
    ship = destroyer()
    births = sp.emit(ship, LIGHT, 2, FPS, 0.0, 10.0)
    a, b = em.waterline_ellipse_m(L, B)
    delta = em.bow_half_angle_rad(B / L)
    for e, sign in ((em.PORT, 1), (em.STARBOARD, -1)):
        x, y = births.local_m[births.emitter == e].T
        np.testing.assert_allclose((x / a) ** 2 + (y / b) ** 2, 1.0, atol=1e-12)
        u = np.arctan2(y / b, x / a)
        assert np.all(sign * u >= delta - 1e-12)
        # arc length from the bow arc's end, by direct quadrature
        uu = np.linspace(delta, np.pi, 20001)
        ds = np.hypot(a * np.sin(uu), b * np.cos(uu))
        arc = np.concatenate([[0], np.cumsum(0.5 * (ds[1:] + ds[:-1]) * np.diff(uu))])
        s = np.interp(np.abs(u), uu, arc) / arc[-1]
        assert np.mean(s) == pytest.approx(0.5, abs=4 * 0.29 / np.sqrt(len(s)))


def test_stern_launches_fill_the_cone():
    ship = destroyer(heading_deg=0.0)  # ship frame = world frame
    births = sp.emit(ship, LIGHT, 3, FPS, 0.0, 10.0)
    stern = births.emitter == em.STERN
    a, b = em.waterline_ellipse_m(L, B)
    np.testing.assert_allclose(births.local_m[stern, 0], -a)
    assert np.all(np.abs(births.local_m[stern, 1]) <= b / 2)
    rel = births.relative_mps[stern]
    e, half = np.deg2rad(LIGHT.stern_elevation_deg), np.deg2rad(LIGHT.stern_cone_deg)
    axis = np.array([-np.cos(e), 0.0, np.sin(e)])
    cos_axis = rel @ axis / np.linalg.norm(rel, axis=1)
    assert np.all(cos_axis >= np.cos(half) - 1e-12)
    # uniform in solid angle: cos from the axis uniform on [cos(half), 1]
    assert np.mean(cos_axis) == pytest.approx((1 + np.cos(half)) / 2, abs=2e-3)
    assert np.all(rel[:, 2] > 0)


# -- eq. 11 from the written positions ------------------------------------------


def test_written_paths_follow_eq_11_with_g_9_81(fits):
    g_fit = np.array([-2 * cz[0] for (_, _, _, cz, _, _) in fits.values()])
    assert np.max(np.abs(g_fit - G)) < 0.01
    assert np.median(np.abs(g_fit - G)) < 1e-3
    for t, p, v, cz, cx, cy in fits.values():
        # horizontal motion at constant velocity; the written velocity is the derivative
        assert np.max(np.abs(np.polyval(cx, t) - p[:, 0])) < 2e-3
        assert np.max(np.abs(np.polyval(cy, t) - p[:, 1])) < 2e-3
        np.testing.assert_allclose(v[:, 2], np.polyval(np.polyder(cz), t), atol=2e-3)
        np.testing.assert_allclose(v[:, 0], cx[0], atol=2e-3)


def _birth_from_fit(cz, cx, cy):
    """Time and place where the fitted parabola left z = 0 (the flat sea) going up."""
    c2, c1, c0 = cz
    t0 = (-c1 + np.sqrt(c1 * c1 - 4 * c2 * c0)) / (2 * c2)  # c2 < 0: the earlier root
    return t0, np.polyval(cx, t0), np.polyval(cy, t0)


def test_bow_particles_are_born_on_the_bow_arc_within_delta(straight_run, fits):
    ship, _ = straight_run
    a, b = em.waterline_ellipse_m(L, B)
    delta = em.bow_half_angle_rad(B / L)
    u_all = []
    for i, (_, _, _, cz, cx, cy) in fits.items():
        if sp.decode_ids(np.array([i]))[1][0] != em.BOW:
            continue
        t0, x0, y0 = _birth_from_fit(cz, cx, cy)
        rel = np.array([x0, y0]) - ship.track.position_m(t0)
        h = ship.track.heading_rad(t0)
        xs = np.cos(h) * rel[0] + np.sin(h) * rel[1]
        ys = -np.sin(h) * rel[0] + np.cos(h) * rel[1]
        assert (xs / a) ** 2 + (ys / b) ** 2 == pytest.approx(1.0, abs=2e-3)
        u_all.append(np.arctan2(ys / b, xs / a))
    u_all = np.array(u_all)
    assert len(u_all) > 100
    assert np.all(np.abs(u_all) < delta + 1e-3)
    assert np.max(np.abs(u_all)) > 0.9 * delta  # the whole arc emits


def test_apex_and_launch_speed_stay_within_u(fits):
    U = 10.0
    ship_v = U * np.array([np.cos(np.pi / 6), np.sin(np.pi / 6)])
    apex, speed = [], []
    for _, _, _, cz, cx, cy in fits.values():
        c2, c1, c0 = cz
        t0, _, _ = _birth_from_fit(cz, cx, cy)
        apex.append(c0 - c1 * c1 / (4 * c2))  # above the launch height 0
        vz0 = c1 + 2 * c2 * t0
        speed.append(np.linalg.norm([cx[0] - ship_v[0], cy[0] - ship_v[1], vz0]))
    assert max(apex) <= U**2 / (2 * G) * 1.001
    assert max(speed) <= U * 1.001
    assert max(speed) > 0.9 * U  # near U, not far below it


def test_launch_speeds_relative_to_the_hull_from_the_births():
    for U in (5.0, 15.0):
        births = sp.emit(destroyer(U), LIGHT, 4, FPS, 0.0, 5.0)
        rel = np.linalg.norm(births.relative_mps, axis=1)
        assert np.all(rel <= U * (1 + 1e-12))
        assert np.all(births.relative_mps[:, 2] ** 2 / (2 * G) <= U**2 / (2 * G) * (1 + 1e-12))
        # a straight track: the world velocity is the ship's plus the launch velocity
        ship_v = U * np.array([np.cos(np.pi / 6), np.sin(np.pi / 6), 0.0])
        np.testing.assert_allclose(
            births.velocity_mps - births.relative_mps, ship_v[None] + 0 * rel[:, None], atol=1e-9
        )


def test_turning_ship_adds_the_hull_point_velocity():
    track = Track.from_waypoints([0, 20, 40], [[0, 0], [200, 30], [330, 160]])
    ship = destroyer(track=track)
    births = sp.emit(ship, LIGHT, 6, FPS, 10.0, 11.0)
    # the emitter point's own velocity, by finite difference of its world position
    h = 1e-4
    t = births.time_s

    def point(ts):
        hd = track.heading_rad(ts)
        c, s = np.cos(hd), np.sin(hd)
        lx, ly = births.local_m.T
        return track.position_m(ts) + np.stack([c * lx - s * ly, s * lx + c * ly], axis=1)

    hull_v = (point(t + h) - point(t - h)) / (2 * h)
    np.testing.assert_allclose(
        births.velocity_mps[:, :2] - births.relative_mps[:, :2], hull_v, atol=1e-4
    )


def test_emitters_ride_the_moving_hull():
    """With the hull heaving, rolling, pitching, surging, swaying and yawing, each droplet
    leaves from its emitter point carried by that motion (x, y), with the velocity of that
    hull point (finite differences of the carried point, heave rate included) plus its launch
    velocity turned with the hull: the same launch relative to the hull as a level one."""
    from shipwake_cli.physics.motion import attitude_matrix

    amp = np.array([0.4, 0.3, 1.2, 0.08, 0.05, 0.03])  # m, m, m, rad, rad, rad
    w = np.array([0.5, 0.7, 0.6, 0.9, 0.6, 0.4])

    def motion(t):
        t = np.asarray(t, dtype=np.float64)[:, None]
        return amp * np.sin(w * t), amp * w * np.cos(w * t)

    level = destroyer()
    riding = sp.SprayShip("destroyer", 0, level.track, L, B, T, motion)
    a = sp.emit(level, LIGHT, 4, FPS, 2.0, 3.0)
    b = sp.emit(riding, LIGHT, 4, FPS, 2.0, 3.0)
    np.testing.assert_array_equal(a.ids, b.ids)
    t, heading = b.time_s, np.radians(30.0)

    def carried(ts):
        values, _ = motion(ts)
        p = np.column_stack([b.local_m, np.zeros(len(ts))])
        rot = attitude_matrix(heading + values[:, 5], values[:, 4], values[:, 3])
        c, s = np.cos(heading), np.sin(heading)
        shift = np.column_stack(
            [c * values[:, 0] - s * values[:, 1], s * values[:, 0] + c * values[:, 1], values[:, 2]]
        )
        return (
            level.track.position_m(ts) + (np.einsum("nij,nj->ni", rot, p) + shift)[:, :2],
            (np.einsum("nij,nj->ni", rot, p)[:, 2] + values[:, 2]),
            rot,
        )

    xy, _, rot = carried(t)
    np.testing.assert_allclose(b.position_m, xy, atol=1e-9)
    assert np.abs(b.position_m - a.position_m).max() > 0.3
    h = 1e-5
    (xy1, z1, _), (xy0, z0, _) = carried(t + h), carried(t - h)
    hull_v = np.column_stack([(xy1 - xy0) / (2 * h), (z1 - z0) / (2 * h)])
    np.testing.assert_allclose(b.velocity_mps - b.relative_mps, hull_v, atol=1e-5)
    assert np.abs(hull_v[:, 2]).max() > 0.5
    level_rel = np.einsum("nji,nj->ni", rot, b.relative_mps)  # back to the hull's axes
    c, s = np.cos(heading), np.sin(heading)
    level_a = np.column_stack(
        [c * a.relative_mps[:, 0] + s * a.relative_mps[:, 1], -s * a.relative_mps[:, 0]
         + c * a.relative_mps[:, 1], a.relative_mps[:, 2]]
    )  # fmt: skip
    np.testing.assert_allclose(level_rel, level_a, atol=1e-9)


# -- landing ----------------------------------------------------------------------


def test_landings_on_a_flat_sea_are_where_the_parabola_meets_it(straight_run):
    ship, out = straight_run
    births = sp.emit(ship, LIGHT, 5, FPS, -5.0, 2.5)
    index = {int(i): k for k, i in enumerate(births.ids)}
    _, landings = out[60]
    assert len(landings) > 100
    k = np.array([index[int(i)] for i in landings.ids])
    vz = births.velocity_mps[k, 2]
    t_exact = births.time_s[k] + 2 * vz / G  # z0 = 0: z = vz t - g t^2 / 2 = 0
    # linear interpolation between frames: |error| <= g dt^2 / 8 / |vz| ~ 1 ms
    np.testing.assert_allclose(landings.time_s, t_exact, atol=5e-3)
    age = landings.time_s - births.time_s[k]
    x_exact = births.position_m[k, 0] + births.velocity_mps[k, 0] * age
    np.testing.assert_allclose(landings.x_m, x_exact, atol=1e-9)


def test_at_most_one_percent_below_the_surface_on_a_rough_sea():
    ship = destroyer(12.0)
    sea = RoughSea(ship.track)
    out = run(ship, LIGHT, range(1, 49), sea)
    total, landed = 0, 0
    for f, (drops, landings) in out.items():
        h = sea(f, drops.positions_m[:, 0].astype(float), drops.positions_m[:, 1].astype(float))
        below = int(np.sum(drops.positions_m[:, 2] < h - 0.2))
        assert below <= 0.01 * len(drops), f"frame {f}: {below} of {len(drops)} below"
        total += len(drops)
        landed += len(landings)
    assert total > 10_000 and landed > 1000


def test_a_droplet_never_comes_back_and_ids_are_unique():
    ship = destroyer(12.0)
    out = run(ship, LIGHT, range(1, 49), RoughSea(ship.track))
    seen: dict[int, list[int]] = {}
    for f, (drops, _) in out.items():
        assert drops.ids.dtype == np.int64 and np.all(drops.ids >= 0)
        assert len(np.unique(drops.ids)) == len(drops.ids)
        for i in drops.ids:
            seen.setdefault(int(i), []).append(f)
    spans = np.array([max(fs) - min(fs) + 1 - len(fs) for fs in seen.values()])
    assert np.all(spans == 0)
    assert len(seen) > 5000


def test_lifetime_bounds_a_droplet():
    params = sp.SprayParams(bow_rate=4.0, side_rate=0.0, stern_rate=0.0, lifetime_s=0.5)
    ship = destroyer()
    births = sp.emit(ship, params, 5, FPS, -10.0, 10.0)
    born_at = dict(zip(births.ids.tolist(), births.time_s, strict=True))
    deep = run(ship, params, range(1, 30), lambda f, x, y: np.full_like(x, -1e6))
    for f, (drops, landings) in deep.items():
        age = (f - 1) / FPS - np.array([born_at[i] for i in drops.ids.tolist()])
        assert len(drops) > 100 and len(landings) == 0
        assert np.all(age < 0.5) and np.max(age) > 0.45


# -- determinism ------------------------------------------------------------------


@pytest.mark.parametrize("drag", [False, True])
def test_frame_alone_equals_the_frame_of_a_full_run(drag):
    track = Track.from_waypoints([0, 20, 40], [[0, 0], [200, 30], [330, 160]])
    ship = destroyer(track=track, index=3)
    params = sp.SprayParams(bow_rate=4.0, side_rate=2.0, stern_rate=2.0, drag=drag)
    sea = RoughSea(track)
    full = run(ship, params, range(1, 41), sea)
    for f in (1, 2, 23, 40):
        alone, land = sp.spray_at_frame(ship, params, 5, CLOCK, f, sea)
        ref, ref_land = full[f]
        for name in ("ids", "positions_m", "velocities_mps", "radii_m"):
            np.testing.assert_array_equal(getattr(alone, name), getattr(ref, name))
        for name in ("ids", "x_m", "y_m", "time_s"):
            np.testing.assert_array_equal(getattr(land, name), getattr(ref_land, name))


def test_a_memo_used_out_of_order_changes_nothing():
    track = Track.from_waypoints([0, 20, 40], [[0, 0], [200, 30], [330, 160]])
    ship = destroyer(track=track)
    sea = RoughSea(track)
    memo = sp.SprayMemo()
    for f in (30, 12, 13, 15, 14, 120, 121, 1):
        got, land = sp.spray_at_frame(ship, LIGHT, 5, CLOCK, f, sea, memo)
        ref, ref_land = sp.spray_at_frame(ship, LIGHT, 5, CLOCK, f, sea)
        np.testing.assert_array_equal(got.ids, ref.ids)
        np.testing.assert_array_equal(got.positions_m, ref.positions_m)
        np.testing.assert_array_equal(land.time_s, ref_land.time_s)


def test_seeded_per_ship_emitter_and_step():
    ship = destroyer()
    a = sp.emit(ship, LIGHT, 11, FPS, 0.0, 2.0)
    b = sp.emit(ship, LIGHT, 11, FPS, 0.0, 2.0)
    np.testing.assert_array_equal(a.velocity_mps, b.velocity_mps)
    c = sp.emit(ship, LIGHT, 12, FPS, 0.0, 2.0)
    assert not np.array_equal(a.time_s[:50], c.time_s[:50])
    # another emitter's rate does not change the bow's droplets
    more_side = sp.SprayParams(bow_rate=4.0, side_rate=9.0, stern_rate=0.0)
    d = sp.emit(ship, more_side, 11, FPS, 0.0, 2.0)
    for births in (a, d):
        assert np.sum(births.emitter == em.BOW) > 0
    bow_a, bow_d = a.take(a.emitter == em.BOW), d.take(d.emitter == em.BOW)
    np.testing.assert_array_equal(bow_a.ids, bow_d.ids)
    np.testing.assert_array_equal(bow_a.velocity_mps, bow_d.velocity_mps)
    # another ship index: other droplets, other ids
    e = sp.emit(destroyer(index=1), LIGHT, 11, FPS, 0.0, 2.0)
    assert not set(e.ids) & set(a.ids)
    assert np.all(sp.decode_ids(e.ids)[0] == 1)


def test_a_re_keyed_stream_is_a_new_philox_of_that_key():
    """StepStreams.at gives the numbers of step_generator's own Philox, stream after
    stream, whatever was drawn from the one before (the emission's counts and blocks)."""
    from shipwake_cli.physics.spray.emission import StepStreams, step_generator

    rng = np.random.default_rng(3)
    for seed, ship in ((0, 0), (2**64 - 1, 2047), (123456789, 5)):
        streams = StepStreams(seed, ship)
        for _ in range(40):
            emitter, step = int(rng.integers(0, 4)), int(rng.integers(-(2**35) + 1, 2**35))
            mine, fresh = streams.at(emitter, step), step_generator(seed, ship, emitter, step)
            n = int(rng.integers(0, 9))
            assert mine.random() == fresh.random()
            np.testing.assert_array_equal(mine.random((n, 6)), fresh.random((n, 6)))
            assert mine.integers(0, 2**62) == fresh.integers(0, 2**62)


def test_ids_round_trip_and_fit_int64():
    emitter = np.array([0, 1, 2, 3, 3])
    step = np.array([-(2**35) + 1, -1, 0, 5, 2**35 - 1])
    index = np.array([0, 1, 2, 3, 2**14 - 1])
    ids = sp.make_ids(2047, emitter, step, index)
    assert ids.dtype == np.int64 and np.all(ids > 0)
    ship, e, s, i = sp.decode_ids(ids)
    assert np.all(ship == 2047)
    np.testing.assert_array_equal(e, emitter)
    np.testing.assert_array_equal(s, step)
    np.testing.assert_array_equal(i, index)


# -- rates and the cap -------------------------------------------------------------


def expected_rate(params, U):
    """The documented law: (bow + side + stern) rate x L x (U / 10 m/s)^p, zero below min speed."""
    if params.min_speed_mps > U:
        return 0.0
    per_m = params.bow_rate + params.side_rate + params.stern_rate
    return per_m * L * (U / 10.0) ** params.rate_exponent


def test_emission_rate_follows_the_law_and_grows_with_speed():
    params = sp.SprayParams()
    measured = []
    for U in (5.0, 10.0, 15.0):
        births = sp.emit(destroyer(U), params, 9, FPS, 0.0, 4.0)
        rate = len(births) / 4.0
        assert rate == pytest.approx(expected_rate(params, U), rel=0.02)
        measured.append(rate)
    assert measured[0] < measured[1] < measured[2]


def test_no_spray_below_the_minimum_speed():
    params = sp.SprayParams(min_speed_mps=2.0)
    assert len(sp.emit(destroyer(1.95), params, 1, FPS, 0.0, 5.0)) == 0
    assert len(sp.emit(destroyer(2.05), params, 1, FPS, 0.0, 5.0)) > 0
    # at rest before its track starts (no extend_back): nothing
    moored = Track.straight((0.0, 0.0), 0.0, 10.0, start_time_s=3.0, extend_back=False)
    births = sp.emit(destroyer(track=moored), params, 1, FPS, 0.0, 5.0)
    assert len(births) > 0 and births.time_s.min() >= 3.0 - params.step_s(FPS)
    drops, _ = sp.spray_at_frame(destroyer(1.95), params, 1, CLOCK, 30, flat)
    assert len(drops) == 0


def test_max_particles_caps_every_frame_and_thins_emitters_alike():
    cap = 400
    capped = sp.SprayParams(max_particles=cap)
    ship = destroyer(15.0)
    free = run(ship, sp.SprayParams(), [40])
    assert len(free[40][0]) > 5 * cap  # the cap binds
    out = run(ship, capped, range(1, 49))
    assert max(len(d) for d, _ in out.values()) <= cap
    assert min(len(d) for d, _ in out.values()) > cap / 10
    births = sp.emit(ship, capped, 5, FPS, 0.0, 2.0)
    share = np.bincount(births.emitter, minlength=4) / len(births)
    per_m = np.array([20.0, 5.0, 5.0, 8.0]) / 38.0
    np.testing.assert_allclose(share, per_m, atol=0.05)


# -- drag ---------------------------------------------------------------------------


def test_drag_matches_an_independent_integration():
    k = G / 6.5
    p0 = np.array([[1.0, 2.0, 0.5]])
    v0 = np.array([[3.0, -1.0, 7.0]])
    ages = np.linspace(0.0, 2.0, 9)

    def rhs(_, s):
        return np.concatenate([s[3:], [-k * s[3], -k * s[4], -G - k * s[5]]])

    ode = solve_ivp(
        rhs, (0, 2), np.concatenate([p0[0], v0[0]]), t_eval=ages, rtol=1e-11, atol=1e-12
    )
    pos, vel = sp.ballistic_state(np.repeat(p0, 9, 0), np.repeat(v0, 9, 0), ages, k)
    np.testing.assert_allclose(pos, ode.y[:3].T, atol=1e-7)
    np.testing.assert_allclose(vel, ode.y[3:].T, atol=1e-7)
    _, late = sp.ballistic_state(p0, v0, np.array([30.0]), k)
    assert late[0, 2] == pytest.approx(-6.5, rel=1e-6)


# -- landing foam -------------------------------------------------------------------


def test_landing_foam_conserves_splash_area_and_fades():
    grid = Grid.from_domain((0.0, 0.0), (100.0, 100.0), 2.0)
    rng = np.random.default_rng(0)
    n = 400
    x, y = rng.uniform(-40, 40, n), rng.uniform(-40, 40, n)
    t = rng.uniform(0.0, 1.0, n)
    land = Landings("s", np.arange(n), x, y, t, np.full(n, 0.05, np.float32))
    params = sp.SprayParams(foam_splash_radius_m=0.5, foam_fade_s=1.5)
    foam = sp.landing_foam(grid, land, 1.0, params)
    assert foam.dtype == np.float32 and foam.shape == grid.shape
    assert foam.min() >= 0.0 and foam.max() < 1.0
    area = -np.log1p(-foam.astype(np.float64)) * 4.0
    expected = np.sum(np.pi * 0.25 * (1 - (1.0 - t) / 1.5))
    assert area.sum() == pytest.approx(expected, rel=1e-4)
    # the same splash anywhere in a cell covers the same total area
    one = [
        Landings("s", np.array([0]), np.array([x0]), np.array([0.3]), np.zeros(1), np.ones(1))
        for x0 in (0.0, 0.7, 1.3)
    ]
    totals = [(-np.log1p(-sp.landing_foam(grid, o, 0.0, params).astype(float))).sum() for o in one]
    np.testing.assert_allclose(totals, np.pi * 0.25 / 4.0, rtol=1e-5)
    assert sp.landing_foam(grid, land, 10.0, params).max() == 0.0


def test_landing_foam_of_several_ships_is_the_union_of_their_coverages():
    from shipwake_cli.physics.spray.foam import add_landing_foam, combine_foam, landing_foam

    grid = Grid.from_domain((0.0, 0.0), (100.0, 80.0), 0.5)
    rng = np.random.default_rng(4)

    def splashes(name, x0):
        n = 400
        return Landings(name, np.arange(n), x0 + rng.normal(0, 4, n), rng.normal(0, 4, n),
                        rng.uniform(0.0, 0.9, n), np.full(n, 0.05, np.float32))  # fmt: skip

    a, b = splashes("a", -10.0), splashes("b", 5.0)
    base = np.full(grid.shape, 0.2, np.float32)
    both = add_landing_foam(base, grid, [a, b], 1.0, 0.5, 1.0)
    one_by_one = combine_foam(combine_foam(base, landing_foam(grid, a, 1.0, 0.5, 1.0)),
                              landing_foam(grid, b, 1.0, 0.5, 1.0))  # fmt: skip
    np.testing.assert_allclose(both, one_by_one, atol=2e-6)
    assert both.max() > 0.9
    far = np.abs(grid.mesh_m()[0]) > 40.0  # no splash reaches there: foam as it was
    np.testing.assert_array_equal(both[far], base[far])


def test_frame_times_ridden_are_the_motions_a_frame_asks():
    """The frame times a frame's emission rides are those its hull-motion calls ask:
    the whole look-back for a frame computed alone, one new interval after the frame before."""
    asked: list[float] = []

    def motion(t):
        t = np.asarray(t, dtype=np.float64)
        asked.extend(np.unique(np.floor(t * FPS)).tolist())
        return np.zeros((len(t), 6)), np.zeros((len(t), 6))

    level = destroyer()
    ship = sp.SprayShip("destroyer", 0, level.track, L, B, T, motion)
    memo = sp.SprayMemo()
    for frame in (30, 31):
        times = sp.frame_times_ridden(ship, LIGHT, CLOCK, frame, memo)
        asked.clear()
        sp.spray_at_frame(ship, LIGHT, 5, CLOCK, frame, flat, memo)
        nodes = {round(t * FPS) for t in times}
        assert {int(n) for n in asked} <= nodes  # each birth's interval starts at a node
        assert all(n + 1 in nodes for n in asked)  # and ends at one
        assert len(nodes) == (len(set(asked)) + 1 if asked else 0)
    lookback = sp.frame_times_ridden(ship, LIGHT, CLOCK, 40, sp.SprayMemo())
    assert len(lookback) >= (LIGHT.lifetime_s + LIGHT.foam_fade_s) * FPS
    assert len(sp.frame_times_ridden(ship, LIGHT, CLOCK, 32, memo)) <= 3


@pytest.mark.parametrize(("cell", "radius"), [(0.195, 0.5), (2.0, 0.5), (0.1, 1.3)])
def test_compiled_landing_splat_is_the_numpy_definitions_bits(cell, radius):
    """The splash areas summed onto the grid by the compiled pass: the bits of the numpy
    definition's terms summed by ``np.bincount`` (landings inside, on the edges and
    outside the grid)."""
    from shipwake_cli.physics.spray.foam import splat_area_m2, splat_area_m2_numpy

    grid = Grid((-20.0, 15.0), (cell, -cell), (int(30 / cell), int(40 / cell)))
    rng = np.random.default_rng(int(cell * 1000))
    n = 3000
    x = rng.uniform(-25.0, 25.0, n)
    y = rng.uniform(-20.0, 20.0, n)
    area = np.pi * radius**2 * rng.uniform(0.0, 1.0, n)
    got = splat_area_m2(grid, x, y, area, radius)
    want = splat_area_m2_numpy(grid, x, y, area, radius)
    np.testing.assert_array_equal(got.view(np.uint64), want.view(np.uint64))
    inside = (x > -20.0) & (x < -20.0 + grid.nx * cell) & (y < 15.0) & (y > 15.0 - grid.ny * cell)
    assert got.sum() > 0.5 * area[inside].sum()
