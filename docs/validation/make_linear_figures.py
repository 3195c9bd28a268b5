"""Figures and measured numbers for docs/validation/linear.md (the linear wave model).

Run from the repository root:  python docs/validation/make_linear_figures.py
Writes linear_*.png and linear_measured.json beside this file. The cases are
those of tests/physics/test_linear.py, and a few more points for the curves.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import scipy.fft

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import KELVIN_HALF_ANGLE_DEG, G
from shipwake_cli.physics.linear import (
    Lattice,
    LinearParams,
    LinearWake,
    PressureShip,
    deep_wave_height_m,
    exact_step,
    finite_depth_wedge_deg,
    line_wake_m,
    linear_wake_frames,
    pressure_transform,
    surface_modes,
)
from shipwake_cli.physics.track import Track
from shipwake_cli.validation import wake_metrics as wm

OUT = Path(__file__).resolve().parent
RHO = 1000.0
MEASURED: dict[str, object] = {}


def static_case() -> float:
    lat = Lattice((512, 512), (4.0, -4.0), damping_per_s=0.2)
    pq = pressure_transform(lat.kx_m, lat.ky_m, 0.0, 40.0, 40.0, "gaussian", 1000.0)
    q = (pq * lat.forcing_mask * (-1.0 / (RHO * G))).astype(np.complex64)
    c = np.zeros(lat.spectrum_shape, np.complex64)
    d = c.copy()
    for _ in range(100):
        c, d = exact_step(lat, c, d, q, np.zeros(2), 1.0)
    zeta = scipy.fft.irfft2(surface_modes(c, d), s=lat.shape) / lat.cell_area_m2
    return float(zeta[0, 0])


def line_case(h_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    speed, sigma, p0, eps, cell = 5.0, 2.0, 1000.0, 0.02, 0.5
    lat = Lattice((1, 8192), (cell, 1.0), eps)
    p_hat = p0 * sigma * np.sqrt(2 * np.pi) * np.exp(-0.5 * (lat.kx_m * sigma) ** 2)
    pq = (-p_hat / (RHO * G) * lat.forcing_mask[0]).astype(np.float32)[None, :]
    c = np.zeros(lat.spectrum_shape, np.complex64)
    d = c.copy()
    x_start, duration = -1000.0, 400.0
    for j in range(round(duration / h_s)):
        x1 = x_start + speed * h_s * (j + 1)
        c, d = exact_step(
            lat, c, d, pq * lat.phase((x1, 0.0), (0.0, 0.0)), np.array([speed, 0]), h_s
        )
    x_end = x_start + speed * duration
    static = pq * lat.phase((x_end, 0.0), (0.0, 0.0))
    wave = scipy.fft.irfft((surface_modes(c, d) - static)[0], n=lat.shape[1]) / cell
    x = np.arange(lat.shape[1]) * cell
    x = np.where(x > 0.5 * x.size * cell, x - x.size * cell, x) - x_end
    return x, wave, line_wake_m(x, speed, sigma, p0, RHO, eps), 2 * np.pi * speed**2 / G


def figure_line() -> None:
    x, wave, expected, lam = line_case(1.0)
    amp = np.abs(expected).max()
    behind = (x < -3 * lam) & (x > -1000 + 10 * lam)
    ahead = (x > 3 * lam) & (x < 1000)
    MEASURED["line"] = {
        "amplitude_m": amp,
        "max_error_behind_over_A": float(np.abs(wave - expected)[behind].max() / amp),
        "max_ahead_over_A": float(np.abs(wave[ahead]).max() / amp),
    }
    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=False)
    order = np.argsort(x)
    ax[0].plot(x[order], wave[order], lw=1.2, label="model (exact steps of 1 s from rest)")
    ax[0].plot(x[order], expected[order], "k--", lw=0.8, label="A e^{-2 eps|x|/U} sin(k0 x)")
    ax[0].set_xlim(-1200, 300)
    ax[0].axvline(0, color="0.6", lw=0.6)
    ax[0].set_ylabel("height (m)")
    ax[0].legend(loc="lower left", fontsize=8)
    ax[0].set_title("2-D line pressure moving at 5 m/s: model against the analytic wake")
    ax[1].plot(x[order], (wave - expected)[order] / amp, lw=0.8)
    ax[1].set_xlim(-1200, 300)
    ax[1].set_ylim(-0.02, 0.02)
    ax[1].axvline(0, color="0.6", lw=0.6)
    ax[1].set_xlabel("distance from the line along its motion (m), ship frame")
    ax[1].set_ylabel("(model - analytic) / A")
    ax[1].text(-1150, 0.012, "residual of order eps/w (1e-3); the near field at 0", fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "linear_line_check.png", dpi=110)
    plt.close(fig)


def figure_low_froude() -> None:
    speed = 5.0
    lam = 2 * np.pi * speed**2 / G
    grid = Grid.from_domain((-10 * lam, 0.0), (28 * lam, 18 * lam), 1.0)
    ship = PressureShip.from_draught(Track.straight((0.0, 0.0), 0.0, speed), 40.0, 6.7, 1.0)
    params = LinearParams(damping_per_s=0.03, wrap_tolerance=1e-2)
    h = LinearWake(grid, [ship], params).advance_to(0.0)
    measured_lam = wm.centreline_wavelength_m(grid, h, np.zeros(2), 0.0, (3 * lam, 12 * lam))
    xs, ys = wm.ship_frame_m(grid, np.zeros(2), 0.0)
    stations = np.arange(6.0, 22.5, 1.0) * lam
    wedge, edges = wm.outer_wedge_deg(xs, ys, h, stations, lam, grid.cell_size_m)
    _, intercept = np.polyfit(stations, edges, 1)
    MEASURED["low_froude"] = {
        "expected_wavelength_m": lam,
        "measured_wavelength_m": measured_lam,
        "wedge_deg": wedge,
        "edge_line_intercept_m": float(intercept),
    }
    fig, ax = plt.subplots(figsize=(11, 6.5))
    v = 0.25 * np.abs(h).max()
    x, y = grid.x_m(), grid.y_m()
    im = ax.imshow(h, extent=[x[0], x[-1], y[-1], y[0]], cmap="RdBu_r", vmin=-v, vmax=v)
    d = np.linspace(0, 24 * lam, 10)
    t = np.tan(np.radians(KELVIN_HALF_ANGLE_DEG))
    for sgn in (1, -1):
        ax.plot(-d, sgn * (intercept + t * d), "k--", lw=0.8)
        ax.plot(-stations, sgn * edges, "k.", ms=3)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[-1], y[0])
    ax.set_xlabel("x (m), ship at the origin moving to +x")
    ax.set_ylabel("y (m)")
    ax.set_title(
        f"paraboloid hull L = 40 m, B = 6.7 m, U = 5 m/s (Fr_L = 0.25): wedge {wedge:.2f} deg "
        f"(dashed: 19.47 deg), lambda = {measured_lam:.2f} m (2 pi U^2/g = {lam:.2f} m)",
        fontsize=9,
    )
    fig.colorbar(im, ax=ax, label="height (m)", shrink=0.8)
    fig.tight_layout()
    fig.savefig(OUT / "linear_top_view.png", dpi=110)
    plt.close(fig)


def max_amplitude_angles(
    froude: float, window_b: tuple[float, float]
) -> tuple[float, float, float]:
    """(model, reference with damping, reference without) angle of maximum amplitude."""
    b, eps, cells = 1.0, 0.1, 6
    speed = froude * np.sqrt(G * b)
    r1, r2 = window_b
    grid = Grid.from_domain((-0.55 * r2, 0.25 * r2), (1.2 * r2, 0.55 * r2), b / cells)
    ship = PressureShip(
        track=Track.straight((0.0, 0.0), 0.0, speed),
        length_m=b,
        beam_m=b,
        p0_pa=100.0,
        shape="gaussian",
    )
    params = LinearParams(damping_per_s=eps, rho_kg_m3=RHO, wrap_tolerance=1e-2)
    h = LinearWake(grid, [ship], params).advance_to(0.0)
    xs, ys, sel = wm.port_sector_m(grid, np.zeros(2), 0.0, (r1, r2), 25.0)
    out = [wm.peak_angle_deg(*wm.angular_amplitude(xs[sel], ys[sel], h[sel], window_b))]
    for damping in (eps, 0.0):
        ref = deep_wave_height_m(
            xs[sel], ys[sel], speed, b, b, "gaussian", 100.0, RHO, damping, n_nodes=4001
        )
        out.append(wm.peak_angle_deg(*wm.angular_amplitude(xs[sel], ys[sel], ref, window_b)))
    return out[0], out[1], out[2]


def stationary_phase_angle(froude: float) -> float:
    """Angle of the divergent branch's interior amplitude maximum (Kelvin's if none)."""
    alpha = np.radians(np.linspace(0.05, KELVIN_HALF_ANGLE_DEG - 0.05, 40000))
    ta = np.tan(alpha)
    t = (1 + np.sqrt(1 - 8 * ta**2)) / (4 * ta)
    k0 = 1.0 / froude**2
    big_k = k0 * (1 + t**2)
    curvature = (1 + t**2) * np.abs(1 - 2 * t**2) / np.sqrt(1 + 4 * t**2)
    amp = big_k**2 * np.exp(-(big_k**2) / (4 * np.pi**2)) / np.sqrt(k0 * curvature)
    i = np.nonzero((amp[1:-1] > amp[:-2]) & (amp[1:-1] > amp[2:]))[0] + 1
    if i.size == 0 or amp[i].max() < 0.5 * amp[-1]:
        return KELVIN_HALF_ANGLE_DEG
    return float(np.degrees(alpha[i[np.argmax(amp[i])]]))


def figure_darmon() -> None:
    froudes = [0.4, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0]
    rows = []
    for fr in froudes:
        model, ref, ref0 = max_amplitude_angles(fr, (20.0, 40.0))
        rows.append(
            {
                "Fr": fr,
                "model_deg": model,
                "reference_deg": ref,
                "reference_no_damping_deg": ref0,
                "stationary_phase_deg": stationary_phase_angle(fr),
            }
        )
        print(rows[-1], flush=True)
    MEASURED["max_amplitude_angle"] = rows
    fine = np.linspace(0.3, 3.2, 300)
    fig, ax = plt.subplots(figsize=(7.5, 5))
    ax.plot(fine, [stationary_phase_angle(f) for f in fine], "k-", lw=1, label="stationary phase")
    ax.plot(fine, 12.86 / fine, "k:", lw=1, label="12.86 deg / Fr (large-Fr limit)")
    ax.axhline(KELVIN_HALF_ANGLE_DEG, color="0.5", lw=0.8, ls="--", label="Kelvin 19.47 deg")
    ax.plot(
        froudes, [r["reference_deg"] for r in rows], "s", mfc="none", ms=9, label="wave integral"
    )
    ax.plot(froudes, [r["model_deg"] for r in rows], "o", ms=5, label="model (FFT steady state)")
    ax.axvspan(0.75, 1.25, color="0.92", zorder=0)
    ax.text(0.78, 3.0, "distance-dependent,\nnot asserted", fontsize=8)
    ax.set_ylim(0, 25)
    ax.set_xlabel("Fr = U / sqrt(g b)")
    ax.set_ylabel("angle of maximum amplitude (deg)")
    ax.set_title("Gaussian body p0 exp(-pi^2 r^2/b^2), amplitude over 20 b < r < 40 b", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "linear_max_amplitude_angle.png", dpi=110)
    plt.close(fig)


def shallow_wedge(depth_froude: float, d_lam: tuple[float, float]) -> dict:
    """The measured wedge (and the field) of a paraboloid L = 24 m, B = 4 m at 5 m/s on depth h."""
    speed, length = 5.0, 24.0
    lam = 2 * np.pi * speed**2 / G
    theory = finite_depth_wedge_deg(depth_froude)
    d1, d2 = d_lam[0] * lam, d_lam[1] * lam
    width = 2 * d2 * np.tan(np.radians(min(theory + 8.0, 80.0))) + 20.0
    grid = Grid.from_domain((-(d2 + 2 * lam) / 2, 0.0), (d2 + 4 * lam, width), 1.0)
    pos = np.array([grid.x_m()[-1] - lam, 0.0])
    track = Track.straight(tuple(pos), 0.0, speed)
    ship = PressureShip.from_draught(track, length, length / 6, 1.0)
    depth = speed**2 / (G * depth_froude**2)
    params = LinearParams(damping_per_s=0.01, wrap_tolerance=1e-2, depth_m=depth)
    h = LinearWake(grid, [ship], params).advance_to(0.0)
    xs, ys = wm.ship_frame_m(grid, pos, 0.0)
    stations = np.linspace(d1, d2, 12)
    angle, edges = wm.outer_wedge_deg(xs, ys, h, stations, lam, grid.cell_size_m)
    return {
        "F_h": depth_froude,
        "depth_m": depth,
        "theory_deg": theory,
        "measured_deg": angle,
        "_plot": (grid, h, pos, stations, edges),
    }


def figure_shallow() -> None:
    rows = [shallow_wedge(f, (12.0, 24.0)) for f in (0.3, 0.6, 0.8, 0.9, 1.2, 1.5, 2.0, 2.5)]
    rows.append(shallow_wedge(0.95, (8.0, 20.0)))
    fig, axes = plt.subplots(1, 2, figsize=(13, 6))
    for ax, row in zip(axes, [r for r in rows if r["F_h"] in (0.9, 1.5)], strict=True):
        grid, h, pos, stations, edges = row["_plot"]
        x, y = grid.x_m() - pos[0], grid.y_m() - pos[1]
        v = 0.3 * np.abs(h).max()
        ax.imshow(h, extent=[x[0], x[-1], y[-1], y[0]], cmap="RdBu_r", vmin=-v, vmax=v)
        _, intercept = np.polyfit(stations, edges, 1)
        d = np.linspace(0.0, -x[0], 10)
        t = np.tan(np.radians(row["theory_deg"]))
        for sgn in (1, -1):
            ax.plot(-d, sgn * (intercept + t * d), "k--", lw=0.8)
            ax.plot(-stations, sgn * edges, "k.", ms=3)
        ax.set_xlim(x[0], x[-1])
        ax.set_ylim(y[-1], y[0])
        ax.set_title(
            f"F_h = {row['F_h']}: measured {row['measured_deg']:.1f} deg, "
            f"Havelock {row['theory_deg']:.1f} deg (dashed)",
            fontsize=10,
        )
        ax.set_xlabel("x behind the ship (m)")
    fig.tight_layout()
    fig.savefig(OUT / "linear_shallow_top_view.png", dpi=90)
    plt.close(fig)
    for row in rows:
        row.pop("_plot")
        print(row, flush=True)
    MEASURED["shallow_wedge"] = rows
    fine = np.concatenate([np.linspace(0.2, 0.995, 120), np.linspace(1.005, 2.8, 120)])
    fig, ax = plt.subplots(figsize=(7.5, 5))
    ax.plot(fine, [finite_depth_wedge_deg(f) for f in fine], "k-", lw=1, label="Havelock (1908)")
    ax.plot([r["F_h"] for r in rows], [r["measured_deg"] for r in rows], "o", label="model")
    ax.axhline(KELVIN_HALF_ANGLE_DEG, color="0.5", lw=0.8, ls="--")
    ax.set_xlabel("F_h = U / sqrt(g h)")
    ax.set_ylabel("wedge half-angle (deg)")
    ax.set_title("Finite depth: wedge edge 12 to 24 wavelengths behind (F_h = 0.95: 8 to 20)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "linear_shallow_wedge.png", dpi=110)
    plt.close(fig)


def figure_curved() -> None:
    grid = Grid.from_domain((0.0, 0.0), (800.0, 800.0), 2.0)
    track = Track.from_waypoints(
        [0.0, 40.0, 80.0, 120.0],
        [[-300.0, -200.0], [-60.0, -200.0], [150.0, -60.0], [200.0, 180.0]],
    )
    ship = PressureShip.from_draught(track, 40.0, 7.0, 2.5)
    times = [60.0, 100.0, 120.0]
    frames = list(linear_wake_frames(grid, [ship], LinearParams(), times))
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.3))
    x, y = grid.x_m(), grid.y_m()
    path = track.position_m(np.linspace(-60.0, 130.0, 400))
    v = 0.3 * max(np.abs(f).max() for f in frames)
    for ax, f, t in zip(axes, frames, times, strict=True):
        ax.imshow(f, extent=[x[0], x[-1], y[-1], y[0]], cmap="RdBu_r", vmin=-v, vmax=v)
        ax.plot(path[:, 0], path[:, 1], "k:", lw=0.6)
        ax.set_xlim(x[0], x[-1])
        ax.set_ylim(y[-1], y[0])
        ax.set_title(f"t = {t:.0f} s")
    fig.suptitle("A turning hull (L = 40 m, U ~ 6 m/s): the wake follows the path sailed")
    fig.tight_layout()
    fig.savefig(OUT / "linear_curved_track.png", dpi=90)
    plt.close(fig)


def frame_alone_case() -> None:
    grid = Grid.from_domain((0.0, 0.0), (600.0, 600.0), 3.0)
    times_w = np.array([0.0, 60.0, 120.0, 180.0, 240.0, 300.0])
    ang = np.linspace(0.0, 2 * np.pi, times_w.size)
    pts = np.stack([200 * np.cos(ang) - 100 + 0.6 * times_w, 200 * np.sin(ang)], axis=1)
    ship = PressureShip.from_draught(Track.from_waypoints(times_w, pts), 30.0, 5.0, 2.0)
    params = LinearParams(damping_per_s=0.1)
    times = np.arange(0.0, 260.0, 10.0)
    full = list(linear_wake_frames(grid, [ship], params, times))
    peak = max(np.abs(f).max() for f in full)
    errors = {}
    for first in (3, 16, 21):
        chunk = list(linear_wake_frames(grid, [ship], params, times[first : first + 3]))
        err = max(
            float(np.abs(a - b).max()) for a, b in zip(chunk, full[first : first + 3], strict=True)
        )
        errors[f"t={times[first]:.0f}s"] = err / peak
    MEASURED["frame_alone_over_peak"] = errors


def step_convergence() -> None:
    """Error of a turning hull's frame against steps of 0.125 s, as the step grows."""
    grid = Grid.from_domain((0.0, 0.0), (800.0, 800.0), 2.0)
    track = Track.from_waypoints(
        [0.0, 40.0, 80.0, 120.0],
        [[-300.0, -200.0], [-60.0, -200.0], [150.0, -60.0], [200.0, 180.0]],
    )
    ship = PressureShip.from_draught(track, 40.0, 7.0, 2.5)
    fields = {}
    for step in (2.0, 1.0, 0.5, 0.25, 0.125):
        params = LinearParams(max_step_s=step, max_phase_error_rad=100.0)
        fields[step] = LinearWake(grid, [ship], params).advance_to(100.0)
    peak = np.abs(fields[0.125]).max()
    auto = LinearWake(grid, [ship], LinearParams()).time_steps_s[0]
    MEASURED["step_convergence"] = {
        "auto_step_s": auto,
        "error_over_peak": {
            f"{h}": float(np.abs(fields[h] - fields[0.125]).max() / peak)
            for h in (2.0, 1.0, 0.5, 0.25)
        },
    }


def main() -> None:
    MEASURED["static_m"] = static_case()
    figure_line()
    figure_low_froude()
    frame_alone_case()
    step_convergence()
    figure_curved()
    figure_shallow()
    figure_darmon()
    (OUT / "linear_measured.json").write_text(json.dumps(MEASURED, indent=1, default=float))
    print(json.dumps(MEASURED, indent=1, default=float))


if __name__ == "__main__":
    main()
