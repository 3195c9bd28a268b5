"""Figures and numbers of docs/validation/ocean.md.

Run from the repository root: ``python docs/validation/make_ocean_figures.py``.
Writes the PNGs beside this script and prints the measured numbers the page
quotes (Hs per wind speed, phase speed, dispersion, folding, frame cost).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LightSource, LogNorm
from scipy.integrate import quad

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # this checkout's package

from shipwake_cli.grid import Grid
from shipwake_cli.physics.ocean import OceanParams, OceanTile, mode_indices, ocean_on_grid
from shipwake_cli.physics.ocean import spectra as spectra

OUT = Path(__file__).resolve().parent
G = 9.81
BETA = 0.74


def pm_hs_full(u10):
    """method.md: Hs = 0.2092 U19.5^2 / g."""
    return 0.2092 * (1.026 * np.asarray(u10)) ** 2 / G


def pm_peak_wavelength(u10):
    return 2 * np.pi * G / (0.877 * G / (1.026 * u10)) ** 2


def pm_band_share(u10, k2):
    return np.exp(-BETA / (k2 * (1.026 * u10) ** 2 / G) ** 2)


def pm_params(u10, seed=0, spectrum="pierson-moskowitz", n=256, wavelengths=24):
    return OceanParams(
        spectrum=spectrum,
        wind_speed_mps=u10,
        wind_direction_deg=25.0,
        tile_size_m=wavelengths * pm_peak_wavelength(u10),
        tile_cells=n,
        choppiness=0.0,
        seed=seed,
    )


def phillips_band_m0(params):
    """The calibrated Phillips density integrated over the tile's ring (quadrature)."""
    a = spectra.phillips_calibrated_amplitude()
    big_l = params.wind_speed_mps**2 / G
    k2 = np.pi * params.tile_cells / params.tile_size_m

    def radial(k):  # angular integral of cos^2 with the 0.25 upwind factor: 1.25 pi / 2
        return a * np.exp(-1 / (k * big_l) ** 2 - (k * big_l / 100) ** 2) / k**3 * 1.25 * np.pi / 2

    return quad(radial, 1e-5 / big_l, k2, limit=400, points=[1 / big_l, 3 / big_l])[0]


def hs_table():
    """Hs of 8 seeds per wind speed against the band integral of each spectrum."""
    rows = []
    for i, u10 in enumerate((5.0, 10.0, 15.0, 20.0, 25.0)):
        for spectrum in ("pierson-moskowitz", "phillips"):
            tiles = [OceanTile(pm_params(u10, 8 * i + s, spectrum)) for s in range(8)]
            hs = np.array([4 * t.fields(0.0).height_m.std() for t in tiles])
            p = tiles[0].params
            k2 = np.pi * p.tile_cells / p.tile_size_m
            if spectrum == "phillips":
                band_m0 = phillips_band_m0(p)
            else:
                band_m0 = (pm_hs_full(u10) / 4) ** 2 * pm_band_share(u10, k2)
            rows.append((spectrum, u10, hs, 4 * np.sqrt(band_m0), tiles[0].variance_m2, band_m0))
    return rows


def radial_spectrum(u10=10.0, seeds=8):
    """Measured S(omega) of PM seas from their periodograms, binned in omega."""
    p = pm_params(u10, n=256)
    mx, my = mode_indices(p.tile_cells)
    k = 2 * np.pi / p.tile_size_m * np.hypot(mx, my)
    omega = np.sqrt(G * k)
    edges = np.linspace(0.3, 3.5, 65)
    power = np.zeros(len(edges) - 1)
    for s in range(seeds):
        h = OceanTile(pm_params(u10, s)).fields(0.0).height_m
        c = np.abs(np.fft.fft2(h) / h.size) ** 2
        power += np.histogram(omega, edges, weights=c)[0] / seeds
    return 0.5 * (edges[1:] + edges[:-1]), power / np.diff(edges)


