"""Wave spectra, directional spreading and the dispersion relation (SI units).

Plain functions of numpy arrays. Frequency spectra ``S(omega)`` are variance
densities in m^2 s/rad (m^2 per rad/s), so ``m0 = integral S d omega`` is the
surface elevation variance and ``Hs = 4 sqrt(m0)``. Directional spreading
functions ``D(theta)`` are in 1/rad and integrate to 1 over ``(-pi, pi]``;
``theta`` is the wave direction measured from the direction the wind blows
toward. The Phillips spectrum is a density in the wavenumber plane, m^4
(m^2 per (rad/m)^2).

Wind speed is ``U10``, metres per second at 10 m above the sea, everywhere.
Pierson and Moskowitz state their spectrum for the wind at 19.5 m; shipwake
converts with ``U19.5 = 1.026 U10`` (method.md, "Physical facts").

Sources: Pierson and Moskowitz, J. Geophys. Res. 69 (1964); Hasselmann et al.,
"JONSWAP", Dtsch. Hydrogr. Z. A8 (1973); Bouws et al., J. Geophys. Res. 90
(1985) (TMA); Longuet-Higgins, Cartwright and Smith (1963) (cos-2s);
Mitsuyasu et al., J. Phys. Oceanogr. 5 (1975); Donelan, Hamilton and Hui,
Phil. Trans. R. Soc. A 315 (1985) and Banner, J. Phys. Oceanogr. 20 (1990)
(Donelan-Banner); Tessendorf, "Simulating Ocean Water" (2001) and osgOcean's
``FFTSimulation::phillips`` (Phillips). The formulas are those of method.md,
"Notes for the ocean".
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.physics.constants import G

U19_5_PER_U10 = 1.026
"""Ratio of the wind at 19.5 m to the wind at 10 m (method.md)."""

PM_ALPHA = 8.1e-3
"""Phillips' constant of the Pierson-Moskowitz spectrum."""

PM_BETA = 0.74
"""Pierson-Moskowitz shape constant, ``exp(-beta (omega0/omega)^4)``."""


def dispersion_omega(k_rad_m: np.ndarray, depth_m: float | None = None) -> np.ndarray:
    """Angular frequency of gravity waves, ``omega^2 = g k tanh(k d)``.

    k_rad_m : wavenumber magnitude, rad/m (>= 0)
    depth_m : water depth d, m; None for deep water (``omega^2 = g k``)
    Returns omega, rad/s, the shape of ``k_rad_m``.
    """
    k = np.asarray(k_rad_m, dtype=np.float64)
    if depth_m is None:
        return np.sqrt(G * k)
    return np.sqrt(G * k * np.tanh(k * depth_m))


def group_velocity(k_rad_m: np.ndarray, depth_m: float | None = None) -> np.ndarray:
    """Group velocity ``d omega / d k``, m/s (0 at k = 0 in finite depth).

    ``c_g = g (tanh(kd) + kd sech^2(kd)) / (2 omega)``; deep water ``g / (2 omega)``.
    """
    k = np.asarray(k_rad_m, dtype=np.float64)
    omega = dispersion_omega(k, depth_m)
    with np.errstate(divide="ignore", invalid="ignore"):
        if depth_m is None:
            cg = G / (2.0 * omega)
        else:
            kd = k * depth_m
            cg = G * (np.tanh(kd) + kd / np.cosh(np.minimum(kd, 350.0)) ** 2) / (2.0 * omega)
    if depth_m is None:
        return cg
    return np.where(k > 0, cg, np.sqrt(G * depth_m))


def _safe_pow_minus(omega: np.ndarray, power: float) -> np.ndarray:
    """``omega^-power`` with 0 where omega <= 0."""
    with np.errstate(divide="ignore"):
        return np.where(omega > 0, np.abs(omega) ** -power, 0.0)


