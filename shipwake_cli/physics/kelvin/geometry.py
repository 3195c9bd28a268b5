"""Kelvin crest-line geometry and heights (method.md sections 2 to 5; paper eqs. 1-6).

Angles are radians unless a name says ``_deg``. In the ship frame x points
forward and y to port; a crest point of wave direction ``theta`` lies to port
for ``theta > 0``.

Crest line of a track point (method.md section 5): the ship passed ``p0``
heading ``sigma0`` and has covered the path ``s`` since. With ``X = s`` in
eqs. 2-3 (``X1 = s / 2``) its points are

    p0 + R(sigma0) (s + offset - x_P(theta), y_P(theta)),
    x_P = (s/2) cos(theta) (1 - cos^2(theta) / 2),   y_P = (s/2) cos^2(theta) sin(theta) / 2,

``offset`` putting the pattern's apex at the bow. Seen from the apex the point
lies at the angle ``alpha(theta) = atan(sin(theta) cos(theta) / (2 - cos^2(theta)))``
from the track, at most asin(1/3) = 19.47 deg at the cusp theta = 35.26 deg;
on the axis the crest is ``s / 4`` behind the apex, so crest lines whose track
points are 4 wavelengths apart stand one wavelength apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipwake_cli.physics.constants import KELVIN_CUSP_THETA_DEG, KELVIN_HALF_ANGLE_DEG, G
from shipwake_cli.physics.track import Track

THETA_CUSP = np.deg2rad(KELVIN_CUSP_THETA_DEG)
ALPHA_CUSP = np.deg2rad(KELVIN_HALF_ANGLE_DEG)

PAPER_THETA_SHIFT = np.deg2rad(35.0 - 19.5)
"""The paper's stand-in theta* = 35 deg - (19.5 deg - alpha): theta* = alpha + 15.5 deg."""
PAPER_ALPHA_MAX = np.deg2rad(19.5)
"""The paper's wedge half-angle (its alpha range is (0, 19.5 deg))."""

AIRY_AI_MAX = 0.5356566560154901
"""Largest value of the Airy function Ai (at -1.0188), the peak of a cusp caustic."""

_F_CUSP = np.sqrt(3.0) / 2.0
"""Kelvin phase function cos(theta + alpha) / cos^2(theta) at the cusp."""
_F3_CUSP = 2.0 / (2.0 / 3.0) ** 1.5
"""|d^3/dtheta^3| of that phase function at the cusp (alpha held fixed)."""


def transverse_wavelength_m(speed_mps: np.ndarray | float) -> np.ndarray:
    """Transverse wavelength 2 pi U^2 / g, metres (phase speed = ship speed)."""
    return 2.0 * np.pi * np.square(speed_mps) / G


def kelvin_alpha(theta: np.ndarray) -> np.ndarray:
    """Angle from the track, seen from the apex, of the crest point of wave direction theta."""
    c = np.cos(theta)
    return np.arctan2(np.sin(theta) * c, 2.0 - c * c)


def paper_theta(alpha_nominal: np.ndarray) -> np.ndarray:
    """The paper's wave direction theta* for its nominal angle alpha (signed by side)."""
    return alpha_nominal + np.sign(alpha_nominal) * PAPER_THETA_SHIFT


