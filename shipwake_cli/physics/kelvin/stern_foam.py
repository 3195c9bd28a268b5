"""The stern's turbulent wake: a foam strip behind the ship (the ``foam`` field).

The propellers and the hull's boundary layer leave a strip of churned, bubbly
water about a beam wide behind the stern that widens and fades over minutes.
Foam left at age ``tau`` (seconds since the stern was there):

    width  w(tau) = w0 sqrt(1 + tau / T_spread),      w0 = width_beams * B
    peak   f(tau) = f0(U) (w0 / w(tau)) exp(-tau / T_fade),
    f0(U)  = intensity * min(U / full_speed, 1)        (U the speed then)
    across the strip: f(tau) exp(-4 ln 2 (y / w)^2)    (w the full width at half maximum)

The square-root widening is that of a turbulent wake spreading by diffusion;
the factor w0 / w keeps the amount of foam across the strip constant while it
spreads, and the exponential is the bubbles' decay. Defaults: w0 = 1 beam,
T_spread = 60 s (twice as wide after 3 minutes), T_fade = 300 s; at 10 m/s
the strip of a destroyer is 18 m wide at the stern, 44 m wide and 0.15 strong
5 minutes (3 km) behind. The strip follows the path the stern took, so it
bends with the track; nothing lies ahead of the stern.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.splat import (
    EpochLattices,
    FrameLattice,
    SplatAccumulator,
    lattice_over,
    sample_levels,
)
from shipwake_cli.physics.track import Track

_STEP_S = 0.5
_ACROSS = 25
"""Samples across the strip, spanning +-1.5 widths."""


@dataclass(frozen=True)
class SternFoamParams:
    """Stern foam strip (scenario ``foam.stern``).

    width_beams : full width at half maximum at the stern, in beams (> 0)
    spread_time_s : T_spread, seconds for the width to grow by sqrt(2) (> 0)
    fade_time_s : T_fade, e-folding time of the foam, seconds (> 0)
    full_speed_mps : speed from which the stern foams fully, m/s (> 0)
    intensity : foam fraction at the stern at full speed, 0..1
    cutoff : foam below this is left out (the strip's length), 0..1
    """

    width_beams: float = 1.0
    spread_time_s: float = 60.0
    fade_time_s: float = 300.0
    full_speed_mps: float = 5.0
    intensity: float = 1.0
    cutoff: float = 1e-3

    def __post_init__(self) -> None:
        positive = ("width_beams", "spread_time_s", "fade_time_s", "full_speed_mps")
        for name in positive:
            if not getattr(self, name) > 0.0:
                raise ValueError(f"SternFoamParams: {name} must be > 0")
        if not 0.0 < self.intensity <= 1.0:
            raise ValueError("SternFoamParams: intensity must be in (0, 1]")
        if not 0.0 < self.cutoff < 1.0:
            raise ValueError("SternFoamParams: cutoff must be in (0, 1)")

    def width_m(self, beam_m: float, age_s: np.ndarray) -> np.ndarray:
        """Full width at half maximum of the strip at age ``age_s``, metres."""
        return self.width_beams * beam_m * np.sqrt(1.0 + np.asarray(age_s) / self.spread_time_s)

    def peak(self, speed_mps: np.ndarray, age_s: np.ndarray) -> np.ndarray:
        """Foam on the strip's centre line at age ``age_s`` left at speed ``speed_mps``."""
        age = np.asarray(age_s)
        start = self.intensity * np.minimum(np.asarray(speed_mps) / self.full_speed_mps, 1.0)
        return start * np.exp(-age / self.fade_time_s) / np.sqrt(1.0 + age / self.spread_time_s)

    @property
    def max_age_s(self) -> float:
        """Age beyond which the peak is below ``cutoff`` whatever the speed."""
        return self.fade_time_s * float(np.log(self.intensity / self.cutoff))


def _along(track: Track, t_s: float, params: SternFoamParams, beam_m: float, cell_m: float):
    """Ages of the strip's cross-sections: an eighth of a width apart (at least half a cell)."""
    tau = np.arange(0.0, params.max_age_s + _STEP_S, _STEP_S)
    dist = track.path_length_m(t_s) - track.path_length_m(t_s - tau)
    spacing = np.maximum(params.width_m(beam_m, tau) / 8.0, 0.5 * cell_m)
    count = np.concatenate([[0.0], np.cumsum(np.diff(dist) / spacing[1:])])
    keep = np.concatenate([[True], np.diff(count) > 0.0])
    picks = np.arange(0.5, count[-1], 1.0)
    return np.interp(picks, count[keep], tau[keep]), np.interp(picks, count[keep], spacing[keep])


def _strip_samples(
    track: Track, hull: HullDims, t_s: float, params: SternFoamParams, cell_m: float
) -> tuple[np.ndarray, ...] | None:
    """The strip's samples at ``t_s``: world x, y, value, spacing and area (all (N,))."""
    tau, spacing = _along(track, float(t_s), params, hull.beam_m, cell_m)
    if len(tau) == 0:
        return None
    t0 = t_s - tau
    pos, heading, speed = track.position_m(t0), track.heading_rad(t0), track.speed_mps(t0)
    stern = pos - hull.half_length_m * np.stack([np.cos(heading), np.sin(heading)], axis=-1)
    width = params.width_m(hull.beam_m, tau)
    peak = params.peak(speed, tau)
    frac = np.linspace(-1.5, 1.5, _ACROSS)
    y = width[:, None] * frac[None, :]
    port = np.stack([-np.sin(heading), np.cos(heading)], axis=-1)
    x_m = stern[:, None, 0] + y * port[:, None, 0]
    y_m = stern[:, None, 1] + y * port[:, None, 1]
    value = peak[:, None] * np.exp(-4.0 * np.log(2.0) * frac[None, :] ** 2)
    across = width * (frac[1] - frac[0])
    return (
        x_m.ravel(),
        y_m.ravel(),
        value.ravel(),
        np.repeat(np.maximum(spacing, across), _ACROSS),
        np.repeat(spacing * across, _ACROSS),
    )


def _splat_strip(grid: Grid, samples: tuple[np.ndarray, ...] | None) -> np.ndarray:
    if samples is None:
        return np.zeros(grid.shape, dtype=np.float32)
    acc = SplatAccumulator(grid)
    acc.add(*samples)
    return np.clip(acc.field(), 0.0, 1.0)


def stern_foam(
    grid: Grid, track: Track, hull: HullDims, t_s: float, params: SternFoamParams
) -> np.ndarray:
    """Foam fraction of one ship's stern wake on the grid at ``t_s``: (ny, nx) float32 in [0, 1]."""
    return _splat_strip(grid, _strip_samples(track, hull, t_s, params, grid.cell_size_m))


class SternFoamShip:
    """One ship's stern foam at any time; on a straight track at constant speed for all
    time (``stationary``) the strip stands still in the ship's frame, so its samples are
    computed once there, splatted on a lattice of the grid's cell there and evaluated at
    the grid's cells wherever the ship is (:mod:`shipwake_cli.physics.splat.ship_frame`)."""

    def __init__(
        self, track: Track, hull: HullDims, params: SternFoamParams, grid: Grid, stationary: bool
    ) -> None:
        self.track, self.hull, self.params, self.grid = track, hull, params, grid
        self.stationary = stationary
        if stationary:
            speed = float(np.linalg.norm(track.tangents_mps[0]))
            canonical = Track.straight((0.0, 0.0), 0.0, speed, extend_back=True)
            self._local = _strip_samples(canonical, hull, 0.0, params, grid.cell_size_m)
            self._lattices = EpochLattices(track, grid, self._lattice)

    def _lattice(self, region: tuple) -> FrameLattice | None:
        """The strip's ship-frame samples splatted on a lattice over ``region`` (cropped to
        the strip)."""
        if self._local is None:
            return None
        x, y, _, spacing, _ = self._local
        cell = self.grid.cell_size_m
        reach = 3.0 * cell * float(np.exp2(sample_levels(spacing, cell).max())) + 2.0 * cell
        box = (
            max(region[0], float(x.min()) - reach),
            min(region[1], float(x.max()) + reach),
            max(region[2], float(y.min()) - reach),
            min(region[3], float(y.max()) + reach),
        )
        if box[0] >= box[1] or box[2] >= box[3]:
            return None
        samples = self._local
        return FrameLattice.build(lattice_over(box, cell), [lambda acc: acc.add(*samples)], True)

    def foam(self, t_s: float) -> np.ndarray:
        """(ny, nx) float32 in [0, 1] at ``t_s``."""
        if not self.stationary:
            return stern_foam(self.grid, self.track, self.hull, t_s, self.params)
        out = np.zeros(self.grid.shape, np.float32)
        self._lattices.add_to(out, t_s)
        return out
