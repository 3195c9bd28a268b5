"""Where a ship's linear waves can be, the periodic lattice they are computed on, and the step.

Each ship's waves are computed on a periodic FFT lattice of their own. A
periodic solution is the sum of the free-ocean solution and its copies shifted
by whole periods, so the lattice is made larger than the region its waves
occupy, and the output keeps only the one period-sized box that contains that
region (zero elsewhere).

The region (deep water): a wave emitted at track point p(tau) with the ship at
velocity V has phase speed c = |V| cos(theta) and group speed c/2, so after an age
A its energy lies on the circle of diameter |V| A/2 ahead of p (Kelvin's
construction). In finite depth the group speed is n c with n <= 1, so the disk
is at most twice as large. Older waves have decayed by e^{-eps A}; with
``horizon = ln(1/wrap_tolerance)/eps`` the region is

    union over 0 <= A <= horizon of disk(p(t - A) + a V A, a |V| A + margin),

with a = 1/4 in deep water, n_max/2 in finite depth, and a margin of the hull's
half-length, one transverse wavelength and two lattice cells (the non-wave near
field).

The lattice cell (``needed_cell_m``, ``lattice_refinement``): the waves and the
near field are linear responses to the footprint, mode by mode, so a mode the
footprint does not force carries nothing. The lattice holds every mode below
its Nyquist wavenumber pi/cell exactly (a spectral method: no dispersion error
there), so it needs pi/cell >= k_res = 2 kappa_res / min(L, B), the wavenumber
beyond which the footprint's transform stays below ``resolve_tolerance`` of its
peak in every direction (``linear_pressure.resolved_kappa``). Its cell is the
largest whole multiple of the output cell at or below pi/k_res, and the field
is sampled at the output pixels by Fourier interpolation
(``linear_spectral.sample_field``): exact for the band-limited field, no
aliasing, no loss of amplitude. An output cell coarser than pi/k_res is the
lattice cell itself, as is every cell for the paraboloid, whose transform
decays only algebraically: the output then shows the waves its own Nyquist
wavenumber can hold, and the rest are not forced, so they neither alias nor
appear.
"""

from __future__ import annotations

import numpy as np
import scipy.fft

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import G
from shipwake_cli.physics.linear.pressure import resolved_kappa
from shipwake_cli.physics.track import Track

_AGES = 129
"""Samples of the wave age between 0 and the horizon."""


def is_straight(track: Track, rtol: float = 1e-9) -> bool:
    """True if the ship runs straight at one constant velocity at all times (or never moves)."""
    v0 = track.tangents_mps[0]
    scale = max(float(np.linalg.norm(v0)), 1e-12)
    same_v = np.allclose(track.tangents_mps, v0, rtol=0.0, atol=rtol * scale)
    expected = track.points_m[0] + v0 * (track.times_s - track.times_s[0])[:, None]
    span = max(float(np.ptp(track.points_m)), 1.0)
    on_line = np.allclose(track.points_m, expected, rtol=0.0, atol=rtol * span)
    moving = scale > 1e-12
    return bool(same_v and on_line and (track.extend_back or not moving))


def max_speed_mps(track: Track) -> float:
    """The largest speed over the waypoints and between them, m/s."""
    t = np.linspace(track.times_s[0], track.times_s[-1], 64 * len(track.times_s))
    return float(max(track.speed_mps(t).max(), np.linalg.norm(track.tangents_mps, axis=1).max()))


def transverse_wavenumber(speed_mps: float, depth_m: float | None, g_mps2: float = G) -> float:
    """k of the wave whose phase speed is ``speed_mps`` (rad/m); 0 if supercritical in depth."""
    k0 = g_mps2 / max(speed_mps, 1e-6) ** 2
    if depth_m is None:
        return k0
    froude2 = speed_mps**2 / (g_mps2 * depth_m)
    if froude2 >= 1.0:
        return 0.0
    # k h = x solves tanh(x)/x = F_h^2 (one root, between F_h^2 x = 1 and 0)
    import scipy.optimize  # on first use: it takes a tenth of a second to import

    x = scipy.optimize.brentq(lambda x: np.tanh(x) - froude2 * x, 1e-9, 1.0 / froude2 + 1.0)
    return float(x / depth_m)