def pierson_moskowitz(
    omega_rad_s: np.ndarray,
    wind_speed_mps: float,
    alpha: float = PM_ALPHA,
    beta: float = PM_BETA,
) -> np.ndarray:
    """Pierson-Moskowitz frequency spectrum of a fully developed sea, m^2 s/rad.

    ``S = alpha g^2 omega^-5 exp(-beta (omega0 / omega)^4)``,
    ``omega0 = g / U19.5``, ``U19.5 = 1.026 U10``.
    Its variance is ``alpha g^2 / (4 beta omega0^4)``, so
    ``Hs = 0.2092 U19.5^2 / g``; the peak is at ``(4 beta / 5)^(1/4) omega0``.
    """
    omega = np.asarray(omega_rad_s, dtype=np.float64)
    if wind_speed_mps <= 0:
        return np.zeros_like(omega)
    omega0 = G / (U19_5_PER_U10 * wind_speed_mps)
    inv = _safe_pow_minus(omega, 1.0)
    return alpha * G**2 * inv**5 * np.exp(-beta * (omega0 * inv) ** 4)


def pierson_moskowitz_peak(wind_speed_mps: float, beta: float = PM_BETA) -> float:
    """Peak angular frequency of Pierson-Moskowitz, rad/s: ``0.877 g / U19.5``."""
    return (0.8 * beta) ** 0.25 * G / (U19_5_PER_U10 * wind_speed_mps)


def pierson_moskowitz_m0(
    wind_speed_mps: float, alpha: float = PM_ALPHA, beta: float = PM_BETA
) -> float:
    """Variance of the full Pierson-Moskowitz spectrum, m^2: ``alpha U19.5^4 / (4 beta g^2)``."""
    u195 = U19_5_PER_U10 * wind_speed_mps
    return alpha * u195**4 / (4.0 * beta * G**2)


def fully_developed_fetch_ratio(beta: float = PM_BETA) -> float:
    """Dimensionless fetch ``g F / U10^2`` at which JONSWAP's peak reaches PM's.

    JONSWAP's ``omega_p = 22 (g^2 / (U10 F))^(1/3)`` falls with fetch; it meets
    the fully developed Pierson-Moskowitz peak at ``chi = (22 / (omega_p U10 / g))^3``
    (about 1.71e4). Beyond that the sea does not grow: :func:`jonswap_peak`
    and :func:`jonswap_alpha` hold their values there.
    """
    pm_peak_dimensionless = (0.8 * beta) ** 0.25 / U19_5_PER_U10
    return (22.0 / pm_peak_dimensionless) ** 3


def _fetch_ratio(wind_speed_mps: float, fetch_m: float) -> float:
    return min(G * fetch_m / wind_speed_mps**2, fully_developed_fetch_ratio())


def jonswap_peak(wind_speed_mps: float, fetch_m: float) -> float:
    """JONSWAP peak angular frequency, rad/s: ``22 (g^2 / (U10 F))^(1/3)``.

    Written as ``22 (g / U10) chi^(-1/3)`` with ``chi = g F / U10^2`` capped at
    :func:`fully_developed_fetch_ratio`.
    """
    chi = _fetch_ratio(wind_speed_mps, fetch_m)
    return 22.0 * G / wind_speed_mps * chi ** (-1.0 / 3.0)


def jonswap_alpha(wind_speed_mps: float, fetch_m: float) -> float:
    """JONSWAP energy scale ``0.076 (U10^2 / (F g))^0.22``, chi capped as for the peak."""
    return 0.076 * _fetch_ratio(wind_speed_mps, fetch_m) ** -0.22


