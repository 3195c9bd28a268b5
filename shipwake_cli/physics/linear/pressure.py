"""The ship as a pressure patch: footprints and their analytic Fourier transforms.

Convention (method.md): ``f^(k) = integral f(x) e^{-i k.x} d^2x``. A footprint is
defined in the ship's frame (x' along the heading, y' to port) and centred on the
ship's position. Both shapes depend on the body coordinates only through the
ellipse-scaled radius, so their transforms depend on the wavenumber only through

    kappa = sqrt((k'_x L/2)^2 + (k'_y B/2)^2),   k' = R(heading)^T k.

``paraboloid`` (the default, a hull with sharp ends):
    p = p0 (1 - (2x'/L)^2 - (2y'/B)^2)  where positive,
    p^ = p0 pi L B J2(kappa) / kappa^2
(the transform of (1 - r^2)_+ on the unit disk is 4 pi J2(kappa)/kappa^2,
scaled to the ellipse of semi-axes L/2, B/2).

``gaussian`` (smooth; with L = B = b it is the body of Darmon, Benzaquen and
Raphael 2014, p0 exp(-pi^2 r^2 / b^2)):
    p = p0 exp(-pi^2 ((x'/L)^2 + (y'/B)^2)),
    p^ = p0 (L B / pi) exp(-kappa^2 / pi^2).

J2(kappa)/kappa^2 is read from a table (linear interpolation, step 0.01: relative
error below 2e-5 of its value at 0), which is ten times cheaper than calling the
Bessel function on every mode, so a turning ship can re-evaluate its footprint
each step.
"""

from __future__ import annotations

import numpy as np
import scipy.special

SHAPES = ("paraboloid", "gaussian")
"""The footprint shapes ``PressureShip.shape`` may take."""

_TABLE_STEP = 0.01
_table: np.ndarray = np.zeros(0, dtype=np.float32)


def j2_over_kappa2(kappa: np.ndarray) -> np.ndarray:
    """J2(kappa)/kappa^2, exact (float64), with its limit 1/8 at kappa = 0."""
    kappa = np.asarray(kappa, dtype=np.float64)
    small = kappa < 1e-3
    safe = np.where(small, 1.0, kappa)
    return np.where(small, 0.125 - kappa**2 / 96.0, scipy.special.jv(2, safe) / safe**2)


def _j2_table(kappa_max: float) -> np.ndarray:
    """The J2(kappa)/kappa^2 table covering [0, kappa_max] (grown on demand)."""
    global _table
    needed = int(np.ceil(kappa_max / _TABLE_STEP)) + 2
    if _table.size < needed:
        size = max(needed, 2 * _table.size, 4096)
        _table = j2_over_kappa2(_TABLE_STEP * np.arange(size)).astype(np.float32)
    return _table


def _j2_over_kappa2_fast(kappa: np.ndarray) -> np.ndarray:
    """J2(kappa)/kappa^2 by table lookup: float32, same shape as ``kappa``."""
    table = _j2_table(float(kappa.max(initial=0.0)))
    u = kappa * np.float32(1.0 / _TABLE_STEP)
    i = u.astype(np.intp)
    u -= i
    lo = np.take(table, i)
    hi = np.take(table, i + 1)
    hi -= lo
    hi *= u
    hi += lo
    return hi


def ellipse_kappa(
    kx_m: np.ndarray, ky_m: np.ndarray, heading_rad: float, length_m: float, beam_m: float
) -> np.ndarray:
    """kappa on the lattice of wavenumbers ``kx_m`` (nkx,) x ``ky_m`` (nky,), rad/m.

    Returns the (nky, nkx) float32 array sqrt((k'_x L/2)^2 + (k'_y B/2)^2) with
    k' the wavevector turned into the frame of a ship heading ``heading_rad``
    (counter-clockwise from +x).
    """
    c, s = np.cos(heading_rad), np.sin(heading_rad)
    a2, b2 = (0.5 * length_m) ** 2, (0.5 * beam_m) ** 2
    kx = np.asarray(kx_m, dtype=np.float64)
    ky = np.asarray(ky_m, dtype=np.float64)
    q = ((a2 * c * c + b2 * s * s) * kx * kx).astype(np.float32)[None, :] + (
        (a2 * s * s + b2 * c * c) * ky * ky
    ).astype(np.float32)[:, None]
    cross = np.float32(2.0 * c * s * (a2 - b2))
    if cross != 0.0:
        q += cross * ky.astype(np.float32)[:, None] * kx.astype(np.float32)[None, :]
    np.maximum(q, 0.0, out=q)
    return np.sqrt(q, out=q)


