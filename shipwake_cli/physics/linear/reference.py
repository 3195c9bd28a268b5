"""Independent reference solutions for the linear wave model's checks.

Nothing here time-steps or uses an FFT: these are the classical closed forms
and single integrals the model (:mod:`linear`) is checked against.

* :func:`line_wake_m`: a 2-D line pressure p0 exp(-x^2/(2 s^2)) moving at U
  leaves zeta = A e^{-2 eps |x|/U} sin(k0 x) behind it, A = 2 k0 P^(k0)/(rho g),
  k0 = g/U^2, and nothing ahead (method.md).
* :func:`deep_wave_height_m`: the far-field (wave) part of the steady wake of a
  pressure patch on deep water, by the residue of the Fourier integral at the
  dispersion pole (Havelock's representation). In the ship's frame (ship at the
  origin moving along +x), with K(theta) = k0 sec^2(theta) and
  varpi = x cos(theta) + y sin(theta),

      zeta_w(x, y) = 1/(pi rho g) integral_{-pi/2}^{pi/2} K^2 P^(K, theta)
                     Im[(1 - i eps/w) e^{i K varpi}] e^{delta varpi} H(-varpi) d theta,

  w = sqrt(g K); delta = 2 eps / (U cos theta) is the damping's shift of the
  pole and (1 - i eps/w) its residue's, to first order in eps, for the damped
  equations of :mod:`linear_spectral` (both vanish as eps -> 0). It omits the
  local (non-wave) disturbance, which decays within a few body sizes.
* :func:`finite_depth_wedge_deg`: Havelock's (1908) wedge half-angle on depth h:
  the largest angle, seen from the ship, of the group-velocity rays of the
  steady waves; asin(1/F_h) when F_h = U/sqrt(g h) > 1.
"""

from __future__ import annotations

import numpy as np
import scipy.special

from shipwake_cli.physics.constants import G


def line_wake_m(
    x_ship_m: np.ndarray,
    speed_mps: float,
    sigma_m: float,
    p0_pa: float,
    rho_kg_m3: float,
    damping_per_s: float,
    g_mps2: float = G,
) -> np.ndarray:
    """Steady deep-water height of a moving 2-D Gaussian line pressure, metres.

    x_ship_m : distance along the motion from the line (negative behind).
    """
    x = np.asarray(x_ship_m, dtype=np.float64)
    k0 = g_mps2 / speed_mps**2
    p_hat = p0_pa * sigma_m * np.sqrt(2.0 * np.pi) * np.exp(-0.5 * (k0 * sigma_m) ** 2)
    amplitude = 2.0 * k0 * p_hat / (rho_kg_m3 * g_mps2)
    decay = np.exp(-2.0 * damping_per_s * np.abs(x) / speed_mps)
    return np.where(x < 0.0, amplitude * decay * np.sin(k0 * x), 0.0)


def body_transform_exact(
    k_body_x: np.ndarray,
    k_body_y: np.ndarray,
    length_m: float,
    beam_m: float,
    shape: str,
    p0_pa: float,
) -> np.ndarray:
    """P^ of a footprint at body-frame wavevectors, with scipy's Bessel function (float64)."""
    kappa = np.hypot(0.5 * length_m * np.asarray(k_body_x), 0.5 * beam_m * np.asarray(k_body_y))
    if shape == "gaussian":
        return p0_pa * length_m * beam_m / np.pi * np.exp(-(kappa**2) / np.pi**2)
    if shape == "paraboloid":
        safe = np.where(kappa < 1e-3, 1.0, kappa)
        ratio = np.where(kappa < 1e-3, 0.125 - kappa**2 / 96.0, scipy.special.jv(2, safe) / safe**2)
        return p0_pa * np.pi * length_m * beam_m * ratio
    raise ValueError(f"unknown pressure shape {shape!r}")


