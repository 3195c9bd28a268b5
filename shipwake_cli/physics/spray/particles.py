"""Bow, side and stern spray particles (method.md section 9, the paper's section 4, eqs. 10-11).

Every frame is a pure function of (ship, parameters, seed, frame clock, frame,
water surface): :func:`spray_at_frame` carries nothing from frame to frame
unless it is handed a :class:`SprayMemo`, a cache whose use gives the same
bytes (the tests check it).

Emission (:mod:`spray_emission`): droplets are born in steps of
``1 / (fps substeps)`` s from counter-based random streams keyed by (seed,
ship, emitter, step). Emitter ``e`` emits ``R_e = rate_e L (U / 10 m/s)^p``
droplets per second, nothing below ``min_speed_mps``. Relative to the hull a
droplet leaves at ``V0 = f U``, ``f`` at most 1 (a sheet leaving a steady bow
moves at no more than about U relative to the hull), so its apex is at most
``U^2 / (2 g)`` above the point it leaves. Its world velocity adds the velocity
of the hull point it leaves (ship velocity plus yaw rate x lever arm), with
position and heading from the track at its birth time. It leaves from the
water surface under its emitter point, interpolated linearly in time between
the two frames around its birth.

Motion is eq. 11, ``p = p0 + v0 t - g t^2 / 2 z``, or with ``drag`` the closed
form of linear drag ``dv/dt = -g z - (g / v_t) v`` (``v_t`` the terminal speed).

End. A droplet ends when its age reaches ``lifetime_s``, or at the first frame
time after its birth at which it is below the water surface under it: it has
landed, at the crossing interpolated between that check and the one before.
It never comes back. So a frame checks each droplet born in the last
``lifetime_s + foam_fade_s`` seconds (the foam of the last ``foam_fade_s``
needs their landings) against the surface at every frame time since its
birth, sampling only the droplet's own points: ``ceil((lifetime_s +
foam_fade_s) fps) + 1`` frames' surfaces and about (droplets in flight) x
(frames of flight) samples. With a memo a frame that follows the one computed
before it checks only its own frame time.

Cap. At most ``max_particles`` droplets of a ship are alive at once: a step's
total count is limited to ``max_particles // (ceil(lifetime / dt) + 1)``, the
number of steps one lifetime touches; a step over it keeps that many of its
droplets, each equally likely (a multivariate hypergeometric draw from a
stream of its own), so all emitters are thinned alike. The limit is decided per
step, from the step alone, so it is frame-independent and no droplet is ever
dropped after it was shown. It is conservative: most droplets land long before
``lifetime_s``, so a capped ship shows fewer than ``max_particles``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from shipwake_cli.frame import SprayParticles
from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import G
from shipwake_cli.physics.spray.emission import (
    Births,
    SprayParams,
    SprayShip,
    blocks_to_emit,
    emit,
)
from shipwake_cli.physics.spray.foam import Landings
from shipwake_cli.physics.spray.foam import landing_foam as _landing_foam


class HeightSampler(Protocol):
    """Water surface height (ocean plus ship waves), metres, at world points at a frame's time."""

    def __call__(self, frame: int, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray: ...


class FrameClock(Protocol):
    """Frame f is at t = (f - start_frame) / fps seconds."""

    @property
    def fps(self) -> float: ...

    @property
    def start_frame(self) -> int: ...


# -- motion ----------------------------------------------------------------------


def ballistic_state(
    p0_m: np.ndarray, v0_mps: np.ndarray, age_s: np.ndarray, drag_rate_per_s: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """Position (n, 3) m and velocity (n, 3) m/s ``age_s`` after launch.

    Eq. 11 without drag; with ``drag_rate_per_s = k > 0`` the exact solution of
    ``dv/dt = -g z - k v``: ``v = v_inf + (v0 - v_inf) e^{-k t}``, ``v_inf = -g/k z``.
    """
    t = np.asarray(age_s, dtype=np.float64)[:, None]
    down = np.array([0.0, 0.0, -G])
    if drag_rate_per_s <= 0.0:
        return p0_m + v0_mps * t + 0.5 * down * t**2, v0_mps + down * t
    k = drag_rate_per_s
    v_inf = down / k
    pos = p0_m + v_inf * t + (v0_mps - v_inf) * (-np.expm1(-k * t)) / k
    return pos, v_inf + (v0_mps - v_inf) * np.exp(-k * t)


def drag_rate_per_s(params: SprayParams) -> float:
    """k = g / v_t with drag on, 0 without."""
    return G / params.drag_terminal_speed_mps if params.drag else 0.0


# -- flight and landing ------------------------------------------------------------


@dataclass(eq=False)
class FlightState:
    """The droplets of a window after the surface checks through ``frame``.

    z0_m : launch height; landed, land_time_s, land_xy_m : landings found;
    d_prev_m, t_prev_s : height above the surface at the last check, and its time
    """

    frame: int
    births: Births
    z0_m: np.ndarray
    landed: np.ndarray
    land_time_s: np.ndarray
    land_xy_m: np.ndarray
    d_prev_m: np.ndarray
    t_prev_s: np.ndarray
    frames_sampled: int = 0

    @classmethod
    def fresh(cls, births: Births, frame: int) -> FlightState:
        n = len(births)
        return cls(
            frame,
            births,
            np.zeros(n),
            np.zeros(n, bool),
            np.full(n, np.nan),
            np.full((n, 2), np.nan),
            np.zeros(n),
            births.time_s.copy(),
        )

    def resumed(self, births: Births) -> tuple[FlightState, int] | None:
        """This state carried over to a later window ``births``, and how many it carried.

        None when the windows do not line up (then start afresh).
        """
        start = int(np.searchsorted(self.births.time_s, births.time_s[:1], side="left")[0])
        m = len(self.births) - start if len(births) else 0
        if m > len(births) or not np.array_equal(births.ids[:m], self.births.ids[start:]):
            return None
        new = FlightState.fresh(births, self.frame)
        for name in ("z0_m", "landed", "land_time_s", "land_xy_m", "d_prev_m", "t_prev_s"):
            getattr(new, name)[:m] = getattr(self, name)[start:]
        return new, m


def _range(sorted_values: np.ndarray, lo: float, hi: float) -> slice:
    """Indices of ``lo <= v < hi`` in a sorted array."""
    a, b = np.searchsorted(sorted_values, [lo, hi], side="left")
    return slice(int(a), int(b))


def fly(
    births: Births,
    params: SprayParams,
    clock: FrameClock,
    frame: int,
    surface: HeightSampler,
    resume: FlightState | None = None,
) -> FlightState:
    """Follow every droplet from its birth to ``frame``, checking the surface at each frame time.

    One sampler call per frame time from the earliest birth (or from
    ``resume.frame``, whose checks are taken over) to ``frame``, holding the
    emitter points of the droplets born around that frame (their launch
    height) and the positions of the droplets still in flight.
    """
    fps, start = float(clock.fps), int(clock.start_frame)
    t_b = births.time_s
    scaled = t_b * fps
    k0 = start + np.floor(scaled).astype(np.int64)
    w = scaled - np.floor(scaled)
    state, n_old, first, checked = _begin(births, k0, frame, resume)
    p0 = np.concatenate([births.position_m, np.zeros((len(births), 1))], axis=1)
    k_drag = drag_rate_per_s(params)
    for k in range(first, frame + 1):
        t_k = (k - start) / fps
        now = _range(k0, k, k + 1)
        before = _range(k0, k - 1, k)
        if k <= checked:  # resumed: only the new droplets' launch heights at this frame
            now = slice(max(now.start, n_old), max(now.stop, n_old))
            before, cand = slice(0, 0), np.zeros(0, np.int64)
        else:
            live = int(np.searchsorted(t_b, t_k - params.lifetime_s, side="right"))
            cand = np.arange(live, before.stop)
            cand = cand[~state.landed[cand]]
        pos, _ = ballistic_state(p0[cand], births.velocity_mps[cand], t_k - t_b[cand], k_drag)
        xe = births.position_m
        xs = np.concatenate([xe[now, 0], xe[before, 0], pos[:, 0]])
        if len(xs) == 0:
            continue
        ys = np.concatenate([xe[now, 1], xe[before, 1], pos[:, 1]])
        h = np.asarray(surface(k, xs, ys), dtype=np.float64)
        state.frames_sampled += 1
        n_now, n_before = now.stop - now.start, before.stop - before.start
        state.z0_m[now] += (1.0 - w[now]) * h[:n_now]
        state.z0_m[before] += w[before] * h[n_now : n_now + n_before]
        _check(state, cand, pos[:, 2], h[n_now + n_before :], t_k, p0, k_drag)
    state.frame = frame
    return state


def _begin(
    births: Births, k0: np.ndarray, frame: int, resume: FlightState | None
) -> tuple[FlightState, int, int, int]:
    """(state, droplets carried over, first frame to visit, last frame already checked)."""
    carried = resume.resumed(births) if resume is not None and len(births) else None
    if carried is not None:
        state, n_old = carried
        return state, n_old, state.frame, state.frame
    first = int(k0.min()) if len(births) else frame + 1
    return FlightState.fresh(births, frame), 0, first, first - 1


def _check(
    state: FlightState,
    cand: np.ndarray,
    dz_m: np.ndarray,
    h_m: np.ndarray,
    t_k: float,
    p0: np.ndarray,
    k_drag: float,
) -> None:
    """Mark the candidates below the surface at ``t_k`` as landed, at the interpolated crossing."""
    d = state.z0_m[cand] + dz_m - h_m
    down = d < 0.0
    hit = cand[down]
    t_prev = state.t_prev_s[hit]
    s = state.d_prev_m[hit] / (state.d_prev_m[hit] - d[down])
    state.land_time_s[hit] = t_prev + s * (t_k - t_prev)
    age = state.land_time_s[hit] - state.births.time_s[hit]
    at, _ = ballistic_state(p0[hit], state.births.velocity_mps[hit], age, k_drag)
    state.land_xy_m[hit] = at[:, :2]
    state.landed[hit] = True
    state.d_prev_m[cand] = d
    state.t_prev_s[cand] = t_k


# -- the entry point -------------------------------------------------------------


@dataclass(eq=False)
class SprayMemo:
    """A cache for :func:`spray_at_frame` over one run: emitted blocks and the last flight state.

    Results are the same with or without it. Hold one per run (one set of
    ships, parameters, seed, clock and surface sampler).
    """

    blocks: dict[int, dict[int, Births]] = field(default_factory=dict)
    flights: dict[int, FlightState] = field(default_factory=dict)


def _horizon_s(params: SprayParams) -> float:
    return params.lifetime_s + params.foam_fade_s


def _births_window(params: SprayParams, clock: FrameClock, frame: int) -> tuple[float, float]:
    """(t_lo, t_f): the droplets a frame holds or has landed are born in ``(t_lo, t_f]``."""
    t_f = (frame - clock.start_frame) / float(clock.fps)
    return t_f - _horizon_s(params), t_f


def frame_times_ridden(
    ship: SprayShip, params: SprayParams, clock: FrameClock, frame: int, memo: SprayMemo | None
) -> list[float]:
    """The frame times whose hull motion :func:`spray_at_frame` asks for ``ship`` at ``frame``:
    the ends of the frame intervals it has still to emit (none kept in ``memo``)."""
    fps = float(clock.fps)
    t_lo, t_f = _births_window(params, clock, frame)
    kept = memo.blocks.get(ship.index) if memo is not None else None
    blocks = blocks_to_emit(fps, t_lo, t_f, kept)
    nodes = sorted({n for b in blocks for n in (b, b + 1)})
    return [n / fps for n in nodes]


def spray_at_frame(
    ship: SprayShip,
    params: SprayParams,
    seed: int,
    clock: FrameClock,
    frame: int,
    surface: HeightSampler,
    memo: SprayMemo | None = None,
) -> tuple[SprayParticles, Landings]:
    """The live droplets of ``ship`` at ``frame`` (sorted by id), and its landings of the
    last ``foam_fade_s`` seconds."""
    fps = float(clock.fps)
    t_lo, t_f = _births_window(params, clock, frame)
    blocks = memo.blocks.setdefault(ship.index, {}) if memo is not None else None
    births = emit(ship, params, seed, fps, t_lo, t_f, blocks)
    resume = memo.flights.get(ship.index) if memo is not None else None
    if resume is not None and not resume.frame < frame:
        resume = None
    flight = fly(births, params, clock, frame, surface, resume)
    if memo is not None and blocks is not None:
        memo.flights[ship.index] = flight
        oldest = int(np.floor(t_lo * fps)) - 1
        for block in [b for b in blocks if b < oldest]:
            del blocks[block]
    return _particles(ship, params, flight, t_f), _landings(ship, params, flight, t_f)


def _particles(
    ship: SprayShip, params: SprayParams, flight: FlightState, t_f: float
) -> SprayParticles:
    births = flight.births
    age = t_f - births.time_s
    alive = np.flatnonzero(~flight.landed & (age < params.lifetime_s))
    alive = alive[np.argsort(births.ids[alive], kind="stable")]
    p0 = np.concatenate([births.position_m[alive], flight.z0_m[alive, None]], axis=1)
    pos, vel = ballistic_state(p0, births.velocity_mps[alive], age[alive], drag_rate_per_s(params))
    return SprayParticles(
        ship.name,
        births.ids[alive],
        pos.astype(np.float32),
        vel.astype(np.float32),
        births.radii_m[alive],
    )


def _landings(ship: SprayShip, params: SprayParams, flight: FlightState, t_f: float) -> Landings:
    recent = np.flatnonzero(flight.landed & (flight.land_time_s > t_f - params.foam_fade_s))
    return Landings(
        ship.name,
        flight.births.ids[recent],
        flight.land_xy_m[recent, 0],
        flight.land_xy_m[recent, 1],
        flight.land_time_s[recent],
        flight.births.radii_m[recent],
    )


def landing_foam(grid: Grid, landings: Landings, t_s: float, params: SprayParams) -> np.ndarray:
    """Foam coverage (ny, nx) float32 in [0, 1) from landings (see foam.landing_foam)."""
    return _landing_foam(grid, landings, t_s, params.foam_splash_radius_m, params.foam_fade_s)
