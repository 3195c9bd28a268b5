"""Ship kinematics: where a ship is, how fast and which way, at any time.

A track is a cubic Hermite curve through timed waypoints ``(t_i, x_i, y_i)``
whose tangents are Catmull-Rom velocities,
``v_i = (p_{i+1} - p_{i-1}) / (t_{i+1} - t_{i-1})``, one-sided at the ends and
zero where the ship stops (two equal neighbouring waypoints). Position and
velocity are therefore continuous, so heading and speed change smoothly
through a waypoint; a track of two waypoints is a straight line at constant
speed. After the last waypoint the ship goes on at the velocity it had there.

Before the first waypoint the ship has been under way: with ``extend_back``
it comes along the straight line of its first velocity, so a wake is fully
developed when the scenario starts. Without it the ship lies at rest on its
first waypoint until then and gets under way at ``t_0``.

Path length ``s`` is measured along the track from the first waypoint
(``s(t_0) = 0``, negative before), so the physics can find the point the ship
passed a given distance behind its present position. Everything here is a
pure function of the waypoints: evaluating at any time gives the same bytes
whatever was evaluated before.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

_SAMPLES_PER_SEGMENT = 512
"""Sub-intervals per waypoint segment in the path-length table."""

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)


def _catmull_rom_tangents(times_s: np.ndarray, points_m: np.ndarray) -> np.ndarray:
    """Velocity at every waypoint, m/s: (n, 2)."""
    n = len(times_s)
    chord = np.diff(points_m, axis=0) / np.diff(times_s)[:, None]
    tangents = np.empty_like(points_m)
    tangents[0] = chord[0]
    tangents[-1] = chord[-1]
    if n > 2:
        tangents[1:-1] = (points_m[2:] - points_m[:-2]) / (times_s[2:] - times_s[:-2])[:, None]
        seg_len = np.linalg.norm(np.diff(points_m, axis=0), axis=1)
        stopped = (seg_len[:-1] == 0.0) | (seg_len[1:] == 0.0)
        tangents[1:-1][stopped] = 0.0
    return tangents


def _linear_segments(track: Track) -> np.ndarray:
    """Segments run at one velocity: equal end tangents, which are the chord (to 1e-12).

    On them the Hermite curve is the straight line at that velocity, whose
    derivative :meth:`Track.velocity_mps` gives exactly (the cubic's own sums
    would differ from it in the last bits from time to time).
    """
    m0, m1 = track.tangents_mps[:-1], track.tangents_mps[1:]
    chord = np.diff(track.points_m, axis=0) / np.diff(track.times_s)[:, None]
    scale = np.maximum(np.linalg.norm(m0, axis=1), 1e-300)
    same = np.all(m0 == m1, axis=1)
    return same & (np.linalg.norm(chord - m0, axis=1) <= 1e-12 * scale)


@dataclass(frozen=True, eq=False)
class Track:
    """Kinematics of one ship.

    times_s : (n,) waypoint times, strictly increasing, seconds
    points_m : (n, 2) waypoint positions, metres
    tangents_mps : (n, 2) velocity at each waypoint, m/s
    extend_back : the ship was under way before ``times_s[0]``
    rest_heading_rad : heading used where the ship has no velocity
    """

    times_s: np.ndarray
    points_m: np.ndarray
    tangents_mps: np.ndarray
    extend_back: bool = True
    rest_heading_rad: float = 0.0
    _table_t: np.ndarray = field(init=False, repr=False)
    _table_s: np.ndarray = field(init=False, repr=False)
    _linear: np.ndarray = field(init=False, repr=False)
    _steady: bool = field(init=False, repr=False)
    _compiled: tuple = field(init=False, repr=False)

    @classmethod
    def from_waypoints(
        cls,
        times_s: np.ndarray,
        points_m: np.ndarray,
        *,
        extend_back: bool = True,
    ) -> Track:
        """A track through timed waypoints (at least two, times increasing)."""
        times = np.asarray(times_s, dtype=np.float64)
        points = np.asarray(points_m, dtype=np.float64).reshape(-1, 2)
        if len(times) < 2 or len(times) != len(points):
            raise ValueError("a track needs at least two waypoints, one time each")
        if np.any(np.diff(times) <= 0):
            raise ValueError("waypoint times must be strictly increasing")
        tangents = _catmull_rom_tangents(times, points)
        moving = np.linalg.norm(tangents, axis=1) > 0
        rest = 0.0
        if moving.any():
            v = tangents[int(np.argmax(moving))]
            rest = float(np.arctan2(v[1], v[0]))
        return cls(times, points, tangents, extend_back, rest)

    @classmethod
    def straight(
        cls,
        start_m: tuple[float, float],
        heading_deg: float,
        speed_mps: float,
        *,
        start_time_s: float = 0.0,
        extend_back: bool = True,
    ) -> Track:
        """A straight track at constant speed, at ``start_m`` at ``start_time_s``."""
        heading = np.deg2rad(heading_deg)
        velocity = speed_mps * np.array([np.cos(heading), np.sin(heading)])
        start = np.asarray(start_m, dtype=np.float64)
        times = np.array([start_time_s, start_time_s + 1.0])
        points = np.stack([start, start + velocity])
        tangents = np.stack([velocity, velocity])
        return cls(times, points, tangents, extend_back, float(heading))

    def __post_init__(self) -> None:
        object.__setattr__(self, "_linear", _linear_segments(self))
        compiled = tuple(
            np.ascontiguousarray(a, dtype=np.float64)
            for a in (self.times_s, self.points_m, self.tangents_mps)
        )
        object.__setattr__(self, "_compiled", (*compiled, np.ascontiguousarray(self._linear)))
        moving = bool(np.linalg.norm(self.tangents_mps[0]) > 0.0)
        steady = len(self.times_s) == 2 and self.extend_back and moving and bool(self._linear[0])
        object.__setattr__(self, "_steady", steady)
        t_tab, s_tab = self._path_length_table()
        object.__setattr__(self, "_table_t", t_tab)
        object.__setattr__(self, "_table_s", s_tab)

    # -- evaluation -----------------------------------------------------------

    @property
    def start_time_s(self) -> float:
        """Time of the first waypoint, seconds."""
        return float(self.times_s[0])

    def _segment(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        idx = np.clip(np.searchsorted(self.times_s, t, side="right") - 1, 0, len(self.times_s) - 2)
        dt = self.times_s[idx + 1] - self.times_s[idx]
        u = (t - self.times_s[idx]) / dt
        return idx, u, dt

    def _hermite(self, t: np.ndarray, derivative: bool) -> np.ndarray:
        idx, u, dt = self._segment(t)
        p0, p1 = self.points_m[idx], self.points_m[idx + 1]
        m0, m1 = self.tangents_mps[idx] * dt[:, None], self.tangents_mps[idx + 1] * dt[:, None]
        u = u[:, None]
        u2 = u * u  # products, not powers: a power is a pow() call per element
        if derivative:
            h00, h10 = 6 * u2 - 6 * u, 3 * u2 - 4 * u + 1
            h01, h11 = -6 * u2 + 6 * u, 3 * u2 - 2 * u
            out = (h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1) / dt[:, None]
            line = self._linear[idx]
            out[line] = self.tangents_mps[idx[line]]  # one velocity: exactly, at every time
            return out
        u3 = u2 * u
        h00, h10 = 2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u
        h01, h11 = -2 * u3 + 3 * u2, u3 - u2
        return h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1

    def _between_waypoints(
        self, flat: np.ndarray, derivative: bool
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The curve (or its derivative) at times (n,) between the first and last waypoints,
        row by row as :meth:`_hermite` gives it; the rows before and after are left for the
        caller to fill, and their masks returned (a crest-line table reaches far back)."""
        before = flat < self.times_s[0]
        after = flat > self.times_s[-1]
        out = np.empty((len(flat), 2))
        inside = ~(before | after)
        out[inside] = self._hermite(flat[inside], derivative=derivative)
        return out, before, after

    def position_m(self, t_s: np.ndarray | float) -> np.ndarray:
        """World position at times ``t_s``: (..., 2) metres (compiled: the bits of
        :meth:`_position_numpy`)."""
        return self._curve(t_s, derivative=False)

    def velocity_mps(self, t_s: np.ndarray | float) -> np.ndarray:
        """World velocity at times ``t_s``: (..., 2) m/s (compiled: the bits of
        :meth:`_velocity_numpy`)."""
        return self._curve(t_s, derivative=True)

    def _curve(self, t_s: np.ndarray | float, derivative: bool) -> np.ndarray:
        from shipwake_cli.physics.track_kernels import curve_into  # numba on first use

        t = np.asarray(t_s, dtype=np.float64)
        flat = np.ascontiguousarray(t.reshape(-1))
        out = np.empty((len(flat), 2))
        curve_into(flat, *self._compiled, self.extend_back, self._steady, derivative, out)
        return out.reshape((*t.shape, 2))

    def _position_numpy(self, t_s: np.ndarray | float) -> np.ndarray:
        """:meth:`position_m`'s definition in numpy."""
        t = np.asarray(t_s, dtype=np.float64)
        flat = t.reshape(-1)
        if self._steady:  # one velocity at all times: the line itself, a few operations
            out = self.points_m[0] + self.tangents_mps[0] * (flat - self.times_s[0])[:, None]
            return out.reshape((*t.shape, 2))
        out, before, after = self._between_waypoints(flat, derivative=False)
        lead = 1.0 if self.extend_back else 0.0
        out[before] = (
            self.points_m[0]
            + lead * self.tangents_mps[0] * (flat[before] - self.times_s[0])[:, None]
        )
        out[after] = (
            self.points_m[-1] + self.tangents_mps[-1] * (flat[after] - self.times_s[-1])[:, None]
        )
        return out.reshape((*t.shape, 2))

    def _velocity_numpy(self, t_s: np.ndarray | float) -> np.ndarray:
        """:meth:`velocity_mps`'s definition in numpy."""
        t = np.asarray(t_s, dtype=np.float64)
        flat = t.reshape(-1)
        if self._steady:
            return np.broadcast_to(self.tangents_mps[0], (*t.shape, 2)).copy()
        out, before, after = self._between_waypoints(flat, derivative=True)
        out[before] = self.tangents_mps[0] if self.extend_back else 0.0
        out[after] = self.tangents_mps[-1]
        return out.reshape((*t.shape, 2))

    def speed_mps(self, t_s: np.ndarray | float) -> np.ndarray:
        """Speed over ground at times ``t_s``, m/s (``np.linalg.norm`` of the velocity's bits)."""
        from shipwake_cli.physics.track_kernels import speeds_into

        v = self.velocity_mps(t_s)
        out = np.empty(v.shape[:-1])
        speeds_into(v.reshape(-1, 2), out.reshape(-1))
        return out if out.ndim else out[()]  # a float64 scalar for one time, as numpy's

    def heading_rad(self, t_s: np.ndarray | float) -> np.ndarray:
        """Heading (direction of travel, counter-clockwise from +x) at ``t_s``, radians.

        Where the ship is at rest the heading is that of its first motion.
        """
        v = self.velocity_mps(t_s)
        heading = np.arctan2(v[..., 1], v[..., 0])
        at_rest = np.linalg.norm(v, axis=-1) == 0.0
        return np.where(at_rest, self.rest_heading_rad, heading)

    @property
    def steady(self) -> bool:
        """The ship runs at one velocity at all times: two waypoints, under way before."""
        return self._steady

    # -- path length ----------------------------------------------------------

    def _path_length_table(self) -> tuple[np.ndarray, np.ndarray]:
        """Cumulative path length at dense times between the first and last waypoints."""
        edges = [
            np.linspace(a, b, _SAMPLES_PER_SEGMENT + 1)[:-1]
            for a, b in zip(self.times_s[:-1], self.times_s[1:], strict=True)
        ]
        t_tab = np.concatenate([*edges, self.times_s[-1:]])
        lo, hi = t_tab[:-1], t_tab[1:]
        mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
        nodes = mid[:, None] + half[:, None] * _GAUSS_X[None, :]
        speeds = self.speed_mps(nodes.reshape(-1)).reshape(nodes.shape)
        pieces = half * (speeds @ _GAUSS_W)
        s_tab = np.concatenate([[0.0], np.cumsum(pieces)])
        return t_tab, s_tab

    @property
    def total_waypoint_length_m(self) -> float:
        """Path length from the first to the last waypoint, metres."""
        return float(self._table_s[-1])

    def path_length_m(self, t_s: np.ndarray | float) -> np.ndarray:
        """Path length covered since the first waypoint at times ``t_s``, metres."""
        t = np.asarray(t_s, dtype=np.float64)
        s = np.interp(t, self._table_t, self._table_s)
        v0 = np.linalg.norm(self.tangents_mps[0]) if self.extend_back else 0.0
        v1 = np.linalg.norm(self.tangents_mps[-1])
        s = np.where(t < self.times_s[0], v0 * (t - self.times_s[0]), s)
        return np.where(t > self.times_s[-1], self._table_s[-1] + v1 * (t - self.times_s[-1]), s)

    def time_at_path_length(self, s_m: np.ndarray | float) -> np.ndarray:
        """The time the ship passed path length ``s_m`` (the earliest, if it paused there).

        NaN where the ship never was: before its start without ``extend_back``,
        or beyond a final stop.
        """
        s = np.asarray(s_m, dtype=np.float64)
        s_tab, t_tab = self._table_s, self._table_t
        keep = np.concatenate([[True], np.diff(s_tab) > 0])
        t = np.interp(s, s_tab[keep], t_tab[keep])
        v0 = np.linalg.norm(self.tangents_mps[0]) if self.extend_back else 0.0
        v1 = np.linalg.norm(self.tangents_mps[-1])
        with np.errstate(divide="ignore", invalid="ignore"):
            back = np.where(v0 > 0, self.times_s[0] + s / v0, np.nan)
            ahead = np.where(v1 > 0, self.times_s[-1] + (s - s_tab[-1]) / v1, np.nan)
        t = np.where(s < 0.0, back, t)
        return np.where(s > s_tab[-1], ahead, t)