def pressure_transform(
    kx_m: np.ndarray,
    ky_m: np.ndarray,
    heading_rad: float,
    length_m: float,
    beam_m: float,
    shape: str,
    p0_pa: float,
) -> np.ndarray:
    """The footprint's Fourier transform P^(k) on a wavenumber lattice, Pa m^2.

    kx_m : (nkx,) and ky_m : (nky,) wavenumbers, rad/m; returns (nky, nkx)
    float32. The footprint is centred on the origin (the ship's position adds a
    phase e^{-i k.X} outside); it is real and even in k.
    """
    kappa = ellipse_kappa(kx_m, ky_m, heading_rad, length_m, beam_m)
    if shape == "paraboloid":
        out = _j2_over_kappa2_fast(kappa)
        out *= np.float32(p0_pa * np.pi * length_m * beam_m)
        return out
    if shape == "gaussian":
        kappa *= kappa
        kappa *= np.float32(-1.0 / np.pi**2)
        np.exp(kappa, out=kappa)
        kappa *= np.float32(p0_pa * length_m * beam_m / np.pi)
        return kappa
    raise ValueError(f"unknown pressure shape {shape!r}; expected one of {SHAPES}")


def footprint_pa(
    x_body_m: np.ndarray,
    y_body_m: np.ndarray,
    length_m: float,
    beam_m: float,
    shape: str,
    p0_pa: float,
) -> np.ndarray:
    """The footprint in real space at body coordinates (x' forward, y' to port), Pa."""
    u = 2.0 * np.asarray(x_body_m) / length_m
    v = 2.0 * np.asarray(y_body_m) / beam_m
    if shape == "paraboloid":
        return p0_pa * np.maximum(1.0 - u * u - v * v, 0.0)
    if shape == "gaussian":
        return p0_pa * np.exp(-0.25 * np.pi**2 * (u * u + v * v))
    raise ValueError(f"unknown pressure shape {shape!r}; expected one of {SHAPES}")


def resolved_kappa(shape: str, tolerance: float) -> float:
    """The kappa beyond which the footprint forces nothing that matters; inf if there is none.

    Gaussian: pi sqrt(ln(1/tolerance)), where its transform exp(-kappa^2/pi^2)
    falls below ``tolerance`` of its peak (8.26 at 1e-3) and stays there.
    Paraboloid: inf. Its edge is a kink, so its transform 8 J2(kappa)/kappa^2
    falls only as kappa^-2.5 and the waves and near field it forces beyond any
    kappa stay visible: cutting at the kappa where the transform is 1e-2, 3e-3
    of its peak changes the wake by 21%, 16% of its peak (a 40 m x 6.7 m hull
    at 5 m/s), an error falling only as kappa^-0.6. Its wake is what the output
    cell can show (docs/validation/linear.md).
    """
    if not 0.0 < tolerance < 1.0:
        raise ValueError("the resolve tolerance must be in (0, 1)")
    if shape == "gaussian":
        return float(np.pi * np.sqrt(np.log(1.0 / tolerance)))
    if shape == "paraboloid":
        return float("inf")
    raise ValueError(f"unknown pressure shape {shape!r}; expected one of {SHAPES}")


def footprint_volume_pa_m2(length_m: float, beam_m: float, shape: str, p0_pa: float) -> float:
    """The integral of the footprint, P^(0), Pa m^2 (the displaced weight per g rho)."""
    if shape == "paraboloid":
        return p0_pa * np.pi * length_m * beam_m / 8.0
    if shape == "gaussian":
        return p0_pa * length_m * beam_m / np.pi
    raise ValueError(f"unknown pressure shape {shape!r}; expected one of {SHAPES}")