def figure_hs(rows):
    fig, (ax, ax1, ax2) = plt.subplots(1, 3, figsize=(15, 4.4))
    u = np.linspace(2, 26, 100)
    ax.plot(u, pm_hs_full(u), "k-", label="PM, full band: 0.2092 $U_{19.5}^2/g$")
    styles = {"pierson-moskowitz": ("o", "C0", -0.2), "phillips": ("s", "C1", 0.2)}
    for spectrum, (marker, color, offset) in styles.items():
        sel = [r for r in rows if r[0] == spectrum]
        us = np.array([r[1] for r in sel])
        ax.plot(
            us,
            [r[2].mean() for r in sel],
            marker,
            color=color,
            mfc="none",
            label=f"{spectrum}: mean of 8 seeds",
        )
        for r in sel:
            ax1.plot(
                np.full(8, r[1] + offset), 100 * (r[2] / r[3] - 1), ".", color=color, alpha=0.5
            )
        ax1.plot(
            us + offset,
            [100 * (r[2].mean() / r[3] - 1) for r in sel],
            marker,
            color=color,
            ms=9,
            mfc="none",
            label=f"{spectrum}: mean of 8",
        )
    ax.set(xlabel="$U_{10}$ (m/s)", ylabel="$H_s$ (m)", title="Significant wave height")
    ax.legend(fontsize=8)
    ax1.axhspan(-2, 2, color="0.9", label="test tolerance on the mean")
    ax1.axhline(0, color="k", lw=0.8)
    ax1.set(
        xlabel="$U_{10}$ (m/s)",
        ylabel=r"$H_s$ / band value $-$ 1 (%)",
        ylim=(-5, 5),
        title="Measured against the band the tile resolves",
    )
    ax1.legend(fontsize=8, loc="lower right")
    w, s_meas = radial_spectrum()
    ax2.semilogy(w, s_meas, "o", mfc="none", label="measured (8 seeds, 256$^2$ tiles)")
    wf = np.linspace(0.3, 3.5, 400)
    ax2.semilogy(wf, spectra.pierson_moskowitz(wf, 10.0), "k-", label="Pierson-Moskowitz")
    p = pm_params(10.0)
    w_max = np.sqrt(G * np.pi * p.tile_cells / p.tile_size_m)
    ax2.axvline(w_max, color="0.5", ls=":", label="band edge of the tile")
    ax2.set(
        xlabel=r"$\omega$ (rad/s)",
        ylabel=r"$S(\omega)$ (m$^2$ s/rad)",
        title="Frequency spectrum, $U_{10}$ = 10 m/s",
        ylim=(1e-3, 5),
    )
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "ocean_hs.png", dpi=100)
    plt.close(fig)


def omega_k_power(depth, size=200.0, n=64, nt=512, dt=0.25):
    """Power of a time series of tiles in the (|k|, omega) plane, and the energetic modes."""
    p = OceanParams(
        spectrum="jonswap",
        wind_speed_mps=10.0,
        tile_size_m=size,
        tile_cells=n,
        choppiness=0.0,
        depth_m=depth,
        seed=5,
    )
    tile = OceanTile(p)
    modes = np.stack([np.fft.fft2(tile.fields(i * dt).height_m) for i in range(nt)])
    pad = 8 * nt
    spec = np.abs(np.fft.fft(modes * np.hanning(nt)[:, None, None], n=pad, axis=0)) ** 2
    omega_axis = np.abs(np.fft.fftfreq(pad, dt) * 2 * np.pi)
    mx, my = mode_indices(n)
    k = 2 * np.pi / size * np.hypot(mx, my)
    energy = spec.sum(axis=0)
    sel = energy > 1e-3 * energy.max()
    measured = omega_axis[np.argmax(spec, axis=0)][sel]
    expected = np.sqrt(G * k[sel] * np.tanh(k[sel] * (depth or 1e9)))
    k_edges = np.linspace(0, k.max(), 90)
    w_edges = np.linspace(0, omega_axis.max(), 240)
    kk = np.broadcast_to(k, spec.shape).ravel()
    ww = np.broadcast_to(omega_axis[:, None, None], spec.shape).ravel()
    image = np.histogram2d(kk, ww, [k_edges, w_edges], weights=spec.ravel())[0]
    return image, k_edges, w_edges, k[sel], measured, expected, 2 * np.pi / (pad * dt)


