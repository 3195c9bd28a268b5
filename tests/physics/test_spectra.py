"""Spectra, spreading and dispersion against closed forms and method.md's numbers."""

import numpy as np
import pytest
from scipy.integrate import quad

from shipwake_cli.physics.ocean import spectra as spectra

G = 9.81


def _pm_hs_method(u10: float) -> float:
    """method.md: Hs = 0.2092 U19.5^2 / g, U19.5 = 1.026 U10."""
    return 0.2092 * (1.026 * u10) ** 2 / G


def _kitaigorodskii_exact(omega: np.ndarray, depth: float) -> np.ndarray:
    """The exact depth factor k^-3 dk/dw over its deep-water value (TMA's definition)."""
    k = omega**2 / G
    for _ in range(60):  # Newton on g k tanh(kd) = w^2
        f = G * k * np.tanh(k * depth) - omega**2
        df = G * np.tanh(k * depth) + G * k * depth / np.cosh(k * depth) ** 2
        k = k - f / df
    cg = G * (np.tanh(k * depth) + k * depth / np.cosh(k * depth) ** 2) / (2 * omega)
    return k**-3 / cg * omega**5 / (2 * G**2)


@pytest.mark.parametrize("u10", [5.0, 10.0, 20.0])
def test_pierson_moskowitz_variance_gives_method_hs(u10):
    m0, _ = quad(lambda w: spectra.pierson_moskowitz(w, u10), 0, np.inf, limit=200)
    # method.md's 0.2092 has four digits: 2 sqrt(8.1e-3 / 0.74) = 0.20925
    assert 4 * np.sqrt(m0) == pytest.approx(_pm_hs_method(u10), rel=5e-4)
    assert spectra.pierson_moskowitz_m0(u10) == pytest.approx(m0, rel=1e-9)


def test_pierson_moskowitz_peak_is_0877_g_over_u195():
    u10 = 12.0
    w = np.linspace(0.2, 3.0, 280_001)
    peak = w[np.argmax(spectra.pierson_moskowitz(w, u10))]
    assert peak == pytest.approx(0.877 * G / (1.026 * u10), rel=1e-3)
    assert spectra.pierson_moskowitz_peak(u10) == pytest.approx(peak, abs=2e-5)


def test_jonswap_with_gamma_one_is_the_pierson_moskowitz_shape():
    u10 = 10.0
    w = np.linspace(0.3, 6.0, 500)
    wp = spectra.pierson_moskowitz_peak(u10)
    s_j = spectra.jonswap(w, u10, 1e5, gamma=1.0, alpha=8.1e-3, peak_rad_s=wp)
    np.testing.assert_allclose(s_j, spectra.pierson_moskowitz(w, u10), rtol=1e-12)


def test_jonswap_peak_enhancement_is_gamma_at_the_peak_and_fades_away():
    u10, fetch, gamma = 10.0, 5e4, 3.3
    wp = spectra.jonswap_peak(u10, fetch)
    ratio = spectra.jonswap(np.array([wp, 3 * wp]), u10, fetch, gamma) / spectra.jonswap(
        np.array([wp, 3 * wp]), u10, fetch, 1.0
    )
    assert ratio[0] == pytest.approx(gamma, rel=1e-12)
    assert ratio[1] == pytest.approx(1.0, abs=1e-6)
    # sigma_a left of the peak, sigma_b right: r = exp(-1/2) one sigma away
    left = spectra.jonswap(wp * (1 - 0.07), u10, fetch, gamma) / spectra.jonswap(
        wp * (1 - 0.07), u10, fetch, 1.0
    )
    right = spectra.jonswap(wp * (1 + 0.09), u10, fetch, gamma) / spectra.jonswap(
        wp * (1 + 0.09), u10, fetch, 1.0
    )
    assert left == pytest.approx(gamma ** np.exp(-0.5), rel=1e-12)
    assert right == pytest.approx(gamma ** np.exp(-0.5), rel=1e-12)


def test_jonswap_fetch_laws_and_fully_developed_cap():
    u10, fetch = 10.0, 1e5
    assert spectra.jonswap_peak(u10, fetch) == pytest.approx(
        22 * (G**2 / (u10 * fetch)) ** (1 / 3), rel=1e-12
    )
    assert spectra.jonswap_alpha(u10, fetch) == pytest.approx(
        0.076 * (u10**2 / (fetch * G)) ** 0.22, rel=1e-12
    )
    # an ocean-wide fetch cannot take the peak below the fully developed one
    assert spectra.jonswap_peak(u10, 1e8) == pytest.approx(0.877 * G / (1.026 * u10), rel=1e-3)


def test_tma_factor_limits_and_the_exact_kitaigorodskii_factor():
    depth = 10.0
    wh = np.array([0.05, 0.1, 0.5, 1.0, 1.5, 2.0, 3.0])
    w = wh / np.sqrt(depth / G)
    phi = spectra.tma_depth_factor(w, depth)
    np.testing.assert_allclose(phi[[3, 5, 6]], [0.5, 1.0, 1.0], rtol=1e-12)
    exact = _kitaigorodskii_exact(w, depth)
    np.testing.assert_allclose(phi[:2], exact[:2], rtol=1e-2)  # shallow limit w_h^2 / 2
    # Thompson and Vincent's piecewise form is a fit of the exact factor (within 4 %)
    fine = np.linspace(0.05, 3.0, 300) / np.sqrt(depth / G)
    np.testing.assert_allclose(
        spectra.tma_depth_factor(fine, depth), _kitaigorodskii_exact(fine, depth), rtol=0.05
    )
    s = spectra.tma(w, 10.0, 1e5, None)
    np.testing.assert_array_equal(s, spectra.jonswap(w, 10.0, 1e5))