def crest_offsets_m(path_m: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 3 with X = s: (x_P, y_P), metres, behind the apex and to port."""
    half = 0.5 * path_m
    c, s = np.cos(theta), np.sin(theta)
    return half * c * (1.0 - 0.5 * c * c), 0.5 * half * c * c * s


def crest_offsets_dtheta_m(path_m: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """d(x_P, y_P)/d theta, metres per radian."""
    half = 0.5 * path_m
    c, s = np.cos(theta), np.sin(theta)
    return half * s * (1.5 * c * c - 1.0), 0.5 * half * c * (c * c - 2.0 * s * s)


def crest_points_m(
    origin_m: np.ndarray,
    heading_rad: np.ndarray,
    path_m: np.ndarray,
    offset_m: float,
    theta: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """World (x, y) of crest points: ``p0 + R(sigma0) (s + offset - x_P, y_P)``."""
    xp, yp = crest_offsets_m(path_m, theta)
    along, side = path_m + offset_m - xp, yp
    ch, sh = np.cos(heading_rad), np.sin(heading_rad)
    return origin_m[..., 0] + ch * along - sh * side, origin_m[..., 1] + sh * along + ch * side


def crest_tangents_m(
    heading_rad: np.ndarray, path_m: np.ndarray, theta: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """World d(x, y)/d theta of crest points, metres per radian."""
    dx, dy = crest_offsets_dtheta_m(path_m, theta)
    ch, sh = np.cos(heading_rad), np.sin(heading_rad)
    return -ch * dx - sh * dy, -sh * dx + ch * dy


def emitted_points_m(
    table: TrackTable, path_m: np.ndarray, offset_m: float, theta: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World (x, y) of crest points by their emission, and the emission heading.

    Eq. 3's crest point of wave direction theta on the line of path ``s`` is, on
    a straight track, the wave emitted at the bow when the ship was
    ``(s/2) cos(theta)`` of path back, carried ``(s/4) cos^2(theta)`` in the
    direction ``sigma_e + theta`` at the group velocity (Kelvin's construction):
    ``p_e + offset e(sigma_e) + (s/4) cos^2(theta) e(sigma_e + theta)`` equals
    ``p0 + R(sigma0)(s + offset - x_P, y_P)`` there. On a turning track each point
    keeps the heading it was emitted with.
    """
    c = np.cos(theta)
    px, py, sigma = table.at(0.5 * path_m * c)
    reach = 0.25 * path_m * c * c
    x = px + offset_m * np.cos(sigma) + reach * np.cos(sigma + theta)
    y = py + offset_m * np.sin(sigma) + reach * np.sin(sigma + theta)
    return x, y, sigma


def stationary_phase_gain(theta: np.ndarray) -> np.ndarray:
    """Kelvin's stationary-phase amplitude along a crest, relative to the track axis.

    On a crest of fixed phase the amplitude goes as sqrt(|F / F''|), F(theta) =
    cos(theta + alpha) / cos^2(theta) the phase function and F'' its second
    derivative at the stationary point, which is cos(2 theta + alpha) / cos^3(theta):
    ``sqrt(cos(theta) cos(theta + alpha) / |cos(2 theta + alpha)|)``, 1 on the
    axis, infinite at the cusp (a caustic), falling to 0 toward the bow.
    """
    t = np.abs(theta)
    a = kelvin_alpha(t)
    with np.errstate(divide="ignore"):
        return np.sqrt(np.cos(t) * np.cos(t + a) / np.abs(np.cos(2.0 * t + a)))


def cusp_ratio(crest_index: np.ndarray | float) -> np.ndarray:
    """Peak amplitude of the cusp caustic over the axis amplitude, on crest ``n``.

    Uniform (Airy) asymptotics of the Kelvin integral: near the cusp the two
    stationary points merge and the amplitude peaks at
    ``2 pi Ai_max (2 / (K |F'''|))^(1/3)``, ``K = 2 pi n / F_c``, against
    ``sqrt(2 pi / (2 pi n))`` on the axis, so the ratio is
    ``sqrt(2 pi) Ai_max (2 F_c / |F'''|)^(1/3) (2 pi n)^(1/6)`` = 1.42 n^(1/6).
    """
    n = np.maximum(np.asarray(crest_index, dtype=np.float64), 1e-9)
    k = np.sqrt(2.0 * np.pi) * AIRY_AI_MAX * (2.0 * _F_CUSP / _F3_CUSP) ** (1.0 / 3.0)
    return k * (2.0 * np.pi * n) ** (1.0 / 6.0)


def open_sea_height_m(
    speed_mps: np.ndarray | float, draft_to_length: float, eps_h: float
) -> np.ndarray:
    """Eq. 5: H = 0.1448 V^2 (d/L)^0.5 (6/7)^-2.5 eps_h, metres."""
    return 0.1448 * np.square(speed_mps) * np.sqrt(draft_to_length) * (6.0 / 7.0) ** -2.5 * eps_h


def channel_height_m(
    speed_mps: np.ndarray | float,
    draft_to_length: float,
    channel_n: float,
    depth_m: float,
    side_distance_m: np.ndarray | float,
) -> np.ndarray:
    """Eq. 4: H = 0.1448 V^2 (d/L)^0.5 (1 - 1/n)^-2.5 exp(-0.588 s sqrt(g h) / V), metres."""
    v = np.maximum(np.asarray(speed_mps, dtype=np.float64), 1e-9)
    shape = (1.0 - 1.0 / channel_n) ** -2.5
    decay = np.exp(-0.588 * np.asarray(side_distance_m) * np.sqrt(G * depth_m) / v)
    return 0.1448 * v * v * np.sqrt(draft_to_length) * shape * decay


def default_lifetime_s(speed_mps: np.ndarray | float) -> np.ndarray:
    """Default crest-line lifetime T: 100 times the age of the crest 10 wavelengths behind.

    That crest line's track point is 40 wavelengths back, passed 40 lambda / U =
    80 pi U / g seconds ago, so T = 8000 pi U / g (25.6 ks at 10 m/s). The ageing
    rule then trims only |alpha| < 0.19 deg at 10 wavelengths behind the ship, less
    than the splat bridges, so the transverse system shows unbroken that far.
    """
    return 8000.0 * np.pi * np.asarray(speed_mps, dtype=np.float64) / G


@dataclass(frozen=True)
class TrackTable:
    """The track behind the ship at one time, by path offset.

    offset_m : (K,) path length behind the present position, increasing from 0, metres
    position_m : (K, 2) where the ship was there, metres
    heading_rad : (K,) its heading there, unwrapped (continuous), radians
    """

    offset_m: np.ndarray
    position_m: np.ndarray
    heading_rad: np.ndarray

    def __post_init__(self) -> None:
        rows = np.stack([self.position_m[:, 0], self.position_m[:, 1], self.heading_rad])
        object.__setattr__(self, "_rows", np.ascontiguousarray(rows, dtype=np.float64))

    def at(self, offset_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """x, y (m) and heading (rad) at path offsets, each of their shape: ``np.interp``
        of each column (linear between entries), its bits, from one search per offset."""
        from shipwake_cli.physics.interp import interp_rows  # compiled: numba on first use

        x, y, heading = interp_rows(offset_m, self.offset_m, self._rows)
        return x, y, heading


@dataclass(frozen=True)
class CrestLines:
    """One ship's crest lines at one time; index 0 is the source (s = 0).

    path_m : (N,) path covered since the line's track point (X of eqs. 2-3), metres
    origin_m : (N, 2) the track point p0, metres
    heading_rad : (N,) heading sigma0 the ship had there
    speed_mps : (N,) speed the ship had there
    age_s : (N,) time since the ship passed p0, seconds
    table : the track behind the ship, by path offset
    """

    path_m: np.ndarray
    origin_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    age_s: np.ndarray
    table: TrackTable

    def __len__(self) -> int:
        return len(self.path_m)


def speed_bound_mps(track: Track, speed_floor_mps: float) -> float:
    """An upper bound of the track's speed (chord and tangent speeds, with margin)."""
    chords = np.linalg.norm(np.diff(track.points_m, axis=0), axis=1) / np.diff(track.times_s)
    tangents = np.linalg.norm(track.tangents_mps, axis=1)
    return 1.5 * float(max(chords.max(), tangents.max(), speed_floor_mps))


def _crest_phase(track: Track, t_s: float, tau_s: np.ndarray, speed_floor_mps: float) -> np.ndarray:
    """Crest phase psi at ages ``tau_s`` (trapezoid rule): psi(0) = 0, one per line."""
    speed = track.speed_mps(t_s - tau_s)
    rate = speed * G / (8.0 * np.pi * np.square(np.maximum(speed, speed_floor_mps)))
    return np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(tau_s))])