def figure_dispersion():
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.3))
    numbers = {}
    for ax, depth in zip(axes, (None, 5.0), strict=True):
        image, ke, we, k, measured, expected, bin_w = omega_k_power(depth)
        ax.pcolormesh(
            ke,
            we,
            image.T + 1e-30,
            norm=LogNorm(image.max() * 1e-6, image.max()),
            cmap="magma_r",
            shading="flat",
        )
        kf = np.linspace(0, ke[-1], 300)
        label = "deep" if depth is None else f"{depth:g} m"
        ax.plot(
            kf,
            np.sqrt(G * kf * np.tanh(kf * (depth or 1e9))),
            "c-",
            lw=1,
            label=r"$\omega^2 = g k \tanh(k d)$",
        )
        if depth is not None:
            ax.plot(kf, np.sqrt(G * kf), "c--", lw=1, label="deep water")
        ax.plot(k, measured, "k.", ms=2, label="peak of each mode's time spectrum")
        ax.set(
            xlabel="|k| (rad/m)",
            ylabel=r"$\omega$ (rad/s)",
            ylim=(0, 3.6),
            title=f"Time series of a 200 m tile, depth {label}",
        )
        ax.legend(fontsize=8, loc="upper left")
        err = measured - expected
        numbers[label] = (len(k), np.abs(err).max(), np.abs(err / expected).max(), bin_w)
    fig.tight_layout()
    fig.savefig(OUT / "ocean_dispersion.png", dpi=110)
    plt.close(fig)
    return numbers


def phase_speed_numbers():
    out = []
    for mx, my, depth in ((8, 0, None), (-6, 3, None), (4, 4, 6.0)):
        p = OceanParams(tile_size_m=256.0, tile_cells=64, choppiness=0.0, depth_m=depth)
        h0 = np.zeros((64, 64), complex)
        h0[my % 64, mx % 64] = 0.35
        tile = OceanTile.from_amplitudes(p, h0)
        kv = 2 * np.pi * np.array([mx, my]) / 256.0
        k = np.hypot(*kv)
        c = np.arange(64) * 4.0
        y, x = np.meshgrid(c, c, indexing="ij")
        carrier = np.exp(-1j * (kv[0] * x + kv[1] * y))
        times = np.arange(0.0, 12.0, 0.25)
        ph = np.unwrap([np.angle(np.sum(tile.fields(t).height_m * carrier)) for t in times])
        speed = np.polyfit(times, -ph / k, 1)[0]
        expected = np.sqrt(G / k * np.tanh(k * (depth or 1e9)))
        out.append(((mx, my), depth, speed, expected))
    return out


def folding_numbers():
    out = []
    for lka in (0.5, 0.9, 0.98, 1.02, 1.2, 1.5):
        k, a = 2 * np.pi * 10 / 100.0, 0.5
        p = OceanParams(tile_size_m=100.0, tile_cells=64, choppiness=lka / (k * a))
        h0 = np.zeros((64, 64), complex)
        h0[8, 6] = a / 2
        f = OceanTile.from_amplitudes(p, h0).fields(0.0)
        out.append((lka, float(f.jacobian().min()), bool((f.jacobian() < 0).any())))
    return out


def sea_rgb(height, foam):
    """Height in dark blues with hill shading, foam painted white over it."""
    sigma = height.std()
    level = np.clip(0.5 + height / (5 * sigma), 0, 1)
    base = plt.cm.Blues(1.0 - 0.4 * level)[..., :3] * 0.8
    shaded = LightSource(azdeg=315, altdeg=35).shade_rgb(
        base, height.astype(float), vert_exag=3, blend_mode="soft"
    )
    return shaded * (1 - foam[..., None]) + foam[..., None]


