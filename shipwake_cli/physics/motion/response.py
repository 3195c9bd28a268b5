"""Ship motions in the sea's own modes: a pure function of (ship, sea, time).

For each degree of freedom m (:data:`~shipwake_cli.physics.motion.rao.DOFS`)::

    xi_m(t) = sum_j Re[H_m(omega_j, beta_j, U) A_j exp(i (k_j . x_s(t) - omega_j t))]

with the modes ``(k_j, omega_j, A_j)`` of :mod:`shipwake_cli.physics.ocean.wave_modes`
(the ocean tile's and the swell's), the ship's reference point ``x_s(t)``,
heading ``psi(t)`` and speed ``U(t)`` from its track, ``beta_j`` the wave's
direction minus the heading and ``H`` from a :class:`~shipwake_cli.physics.
motion.rao.RaoModel`. Where the encounter frequency ``omega_e = omega - k . U``
is negative (the ship overtakes the wave: following seas slower than the
ship) the model is asked at ``|omega_e|`` for the reversed wave and its
answer conjugated (:func:`overtaken_as_met`): the oscillator's conjugate
phase, the wave's own spatial factors unchanged.
The phase is taken at the ship wherever it is, inside the output domain or not.

Rates are the time derivative at a fixed ``H``: the phase of mode j moves at
``k_j . U - omega_j = -omega_e``. Every sum is a float64 sum over the modes in
their order, so the motion at a time is the same bits however it is reached.

Attitude. Roll, pitch and yaw (rad) are Tait-Bryan angles about the ship's
own axes (x forward, y to port, z up), composed with the heading psi as
``R = Rz(psi + yaw) Ry(pitch) Rx(roll)``; a ship-frame point p goes to the
world at ``X + R p``, ``X = (x_s + R_psi (surge, sway), heave)``: rotations are
about the mid-waterline reference point, which heaves along the vertical.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable
from concurrent.futures import Future
from dataclasses import dataclass

import numpy as np

from shipwake_cli.frame import attitude_matrix
from shipwake_cli.physics.motion.rao import EncounteredWaves, RaoModel
from shipwake_cli.physics.ocean import WaveModes
from shipwake_cli.physics.track import Track

HullMotion = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
"""motion(t_s (n,)) -> (values (n, 6), rates (n, 6)) of DOFS: what the spray emitters ride."""


def encountered(modes: WaveModes, heading_rad: float, speed_mps: float) -> EncounteredWaves:
    """The modes as a ship on ``heading_rad`` at ``speed_mps`` meets them."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    k_dot_u = speed_mps * (modes.kx_rad_m * c + modes.ky_rad_m * s)
    return EncounteredWaves(
        omega_rad_s=modes.omega_rad_s,
        k_rad_m=modes.k_rad_m,
        beta_rad=modes.direction_rad - heading_rad,
        omega_e_rad_s=modes.omega_rad_s - k_dot_u,
        depth_m=modes.depth_m,
    )


DROPPED_VARIANCE = 1e-6
"""Modes are left out of a ship's sum where each carries less than this over the number of modes
of every motion's variance ``sum |H A|^2 / 2``: together at most this fraction of any motion's."""


def overtaken_as_met(waves: EncounteredWaves) -> EncounteredWaves:
    """The waves a RAO is asked about: ``omega_e >= 0`` always.

    A wave the ship overtakes (``omega_e < 0``) is, in the ship's frame, the
    complex conjugate of a wave of frequency ``|omega_e|`` travelling the
    other way (``exp(i (q . x - omega_e t))`` conjugated is
    ``exp(i (-q . x - |omega_e| t))``). The response to it is therefore the
    conjugate of the response to that wave: ``conj(H(|omega_e|, beta + pi))``.
    For a RAO built of spatial factors of the wave (``S(-q) = conj(S(q))``,
    as for any real field: heave's ``sinc``, pitch's slope ``-i k cos beta``)
    times an oscillator, this is ``S(q) conj(O(|omega_e|))``: the oscillator's
    phase conjugated, the wave's own shape kept.
    """
    behind = waves.omega_e_rad_s < 0.0
    return EncounteredWaves(
        omega_rad_s=waves.omega_rad_s,
        k_rad_m=waves.k_rad_m,
        beta_rad=np.where(behind, waves.beta_rad + np.pi, waves.beta_rad),
        omega_e_rad_s=np.abs(waves.omega_e_rad_s),
        depth_m=waves.depth_m,
    )


