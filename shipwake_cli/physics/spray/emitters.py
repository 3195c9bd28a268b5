"""Spray emitter geometry on the waterline ellipse (method.md section 9, the paper's section 4).

Everything here is in the ship frame: x forward (bow at +x), y to port, z up,
origin mid-length on the centre line at the waterline. The waterline is the
ellipse ``(a cos u, b sin u)`` with ``a = k L / 2`` and ``b = a eps``,
``eps = beam / length``; ``u = 0`` is the stem, ``u > 0`` the port side,
``u = +-pi`` the stern.

Emitters (ids as in :data:`EMITTER_NAMES`):

* bow: the arc ``u in (-delta, delta)``, ``delta = (1 - eps) pi / 2``, drawn
  uniformly in ``u`` as the paper writes it (so per metre of waterline the
  emission is densest at the stem, where the bow wave is highest);
* port and starboard sides: the rest of the ellipse, ``delta <= |u| <= pi``,
  drawn uniformly in arc length (the hull sides);
* stern: a cone at the stern, apex on the segment ``x = -a``, ``|y| <= b / 2``
  (the propellers), axis pointing aft and up at an elevation above the horizon.

Launch directions on the ellipse are the hull's aft tangent turned outward
by a splay angle ``chi``: ``cos(chi) t_aft + sin(chi) n_out``. Water passes
the hull aft at about the ship's speed; the sheet it throws leaves along the
hull and away from it, never into it.
"""

from __future__ import annotations

import numpy as np

BOW, PORT, STARBOARD, STERN = 0, 1, 2, 3
EMITTER_NAMES = ("bow", "port", "starboard", "stern")

_ARC_TABLE_POINTS = 4097
"""Samples of the arc-length table used to draw side points uniformly in arc length."""


def waterline_ellipse_m(length_m: float, beam_m: float, k: float = 0.985) -> tuple[float, float]:
    """Semi-axes (a, b) of the waterline ellipse, metres: ``a = k L / 2``, ``b = a beam / L``."""
    a = k * length_m / 2.0
    return a, a * (beam_m / length_m)


def bow_half_angle_rad(beam_ratio: float) -> float:
    """The bow arc's half-width in the ellipse parameter: ``delta = (1 - eps) pi / 2``."""
    return (1.0 - beam_ratio) * np.pi / 2.0


def ellipse_points_m(a_m: float, b_m: float, u_rad: np.ndarray) -> np.ndarray:
    """Ellipse points ``(a cos u, b sin u)`` in the ship frame: (n, 2) metres."""
    u = np.asarray(u_rad, dtype=np.float64)
    return np.stack([a_m * np.cos(u), b_m * np.sin(u)], axis=-1)


def ellipse_outward_normal(a_m: float, b_m: float, u_rad: np.ndarray) -> np.ndarray:
    """Unit outward normal of the ellipse at ``u``: (n, 2)."""
    u = np.asarray(u_rad, dtype=np.float64)
    n = np.stack([b_m * np.cos(u), a_m * np.sin(u)], axis=-1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def ellipse_aft_tangent(a_m: float, b_m: float, u_rad: np.ndarray) -> np.ndarray:
    """Unit tangent of the ellipse at ``u`` pointing from the stem toward the stern: (n, 2).

    At the stem itself (``u = 0``) the port-side tangent (+y) is returned.
    """
    u = np.asarray(u_rad, dtype=np.float64)
    side = np.where(u < 0.0, -1.0, 1.0)
    t = side[..., None] * np.stack([-a_m * np.sin(u), b_m * np.cos(u)], axis=-1)
    return t / np.linalg.norm(t, axis=-1, keepdims=True)


def bow_arc_parameter(delta_rad: float, fraction: np.ndarray) -> np.ndarray:
    """Bow-arc parameter ``u`` uniform in ``(-delta, delta)`` from uniforms in [0, 1)."""
    return delta_rad * (2.0 * np.asarray(fraction, dtype=np.float64) - 1.0)


def side_arc_parameter(
    a_m: float, b_m: float, delta_rad: float, fraction: np.ndarray, port: np.ndarray
) -> np.ndarray:
    """Side parameter ``u`` uniform in arc length over ``delta <= |u| <= pi``.

    fraction : uniforms in [0, 1) (0 at the end of the bow arc, 1 at the stern)
    port : bool, True for the port side (u > 0), False for starboard (u < 0)
    """
    table_u = np.linspace(delta_rad, np.pi, _ARC_TABLE_POINTS)
    speed = np.hypot(a_m * np.sin(table_u), b_m * np.cos(table_u))
    arc = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(table_u))])
    u = np.interp(np.asarray(fraction) * arc[-1], arc, table_u)
    return np.where(port, u, -u)


def splay_direction(a_m: float, b_m: float, u_rad: np.ndarray, splay_rad: np.ndarray) -> np.ndarray:
    """Horizontal launch direction: the aft tangent turned outward by ``splay``: (n, 2) unit."""
    t = ellipse_aft_tangent(a_m, b_m, u_rad)
    n = ellipse_outward_normal(a_m, b_m, u_rad)
    chi = np.asarray(splay_rad, dtype=np.float64)[..., None]
    return np.cos(chi) * t + np.sin(chi) * n


def stern_points_m(a_m: float, b_m: float, fraction: np.ndarray) -> np.ndarray:
    """Stern cone apexes on ``x = -a``, ``y`` uniform in ``(-b/2, b/2)``: (n, 2) metres."""
    y = b_m * (np.asarray(fraction, dtype=np.float64) - 0.5)
    return np.stack([np.full_like(y, -a_m), y], axis=-1)


def stern_cone_directions(
    elevation_rad: float,
    half_angle_rad: float,
    cos_fraction: np.ndarray,
    azimuth_fraction: np.ndarray,
) -> np.ndarray:
    """Unit directions uniform in solid angle inside the stern cone: (n, 3), ship frame.

    The axis points aft and up, ``(-cos e, 0, sin e)``; the angle from the axis
    has ``cos`` uniform in ``[cos(half_angle), 1]``.
    """
    cos_t = 1.0 - np.asarray(cos_fraction, dtype=np.float64) * (1.0 - np.cos(half_angle_rad))
    sin_t = np.sqrt(np.clip(1.0 - cos_t**2, 0.0, None))
    psi = 2.0 * np.pi * np.asarray(azimuth_fraction, dtype=np.float64)
    axis = np.array([-np.cos(elevation_rad), 0.0, np.sin(elevation_rad)])
    e1 = np.array([np.sin(elevation_rad), 0.0, np.cos(elevation_rad)])
    e2 = np.array([0.0, 1.0, 0.0])
    return (
        cos_t[:, None] * axis
        + (sin_t * np.cos(psi))[:, None] * e1
        + (sin_t * np.sin(psi))[:, None] * e2
    )


def launch_velocity_mps(
    speed_mps: np.ndarray, polar_rad: np.ndarray, azimuth_rad: np.ndarray
) -> np.ndarray:
    """Eq. 10: ``V0 (sin t cos p, sin t sin p, cos t)``, polar angle from the vertical: (n, 3)."""
    v0 = np.asarray(speed_mps, dtype=np.float64)
    s = np.sin(polar_rad)
    return np.stack(
        [v0 * s * np.cos(azimuth_rad), v0 * s * np.sin(azimuth_rad), v0 * np.cos(polar_rad)],
        axis=-1,
    )