def figure_tile():
    """A tile's height with hill shading and foam, and the world grid over 2.5 tiles."""
    p = OceanParams(
        spectrum="jonswap",
        wind_speed_mps=12.0,
        wind_direction_deg=30.0,
        tile_size_m=400.0,
        tile_cells=512,
        choppiness=1.0,
        seed=2,
    )
    tile = OceanTile(p)
    f = tile.fields(0.0)
    foam = f.foam(p.foam_threshold, p.foam_fade)
    fig, axes = plt.subplots(1, 3, figsize=(19, 6.4))
    rgb = sea_rgb(f.height_m, foam)
    axes[0].imshow(rgb, origin="lower", extent=(0, 400, 0, 400))
    axes[0].add_patch(plt.Rectangle((200, 100), 100, 100, fill=False, ec="r", lw=1))
    zoom = (slice(128, 256), slice(256, 384))
    im = axes[1].imshow(foam[zoom], origin="lower", extent=(200, 300, 100, 200), cmap="gray")
    xs = 200 + np.arange(128) * tile.cell_m
    axes[1].contour(xs, 100 + np.arange(128) * tile.cell_m, f.height_m[zoom],
                    [f.height_m.std()], colors="c", linewidths=0.8)  # fmt: skip
    fig.colorbar(im, ax=axes[1], shrink=0.75, label="foam")
    axes[1].set(xlabel="x (m)", ylabel="y (m)",
                title="Foam in the red square; cyan: height = +1 sd (crests)")  # fmt: skip
    axes[0].set(
        xlabel="x (m, east)",
        ylabel="y (m, north)",
        title="Tile (rows go north): JONSWAP, 12 m/s toward 30°, choppiness 1\n"
        f"Hs {4 * f.height_m.std():.2f} m; foam (white) > 0 on {100 * (foam > 0).mean():.1f} %, "
        f"mean {100 * foam.mean():.2f} %",
    )
    axes[0].annotate(
        "wind", xy=(95, 80), xytext=(30, 42), color="y",
        arrowprops={"arrowstyle": "->", "color": "y", "lw": 2},
    )  # fmt: skip
    grid = Grid.from_domain((300.0, 300.0), (1000.0, 1000.0), 2.0)
    world = ocean_on_grid(tile, grid, 0.0)
    xmin, xmax, ymin, ymax = grid.bounds_m()
    axes[2].imshow(sea_rgb(world.height_m, world.foam), extent=(xmin, xmax, ymin, ymax))
    for edge in np.arange(0, 1000, p.tile_size_m):
        axes[2].axvline(edge, color="r", lw=0.7, ls=":")
        axes[2].axhline(edge, color="r", lw=0.7, ls=":")
    axes[2].set(
        xlabel="x (m)",
        ylabel="y (m)",
        title="ocean_on_grid on 2 m world cells (north up)\ntile edges (red) leave no seam",
    )
    fig.tight_layout()
    fig.savefig(OUT / "ocean_tile.png", dpi=100)
    plt.close(fig)