@pytest.mark.parametrize("s", [0.5, 1.0, 2.0, 10.0, 50.0, 300.0])
def test_cos_2s_spreading_integrates_to_one(s):
    total, _ = quad(lambda t: spectra.cos_2s_spreading(t, s), -np.pi, np.pi, limit=400)
    assert total == pytest.approx(1.0, abs=1e-8)


def test_cos_2s_with_s_one_is_one_plus_cos_over_two_pi():
    theta = np.linspace(-7.0, 7.0, 101)
    np.testing.assert_allclose(
        spectra.cos_2s_spreading(theta, 1.0), (1 + np.cos(theta)) / (2 * np.pi), atol=1e-14
    )


@pytest.mark.parametrize("ratio", [0.3, 0.8, 0.95, 1.0, 1.3, 1.6, 2.5, 10.0])
def test_donelan_banner_spreading_integrates_to_one(ratio):
    total, _ = quad(lambda t: spectra.donelan_banner_spreading(t, ratio), -np.pi, np.pi, limit=400)
    assert total == pytest.approx(1.0, abs=1e-8)


def test_donelan_banner_beta_is_continuous_and_2_28_at_the_peak():
    beta = spectra.donelan_banner_beta
    assert beta(1.0) == pytest.approx(2.28)
    for edge in (0.95, 1.6):
        assert beta(edge - 1e-9) == pytest.approx(beta(edge + 1e-9), rel=2e-3)


def test_mitsuyasu_s_peaks_at_11_5_times_inverse_age():
    u10, wp = 10.0, 0.8
    s = spectra.mitsuyasu_s(np.array([0.5 * wp, wp, 2 * wp]), wp, u10)
    sp = 11.5 * (wp * u10 / G) ** -2.5
    np.testing.assert_allclose(s, [sp / 32, sp, sp * 2**-2.5], rtol=1e-12)
    total, _ = quad(lambda t: spectra.cos_2s_spreading(t, s[2]), -np.pi, np.pi)
    assert total == pytest.approx(1.0, abs=1e-8)


def _phillips_hs(amplitude, u10, ratio, upwind):
    """Hs of the Phillips density by a 2-D quadrature over (ln k, theta)."""

    def ring(log_k):
        k = np.exp(log_k)

        def density(theta):
            return spectra.phillips(
                k * np.cos(theta), k * np.sin(theta), u10, 0.0, amplitude, ratio, upwind
            )

        angular = sum(
            quad(density, a, b)[0]
            for a, b in [(-np.pi, -np.pi / 2), (-np.pi / 2, np.pi / 2), (np.pi / 2, np.pi)]
        )
        return angular * k * k  # k dk = k^2 d(ln k)

    m0, _ = quad(ring, np.log(1e-5), np.log(1e2), limit=200)
    return 4 * np.sqrt(m0)


def test_calibrated_phillips_has_the_pierson_moskowitz_hs():
    a = spectra.phillips_calibrated_amplitude()
    for u10 in (8.0, 15.0):
        assert _phillips_hs(a, u10, 0.01, 0.25) == pytest.approx(_pm_hs_method(u10), rel=1e-3)


def test_phillips_with_tessendorf_constant_matches_method_numbers():
    a = 8.1e-3 / (2 * np.pi)  # method.md: A = alpha / (2 pi) = 1.289e-3
    u10 = 10.0
    assert _phillips_hs(a, u10, 0.0, 1.0) == pytest.approx(0.180 * u10**2 / G, rel=2e-3)
    assert _phillips_hs(a, u10, 0.0, 0.25) == pytest.approx(0.142 * u10**2 / G, rel=3e-3)


def test_phillips_damps_waves_against_the_wind_and_none_across():
    k = 0.05
    d = np.deg2rad(40.0)
    down = spectra.phillips(k * np.cos(d), k * np.sin(d), 10.0, d, 1.0)
    up = spectra.phillips(-k * np.cos(d), -k * np.sin(d), 10.0, d, 1.0)
    across = spectra.phillips(-k * np.sin(d), k * np.cos(d), 10.0, d, 1.0)
    assert up / down == pytest.approx(0.25)
    assert across == pytest.approx(0.0, abs=1e-12 * down)
    assert spectra.phillips(0.0, 0.0, 10.0, d, 1.0) == 0.0


def test_dispersion_limits_and_group_velocity():
    k = np.array([1e-3, 0.01, 0.1, 1.0])
    np.testing.assert_allclose(spectra.dispersion_omega(k), np.sqrt(G * k))
    np.testing.assert_allclose(spectra.dispersion_omega(k, 1e5), np.sqrt(G * k), rtol=1e-12)
    shallow = spectra.dispersion_omega(np.array([1e-4]), 2.0)
    assert shallow[0] == pytest.approx(1e-4 * np.sqrt(G * 2.0), rel=1e-7)
    for depth in (None, 5.0):
        h = 1e-6
        up, down = spectra.dispersion_omega(k + h, depth), spectra.dispersion_omega(k - h, depth)
        numeric = (up - down) / (2 * h)
        np.testing.assert_allclose(spectra.group_velocity(k, depth), numeric, rtol=1e-5)
