"""The sea as a list of regular travelling waves: the ocean tile's modes and the swell.

Every part of shipwake's ambient sea is a sum of modes ``j`` with a wave
vector ``k_j`` (rad/m), a frequency ``omega_j`` (rad/s) and a complex
travelling-wave amplitude ``A_j`` (m)::

    height(x, t) = sum_j Re[A_j exp(i (k_j . x - omega_j t))]

so mode ``j`` travels toward ``+k_j`` and ``|A_j|`` is its crest amplitude.
The ship motions (:mod:`shipwake_cli.physics.motion`) respond to exactly
these modes, so a ship rides the sea that is drawn around it.

The tile (:mod:`shipwake_cli.physics.ocean`) writes its height as
``sum_k h(k, t) exp(i k . x)`` with ``h(k, t) = h0(k) exp(-i w t) +
conj(h0(-k)) exp(+i w t)`` over the whole FFT plane. Gathering the terms that
travel the same way, each lattice wave vector ``k`` once::

    height = sum_k 2 Re[h0(k) exp(i (k . x - w t))]

so the tile's modes are ``A = 2 h0(k)`` at every ``k`` of the plane whose
``h0`` is not zero (the band the tile keeps), with the tile's own ``w(k)``
(its depth, and its loop-period rounding). The sum is periodic on the tile,
like the tile.

Swell (``ocean.swell``) is a few regular waves given by crest amplitude
``a``, period ``T``, direction ``theta`` (toward, counter-clockwise from +x)
and phase ``phi`` at the world origin at t = 0:
``a cos(k . x - w t + phi)``, i.e. ``A = a exp(i phi)``, ``w = 2 pi / T``
and ``|k|`` from the same dispersion relation and depth as the tile
(``w^2 = g k tanh(k d)``). With a loop period ``w`` is rounded as the
tile's are (to a multiple of ``2 pi / loop``, at least one) and ``k`` kept,
so a looping sea stays seamless.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from shipwake_cli.physics.constants import G
from shipwake_cli.physics.ocean import spectra as spectra
from shipwake_cli.physics.ocean.tile import OceanTile, mode_indices


@dataclass(frozen=True, eq=False)
class WaveModes:
    """Regular travelling waves ``Re[A_j exp(i (k_j . x - omega_j t))]``.

    kx_rad_m, ky_rad_m : (n,) float64 wave vector components, rad/m
    omega_rad_s : (n,) float64 angular frequencies, rad/s (> 0)
    amplitude_m : (n,) complex128 travelling-wave amplitudes A_j, m
    depth_m : water depth, m, or None for deep water
    """

    kx_rad_m: np.ndarray
    ky_rad_m: np.ndarray
    omega_rad_s: np.ndarray
    amplitude_m: np.ndarray
    depth_m: float | None = None

    def __len__(self) -> int:
        return int(self.omega_rad_s.shape[0])

    @property
    def k_rad_m(self) -> np.ndarray:
        """Wavenumbers ``|k_j|``, rad/m."""
        return np.hypot(self.kx_rad_m, self.ky_rad_m)

    @property
    def direction_rad(self) -> np.ndarray:
        """Directions of travel, counter-clockwise from +x, rad."""
        return np.arctan2(self.ky_rad_m, self.kx_rad_m)

    @property
    def variance_m2(self) -> float:
        """Variance of the height at a point, ``sum |A_j|^2 / 2``, m^2."""
        return float(np.sum(np.abs(self.amplitude_m) ** 2) / 2.0)

    def height_m(self, x_m: float, y_m: float, t_s: float) -> float:
        """The sea's height at one world point and time, m (float64 sum over the modes)."""
        phase = self.kx_rad_m * x_m + self.ky_rad_m * y_m - self.omega_rad_s * t_s
        a = self.amplitude_m
        return float(np.sum(a.real * np.cos(phase) - a.imag * np.sin(phase)))


def no_modes(depth_m: float | None = None) -> WaveModes:
    """An empty set of modes (calm water)."""
    empty = np.zeros(0)
    return WaveModes(empty, empty.copy(), empty.copy(), np.zeros(0, np.complex128), depth_m)


