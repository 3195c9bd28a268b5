"""Figures and measured numbers for docs/validation/kelvin.md.

Run:  python docs/validation/make_kelvin_figures.py  (it imports this checkout's package)
Writes docs/validation/images/kelvin_*.png and docs/validation/kelvin_results.json,
and prints the measured-against-expected table.
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LightSource

from shipwake_cli.grid import Grid
from shipwake_cli.hulls import proxy_hull
from shipwake_cli.physics.constants import KELVIN_HALF_ANGLE_DEG, G
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.kelvin import (
    KelvinParams,
    SternFoamParams,
    kelvin_layers,
    kelvin_wake_m,
    stern_foam,
)
from shipwake_cli.physics.kelvin import geometry as kg
from shipwake_cli.physics.track import Track
from shipwake_cli.validation import wake_metrics as wm

HERE = Path(__file__).parent
IMAGES = HERE / "images"
U = 10.0
LAMBDA = 2 * math.pi * U**2 / G
DESTROYER = HullDims(155.0, 18.0, 155.0 / 22.5)  # the paper's destroyer, d/L = 1/22.5
APEX = (DESTROYER.length_m / 2, 0.0)
EPS_H = 0.15
H_EQ5 = float(kg.open_sea_height_m(U, DESTROYER.draft_to_length, EPS_H))
BAND = (3 * LAMBDA, 8 * LAMBDA)


def straight(x0: float = 0.0, y0: float = 0.0, heading: float = 0.0) -> Track:
    return Track.straight((x0, y0), heading_deg=heading, speed_mps=U)


def turning_track(radius_m: float = 400.0) -> Track:
    """East at 10 m/s, a quarter circle to the north, then north."""
    phi = np.deg2rad(np.arange(0.0, 91.0, 15.0))
    points = [(-3000.0, 0.0)]
    points += [(radius_m * np.sin(p), radius_m * (1 - np.cos(p))) for p in phi]
    points += [(radius_m, radius_m + 3000.0)]
    times = [-300.0, *(radius_m * phi / U), radius_m * np.pi / 2 / U + 300.0]
    return Track.from_waypoints(np.array(times), np.array(points))


def draw_hull(ax, pos, heading: float, color: str = "0.15") -> None:
    loop = proxy_hull(DESTROYER).waterline_m
    c, s = math.cos(heading), math.sin(heading)
    x = pos[0] + c * loop[:, 0] - s * loop[:, 1]
    y = pos[1] + s * loop[:, 0] + c * loop[:, 1]
    ax.fill(x, y, color=color, zorder=3)


def show_height(ax, grid: Grid, field: np.ndarray, vmax: float, title: str) -> None:
    xmin, xmax, ymin, ymax = grid.bounds_m()
    im = ax.imshow(field, extent=(xmin, xmax, ymin, ymax), cmap="RdBu_r", vmin=-vmax, vmax=vmax)
    ax.set_title(title)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    plt.colorbar(im, ax=ax, shrink=0.8, label="wake height (m)")


def show_shaded(ax, grid: Grid, field: np.ndarray, title: str) -> None:
    """Sun-lit relief of the height field, as an aerial photograph shows wave slopes."""
    xmin, xmax, ymin, ymax = grid.bounds_m()
    light = LightSource(azdeg=300, altdeg=30)
    scale = 4.0 / max(float(np.abs(field).max()), 1e-9)
    rgb = light.shade(field * scale, cmap=plt.get_cmap("Blues_r"), blend_mode="soft", vert_exag=1)
    ax.imshow(rgb, extent=(xmin, xmax, ymin, ymax))
    ax.set_title(title)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def kelvin_lines(ax, length: float) -> None:
    a = math.radians(KELVIN_HALF_ANGLE_DEG)
    for side in (1, -1):
        ax.plot(
            [APEX[0], APEX[0] - length * math.cos(a)],
            [0.0, side * length * math.sin(a)],
            "k--",
            lw=0.8,
        )


# -- figures ----------------------------------------------------------------------


def fig_top(mode: str) -> tuple[Grid, np.ndarray]:
    grid = Grid.from_domain((-560.0, 0.0), (1400.0, 700.0), 1.0)
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams(theta_mapping=mode))
    fig, axes = plt.subplots(2, 1, figsize=(11, 11.5))
    label = {"exact": "exact (default)", "paper": "paper: theta* = 35 - (19.5 - alpha)"}[mode]
    show_height(axes[0], grid, field, 0.4 * float(np.abs(field).max()), f"{label}: height")
    kelvin_lines(axes[0], 1400.0)
    draw_hull(axes[0], (0.0, 0.0), 0.0)
    show_shaded(axes[1], grid, field, f"{label}: lit relief (what an aerial photograph shows)")
    draw_hull(axes[1], (0.0, 0.0), 0.0)
    for ax in axes:
        ax.set_xlim(grid.bounds_m()[0], grid.bounds_m()[1])
        ax.set_ylim(grid.bounds_m()[2], grid.bounds_m()[3])
    fig.tight_layout()
    fig.savefig(IMAGES / f"kelvin_{mode}_top.png", dpi=90)
    plt.close(fig)
    return grid, field


def wedge(mode: str) -> tuple[Grid, np.ndarray]:
    grid = Grid.from_domain((-250.0, 0.0), (835.0, 420.0), 2.0)
    return grid, kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams(theta_mapping=mode))


def fig_envelope(results: dict) -> None:
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for mode, style in (("exact", "C0-"), ("paper", "C1-")):
        grid, field = wedge(mode)
        angles, env = wm.angular_envelope(grid, field, APEX, 0.0, BAND)
        peak = np.nanmax(env)
        ax.plot(angles, env / peak, style, label=f"{mode}")
        results[mode]["edge_deg"] = wm.edge_angle_deg(angles, env, 0.1)
        results[mode]["peak_deg"] = wm.peak_angle_deg(angles, env)
    ax.axvline(KELVIN_HALF_ANGLE_DEG, color="k", ls="--", lw=0.8, label="19.47 deg")
    ax.axhline(0.1, color="0.5", ls=":", lw=0.8, label="10 % of the peak")
    ax.set_xlim(0, 30)
    ax.set_xlabel("angle from the track at the bow (deg)")
    ax.set_ylabel("max |wake| over 3 to 8 wavelengths / its peak")
    ax.set_title("Angular envelope, destroyer at 10 m/s")
    ax.legend()
    fig.tight_layout()
    fig.savefig(IMAGES / "kelvin_envelope.png", dpi=90)
    plt.close(fig)


def fig_centreline(results: dict) -> None:
    grid, field = wedge("exact")
    d = np.arange(0.0, 9 * LAMBDA, 0.25)
    profile = wm.axis_profile(grid, field, APEX, 0.0, d)
    crossings = wm.zero_upcrossings(d, profile)
    band = crossings[(crossings > BAND[0]) & (crossings < BAND[1])]
    results["exact"]["wavelength_m"] = wm.crossing_wavelength_m(band)
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(d, profile * 1000.0, "C0-", lw=1)
    ax.plot(band, np.zeros_like(band), "ko", ms=4, label="zero up-crossings used")
    for k in range(1, 9):
        ax.axvline(k * LAMBDA, color="0.8", lw=0.6, zorder=0)
    ax.set_xlabel(
        "distance behind the bow on the track (m); grey lines every 2 pi U^2 / g = 64.0 m"
    )
    ax.set_ylabel("wake height (mm)")
    ax.set_title(
        f"Centre-line profile: measured wavelength {results['exact']['wavelength_m']:.2f} m"
    )
    ax.legend()
    fig.tight_layout()
    fig.savefig(IMAGES / "kelvin_centreline.png", dpi=90)
    plt.close(fig)


def fig_turn(results: dict) -> None:
    track = turning_track()
    fig, axes = plt.subplots(1, 2, figsize=(13, 6.8))
    t = 400.0 * np.pi / 2 / U + 40.0
    pos, heading = track.position_m(t), float(track.heading_rad(t))
    grid = Grid.from_domain((pos[0] - 200.0, pos[1] - 500.0), (1600.0, 1400.0), 2.0)
    bow = pos + DESTROYER.half_length_m * np.array([math.cos(heading), math.sin(heading)])
    for ax, model in zip(axes, ("emission", "crest-line"), strict=True):
        field = kelvin_wake_m(grid, track, DESTROYER, t, KelvinParams(turn_model=model))
        peak = float(np.abs(field).max())
        ahead = wm.sector_max(grid, field, tuple(bow), heading, (77.5, 5 * LAMBDA), 20.0)
        results["exact"][f"ahead_after_turn_{model}"] = ahead / peak
        show_shaded(ax, grid, field, f"turn_model: {model}")
        past = track.position_m(np.linspace(t - 400.0, t, 400))
        ax.plot(past[:, 0], past[:, 1], "r-", lw=0.6)
        draw_hull(ax, pos, heading)
        ax.set_xlim(grid.bounds_m()[0], grid.bounds_m()[1])
        ax.set_ylim(grid.bounds_m()[2], grid.bounds_m()[3])
    fig.suptitle("90-degree turn of radius 400 m, 400 m after it (red: the path)")
    fig.tight_layout()
    fig.savefig(IMAGES / "kelvin_turn.png", dpi=90)
    plt.close(fig)


def fig_gentle_turn() -> None:
    phi = np.deg2rad(np.arange(0.0, 181.0, 10.0))
    radius = 1500.0
    points = [(-3000.0, 0.0)]
    points += [(radius * np.sin(p), radius * (1 - np.cos(p))) for p in phi]
    points += [(-3000.0, 2 * radius)]
    times = [-300.0, *(radius * phi / U), radius * np.pi / U + 300.0]
    track = Track.from_waypoints(np.array(times), np.array(points))
    t = radius * np.pi * 0.75 / U
    pos, heading = track.position_m(t), float(track.heading_rad(t))
    grid = Grid.from_domain((pos[0], pos[1] - 600.0), (1800.0, 1800.0), 2.0)
    field = kelvin_wake_m(grid, track, DESTROYER, t, KelvinParams())
    fig, ax = plt.subplots(figsize=(8, 8))
    show_shaded(ax, grid, field, "steady turn of radius 1.5 km (emission, default)")
    past = track.position_m(np.linspace(t - 250.0, t, 300))
    ax.plot(past[:, 0], past[:, 1], "r-", lw=0.6)
    draw_hull(ax, pos, heading)
    fig.tight_layout()
    fig.savefig(IMAGES / "kelvin_gentle_turn.png", dpi=90)
    plt.close(fig)


def fig_amplitude_law() -> None:
    theta = np.linspace(0.0, np.deg2rad(89.0), 2000)
    alpha = np.rad2deg(kg.kelvin_alpha(theta))
    gain = kg.stationary_phase_gain(theta)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for n in (1, 5, 20):
        ratio = float(kg.cusp_ratio(n))
        law = np.minimum(gain, ratio / 2) / ratio
        tr = theta <= kg.THETA_CUSP
        ax.plot(alpha[tr], law[tr], f"C{n % 7}-", label=f"crest n = {n}: transverse")
        ax.plot(alpha[~tr], law[~tr], f"C{n % 7}--", label=f"crest n = {n}: divergent")
    ax.set_xlabel("alpha, angle of the crest point from the track (deg)")
    ax.set_ylabel("crest height / (H / t)")
    ax.set_title("Height along a crest: sqrt|F / F''|, capped at half the Airy peak R(n)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(IMAGES / "kelvin_amplitude_law.png", dpi=90)
    plt.close(fig)


def fig_grids(results: dict) -> None:
    params = KelvinParams(min_wavelength_m=16.0)
    fig, ax = plt.subplots(figsize=(9, 4))
    d = np.arange(2.5 * LAMBDA, 4.5 * LAMBDA, 0.05)
    fine = None
    errors = {}
    for cell in (0.25, 0.5, 1.0, 2.0, 4.0):
        grid = Grid.from_domain((APEX[0] - 3.5 * LAMBDA, 64.0), (128.0, 128.0), cell)
        field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, params)
        profile = wm.axis_profile(grid, field, APEX, 0.0, d, side_m=40.0)
        ax.plot(d, profile * 1000, lw=1, label=f"{cell} m cells")
        weights = [w for _, w in kelvin_layers(grid, straight(), DESTROYER, 0.0, params)]
        r, ang = wm.polar_from_apex(grid, APEX, 0.0)
        inside = (np.abs(ang) > 1.0) & (np.abs(ang) < 18.0) & (r > 2.6 * LAMBDA)
        if fine is None:
            fine = (grid, field)
        else:
            x, y = grid.mesh_m()
            ref = fine[0].sample_bilinear(fine[1].astype(float), x, y)
            sel = inside
            rms = float(np.sqrt(np.mean(ref[sel] ** 2)))
            errors[cell] = float(np.sqrt(np.mean((field[sel] - ref[sel]) ** 2))) / rms
        results["grids"][str(cell)] = {
            "min_transverse_weight": float(weights[0][inside].min()),
            "rms_error_vs_0.25m": errors.get(cell, 0.0),
        }
    ax.set_xlabel("distance behind the bow, 40 m to port of the track (m)")
    ax.set_ylabel("wake height (mm)")
    ax.set_title("The same wake on grids of 0.25 to 4 m cells")
    ax.legend()
    fig.tight_layout()
    fig.savefig(IMAGES / "kelvin_grids.png", dpi=90)
    plt.close(fig)


def fig_foam() -> None:
    track = turning_track(300.0)
    t = 300.0 * np.pi / 2 / U + 60.0
    grid = Grid.from_domain((0.0, 350.0), (1600.0, 1300.0), 2.0)
    foam = stern_foam(grid, track, DESTROYER, t, SternFoamParams())
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    xmin, xmax, ymin, ymax = grid.bounds_m()
    axes[0].imshow(foam, extent=(xmin, xmax, ymin, ymax), cmap="gray", vmin=0, vmax=1)
    pos, heading = track.position_m(t), float(track.heading_rad(t))
    draw_hull(axes[0], pos, heading, color="tab:orange")
    axes[0].set_title("stern foam of a turning destroyer at 10 m/s")
    params = SternFoamParams()
    age = np.linspace(0, 900, 200)
    axes[1].plot(
        age / 60, params.width_m(DESTROYER.beam_m, age) / DESTROYER.beam_m, label="width / beam"
    )
    axes[1].plot(age / 60, params.peak(U, age), label="centre-line foam")
    axes[1].set_xlabel("age (min)")
    axes[1].set_title("the strip's model: w0 sqrt(1 + t/60 s), (w0/w) exp(-t/300 s)")
    axes[1].legend()
    fig.tight_layout()
    fig.savefig(IMAGES / "stern_foam.png", dpi=90)
    plt.close(fig)


# -- numbers ----------------------------------------------------------------------


def stationarity() -> float:
    grid0 = Grid.from_domain((-250.0, 0.0), (835.0, 420.0), 2.0)
    d = np.arange(2.5 * LAMBDA, 8.5 * LAMBDA, 0.25)
    crossings = []
    for t in (0.0, 1.0):
        grid = Grid((grid0.origin_m[0] + 9.3 * t, grid0.origin_m[1]), grid0.cell_m, grid0.shape)
        field = kelvin_wake_m(grid, straight(), DESTROYER, t, KelvinParams())
        apex = (APEX[0] + U * t, 0.0)
        crossings.append(wm.zero_upcrossings(d, wm.axis_profile(grid, field, apex, 0.0, d)))
    return float(np.abs(crossings[1] - crossings[0]).max())


def heights(mode: str) -> dict:
    out = {}
    for n in (1, 2, 3, 5):
        s = 4 * n * LAMBDA
        theta = kg.THETA_CUSP if mode == "exact" else float(kg.paper_theta(np.deg2rad(17.0)))
        xp, yp = kg.crest_offsets_m(np.array(s), np.array(theta))
        grid = Grid.from_domain((APEX[0] - float(xp), float(yp)), (LAMBDA / 2, LAMBDA / 2), 1.0)
        field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams(theta_mapping=mode))
        # the default decay counts age in first-line ages (8 pi U / g): line n has H / n
        out[n] = {"measured_m": float(field.max()), "eq5_over_n_m": H_EQ5 / n}
    return out


def straight_numbers(results: dict) -> None:
    grid, field = wedge("exact")
    peak = float(np.abs(field).max())
    results["exact"]["symmetry_error"] = float(np.abs(field - field[::-1]).max()) / peak
    ahead_grid = Grid.from_domain((300.0, 0.0), (600.0, 300.0), 2.0)
    ahead = kelvin_wake_m(ahead_grid, straight(), DESTROYER, 0.0, KelvinParams())
    results["exact"]["ahead_straight"] = (
        wm.sector_max(ahead_grid, ahead, APEX, 0.0, (77.5, 5 * LAMBDA), 20.0) / peak
    )
    results["exact"]["stationarity_shift_m"] = stationarity()
    r, ang = wm.polar_from_apex(grid, APEX, 0.0)
    inside = (r > BAND[0]) & (r < BAND[1]) & (np.abs(ang) < 19.0)
    results["exact"]["mean_over_rms"] = float(
        field[inside].mean() / np.sqrt(np.mean(field[inside] ** 2))
    )
    _, paper = wedge("paper")
    arms = inside & (np.abs(ang) > 14.5)
    results["paper"]["mean_over_crest"] = float(paper[arms].mean() / np.percentile(paper[arms], 99))
    for mode in ("exact", "paper"):
        results[mode]["heights"] = heights(mode)


def timing(results: dict) -> None:
    grid = Grid.from_domain((-824.0, 0.0), (2048.0, 2048.0), 2.0)
    kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams())
    for name, fn in (
        (
            "kelvin_1024_2m_s",
            lambda: kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams()),
        ),
        ("foam_1024_2m_s", lambda: stern_foam(grid, straight(), DESTROYER, 0.0, SternFoamParams())),
    ):
        best = math.inf
        for _ in range(3):
            t0 = time.process_time()
            fn()
            best = min(best, time.process_time() - t0)
        results["timing"][name] = best


def main() -> None:
    IMAGES.mkdir(parents=True, exist_ok=True)
    results: dict = {"exact": {}, "paper": {}, "grids": {}, "timing": {}}
    results["eq5_H_m"] = H_EQ5
    fig_top("exact")
    fig_top("paper")
    fig_envelope(results)
    fig_centreline(results)
    fig_turn(results)
    fig_gentle_turn()
    fig_amplitude_law()
    fig_grids(results)
    fig_foam()
    straight_numbers(results)
    timing(results)
    (HERE / "kelvin_results.json").write_text(json.dumps(results, indent=2) + "\n")
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