def figure_seeding():
    """The same seed at 128 and 1024 cells: the same large waves."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    for ax, n in zip(axes, (128, 1024), strict=True):
        p = OceanParams(
            spectrum="pierson-moskowitz",
            wind_speed_mps=8.0,
            tile_size_m=600.0,
            tile_cells=n,
            seed=7,
            wind_direction_deg=-20.0,
        )
        h = OceanTile(p).fields(0.0).height_m
        ax.imshow(h, origin="lower", extent=(0, 600, 0, 600), cmap="ocean", vmin=-1.6, vmax=1.6)
        ax.set(title=f"tile_cells = {n}, seed 7", xlabel="x (m)", ylabel="y (m)")
    fig.tight_layout()
    fig.savefig(OUT / "ocean_seeding.png", dpi=90)
    plt.close(fig)


def seed_statistics(u10=15.0, seeds=300):
    """Per-seed Hs scatter against the spread the mode count predicts."""
    p = pm_params(u10)
    tile = OceanTile(p)
    expected = 4 * np.sqrt(tile.variance_m2)
    rel = np.array(
        [4 * OceanTile(pm_params(u10, s)).fields(0.0).height_m.std() / expected - 1
         for s in range(seeds)]
    )  # fmt: skip
    v = tile.mode_variance_m2
    mx, my = mode_indices(p.tile_cells)
    pair = v + v[(-my) % p.tile_cells, (-mx) % p.tile_cells]  # each {k, -k} pair counted twice
    n_eff = (pair.sum() / 2) ** 2 / ((pair**2).sum() / 2)
    return rel.mean(), rel.std(ddof=1), 0.5 / np.sqrt(n_eff), n_eff


def interpolation_errors():
    """Catmull-Rom error on one sinusoid, and on a sea, against the Fourier series."""
    t = np.linspace(0, 1, 201)
    w = 0.5 * np.stack([-(t**3) + 2 * t**2 - t, 3 * t**3 - 5 * t**2 + 2,
                        -3 * t**3 + 4 * t**2 + t, t**3 - t**2])  # fmt: skip
    single = {}
    for cells in (2.5, 3, 4, 6, 8, 12, 16):
        kh = 2 * np.pi / cells
        single[cells] = max(
            np.abs(
                (w * np.cos(kh * np.arange(-1, 3)[:, None] + ph)).sum(0) - np.cos(kh * t + ph)
            ).max()
            for ph in np.linspace(0, 2 * np.pi, 33)
        )
    sea = {}
    grid = Grid((-20.3, 20.1), (0.37, -0.37), (120, 120))
    x, y = grid.mesh_m()
    for lmin in (None, 4.0, 6.0, 8.0):
        p = OceanParams(spectrum="jonswap", wind_speed_mps=6.0, fetch_m=1e4, tile_size_m=64.0,
                        tile_cells=64, wind_direction_deg=60.0, min_wavelength_m=lmin)  # fmt: skip
        tile = OceanTile(p)
        h = tile.fields(1.7).height_m
        coeff = np.fft.fft2(h.astype(float)) / h.size
        mx, my = mode_indices(64)
        keep = np.abs(coeff) > 1e-6 * np.abs(coeff).max()
        kx, ky = 2 * np.pi / 64 * mx[keep], 2 * np.pi / 64 * my[keep]
        phase = np.multiply.outer(x.ravel(), kx) + np.multiply.outer(y.ravel(), ky)
        exact = np.real(np.exp(1j * phase) @ coeff[keep])
        err = ocean_on_grid(tile, grid, 1.7).height_m.ravel() - exact
        sea[lmin] = (np.sqrt(np.mean(err**2)) / exact.std(), np.abs(err).max() / np.ptp(exact))
    return single, sea


def frame_cost():
    out = []
    for n in (256, 512, 1024, 2048):
        tile = OceanTile(OceanParams(tile_cells=n, tile_size_m=1000.0))
        best = {}
        for workers in (1, -1):
            times = []
            for i in range(5):
                t0 = time.perf_counter()
                tile.fields(1.0 + i, workers=workers)
                times.append(time.perf_counter() - t0)
            best[workers] = min(times)
        out.append((n, best[1], best[-1]))
    tile = OceanTile(OceanParams(tile_cells=1024, tile_size_m=1000.0))
    grid = Grid.from_domain((0.0, 0.0), (4000.0, 4000.0), 2.0)
    times = []
    for i in range(3):
        t0 = time.perf_counter()
        ocean_on_grid(tile, grid, 1.0 + i)
        times.append(time.perf_counter() - t0)
    return out, (grid.shape, min(times))


def main():
    rows = hs_table()
    figure_hs(rows)
    print("Hs (m): spectrum, U10, mean of 8, expected band, error; sum of modes vs band integral")
    for spectrum, u10, hs, expected, var, band in rows:
        print(
            f"  {spectrum:18s} {u10:5.1f}  {hs.mean():7.3f}  {expected:7.3f}  "
            f"{100 * (hs.mean() / expected - 1):+6.2f} %   modes {100 * (var / band - 1):+6.2f} %"
        )
    print("dispersion: modes, max |dw|, max rel, bin", figure_dispersion())
    for k, depth, speed, expected in phase_speed_numbers():
        print(
            f"phase speed {k} depth {depth}: {speed:.5f} vs {expected:.5f} "
            f"({100 * (speed / expected - 1):+.4f} %)"
        )
    print("folding (lambda k a, J_min, folds):", folding_numbers())
    print("seed statistics at 15 m/s (mean, sd per seed, predicted sd, N_eff):", seed_statistics())
    print("interpolation errors:", interpolation_errors())
    figure_tile()
    figure_seeding()
    cost, grid_cost = frame_cost()
    for n, one, allw in cost:
        print(f"frame {n}^2: {1e3 * one:.0f} ms (1 worker), {1e3 * allw:.0f} ms (all cores)")
    print(f"ocean_on_grid {grid_cost[0]} from a 1024^2 tile: {1e3 * grid_cost[1]:.0f} ms")


if __name__ == "__main__":
    main()