def concat(parts: Sequence[WaveModes]) -> WaveModes:
    """Several sets of modes as one (the depth of the first)."""
    if not parts:
        return no_modes()
    cat = np.concatenate
    return WaveModes(
        cat([p.kx_rad_m for p in parts]),
        cat([p.ky_rad_m for p in parts]),
        cat([p.omega_rad_s for p in parts]),
        cat([p.amplitude_m for p in parts]),
        parts[0].depth_m,
    )


def loop_rounded(omega_rad_s: np.ndarray, loop_period_s: float | None) -> np.ndarray:
    """``omega`` rounded to a multiple of ``2 pi / loop_period_s`` (at least one); as is if None."""
    omega = np.asarray(omega_rad_s, dtype=np.float64)
    if loop_period_s is None:
        return omega
    base = 2.0 * np.pi / loop_period_s
    return base * np.maximum(1.0, np.round(omega / base))


def tile_modes(tile: OceanTile) -> WaveModes:
    """The ocean tile's modes: ``A = 2 h0(k)`` at every lattice ``k`` with ``h0 != 0``.

    Their frequencies are the tile's: ``w(k)`` in its depth, rounded as its
    loop period asks.
    """
    params = tile.params
    if tile.h0 is None:
        return no_modes(params.depth_m)
    mx, my = mode_indices(tile.cells)
    keep = np.flatnonzero(tile.h0.reshape(-1) != 0)
    dk = 2.0 * np.pi / tile.size_m
    kx = dk * mx.reshape(-1)[keep].astype(np.float64)
    ky = dk * my.reshape(-1)[keep].astype(np.float64)
    omega = spectra.dispersion_omega(np.hypot(kx, ky), params.depth_m)
    amplitude = 2.0 * np.asarray(tile.h0, dtype=np.complex128).reshape(-1)[keep]
    omega = loop_rounded(omega, params.loop_period_s)
    return WaveModes(kx, ky, omega, amplitude, params.depth_m)


def wavenumber_rad_m(omega_rad_s: float, depth_m: float | None = None) -> float:
    """The wavenumber of frequency ``omega``: the root of ``omega^2 = g k tanh(k d)``, rad/m.

    Deep water ``omega^2 / g``; in finite depth Newton's method from the
    larger of the deep- and shallow-water values, to full float64 precision.
    """
    if omega_rad_s <= 0:
        raise ValueError("omega must be > 0")
    k_deep = omega_rad_s**2 / G
    if depth_m is None:
        return k_deep
    k = max(k_deep, omega_rad_s / math.sqrt(G * depth_m))
    for _ in range(100):
        th = math.tanh(k * depth_m)
        f = G * k * th - omega_rad_s**2
        df = G * th + G * k * depth_m * (1.0 - th * th)
        step = f / df
        k -= step
        if abs(step) <= 1e-15 * k:
            break
    return k


@dataclass(frozen=True)
class SwellComponent:
    """One regular swell wave ``a cos(k . x - w t + phase)`` (``ocean.swell[]``).

    amplitude_m : crest amplitude a, m; period_s : T, s
    direction_deg : direction of travel, counter-clockwise from +x, deg
    phase_deg : phase at the world origin at t = 0, deg
    """

    amplitude_m: float
    period_s: float
    direction_deg: float
    phase_deg: float = 0.0


def swell_modes(
    components: Sequence[SwellComponent],
    depth_m: float | None = None,
    loop_period_s: float | None = None,
) -> WaveModes:
    """The swell as modes: ``A = a exp(i phase)``, ``|k|`` from ``w = 2 pi / T`` and the depth."""
    if not components:
        return no_modes(depth_m)
    omega = np.array([2.0 * np.pi / c.period_s for c in components])
    k = np.array([wavenumber_rad_m(float(w), depth_m) for w in omega])
    theta = np.radians([c.direction_deg for c in components])
    phase = np.radians([c.phase_deg for c in components])
    amplitude = np.array([c.amplitude_m for c in components]) * np.exp(1j * phase)
    return WaveModes(
        k * np.cos(theta),
        k * np.sin(theta),
        loop_rounded(omega, loop_period_s),
        amplitude.astype(np.complex128),
        depth_m,
    )