@dataclass(frozen=True, eq=False)
class ResponseCoefficients:
    """``C_mj = H_m A_j`` (conjugated H where ``omega_e < 0``) for one heading and speed.

    Only the modes that matter to the ship are kept (:data:`DROPPED_VARIANCE`),
    in their order: real, imag : (6, n) float64; kx_rad_m, ky_rad_m,
    omega_rad_s, omega_e_rad_s : (n,) float64 of the kept modes.
    """

    real: np.ndarray
    imag: np.ndarray
    kx_rad_m: np.ndarray
    ky_rad_m: np.ndarray
    omega_rad_s: np.ndarray
    omega_e_rad_s: np.ndarray

    @classmethod
    def of(
        cls,
        rao: RaoModel,
        modes: WaveModes,
        heading_rad: float,
        speed_mps: float,
        dropped_variance: float = DROPPED_VARIANCE,
        arrays: object | None = None,
    ) -> ResponseCoefficients:
        """arrays : the modes' :class:`~shipwake_cli.physics.motion.kernels.ModeArrays`
        (made here if None), for a model with a compiled ``coefficients``."""
        compiled = getattr(rao, "coefficients", None)
        if compiled is not None:
            if arrays is None:
                from shipwake_cli.physics.motion.kernels import ModeArrays

                arrays = ModeArrays(modes)
            return cls(*compiled(arrays, heading_rad, speed_mps, dropped_variance))
        waves = encountered(modes, heading_rad, speed_mps)
        h = rao.transfer(overtaken_as_met(waves))
        h = np.where(waves.omega_e_rad_s < 0.0, np.conj(h), h)
        c = h * modes.amplitude_m[None, :]
        power = c.real * c.real + c.imag * c.imag
        floor = dropped_variance * power.sum(axis=1, keepdims=True) / max(len(modes), 1)
        keep = np.flatnonzero((power > floor).any(axis=0))
        c = c[:, keep]
        return cls(
            np.ascontiguousarray(c.real),
            np.ascontiguousarray(c.imag),
            modes.kx_rad_m[keep],
            modes.ky_rad_m[keep],
            modes.omega_rad_s[keep],
            waves.omega_e_rad_s[keep],
        )

    def variance(self) -> np.ndarray:
        """The time-mean variance of each motion, ``sum |C|^2 / 2``: (6,) (distinct omega_e)."""
        return 0.5 * (self.real * self.real + self.imag * self.imag).sum(axis=1)


def response(
    coefficients: ResponseCoefficients, position_m: tuple[float, float], t_s: float
) -> tuple[np.ndarray, np.ndarray]:
    """Values and rates of the six motions at one time: two (6,) float64 arrays.

    position_m : the ship's reference point at ``t_s`` (world x, y, m)
    """
    values, rates = response_block(coefficients, position_m, t_s, 0.0, 1)
    return values[0], rates[0]


