"""The ocean's counter-based generator: splitmix64, portable functions, Gaussian pairs."""

import numpy as np
import pytest
from scipy import stats

from shipwake_cli.physics.ocean import modehash as modehash


def test_splitmix64_matches_the_reference_sequence():
    # Vigna's splitmix64.c seeded with 0 outputs these; output n is mix(n * golden)
    golden = np.uint64(0x9E3779B97F4A7C15)
    states = np.array([0, 1, 2], dtype=np.uint64) * golden
    expected = np.array([0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F], np.uint64)
    np.testing.assert_array_equal(modehash.splitmix64(states), expected)


def test_portable_log_and_sincos_agree_with_libm():
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.random(200_000), [1.0, 2.0**-53, 1e-300, 0.70710678118654746]])
    np.testing.assert_allclose(modehash.portable_log(x), np.log(x), rtol=1e-15, atol=1e-15)
    u = np.concatenate([rng.random(200_000), [0.0, 0.25, 0.5, 0.75, 1 - 2.0**-53]])
    cos_u, sin_u = modehash.portable_sincos_2pi(u)
    np.testing.assert_allclose(cos_u, np.cos(2 * np.pi * u), atol=2e-15)
    np.testing.assert_allclose(sin_u, np.sin(2 * np.pi * u), atol=2e-15)


def test_mode_gaussians_are_standard_normal_and_independent():
    mx, my = np.meshgrid(np.arange(-256, 256), np.arange(-256, 256))
    g1, g2 = modehash.mode_gaussians(11, mx, my)
    n = g1.size
    for g in (g1, g2):
        assert abs(g.mean()) < 5 / np.sqrt(n)
        assert g.var() == pytest.approx(1.0, abs=5 * np.sqrt(2 / n))
        assert stats.kstest(g.ravel(), "norm").pvalue > 1e-4
    assert abs(np.corrcoef(g1.ravel(), g2.ravel())[0, 1]) < 5 / np.sqrt(n)
    # neighbouring modes and neighbouring seeds are uncorrelated too
    assert abs(np.corrcoef(g1[:, 1:].ravel(), g1[:, :-1].ravel())[0, 1]) < 5 / np.sqrt(n)
    h1, _ = modehash.mode_gaussians(12, mx, my)
    assert abs(np.corrcoef(g1.ravel(), h1.ravel())[0, 1]) < 5 / np.sqrt(n)


def test_a_mode_gets_its_numbers_whatever_else_is_drawn():
    mx, my = np.meshgrid(np.arange(-8, 8), np.arange(-8, 8))
    full = modehash.mode_gaussians(3, mx, my)
    one = modehash.mode_gaussians(3, np.array([5]), np.array([-2]))
    index = (-2 + 8, 5 + 8)
    assert full[0][index] == one[0][0] and full[1][index] == one[1][0]


@pytest.mark.parametrize("seed", [0, 11, 2**63 + 5, 2**64 - 3])
def test_compiled_gaussians_are_the_numpy_bits(seed):
    mx, my = np.meshgrid(np.arange(-300, 301), np.arange(-200, 201))
    far = np.array([-(2**40), -1, 0, 1, 2**33, 2**62])
    for a, b in ((mx, my), (far[:, None], far[None, ::-1])):
        got = modehash.mode_gaussians(seed, a, b)
        want = modehash.mode_gaussians_numpy(seed, a, b)
        for g, w in zip(got, want, strict=True):
            assert g.shape == w.shape
            np.testing.assert_array_equal(g.view(np.uint64), w.view(np.uint64))
