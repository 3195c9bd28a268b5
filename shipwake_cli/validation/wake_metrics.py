"""Measurements on a wake height field: the quantities the wave models' validation checks.

Plain functions on a (ny, nx) height field on a :class:`~shipwake_cli.grid.Grid`,
used by the tests and figures of both wave models (docs/validation/kelvin.md,
docs/validation/linear.md). Each returns one number or profile whose
definition is stated in its docstring.

Angles from an apex (the Kelvin-crest checks): measured at the pattern's apex
from the track behind it, in degrees, positive to port --
``polar_from_apex``, ``angular_envelope`` (max |wake| per angle over a range
of distances), ``edge_angle_deg`` (where the envelope falls to a fraction of
its peak), ``axis_profile`` / ``zero_upcrossings`` / ``crossing_wavelength_m``
(the wavelength on the track), ``sector_max``.

In the ship's frame (the linear-model checks):

* ``ship_frame_m``: every pixel's coordinates in the ship's frame (x forward,
  y to port).
* ``port_sector_m``: the pixels on the port side behind the ship within a
  distance window and an angle from the track (where the angular checks look).
* ``centreline_wavelength_m``: the transverse wavelength, from the zero
  crossings of the height along the track behind the ship (a least-squares
  line through crossing number against distance; its slope is lambda / 2).
* ``angular_amplitude``: A(alpha), the wave amplitude (sqrt(2) x RMS height)
  over the pixels of an annulus r1 <= r <= r2 behind the ship whose angle from
  the track, alpha = atan2(|y|, -x), falls in each bin.
* ``peak_angle_deg``: the angle of a profile's maximum, refined by a parabola
  through the three bins around it.
* ``outer_wedge_deg``: the wedge. At stations a distance d behind the ship
  the lateral envelope E(|y|) (max |zeta| over a strip one wavelength long,
  both sides folded) is taken; beyond its outermost strong peak, the point
  where it falls to half that peak is the edge; the angle is the arctangent of
  the slope of a least-squares line through the edges (so it does not depend
  on where the wedge's apex sits along the hull).
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.grid import Grid


def polar_from_apex(
    grid: Grid, apex_m: tuple[float, float], heading_rad: float
) -> tuple[np.ndarray, np.ndarray]:
    """Distance from the apex (m) and angle from the track behind it (deg, + to port)."""
    x, y = grid.mesh_m()
    dx, dy = x - apex_m[0], y - apex_m[1]
    back = -(dx * np.cos(heading_rad) + dy * np.sin(heading_rad))
    # port is to the left of the heading: +90 deg from it
    port = -dx * np.sin(heading_rad) + dy * np.cos(heading_rad)
    return np.hypot(dx, dy), np.rad2deg(np.arctan2(port, back))


def angular_envelope(
    grid: Grid,
    field: np.ndarray,
    apex_m: tuple[float, float],
    heading_rad: float,
    r_range_m: tuple[float, float],
    bin_deg: float = 0.25,
    max_deg: float = 40.0,
) -> tuple[np.ndarray, np.ndarray]:
    """max |field| per angle bin over distances ``r_range_m``, both sides folded.

    Returns the bin centres (deg, from 0) and the envelope (field units; NaN in
    bins that hold no cell).
    """
    r, ang = polar_from_apex(grid, apex_m, heading_rad)
    sel = (r >= r_range_m[0]) & (r <= r_range_m[1]) & (np.abs(ang) < max_deg)
    nbin = round(max_deg / bin_deg)
    idx = np.minimum((np.abs(ang[sel]) / bin_deg).astype(np.int64), nbin - 1)
    env = np.full(nbin, -np.inf)
    np.maximum.at(env, idx, np.abs(field[sel]).astype(np.float64))
    env[np.isinf(env)] = np.nan
    return (np.arange(nbin) + 0.5) * bin_deg, env


def edge_angle_deg(angles_deg: np.ndarray, envelope: np.ndarray, fraction: float = 0.1) -> float:
    """Where the envelope, going outward from its peak, first falls below ``fraction`` of it.

    Linear interpolation between bins; NaN if it never falls that low.
    """
    env = np.nan_to_num(envelope, nan=0.0)
    k = int(np.argmax(env))
    level = fraction * env[k]
    below = np.nonzero(env[k:] < level)[0]
    if len(below) == 0:
        return float("nan")
    j = k + int(below[0])
    a0, a1, e0, e1 = angles_deg[j - 1], angles_deg[j], env[j - 1], env[j]
    return float(a0 + (e0 - level) / (e0 - e1) * (a1 - a0))


def axis_profile(
    grid: Grid,
    field: np.ndarray,
    apex_m: tuple[float, float],
    heading_rad: float,
    distances_m: np.ndarray,
    side_m: float = 0.0,
) -> np.ndarray:
    """The field sampled (bilinear) at ``distances_m`` behind the apex on the track axis."""
    back = np.array([-np.cos(heading_rad), -np.sin(heading_rad)])
    port = np.array([-np.sin(heading_rad), np.cos(heading_rad)])
    x = apex_m[0] + distances_m * back[0] + side_m * port[0]
    y = apex_m[1] + distances_m * back[1] + side_m * port[1]
    return grid.sample_bilinear(field.astype(np.float64), x, y)


def zero_upcrossings(distances_m: np.ndarray, profile: np.ndarray) -> np.ndarray:
    """Distances where the profile crosses zero going up (linear interpolation)."""
    a, b = profile[:-1], profile[1:]
    k = np.nonzero((a < 0.0) & (b >= 0.0))[0]
    t = a[k] / (a[k] - b[k])
    return distances_m[k] + t * (distances_m[k + 1] - distances_m[k])


def crossing_wavelength_m(crossings_m: np.ndarray) -> float:
    """The least-squares spacing of successive crossings (the slope of position vs index)."""
    n = np.arange(len(crossings_m))
    return float(np.polyfit(n, crossings_m, 1)[0])


def sector_max(
    grid: Grid,
    field: np.ndarray,
    origin_m: tuple[float, float],
    heading_rad: float,
    r_range_m: tuple[float, float],
    half_angle_deg: float,
) -> float:
    """max |field| within ``half_angle_deg`` of ``heading`` ahead of ``origin``, r in range."""
    x, y = grid.mesh_m()
    dx, dy = x - origin_m[0], y - origin_m[1]
    ahead = dx * np.cos(heading_rad) + dy * np.sin(heading_rad)
    side = -dx * np.sin(heading_rad) + dy * np.cos(heading_rad)
    r = np.hypot(dx, dy)
    ang = np.rad2deg(np.abs(np.arctan2(side, ahead)))
    sel = (r >= r_range_m[0]) & (r <= r_range_m[1]) & (ang <= half_angle_deg)
    return float(np.abs(field[sel]).max()) if sel.any() else 0.0


def ship_frame_m(
    grid: Grid, position_m: np.ndarray, heading_rad: float
) -> tuple[np.ndarray, np.ndarray]:
    """(x forward, y to port) of every pixel relative to the ship: two (ny, nx) arrays."""
    xw, yw = grid.mesh_m()
    dx, dy = xw - position_m[0], yw - position_m[1]
    c, s = np.cos(heading_rad), np.sin(heading_rad)
    return c * dx + s * dy, -s * dx + c * dy


def port_sector_m(
    grid: Grid,
    position_m: np.ndarray,
    heading_rad: float,
    r_window_m: tuple[float, float],
    max_angle_deg: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ship-frame (x, y) of every pixel and the mask of those in the port sector:
    r1 <= r <= r2 from the ship, y >= 0, and alpha = atan2(|y|, -x) below
    ``max_angle_deg``. Three (ny, nx) arrays (metres, metres, bool)."""
    xs, ys = ship_frame_m(grid, position_m, heading_rad)
    r = np.hypot(xs, ys)
    alpha = np.degrees(np.arctan2(np.abs(ys), -xs))
    r1, r2 = r_window_m
    return xs, ys, (r >= r1) & (r <= r2) & (alpha < max_angle_deg) & (ys >= 0)


