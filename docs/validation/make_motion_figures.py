"""Figures and measured numbers for docs/validation/motion.md.

Run from the repository root:  python docs/validation/make_motion_figures.py
Writes docs/validation/images/motion_*.png and docs/validation/motion_measured.json.
The motions come from shipwake_cli's own response sum (physics/motion/response.py, through
the cases of tests/physics/test_motion.py) or,
for the encounter period, from the USD a `shipwake run` wrote; the
expectations are computed here from their formulas (Jensen, Mansour and
Olsen's amplitudes eta F and eta G written out again, w_e = w + k U, k a /
(2 zeta), sqrt(sum |H A|^2 / 2)).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from shipwake_cli.physics.motion import HEAVE, PITCH, ROLL, ShipHydro  # noqa: E402
from shipwake_cli.physics.ocean import concat, tile_modes  # noqa: E402
from shipwake_cli.pipeline.motion_stage import scenario_ship_states  # noqa: E402
from shipwake_cli.pipeline.ocean_stage import OceanStage  # noqa: E402
from shipwake_cli.scenario.loader import load_scenario  # noqa: E402
from tests.physics.test_motion import BOX, irregular_sea, regular  # noqa: E402

OUT = Path(__file__).resolve().parent
IMAGES = OUT / "images"
G = 9.81


def amplitudes(ship: ShipHydro, wavelength_m: float, beta_deg: float) -> tuple[np.ndarray, float]:
    """Largest |motion| over three encounter periods at rest in a unit wave (the tests' series)."""
    series, k = regular(ship, wavelength_m, beta_deg)
    return np.abs(series).max(axis=0), k


def jmo_amplitudes(ship: ShipHydro, k: float) -> tuple[float, float]:
    """Jensen, Mansour and Olsen's heave eta F and pitch eta G, head seas at rest (alpha = 1)."""
    b, t, length = ship.block_coefficient * ship.beam_m, ship.draft_m, ship.length_m
    sigma = k * length / 2
    kappa = math.exp(-k * t)
    a = 2 * math.sin(k * b / 2) * math.exp(-k * t)
    f = math.sqrt((1 - k * t) ** 2 + (a * a / (k * b)) ** 2)
    eta = 1 / math.sqrt((1 - 2 * k * t) ** 2 + (a * a / (k * b)) ** 2)
    big_f = kappa * f * math.sin(sigma) / sigma
    big_g = kappa * f * (6 / length) / sigma * (math.sin(sigma) / sigma - math.cos(sigma))
    return abs(eta * big_f), abs(eta * big_g)


def long_and_short(measured: dict) -> None:
    ratios = np.geomspace(0.25, 40.0, 90)
    heave, pitch, jmo_h, jmo_p = [], [], [], []
    for r in ratios:
        amp, k = amplitudes(BOX, r * BOX.length_m, 180.0)
        heave.append(amp[HEAVE])
        pitch.append(amp[PITCH] / k)
        h, p = jmo_amplitudes(BOX, k)
        jmo_h.append(h)
        jmo_p.append(p / k)
    checks = {}
    for r in (14.0, 20.0, 40.0):
        amp, k = amplitudes(BOX, r * BOX.length_m, 180.0)
        checks[f"lambda/L = {r:g}"] = {"heave/a": amp[HEAVE], "pitch/(k a)": amp[PITCH] / k}
    amp, _ = amplitudes(BOX, 0.3 * BOX.length_m, 180.0)
    checks["lambda/L = 0.3"] = {"heave/a": amp[HEAVE]}
    measured["long_and_short"] = checks
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    ax.semilogx(ratios, heave, "-", color="tab:blue", lw=2, label="heave / a (shipwake, measured)")
    ax.semilogx(ratios, jmo_h, ":", color="k", lw=1.2, label="Jensen et al. eta F")
    ax.semilogx(ratios, pitch, "-", color="tab:red", lw=2, label="pitch / (k a) (shipwake)")
    ax.semilogx(ratios, jmo_p, "--", color="k", lw=1.0, label="Jensen et al. eta G / k")
    ax.axvline(14.0, color="0.6", lw=0.8)
    ax.axvline(0.3, color="0.6", lw=0.8)
    ax.axhspan(0.99, 1.01, color="tab:green", alpha=0.2, label="1 +- 1 % (lambda/L >= 14)")
    ax.axhline(0.03, color="tab:orange", lw=0.8, label="0.03 (lambda = 0.3 L)")
    ax.set_xlabel("wavelength / ship length")
    ax.set_ylabel("response amplitude")
    ax.set_title("150 x 20 x 6 m ship at rest in head seas")
    ax.legend(fontsize=8, loc="center right")
    fig.tight_layout()
    fig.savefig(IMAGES / "motion_long_short.png", dpi=110)
    plt.close(fig)


def encounter(measured: dict) -> None:
    """The encounter check through `shipwake run`, the heave read back from the written USD."""
    from pxr import Usd, UsdGeom

    scenario = """\
version: 1
time: {fps: 12, frames: 480}
domain: {size: [16.0, 16.0], cell: 8.0}
ocean: {spectrum: none, swell: [{amplitude: 1.0, period: 14.0, direction: 180.0}]}
ships:
  - {name: box, type: custom, length: 150, beam: 20, draft: 6,
     track: {start: [0, 0], heading: 0, speed: 10}}
wake: {model: none}
spray: {enabled: false}
outputs: {exr: {enabled: false}, usd: {path: scene.usdc, up_axis: Y}}
"""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "head.yaml"
        path.write_text(scenario)
        subprocess.run(
            [sys.executable, "-m", "shipwake_cli", "run", str(path), "-o", f"{tmp}/out", "-q"],
            cwd=ROOT, check=True,
        )  # fmt: skip
        stage = Usd.Stage.Open(f"{tmp}/out/scene.usdc")
        op = UsdGeom.Xformable(stage.GetPrimAtPath("/World/Ships/box")).GetOrderedXformOps()[0]
        codes = np.array(op.GetTimeSamples())
        heave = np.array([op.Get(c)[1] for c in codes])  # Y-up: heave is stage Y
    t = (codes - codes[0]) / 12.0
    up = np.flatnonzero((heave[:-1] < 0) & (heave[1:] >= 0))
    crossings = t[up] - heave[up] * (t[up + 1] - t[up]) / (heave[up + 1] - heave[up])
    period = float(np.mean(np.diff(crossings)))
    omega = 2 * math.pi / 14.0
    expected = 2 * math.pi / (omega + omega**2 / G * 10.0)
    measured["encounter"] = {"up-crossing period s": period, "expected s": expected}
    fig, ax = plt.subplots(figsize=(7.5, 3.2))
    ax.plot(t, heave, color="tab:blue", lw=1.5, label="heave in scene.usdc (Y-up)")
    ax.plot(crossings, np.zeros_like(crossings), "o", color="tab:red", label="up-crossings")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("heave (m)")
    ax.set_title(f"head swell 14 s, U = 10 m/s: period {period:.3f} s (2 pi / (w + k U) = "
                 f"{expected:.3f} s)")  # fmt: skip
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(IMAGES / "motion_encounter.png", dpi=110)
    plt.close(fig)


def roll_resonance(measured: dict) -> None:
    zeta = 0.05
    ship = ShipHydro(16.0, 4.0, 0.5, gm_m=0.2, roll_damping=zeta)
    t_roll = ship.natural_roll_period_s
    periods = t_roll * np.linspace(0.6, 1.6, 101)
    ratio = []
    for period in periods:
        wavelength = G * period**2 / (2 * math.pi)
        amp, k = amplitudes(ship, wavelength, 90.0)
        ratio.append(amp[ROLL] / (k / (2 * zeta)))
    best = int(np.argmax(ratio))
    at = int(np.argmin(np.abs(periods - t_roll)))
    measured["roll_resonance"] = {
        "natural period s (IMO)": t_roll,
        "peak period s": float(periods[best]),
        "peak / (k a / (2 zeta))": float(ratio[at]),
    }
    r = t_roll / periods
    fig, ax = plt.subplots(figsize=(7.5, 3.6))
    label = "roll / (k a / (2 zeta)), measured"
    ax.plot(periods / t_roll, ratio, color="tab:blue", lw=2, label=label)
    ax.plot(periods / t_roll, 2 * zeta / np.hypot(1 - r**2, 2 * zeta * r), ":",
            color="k", label="a damped oscillator, static gain 1")  # fmt: skip
    ax.axvline(1.0, color="0.6", lw=0.8)
    ax.axhspan(0.95, 1.05, color="tab:green", alpha=0.2, label="1 +- 5 %")
    ax.set_xlabel("wave period / natural roll period")
    ax.set_ylabel("normalised roll amplitude")
    ax.set_title(f"16 x 4 x 0.5 m boat in beam seas, GM 0.2 m, zeta 0.05: T_roll = {t_roll:.2f} s")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(IMAGES / "motion_roll_resonance.png", dpi=110)
    plt.close(fig)


def irregular(measured: dict) -> None:
    times, series, predicted, modes = irregular_sea()
    heave = series[:, HEAVE]
    running = np.sqrt(np.cumsum(heave**2) / np.arange(1, len(heave) + 1))
    measured["irregular"] = {
        "heave std m (3 h)": float(heave.std()),
        "predicted sqrt(sum |H A|^2 / 2) m": float(predicted[HEAVE]),
        "sea std m": float(np.sqrt(modes.variance_m2)),
    }
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.5, 5.0))
    a.plot(times[:300], heave[:300], color="tab:blue", lw=1)
    a.set_ylabel("heave (m)")
    a.set_title("100 x 15 x 5 m ship at 5 m/s, heading 30 deg, in a 10 m/s wind sea")
    b.plot(times / 3600, running, color="tab:blue", label="running rms of heave")
    b.axhline(predicted[HEAVE], color="k", ls=":", label="sqrt(sum |H A|^2 / 2)")
    b.axhspan(0.97 * predicted[HEAVE], 1.03 * predicted[HEAVE], color="tab:green", alpha=0.2,
              label="+- 3 %")  # fmt: skip
    b.set_xlabel("t (h)")
    b.set_ylabel("rms (m)")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(IMAGES / "motion_irregular.png", dpi=110)
    plt.close(fig)