def response_block(
    coefficients: ResponseCoefficients,
    position_m: tuple[float, float],
    t_s: float,
    dt_s: float,
    count: int,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`response` at ``count`` times ``t_s + n dt_s`` of a ship at the one velocity
    the coefficients were made for (``position_m`` at ``t_s``): two (count, 6) float64
    arrays, one pass over the modes.

    Equal to :func:`response` at each time to rounding (1e-12 of the motion; the phases
    are turned by products instead of each taken by its own cosine and sine)."""
    from shipwake_cli.physics.motion.kernels import motion_sums  # numba starts on first use

    c = coefficients
    values, rates = np.empty((count, 6)), np.empty((count, 6))
    x, y = float(position_m[0]), float(position_m[1])
    args = (c.real, c.imag, c.kx_rad_m, c.ky_rad_m, c.omega_rad_s, c.omega_e_rad_s)
    motion_sums(*args, x, y, float(t_s), float(dt_s), values, rates)
    return values, rates


class SeaCoefficients:
    """H A of one sea, computed once per (model, heading, speed) for every ship in it.

    A straight track at constant speed needs one set of coefficients, and ships
    of one type on the same heading and speed share it; a turning ship needs a
    set per distinct (heading, speed), the most recent ``keep`` kept.
    """

    def __init__(self, modes: WaveModes, keep: int = 16) -> None:
        self.modes = modes
        self.keep = keep
        self._arrays: object | None = None
        self._cache: dict[tuple, ResponseCoefficients] = {}
        self._pending: dict[tuple, Future] = {}
        self._lock = threading.Lock()  # ships' motions may be computed ahead on threads

    def get(self, rao: RaoModel, heading_rad: float, speed_mps: float) -> ResponseCoefficients:
        """The set of ``(rao, heading, speed)``, computed once: a thread asking for a set
        another is computing waits for it (a steady ship's blocks of frame times ask for
        the same set on several threads at once)."""
        key = (rao, float(heading_rad), float(speed_mps))
        with self._lock:
            found = self._cache.get(key)
            if self._arrays is None and hasattr(rao, "coefficients"):
                from shipwake_cli.physics.motion.kernels import ModeArrays

                self._arrays = ModeArrays(self.modes)
            pending = None if found is not None else self._pending.get(key)
            mine = found is None and pending is None
            if mine:
                pending = self._pending[key] = Future()
        if mine:  # computed outside the lock (the same bits whoever computes it)
            try:
                arrays = self._arrays
                found = ResponseCoefficients.of(rao, self.modes, key[1], key[2], arrays=arrays)
                pending.set_result(found)
            except BaseException as error:
                pending.set_exception(error)
                raise
            finally:
                with self._lock:
                    self._pending.pop(key, None)
        elif found is None:
            found = pending.result()
        with self._lock:
            self._cache.pop(key, None)
            self._cache[key] = found
            while len(self._cache) > self.keep:
                self._cache.pop(next(iter(self._cache)))
        return found


class ShipResponse:
    """The motions of one ship in one sea (coefficients from a :class:`SeaCoefficients`,
    its own unless one is shared)."""

    def __init__(self, rao: RaoModel, modes: WaveModes, sea: SeaCoefficients | None = None) -> None:
        self.rao = rao
        self.modes = modes
        self.sea = SeaCoefficients(modes) if sea is None else sea

    def coefficients(self, heading_rad: float, speed_mps: float) -> ResponseCoefficients:
        return self.sea.get(self.rao, heading_rad, speed_mps)

    def at(
        self, position_m: tuple[float, float], heading_rad: float, speed_mps: float, t_s: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """(values, rates) of the six motions, two (6,) float64 arrays."""
        if len(self.modes) == 0:
            return np.zeros(6), np.zeros(6)
        return response(self.coefficients(heading_rad, speed_mps), position_m, t_s)

    def on_track(self, track: Track, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """(values, rates) at ``t_s`` of a ship on ``track`` (its position, heading, speed)."""
        pos = track.position_m(t_s)
        position = (float(pos[0]), float(pos[1]))
        return self.at(position, float(track.heading_rad(t_s)), float(track.speed_mps(t_s)), t_s)


def hermite(
    u: np.ndarray, dt_s: float, v0: np.ndarray, v1: np.ndarray, r0: np.ndarray, r1: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Hermite values and rates at fractions ``u`` (n,) of an interval of ``dt_s``.

    v0, v1, r0, r1 : (n, m) values and rates at the interval's ends. Returns (n, m) each.
    """
    u = np.asarray(u, dtype=np.float64)[:, None]
    u2, u3 = u * u, u * u * u
    h00, h10, h01, h11 = 2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2
    values = h00 * v0 + h10 * dt_s * r0 + h01 * v1 + h11 * dt_s * r1
    d00, d10, d01, d11 = 6 * u2 - 6 * u, 3 * u2 - 4 * u + 1, -6 * u2 + 6 * u, 3 * u2 - 2 * u
    rates = (d00 * v0 + d01 * v1) / dt_s + d10 * r0 + d11 * r1
    return values, rates


# -- attitude ---------------------------------------------------------------------


def attitude_quaternion(
    yaw_rad: float, pitch_rad: float, roll_rad: float
) -> tuple[float, float, float, float]:
    """(real, i, j, k) of :func:`attitude_matrix` (world axes, Z up)."""
    cz, sz = math.cos(yaw_rad / 2), math.sin(yaw_rad / 2)
    cy, sy = math.cos(pitch_rad / 2), math.sin(pitch_rad / 2)
    cx, sx = math.cos(roll_rad / 2), math.sin(roll_rad / 2)
    return (
        cx * cy * cz + sx * sy * sz,
        sx * cy * cz - cx * sy * sz,
        cx * sy * cz + sx * cy * sz,
        cx * cy * sz - sx * sy * cz,
    )


def euler_from_matrix(r: np.ndarray) -> tuple[float, float, float]:
    """(yaw, pitch, roll) of a rotation ``Rz Ry Rx``, rad (pitch in [-pi/2, pi/2])."""
    r = np.asarray(r, dtype=np.float64)
    pitch = math.asin(max(-1.0, min(1.0, -float(r[2, 0]))))
    return (
        math.atan2(float(r[1, 0]), float(r[0, 0])),
        pitch,
        math.atan2(float(r[2, 1]), float(r[2, 2])),
    )


def rigid_motion(
    points_m: np.ndarray, values: np.ndarray, rates: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ship-frame points carried by the motions: positions, velocities and attitudes.

    points_m : (n, 3) points in the ship frame at rest; values, rates : (n, 6) DOFS
    Returns (n, 3) displaced positions and (n, 3) velocities, both in the ship's
    (heading-aligned, level) frame, and the (n, 3, 3) attitude ``Rz(yaw) Ry Rx``.
    The angular velocity of ``Rz(yaw) Ry(pitch) Rx(roll)`` is
    ``yaw' z + pitch' Rz(yaw) y + roll' Rz(yaw) Ry(pitch) x``.
    """
    roll, pitch, yaw = values[:, 3], values[:, 4], values[:, 5]
    att = attitude_matrix(yaw, pitch, roll)
    arm = np.einsum("nij,nj->ni", att, points_m)
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    omega = (
        rates[:, 5, None] * np.array([0.0, 0.0, 1.0])
        + rates[:, 4, None] * np.column_stack([-sy, cy, np.zeros_like(cy)])
        + rates[:, 3, None] * np.column_stack([cy * cp, sy * cp, -sp])
    )
    velocity = rates[:, 0:3] + np.cross(omega, arm)
    return values[:, 0:3] + arm, velocity, att