def _age_table(
    track: Track, t_s: float, max_lines: int, max_age_s: float, speed_floor_mps: float
) -> np.ndarray:
    """Ages at which to tabulate the track: far enough back for ``max_lines`` lines,
    finely enough for a tenth of the shortest crest-line period met there."""
    bound = speed_bound_mps(track, speed_floor_mps)
    tau_max = min(max_age_s, (max_lines + 2) * 8.0 * np.pi * bound / G)
    coarse = np.linspace(0.0, tau_max, max(16, int(np.ceil(tau_max / 4.0)) + 1))
    psi = _crest_phase(track, t_s, coarse, speed_floor_mps)
    if psi[-1] > max_lines + 2:
        tau_max = min(tau_max, float(np.interp(max_lines + 2, psi, coarse)) + 8.0)
    slowest = max(float(track.speed_mps(t_s - coarse[coarse <= tau_max]).min()), speed_floor_mps)
    step = float(np.clip(8.0 * np.pi * slowest / G / 10.0, 0.25, 2.0))
    return np.linspace(0.0, tau_max, max(16, int(np.ceil(tau_max / step)) + 1))


def crest_lines(
    track: Track,
    t_s: float,
    *,
    max_lines: int,
    max_age_s: float,
    speed_floor_mps: float,
) -> CrestLines:
    """The track points whose crest lines stand one transverse wavelength apart.

    Crest phase ``psi`` counts crest lines back along the track: it grows by one
    every 4 wavelengths of path, each wavelength that of the speed the ship had
    there, ``dpsi/dtau = U / (4 lambda(U)) = g / (8 pi U)`` (``U`` raised to
    ``speed_floor_mps`` in lambda, so a ship at rest makes no new lines). Line
    ``n`` belongs to the track point at ``psi = n``: on a straight track at
    constant speed these are fixed path lengths 4 n lambda behind the ship, so
    the pattern stands still relative to it.
    """
    tau = _age_table(track, t_s, max_lines, max_age_s, speed_floor_mps)
    psi = _crest_phase(track, t_s, tau, speed_floor_mps)
    n_lines = min(max_lines, int(np.floor(psi[-1])))
    tau_n = np.concatenate([[0.0], np.interp(np.arange(1, n_lines + 1), psi, tau)])
    t0 = t_s - tau_n
    s_now = track.path_length_m(t_s)
    return CrestLines(
        path_m=np.maximum(s_now - track.path_length_m(t0), 0.0),
        origin_m=track.position_m(t0),
        heading_rad=track.heading_rad(t0),
        speed_mps=track.speed_mps(t0),
        age_s=tau_n,
        table=_track_table(track, t_s - tau, s_now),
    )


def _track_table(track: Track, times_s: np.ndarray, s_now: float) -> TrackTable:
    """The track at decreasing times, by path offset (repeated offsets dropped)."""
    offset = s_now - track.path_length_m(times_s)
    keep = np.concatenate([[True], np.diff(offset) > 0.0])
    times = times_s[keep]
    heading = np.unwrap(track.heading_rad(times))
    return TrackTable(offset[keep], track.position_m(times), heading)