def jonswap(
    omega_rad_s: np.ndarray,
    wind_speed_mps: float,
    fetch_m: float,
    gamma: float = 3.3,
    sigma_a: float = 0.07,
    sigma_b: float = 0.09,
    *,
    alpha: float | None = None,
    peak_rad_s: float | None = None,
) -> np.ndarray:
    """JONSWAP frequency spectrum of a fetch-limited sea, m^2 s/rad.

    ``S = alpha g^2 omega^-5 exp(-1.25 (omega_p / omega)^4) gamma^r``,
    ``r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2))``, sigma = sigma_a
    at and below the peak, sigma_b above. ``alpha`` and ``omega_p`` follow from
    wind and fetch (:func:`jonswap_alpha`, :func:`jonswap_peak`) unless given.
    With ``gamma = 1`` it is the Pierson-Moskowitz shape with that peak.
    """
    omega = np.asarray(omega_rad_s, dtype=np.float64)
    if wind_speed_mps <= 0:
        return np.zeros_like(omega)
    a = jonswap_alpha(wind_speed_mps, fetch_m) if alpha is None else alpha
    wp = jonswap_peak(wind_speed_mps, fetch_m) if peak_rad_s is None else peak_rad_s
    inv = _safe_pow_minus(omega, 1.0)
    sigma = np.where(omega <= wp, sigma_a, sigma_b)
    r = np.exp(-((omega - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return a * G**2 * inv**5 * np.exp(-1.25 * (wp * inv) ** 4) * gamma**r


def tma_depth_factor(omega_rad_s: np.ndarray, depth_m: float | None) -> np.ndarray:
    """Kitaigorodskii depth factor of the TMA spectrum (Thompson-Vincent form), 1.

    ``omega_h = omega sqrt(h / g)``: ``omega_h^2 / 2`` for ``omega_h <= 1``,
    ``1 - (2 - omega_h)^2 / 2`` for ``omega_h < 2``, 1 above; 1 in deep water.
    """
    omega = np.asarray(omega_rad_s, dtype=np.float64)
    if depth_m is None:
        return np.ones_like(omega)
    wh = omega * np.sqrt(depth_m / G)
    return np.where(wh <= 1.0, 0.5 * wh**2, np.where(wh < 2.0, 1.0 - 0.5 * (2.0 - wh) ** 2, 1.0))


def tma(
    omega_rad_s: np.ndarray,
    wind_speed_mps: float,
    fetch_m: float,
    depth_m: float | None,
    gamma: float = 3.3,
    sigma_a: float = 0.07,
    sigma_b: float = 0.09,
) -> np.ndarray:
    """TMA spectrum (JONSWAP in finite depth), m^2 s/rad: JONSWAP times :func:`tma_depth_factor`."""
    s = jonswap(omega_rad_s, wind_speed_mps, fetch_m, gamma, sigma_a, sigma_b)
    return s * tma_depth_factor(omega_rad_s, depth_m)


def wrap_angle(theta_rad: np.ndarray) -> np.ndarray:
    """Angle wrapped to ``(-pi, pi]``, rad."""
    t = np.asarray(theta_rad, dtype=np.float64)
    return np.pi - np.mod(np.pi - t, 2.0 * np.pi)


def cos_2s_spreading(theta_rad: np.ndarray, s: np.ndarray | float) -> np.ndarray:
    """Longuet-Higgins cos-2s spreading, 1/rad.

    ``D = 2^(2s-1) Gamma(s+1)^2 / (pi Gamma(2s+1)) |cos(theta/2)|^(2s)``,
    theta from the wind direction; integrates to 1 over ``(-pi, pi]`` for any s > 0.
    """
    theta = wrap_angle(theta_rad)
    s = np.asarray(s, dtype=np.float64)
    from scipy.special import gammaln  # on first use: scipy.special takes 0.1 s to import

    log_norm = (2.0 * s - 1.0) * np.log(2.0) + 2.0 * gammaln(s + 1.0) - gammaln(2.0 * s + 1.0)
    return np.exp(log_norm) / np.pi * np.abs(np.cos(0.5 * theta)) ** (2.0 * s)


def mitsuyasu_s(omega_rad_s: np.ndarray, peak_rad_s: float, wind_speed_mps: float) -> np.ndarray:
    """Frequency-dependent cos-2s exponent of Mitsuyasu et al. (1975), 1.

    ``s = s_p (omega / omega_p)^5`` below the peak, ``s_p (omega / omega_p)^-2.5``
    above, ``s_p = 11.5 (omega_p U10 / g)^-2.5``.
    """
    ratio = np.asarray(omega_rad_s, dtype=np.float64) / peak_rad_s
    s_p = 11.5 * (peak_rad_s * wind_speed_mps / G) ** -2.5
    with np.errstate(divide="ignore"):
        return s_p * np.where(ratio <= 1.0, ratio**5, ratio**-2.5)


def donelan_banner_beta(omega_ratio: np.ndarray) -> np.ndarray:
    """Donelan-Banner spreading width beta as a function of ``omega / omega_p``, 1.

    ``2.61 r^1.3`` for r < 0.95 (Donelan et al. give it from r = 0.56; shipwake
    uses it below too), ``2.28 r^-1.3`` for 0.95 <= r < 1.6, and Banner's
    ``10^(-0.4 + 0.8393 exp(-0.567 ln r^2))`` above.
    """
    r = np.maximum(np.asarray(omega_ratio, dtype=np.float64), 1e-12)
    high = 10.0 ** (-0.4 + 0.8393 * np.exp(-0.567 * np.log(np.maximum(r, 1.6) ** 2)))
    return np.where(r < 0.95, 2.61 * r**1.3, np.where(r < 1.6, 2.28 * r**-1.3, high))


def donelan_banner_spreading(theta_rad: np.ndarray, omega_ratio: np.ndarray) -> np.ndarray:
    """Donelan-Banner spreading, 1/rad: ``beta / (2 tanh(beta pi)) sech^2(beta theta)``.

    theta from the wind direction, wrapped to ``(-pi, pi]``; ``omega_ratio = omega / omega_p``.
    """
    theta = wrap_angle(theta_rad)
    beta = donelan_banner_beta(omega_ratio)
    return beta / (2.0 * np.tanh(beta * np.pi)) / np.cosh(beta * theta) ** 2


def phillips(
    kx_rad_m: np.ndarray,
    ky_rad_m: np.ndarray,
    wind_speed_mps: float,
    wind_direction_rad: float,
    amplitude: float,
    small_wave_ratio: float = 0.01,
    upwind_factor: float = 0.25,
) -> np.ndarray:
    """Phillips spectrum in osgOcean's form, a density in the k plane, m^4.

    ``P = A exp(-1/(k L)^2) / k^4 |k^ . w^|^2 exp(-k^2 l^2)``, ``L = V^2 / g``,
    ``l = small_wave_ratio L`` (osgOcean: 1/100), times ``upwind_factor``
    (osgOcean: 0.25) where ``k . w < 0``. ``V`` is U10, ``w^`` the unit vector
    the wind blows toward, ``A`` (dimensionless) as given; 0 at k = 0.
    """
    kx = np.asarray(kx_rad_m, dtype=np.float64)
    ky = np.asarray(ky_rad_m, dtype=np.float64)
    k2 = kx**2 + ky**2
    if wind_speed_mps <= 0:
        return np.zeros_like(k2)
    big_l = wind_speed_mps**2 / G
    small_l = small_wave_ratio * big_l
    k_dot_w = kx * np.cos(wind_direction_rad) + ky * np.sin(wind_direction_rad)
    safe_k2 = np.where(k2 > 0, k2, 1.0)
    p = (
        amplitude
        * np.exp(-1.0 / (safe_k2 * big_l**2))
        / safe_k2**2
        * (k_dot_w**2 / safe_k2)
        * np.exp(-safe_k2 * small_l**2)
    )
    p = np.where(k_dot_w < 0, upwind_factor * p, p)
    return np.where(k2 > 0, p, 0.0)


def phillips_m0_per_amplitude(
    wind_speed_mps: float, small_wave_ratio: float = 0.01, upwind_factor: float = 0.25
) -> float:
    """Variance of :func:`phillips` over the whole k plane per unit A, m^2.

    ``m0 / A = (1 + u) (pi / 2) (L^2 / 2) z K1(z)``, ``z = 2 l / L``: the angular
    integral of ``cos^2`` weighted by the upwind factor u, and the radial one,
    ``integral exp(-1/(kL)^2 - k^2 l^2) k^-3 dk = (L^2/2) z K1(z)``.
    """
    big_l = wind_speed_mps**2 / G
    z = 2.0 * small_wave_ratio
    from scipy.special import k1

    radial = 0.5 * big_l**2 * (z * float(k1(z)) if z > 0 else 1.0)
    return (1.0 + upwind_factor) * 0.5 * np.pi * radial


def phillips_calibrated_amplitude(
    small_wave_ratio: float = 0.01, upwind_factor: float = 0.25
) -> float:
    """Phillips A giving the Pierson-Moskowitz variance for the same U10, 1.

    ``A = m0_PM / (m0_Phillips / A)``; both scale as U10^4, so A is a constant:
    3.09e-3 with osgOcean's cut and upwind factor, 2.40 times Tessendorf's
    ``alpha / (2 pi) = 1.289e-3`` (which, with the upwind factor, gives
    ``Hs = 0.142 V^2/g`` instead of PM's ``0.2092 (1.026 V)^2 / g``).
    """
    return pierson_moskowitz_m0(1.0) / phillips_m0_per_amplitude(
        1.0, small_wave_ratio, upwind_factor
    )