def group_factor(depth_m: float | None, speed_mps: float, g_mps2: float = G) -> float:
    """a in the region's disks: 1/4 in deep water, n_max/2 in finite depth."""
    if depth_m is None:
        return 0.25
    kh = transverse_wavenumber(speed_mps, depth_m, g_mps2) * depth_m
    if kh <= 1e-6:
        return 0.5
    n = 0.5 * (1.0 + 2.0 * kh / np.sinh(2.0 * kh))
    return float(0.5 * n)


def influence_bounds_m(
    track: Track, times_s: np.ndarray, horizon_s: float, factor: float, margin_m: float
) -> np.ndarray:
    """(xmin, xmax, ymin, ymax) of the region a ship's waves occupy at each time: (nt, 4)."""
    t = np.atleast_1d(np.asarray(times_s, dtype=np.float64))
    ages = np.linspace(0.0, horizon_s, _AGES)
    tau = t[:, None] - ages[None, :]
    p = track.position_m(tau)
    v = track.velocity_mps(tau)
    centre = p + factor * v * ages[None, :, None]
    radius = factor * np.linalg.norm(v, axis=-1) * ages[None, :] + margin_m
    radius += factor * max_speed_mps(track) * horizon_s / (_AGES - 1)
    lo = (centre - radius[..., None]).min(axis=1)
    hi = (centre + radius[..., None]).max(axis=1)
    return np.stack([lo[:, 0], hi[:, 0], lo[:, 1], hi[:, 1]], axis=1)


def sizing_times_s(track: Track, horizon_s: float) -> np.ndarray:
    """Times at which the region's extent is sampled to size the lattice."""
    t0, t1 = track.times_s[0], track.times_s[-1]
    if is_straight(track):
        return np.array([t0])
    return np.concatenate([track.times_s, np.linspace(t0, t1 + horizon_s, 400)])


class LatticeTooLarge(ValueError):
    """A ship's waves need more lattice cells along an axis than ``max_cells``."""

    def __init__(self, cells: int, extent_m: float, cell_m: float, max_cells: int, axis: str):
        self.cells, self.extent_m, self.cell_m = cells, extent_m, cell_m
        self.max_cells, self.axis = max_cells, axis
        super().__init__(
            f"the linear wake needs a {cells}-cell FFT lattice along {axis} ({extent_m:.0f} m "
            f"at {cell_m:g} m cells), over the limit of {max_cells}: raise damping_per_s, "
            "wrap_tolerance or max_fft_cells, or coarsen the cells"
        )


def needed_cell_m(length_m: float, beam_m: float, shape: str, tolerance: float) -> float:
    """The coarsest lattice cell that holds every mode the footprint forces, metres.

    pi / k_res with k_res = 2 kappa_res / min(L, B): beyond k_res the footprint's
    transform is below ``tolerance`` of its peak in every direction (kappa, the
    ellipse-scaled wavenumber, is at least |k| min(L, B)/2). 0 for a footprint
    that forces every wavenumber (the paraboloid: its lattice is the output grid).
    """
    k_res = 2.0 * resolved_kappa(shape, tolerance) / min(length_m, beam_m)
    return float(np.pi / k_res)


def lattice_refinement(needed_m: float, output_cell_m: float) -> int:
    """How many output cells one lattice cell spans: the largest whole m with m cell <= needed."""
    return max(1, int(np.floor(needed_m / output_cell_m + 1e-9)))


def even_fast_len(n: int) -> int:
    """The smallest even 5-smooth FFT length >= max(n, 16) (an odd fast length plus one is not)."""
    m = scipy.fft.next_fast_len(max(n, 16), real=True)
    while m % 2:
        m = scipy.fft.next_fast_len(m + 1, real=True)
    return m