def _theta_nodes(k0: float, k_max: float, n_nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes u = tan(theta) and trapezoid weights covering K = k0 (1 + u^2) <= k_max."""
    u_max = np.sqrt(max(k_max / k0 - 1.0, 1e-6))
    u = np.linspace(-u_max, u_max, n_nodes)
    w = np.full(n_nodes, u[1] - u[0])
    w[[0, -1]] *= 0.5
    return u, w


def deep_wave_height_m(
    x_ship_m: np.ndarray,
    y_ship_m: np.ndarray,
    speed_mps: float,
    length_m: float,
    beam_m: float,
    shape: str,
    p0_pa: float,
    rho_kg_m3: float,
    damping_per_s: float = 0.0,
    k_max_rad_m: float | None = None,
    n_nodes: int = 20001,
    g_mps2: float = G,
) -> np.ndarray:
    """Far-field wave height of a pressure patch in steady motion on deep water, metres.

    x_ship_m, y_ship_m : points in the ship's frame (x forward, y to port), any
    shape. The integral over theta is taken in u = tan(theta) with the
    trapezoid rule on ``n_nodes`` nodes up to the wavenumber ``k_max_rad_m``
    (default: where a Gaussian footprint's transform is e^{-40} of its peak).
    """
    x = np.asarray(x_ship_m, dtype=np.float64).ravel()
    y = np.asarray(y_ship_m, dtype=np.float64).ravel()
    k0 = g_mps2 / speed_mps**2
    if k_max_rad_m is None:
        k_max_rad_m = 2.0 * np.pi * np.sqrt(40.0) / min(length_m, beam_m)
    u, w = _theta_nodes(k0, k_max_rad_m, n_nodes)
    sec = np.sqrt(1.0 + u * u)
    big_k = k0 * sec**2
    p_hat = body_transform_exact(big_k / sec, big_k * u / sec, length_m, beam_m, shape, p0_pa)
    weight = w * big_k**2 * p_hat / sec**2 / (np.pi * rho_kg_m3 * g_mps2)
    delta = 2.0 * damping_per_s * sec / speed_mps
    detune = damping_per_s / np.sqrt(g_mps2 * big_k)
    out = np.empty_like(x)
    chunk = max(1, 4_000_000 // u.size)
    for i in range(0, x.size, chunk):
        varpi = (x[i : i + chunk, None] + y[i : i + chunk, None] * u[None, :]) / sec[None, :]
        phase = big_k * varpi
        term = np.sin(phase) - detune * np.cos(phase)
        term *= np.exp(np.minimum(delta * varpi, 0.0))
        term[varpi >= 0.0] = 0.0
        out[i : i + chunk] = term @ weight
    return out.reshape(np.shape(x_ship_m))


def finite_depth_wedge_deg(depth_froude: float) -> float:
    """Wedge half-angle of steady ship waves on finite depth, degrees (Havelock 1908).

    depth_froude : F_h = U / sqrt(g h). For F_h < 1 the largest ray angle over
    the stationary waves (19.47 deg as F_h -> 0, widening to 90 deg as
    F_h -> 1); for F_h > 1, asin(1/F_h).
    """
    f2 = depth_froude**2
    import scipy.optimize  # a reference solution: not imported by a run

    theta_min = np.arccos(min(1.0, 1.0 / depth_froude)) if depth_froude > 1 else 0.0

    def ray_angle(theta: float) -> float:
        c2 = np.cos(theta) ** 2
        target = f2 * c2  # tanh(kh)/(kh) = F_h^2 cos^2(theta)
        if target >= 1.0:
            n = 1.0
        else:
            kh = scipy.optimize.brentq(lambda s: np.tanh(s) - target * s, 1e-12, 1.0 / target + 1.0)
            n = 0.5 * (1.0 + 2.0 * kh / np.sinh(2.0 * kh)) if kh < 300.0 else 0.5
        return float(np.arctan2(n * np.cos(theta) * np.sin(theta), 1.0 - n * c2))

    thetas = np.linspace(theta_min + 1e-9, np.pi / 2 - 1e-6, 2000)
    angles = np.array([ray_angle(t) for t in thetas])
    i = int(np.argmax(angles))
    lo, hi = thetas[max(i - 1, 0)], thetas[min(i + 1, thetas.size - 1)]
    best = scipy.optimize.minimize_scalar(
        lambda t: -ray_angle(t), bounds=(lo, hi), method="bounded", options={"xatol": 1e-10}
    )
    return float(np.rad2deg(max(-best.fun, angles[i])))
