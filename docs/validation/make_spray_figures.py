"""Figures and measured numbers for docs/spray.md.

Run from the repository root:  python docs/validation/make_spray_figures.py
Writes docs/validation/spray_*.png and docs/validation/spray_measurements.md.
Everything is computed through shipwake_cli.physics.spray with the default
SprayParams, on analytic surfaces (flat sea; a travelling swell plus a hump
that moves with the ship).
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from shipwake_cli.grid import Grid
from shipwake_cli.physics import spray as sp
from shipwake_cli.physics.spray import emitters as em
from shipwake_cli.physics.track import Track

OUT = Path(__file__).resolve().parent
G = 9.81
FPS = 24.0
L, B, T = 155.0, 18.0, 9.3  # destroyer (ship_types.py)
COLORS = {em.BOW: "tab:red", em.PORT: "tab:blue", em.STARBOARD: "tab:green", em.STERN: "tab:purple"}
PARAMS = sp.SprayParams()


@dataclass(frozen=True)
class Clock:
    fps: float = FPS
    start_frame: int = 1


CLOCK = Clock()


def flat(frame, x, y):
    return np.zeros_like(np.asarray(x, dtype=np.float64))


@dataclass(frozen=True)
class RoughSea:
    """Swell (1 m amplitude, 30 m long, deep-water speed) plus a 1.5 m hump riding with the ship."""

    track: Track

    def __call__(self, frame, x, y):
        t = (frame - 1) / FPS
        k = 2 * np.pi / 30.0
        swell = np.sin(k * (0.6 * x - 0.8 * y) - np.sqrt(G * k) * t)
        px, py = self.track.position_m(t)
        return swell + 1.5 * np.exp(-((x - px) ** 2 + (y - py) ** 2) / (2 * 40.0**2))


def ship_at(speed, heading_deg=30.0):
    return sp.SprayShip("destroyer", 0, Track.straight((0.0, 0.0), heading_deg, speed), L, B, T)


def run(ship, frames, surface=flat, params=PARAMS):
    memo = sp.SprayMemo()
    return {f: sp.spray_at_frame(ship, params, 1, CLOCK, f, surface, memo) for f in frames}


def paths(out):
    acc: dict[int, list] = {}
    for f, (d, _) in sorted(out.items()):
        t = (f - 1) / FPS
        for i, p in zip(d.ids.tolist(), d.positions_m.astype(float), strict=True):
            acc.setdefault(i, []).append((t, p))
    return {i: (np.array([a for a, _ in r]), np.array([b for _, b in r])) for i, r in acc.items()}


# -- figure 1: emitter geometry -------------------------------------------------------


def figure_emitters(lines):
    a, b = em.waterline_ellipse_m(L, B, PARAMS.waterline_k)
    eps = B / L
    delta = em.bow_half_angle_rad(eps)
    births = sp.emit(ship_at(10.0, 0.0), PARAMS, 1, FPS, 0.0, 0.5)
    fig = plt.figure(figsize=(12, 7.2))
    gs = fig.add_gridspec(2, 3, height_ratios=[0.42, 1.2])
    ax = fig.add_subplot(gs[0, :])
    u = np.linspace(-np.pi, np.pi, 721)
    ax.plot(*em.ellipse_points_m(a, b, u).T, color="0.6", lw=1)
    for e in (em.BOW, em.PORT, em.STARBOARD, em.STERN):
        m = births.emitter == e
        ax.plot(*births.local_m[m].T, ".", ms=3, color=COLORS[e], label=em.EMITTER_NAMES[e])
    ax.set_aspect("equal")
    ax.set_xlabel("x forward (m)")
    ax.set_ylabel("y port (m)")
    ax.set_title(
        f"destroyer waterline ellipse: a = k L/2 = {a:.1f} m, b = a eps = {b:.2f} m "
        f"(k = {PARAMS.waterline_k}, eps = B/L = 1/{1 / eps:.2f}); 0.5 s of births at 10 m/s"
    )
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.35), ncol=4, fontsize=8, markerscale=3)

    ax = fig.add_subplot(gs[1, 0])
    ax.plot(np.cos(u), np.sin(u), color="0.6", lw=1)
    for e in (em.BOW, em.PORT, em.STARBOARD):
        m = births.emitter == e
        ax.plot(births.local_m[m, 0] / a, births.local_m[m, 1] / b, ".", ms=3, color=COLORS[e])
    for s in (1, -1):
        ax.plot([0, np.cos(delta)], [0, s * np.sin(delta)], "k--", lw=0.8)
    ax.annotate(f"delta = (1 - eps) pi/2\n= {np.rad2deg(delta):.1f} deg", (0.05, 0.05), fontsize=9)
    ax.set_aspect("equal")
    ax.set_title("ellipse parameter u: (x/a, y/b) = (cos u, sin u)", fontsize=9)
    ax.set_xlabel("x / a")
    ax.set_ylabel("y / b")

    ax = fig.add_subplot(gs[1, 1])
    bow = np.flatnonzero(births.emitter <= em.STARBOARD)[::3]
    ax.plot(*em.ellipse_points_m(a, b, np.linspace(-np.pi / 2, np.pi / 2, 181)).T, color="0.6")
    rel = births.relative_mps[bow]  # heading 0: ship frame = world frame
    ax.quiver(
        births.local_m[bow, 0],
        births.local_m[bow, 1],
        rel[:, 0],
        rel[:, 1],
        color=[COLORS[e] for e in births.emitter[bow]],
        angles="xy",
        scale_units="xy",
        scale=2.0,
        width=0.003,
    )
    ax.set_xlim(20, 90)
    ax.set_ylim(-20, 20)
    ax.set_aspect("equal")
    ax.set_title(
        "launch velocity relative to the hull, top view\n(arrow = 0.5 s of flight)", fontsize=9
    )
    ax.set_xlabel("x forward (m)")

    ax = fig.add_subplot(gs[1, 2])
    st = np.flatnonzero(births.emitter == em.STERN)
    rel = births.relative_mps[st]
    ax.quiver(
        births.local_m[st, 0],
        0 * st,
        rel[:, 0],
        rel[:, 2],
        color=COLORS[em.STERN],
        angles="xy",
        scale_units="xy",
        scale=2.0,
        width=0.004,
    )
    e, h = np.deg2rad(PARAMS.stern_elevation_deg), np.deg2rad(PARAMS.stern_cone_deg)
    for ang, style in ((e, "k-"), (e - h, "k--"), (e + h, "k--")):
        ax.plot([-a, -a - 4 * np.cos(ang)], [0, 4 * np.sin(ang)], style, lw=0.8)
    ax.set_xlim(-a - 6, -a + 1)
    ax.set_ylim(-0.5, 4.5)
    ax.set_aspect("equal")
    ax.set_title(
        f"stern cone, side view: axis {PARAMS.stern_elevation_deg:.0f} deg above aft,\n"
        f"half-angle {PARAMS.stern_cone_deg:.0f} deg (arrow = 0.5 s)",
        fontsize=9,
    )
    ax.set_xlabel("x forward (m)")
    ax.set_ylabel("z (m)")
    fig.tight_layout()
    fig.savefig(OUT / "spray_emitters.png", dpi=110)
    plt.close(fig)


# -- figure 2: trajectories against eq. 11 ---------------------------------------------


def fit_paths(ship, out):
    rows = []
    for i, (t, p) in paths(out).items():
        if len(t) >= 8:
            rows.append(
                (
                    i,
                    t,
                    p,
                    np.polyfit(t, p[:, 2], 2),
                    np.polyfit(t, p[:, 0], 1),
                    np.polyfit(t, p[:, 1], 1),
                )
            )
    return rows


def birth_of(cz, cx, cy):
    c2, c1, c0 = cz
    t0 = (-c1 + np.sqrt(c1 * c1 - 4 * c2 * c0)) / (2 * c2)
    return t0, np.polyval(cx, t0), np.polyval(cy, t0)


def figure_trajectories(lines):
    U = 10.0
    ship = ship_at(U)
    out = run(ship, range(1, 73))
    rows = fit_paths(ship, out)
    births = sp.emit(ship, PARAMS, 1, FPS, -5.0, 3.0)
    where = {i: k for k, i in enumerate(births.ids.tolist())}
    g_fit = np.array([-2 * r[3][0] for r in rows])
    a, b = em.waterline_ellipse_m(L, B)
    delta = em.bow_half_angle_rad(B / L)
    u_fit, resid, apex, speed = [], [], [], []
    ship_v = U * np.array([np.cos(np.pi / 6), np.sin(np.pi / 6)])
    for i, _, _, cz, cx, cy in rows:
        t0, x0, y0 = birth_of(cz, cx, cy)
        apex.append((cz[2] - cz[1] ** 2 / (4 * cz[0]), sp.decode_ids(np.array([i]))[1][0]))
        speed.append(np.linalg.norm([cx[0] - ship_v[0], cy[0] - ship_v[1], cz[1] + 2 * cz[0] * t0]))
        if sp.decode_ids(np.array([i]))[1][0] == em.BOW:
            r = np.array([x0, y0]) - ship.track.position_m(t0)
            hd = np.pi / 6
            xs, ys = np.cos(hd) * r[0] + np.sin(hd) * r[1], -np.sin(hd) * r[0] + np.cos(hd) * r[1]
            u_fit.append(np.arctan2(ys / b, xs / a))
            resid.append(abs((xs / a) ** 2 + (ys / b) ** 2 - 1))
    u_fit = np.array(u_fit)
    apex_z = np.array([x for x, _ in apex])
    apex_e = np.array([e for _, e in apex])
    lines += [
        "| fitted g from written positions (ids seen in >= 8 frames) | "
        f"{len(g_fit)} ids: mean {g_fit.mean():.5f}, max abs error {np.abs(g_fit - G).max():.1e} "
        "m/s^2 | 9.81 m/s^2 (eq. 11) |",
        "| bow births (fitted paths traced back to z = 0), abs(u) / delta | "
        f"{len(u_fit)} ids: max {np.abs(u_fit).max() / delta:.4f}, mean "
        f"{np.abs(u_fit).mean() / delta:.3f}; ellipse residual max {max(resid):.1e} | "
        "< 1 (u in (-delta, delta)); mean 0.5 for u uniform |",
        f"| apex above launch, max / (U^2 / 2g), U = {U:g} m/s | "
        f"{apex_z.max() / (U**2 / (2 * G)):.3f} | <= 1 (method.md, notes for spray) |",
        f"| launch speed relative to the hull, max / U | {max(speed) / U:.3f} | <= 1 |",
    ]
    fd = U / np.sqrt(G * T)
    zb = [U**2 / G * 2.2 * np.tan(np.deg2rad(al)) / (1 + fd) for al in (10, 20)]
    bow_apex = apex_z[apex_e == em.BOW]
    lines.append(
        f"| median apex of bow droplets, U = {U:g} m/s | {np.median(bow_apex):.2f} m "
        f"(90th percentile {np.percentile(bow_apex, 90):.2f} m) | Noblesse bow-wave height "
        f"Z_b = {zb[0]:.2f} to {zb[1]:.2f} m for entrance half-angles 10 to 20 deg "
        f"(F_D = {fd:.2f}); U^2/2g = {U**2 / (2 * G):.2f} m |"
    )

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.3))
    ax = axes[0]
    picked = [r for r in rows if r[0] in where][:: max(1, len(rows) // 14)][:14]
    for i, t, p, *_ in picked:
        k = where[i]
        tb, vz = births.time_s[k], births.velocity_mps[k, 2]
        tt = np.linspace(0, 2 * vz / G, 60)
        e = sp.decode_ids(np.array([i]))[1][0]
        ax.plot(tt, vz * tt - 0.5 * G * tt**2, "-", color=COLORS[e], lw=0.8)
        ax.plot(t - tb, p[:, 2], "o", ms=2.5, color=COLORS[e])
    ax.set_xlabel("time since birth (s)")
    ax.set_ylabel("z (m)")
    ax.set_title(
        "written positions (dots) and eq. 11 from the birth\nstate with g = 9.81 (lines)",
        fontsize=9,
    )
    ax = axes[1]
    ax.hist(g_fit - G, bins=40, color="0.4")
    ax.set_xlabel("fitted g - 9.81 (m/s^2)")
    ax.set_title(f"quadratic fit of z(t), {len(g_fit)} droplets", fontsize=9)
    ax = axes[2]
    for e in (em.BOW, em.PORT, em.STERN):
        m = apex_e == e if e != em.PORT else (apex_e == em.PORT) | (apex_e == em.STARBOARD)
        ax.hist(
            apex_z[m] / (U**2 / (2 * G)),
            bins=30,
            range=(0, 1.05),
            histtype="step",
            color=COLORS[e],
            label=("bow", "sides", "", "stern")[e],
        )
    ax.axvline(1.0, color="k", lw=1)
    for z in zb:
        ax.axvline(z / (U**2 / (2 * G)), color="tab:orange", ls="--", lw=1)
    ax.set_xlabel("apex above launch / (U^2 / 2g)")
    ax.set_title(
        "apex heights; dashed: Noblesse bow-wave height\n(entrance 10, 20 deg)", fontsize=9
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "spray_trajectories.png", dpi=110)
    plt.close(fig)


# -- figure 3: one frame from above --------------------------------------------------------


def figure_top_view(lines):
    ship = ship_at(10.0)
    sea = RoughSea(ship.track)
    frame = 72
    out = run(ship, range(frame - 3, frame + 1), sea)
    drops, landings = out[frame]
    t = (frame - 1) / FPS
    px, py = ship.track.position_m(t)
    grid = Grid.from_domain((px - 20, py - 10), (240.0, 130.0), 1.0)
    foam = sp.landing_foam(grid, landings, t, PARAMS)
    fig, ax = plt.subplots(figsize=(12, 6.8))
    x0, x1, y0, y1 = grid.bounds_m()
    ax.imshow(foam, extent=(x0, x1, y0, y1), origin="upper", cmap="Greys", vmin=0, vmax=1)
    _, emitter, _, _ = sp.decode_ids(drops.ids)
    for e in (em.BOW, em.PORT, em.STARBOARD, em.STERN):
        m = emitter == e
        ax.scatter(
            drops.positions_m[m, 0],
            drops.positions_m[m, 1],
            s=1.5,
            color=COLORS[e],
            label=f"{em.EMITTER_NAMES[e]} ({m.sum()})",
        )
    a, b = em.waterline_ellipse_m(L, B)
    u = np.linspace(-np.pi, np.pi, 361)
    hd = ship.track.heading_rad(t)
    ex, ey = em.ellipse_points_m(a, b, u).T
    ax.plot(px + np.cos(hd) * ex - np.sin(hd) * ey, py + np.sin(hd) * ex + np.cos(hd) * ey, "k-")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.set_title(
        f"destroyer at 10 m/s, heading 30 deg, frame {frame}: {len(drops)} droplets; "
        "grey: landing foam (1 m cells)"
    )
    ax.legend(loc="lower right", markerscale=6, fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "spray_top_view.png", dpi=110)
    plt.close(fig)


# -- rough sea, rates and cost --------------------------------------------------------------


def below_fraction(lines):
    ship = ship_at(12.0)
    sea = RoughSea(ship.track)
    worst = 0.0
    out = run(ship, range(1, 49), sea)
    flat_out = run(ship, range(1, 49), flat)
    worst_flat = 0.0
    for f in out:
        for store, name in ((out, "rough"), (flat_out, "flat")):
            d = store[f][0]
            h = sea(f, d.positions_m[:, 0].astype(float), d.positions_m[:, 1].astype(float))
            frac = np.mean(d.positions_m[:, 2] < h - 0.2) if len(d) else 0.0
            if name == "rough":
                worst = max(worst, frac)
            else:
                worst_flat = max(worst_flat, frac)
    lines.append(
        "| droplets more than 0.2 m below the surface, worst frame of 48, rough sea "
        f"(1 m swell + 1.5 m hump), U = 12 m/s | {100 * worst:.2f} % (control, landing checked "
        f"against a flat sea instead: {100 * worst_flat:.1f} %) | <= 1 % |"
    )


def rates_and_cost(lines):
    speeds = np.array([2.5, 4, 5, 6, 8, 10, 12, 15, 18, 20])
    measured, alive = [], []
    for U in speeds:
        ship = ship_at(float(U))
        measured.append(len(sp.emit(ship, PARAMS, 1, FPS, 0.0, 4.0)) / 4.0)
        alive.append(len(sp.spray_at_frame(ship, PARAMS, 1, CLOCK, 100, flat)[0]))
    law = (PARAMS.bow_rate + PARAMS.side_rate + PARAMS.stern_rate) * L * (speeds / 10.0) ** 3
    for U in (5.0, 10.0, 15.0):
        k = int(np.flatnonzero(speeds == U)[0])
        lines.append(
            f"| destroyer at {U:g} m/s: droplets per second / alive in a frame | "
            f"{measured[k]:.0f} / {alive[k]} | law {law[k]:.0f} per second |"
        )
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    uu = np.linspace(0, 21, 200)
    ax.plot(
        uu,
        np.where(uu >= PARAMS.min_speed_mps, 38 * L * (uu / 10) ** 3, 0),
        "k-",
        label="law: 38 L (U/10)^3, 0 below 2 m/s",
    )
    ax.plot(speeds, measured, "o", color="tab:red", label="measured births per second")
    ax.plot(speeds, alive, "s", color="tab:blue", label="alive in one frame (flat sea)")
    ax.axhline(PARAMS.max_particles, color="0.5", ls=":", label="max_particles (alive)")
    cap_rate = PARAMS.step_budget(FPS) * FPS * PARAMS.substeps
    ax.axhline(cap_rate, color="tab:red", ls=":", lw=0.8, label="births per second the cap allows")
    ax.set_yscale("log")
    ax.set_ylim(50, 3e5)
    ax.set_xlabel("ship speed U (m/s)")
    ax.set_ylabel("droplets")
    ax.set_title("destroyer (L = 155 m), default rates", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "spray_rates.png", dpi=110)
    plt.close(fig)

    for U in (10.0, 15.0):
        ship = ship_at(U)
        sampled = []

        def counting(frame, x, y, sampled=sampled):
            sampled.append(frame)
            return flat(frame, x, y)

        t0 = time.perf_counter()
        sp.spray_at_frame(ship, PARAMS, 1, CLOCK, 200, counting)
        alone = time.perf_counter() - t0
        n_alone = len(set(sampled))
        memo = sp.SprayMemo()
        for f in range(150, 200):
            sp.spray_at_frame(ship, PARAMS, 1, CLOCK, f, flat, memo)
        sampled.clear()
        t0 = time.perf_counter()
        sp.spray_at_frame(ship, PARAMS, 1, CLOCK, 200, counting, memo)
        seq = time.perf_counter() - t0
        lines.append(
            f"| cost of one frame, destroyer at {U:g} m/s, 24 fps (spray only, analytic surface) | "
            f"alone {alone:.2f} s, {n_alone} frames' surfaces; after the frame before "
            f"{1000 * seq:.0f} ms, {len(set(sampled))} surfaces | alone: "
            "ceil((lifetime + foam_fade) fps) + 1 = 97 surfaces |"
        )


def main():
    lines = [
        "# Spray: measured against expected",
        "",
        "Written by `python docs/validation/make_spray_figures.py` (default SprayParams, "
        "destroyer L = 155 m, B = 18 m, T = 9.3 m, 24 fps). Timings are from a shared 2-core "
        "machine.",
        "",
        "| quantity | measured | expected |",
        "| --- | --- | --- |",
    ]
    figure_emitters(lines)
    figure_trajectories(lines)
    figure_top_view(lines)
    below_fraction(lines)
    rates_and_cost(lines)
    (OUT / "spray_measurements.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