def lattice_shape(
    track: Track,
    cell_m: float,
    horizon_s: float,
    factor: float,
    margin_m: float,
    max_cells: int | None,
) -> tuple[int, int]:
    """(ny, nx) of the periodic lattice: the largest extent of the region, in cells, rounded up.

    Raises :class:`LatticeTooLarge` beyond ``max_cells`` per axis (None: no cap);
    more damping, a looser wrap or resolve tolerance, or coarser cells shrink it.
    """
    bounds = influence_bounds_m(
        track, sizing_times_s(track, horizon_s), horizon_s, factor, margin_m
    )
    extent_x = float((bounds[:, 1] - bounds[:, 0]).max())
    extent_y = float((bounds[:, 3] - bounds[:, 2]).max())
    shape = []
    for extent, axis in ((extent_y, "y"), (extent_x, "x")):
        n = even_fast_len(int(np.ceil(extent / cell_m)) + 4)
        if max_cells is not None and n > max_cells:
            raise LatticeTooLarge(n, extent, cell_m, max_cells, axis)
        shape.append(n)
    return shape[0], shape[1]


def box_offset(bounds_m: np.ndarray, grid: Grid, shape: tuple[int, int]) -> tuple[int, int]:
    """(row0, col0) of the period-sized box, in world-grid indices, centred on the region.

    shape : (rows, columns) of one period in output pixels.
    """
    rows, cols = grid.fractional_index(bounds_m[0:2], bounds_m[2:4])
    row_c, col_c = 0.5 * (rows[0] + rows[1]), 0.5 * (cols[0] + cols[1])
    return int(np.floor(row_c - 0.5 * shape[0] + 0.5)), int(np.floor(col_c - 0.5 * shape[1] + 0.5))


FOOTPRINT_KAPPA_10 = 4.5
"""kappa at which both footprints' transforms have fallen to about 10% of their peak."""


def forced_wavenumber(length_m: float, beam_m: float, k_max_rad_m: float) -> float:
    """The largest wavenumber a footprint forces strongly: 2 kappa_10 / min(L, B), rad/m.

    Beyond it the footprint's transform is below ~10% of its peak (and falls as
    kappa^-2.5 for the paraboloid, faster for the Gaussian), so step errors
    there are small in absolute terms; capped at the lattice's largest |k|.
    """
    return float(min(k_max_rad_m, 2.0 * FOOTPRINT_KAPPA_10 / min(length_m, beam_m)))


def auto_time_step_s(
    track: Track,
    k_rad_m: float,
    body_radius_m: float,
    max_phase_error_rad: float,
    max_step_s: float,
) -> float:
    """The largest step that keeps the forcing's phase error within ``max_phase_error_rad``.

    Between the step's end points the ship is taken on its chord: the phase
    k.X departs from that by at most |k| |a| h^2 / 8. The footprint's transform
    is interpolated linearly in time between the step's end headings: its
    argument turns by R |k| psi' h over the step (R the hull's half-length), an
    interpolation error of (R |k| psi' h)^2 / 8. Both are bounded at
    |k| = ``k_rad_m`` (``forced_wavenumber``), with the largest acceleration
    and turn rate between the first and last waypoints.
    """
    t = np.linspace(track.times_s[0], track.times_s[-1], 64 * len(track.times_s) + 1)
    v = track.velocity_mps(t)
    a = np.gradient(v, t, axis=0)
    speed = np.linalg.norm(v, axis=1)
    floor = 0.1 * max(float(speed.max()), 1e-6)
    turn = np.abs(v[:, 0] * a[:, 1] - v[:, 1] * a[:, 0]) / np.maximum(speed, floor) ** 2
    a_max = float(np.linalg.norm(a, axis=1).max())
    turn_max = float(turn.max())
    step = max_step_s
    if a_max > 0:
        step = min(step, np.sqrt(8.0 * max_phase_error_rad / (k_rad_m * a_max)))
    if turn_max > 0 and body_radius_m > 0:
        step = min(step, np.sqrt(8.0 * max_phase_error_rad) / (body_radius_m * k_rad_m * turn_max))
    return float(step)