def centreline_wavelength_m(
    grid: Grid,
    height_m: np.ndarray,
    position_m: np.ndarray,
    heading_rad: float,
    distance_window_m: tuple[float, float],
) -> float:
    """Transverse wavelength from zero crossings along the track behind the ship, metres."""
    step = 0.25 * grid.cell_size_m
    d = np.arange(distance_window_m[0], distance_window_m[1], step)
    back = -np.array([np.cos(heading_rad), np.sin(heading_rad)])
    pts = np.asarray(position_m)[None, :] + d[:, None] * back[None, :]
    z = grid.sample_bilinear(height_m, pts[:, 0], pts[:, 1])
    sign = np.signbit(z)
    i = np.nonzero(sign[1:] != sign[:-1])[0]
    if i.size < 3:
        raise ValueError("fewer than three zero crossings in the window")
    crossing = d[i] - z[i] * (d[i + 1] - d[i]) / (z[i + 1] - z[i])
    slope = np.polyfit(np.arange(i.size), crossing, 1)[0]
    return float(2.0 * slope)


def angular_amplitude(
    x_ship_m: np.ndarray,
    y_ship_m: np.ndarray,
    height_m: np.ndarray,
    radius_window_m: tuple[float, float],
    bin_deg: float = 0.25,
    max_deg: float = 30.0,
    statistic: str = "rms",
) -> tuple[np.ndarray, np.ndarray]:
    """(bin centres in degrees, A(alpha)) over an annulus behind the ship.

    ``statistic="rms"`` (default): A = sqrt(2) x the RMS height of the bin's
    pixels, the local amplitude with the beating between the transverse and
    divergent systems averaged out (the stationary-phase amplitude's notion).
    ``"max"``: the largest |height| in the bin.
    """
    r = np.hypot(x_ship_m, y_ship_m)
    alpha = np.degrees(np.arctan2(np.abs(y_ship_m), -x_ship_m))
    edges = np.arange(0.0, max_deg + 0.5 * bin_deg, bin_deg)
    sel = (r >= radius_window_m[0]) & (r <= radius_window_m[1]) & (alpha < edges[-1])
    idx = np.digitize(alpha[sel], edges) - 1
    values = np.asarray(height_m, dtype=np.float64)[sel]
    if statistic == "rms":
        total = np.bincount(idx, values**2, minlength=edges.size - 1)
        count = np.bincount(idx, minlength=edges.size - 1)
        amp = np.sqrt(2.0 * total / np.maximum(count, 1))
    elif statistic == "max":
        amp = np.zeros(edges.size - 1)
        np.maximum.at(amp, idx, np.abs(values))
    else:
        raise ValueError(f"unknown statistic {statistic!r}")
    return 0.5 * (edges[1:] + edges[:-1]), amp