def hull_in_water(measured: dict) -> None:
    """examples/head_swell.yaml: the hull's waterline at bow, midship and stern against the sea's
    height there (tile and swell), over 40 s."""
    scenario = load_scenario(ROOT / "examples" / "head_swell.yaml")
    states = scenario_ship_states(scenario)
    ocean = OceanStage(scenario.ocean, scenario.seed)
    sea = concat([tile_modes(ocean.tile), ocean.swell])
    half = 0.5 * scenario.ships[0].length
    times = np.arange(0.0, 40.0, 0.25)
    rows = []
    for t in times:
        ship = states(t)[0]
        translation, rotation = ship.pose()
        row = []
        for x in (half, 0.0, -half):
            p = translation + rotation @ np.array([x, 0.0, 0.0])
            row += [p[2], sea.height_m(p[0], p[1], t)]
        rows.append(row)
    rows = np.array(rows)
    relative = rows[:, 0::2] - rows[:, 1::2]
    measured["hull_in_water"] = {
        "sea height std m (bow, mid, stern)": rows[:, 1::2].std(axis=0).tolist(),
        "hull minus sea rms m (bow, mid, stern)": np.sqrt((relative**2).mean(axis=0)).tolist(),
        "hull minus sea largest m": float(np.abs(relative).max()),
        "draft m": scenario.ships[0].draft,
    }
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    names = (("bow", "tab:red"), ("midship", "tab:blue"), ("stern", "tab:green"))
    for i, (name, colour) in enumerate(names):
        ax.plot(times, rows[:, 2 * i + 1], color=colour, lw=1, ls=":", label=f"sea at the {name}")
        ax.plot(times, rows[:, 2 * i], color=colour, lw=1.8, label=f"hull waterline, {name}")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("height (m)")
    ax.set_title("examples/head_swell.yaml: destroyer at 10 m/s into a 16 s, 1.5 m swell")
    ax.legend(fontsize=7, ncol=3, loc="lower left")
    fig.tight_layout()
    fig.savefig(IMAGES / "motion_hull_in_water.png", dpi=110)
    plt.close(fig)


def main() -> None:
    measured: dict = {}
    for step in (long_and_short, encounter, roll_resonance, irregular, hull_in_water):
        step(measured)
        print(step.__name__, json.dumps(measured[list(measured)[-1]], indent=1))
    (OUT / "motion_measured.json").write_text(json.dumps(measured, indent=2) + "\n")


if __name__ == "__main__":
    main()