def peak_angle_deg(centres_deg: np.ndarray, amplitude: np.ndarray) -> float:
    """The angle of the largest amplitude, refined by a parabola through its neighbours."""
    i = int(np.nanargmax(amplitude))
    if 0 < i < amplitude.size - 1 and np.all(np.isfinite(amplitude[i - 1 : i + 2])):
        a, b, c = amplitude[i - 1 : i + 2]
        den = a - 2.0 * b + c
        shift = 0.5 * (a - c) / den if den != 0 else 0.0
        return float(centres_deg[i] + shift * (centres_deg[1] - centres_deg[0]))
    return float(centres_deg[i])


def _outer_edge(y: np.ndarray, env: np.ndarray, peak_fraction: float) -> float:
    """|y| beyond the outermost strong peak of an envelope where it falls to half that peak."""
    big = env >= peak_fraction * env.max()
    peaks = np.nonzero(big[1:-1] & (env[1:-1] >= env[:-2]) & (env[1:-1] >= env[2:]))[0] + 1
    if peaks.size == 0:
        return float("nan")
    j = int(peaks.max())
    half = 0.5 * env[j]
    below = np.nonzero(env[j:] < half)[0]
    if below.size == 0:
        return float("nan")
    k = j + int(below[0])
    return float(y[k - 1] + (half - env[k - 1]) * (y[k] - y[k - 1]) / (env[k] - env[k - 1]))


def lateral_envelope(
    x_ship_m: np.ndarray,
    y_ship_m: np.ndarray,
    height_m: np.ndarray,
    distance_m: float,
    strip_m: float,
    bin_m: float,
) -> tuple[np.ndarray, np.ndarray]:
    """(|y| bin centres, max |zeta| per bin) over the strip |x + d| <= strip/2 behind the ship."""
    y_edges = np.arange(0.0, np.abs(y_ship_m).max() + 2.0 * bin_m, bin_m)
    strip = np.abs(x_ship_m + distance_m) <= 0.5 * strip_m
    idx = np.digitize(np.abs(y_ship_m[strip]), y_edges) - 1
    env = np.zeros(y_edges.size - 1)
    np.maximum.at(env, idx, np.abs(height_m[strip]))
    return 0.5 * (y_edges[1:] + y_edges[:-1]), env


def outer_wedge_deg(
    x_ship_m: np.ndarray,
    y_ship_m: np.ndarray,
    height_m: np.ndarray,
    stations_m: np.ndarray,
    strip_m: float,
    bin_m: float,
    peak_fraction: float = 0.5,
) -> tuple[float, np.ndarray]:
    """(wedge half-angle in degrees, edge |y| at each station) of the wave pattern.

    At each station d behind the ship, the lateral envelope's outermost local
    maximum above ``peak_fraction`` of the envelope's maximum is the outer crest
    (the caustic's Airy peak in deep water); the edge is where the envelope
    falls to half that peak beyond it (close to the caustic itself, which is
    the Airy profile's inflection). The angle is the arctangent of the slope of
    a least-squares line through (d, edge), so the apex's position along the
    hull does not enter.
    """
    edges = []
    for d in stations_m:
        y_mid, env = lateral_envelope(x_ship_m, y_ship_m, height_m, d, strip_m, bin_m)
        edges.append(_outer_edge(y_mid, env, peak_fraction))
    edges = np.asarray(edges)
    ok = np.isfinite(edges)
    if ok.sum() < 3:
        raise ValueError("the wedge edge was found at fewer than three stations")
    slope = np.polyfit(np.asarray(stations_m)[ok], edges[ok], 1)[0]
    return float(np.degrees(np.arctan(slope))), edges
