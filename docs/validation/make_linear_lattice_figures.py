"""The linear wake's lattice cell: measured cut errors, the 0.5 m / 1.0 m case, its cost.

Run from the repository root:  python docs/validation/make_linear_lattice_figures.py
Writes linear_lattice.png and linear_lattice_measured.json beside this file;
docs/validation/linear.md ("The lattice cell") quotes them.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.interpolate import RectBivariateSpline

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import G
from shipwake_cli.physics.linear import (
    LinearParams,
    LinearWake,
    PressureShip,
    footprint_volume_pa_m2,
    plan_linear_wake,
    pressure_transform,
)
from shipwake_cli.physics.track import Track

OUT = Path(__file__).resolve().parent
MEASURED: dict[str, object] = {}

CUT_CASES = [  # shape, L, B, Froude number on L
    ("gaussian", 10.0, 10.0, 0.5),
    ("gaussian", 10.0, 10.0, 1.5),
    ("gaussian", 10.0, 10.0, 3.0),
    ("gaussian", 40.0, 6.7, 0.25),
    ("paraboloid", 40.0, 6.7, 0.25),
    ("paraboloid", 10.0, 10.0, 1.5),
]
REFINES = (2, 3, 4, 6)
"""Lattice cells of 2, 3, 4 and 6 output cells."""


def cut_error(shape: str, length: float, beam: float, froude: float, refine: int) -> dict:
    """The wake on a lattice of ``refine`` output cells against the output cell's own lattice.

    Output cells of min(L, B)/20 (gaussian) or /40 (paraboloid). The grid lies
    inside the region the waves occupy, so both runs' boxes cover it and their
    edges do not enter. Returns kappa at the coarse lattice's Nyquist
    wavenumber, the largest |P^| beyond it over P^(0), and max |difference| / peak.
    """
    speed = froude * np.sqrt(G * length)
    eps, wrap = 0.2, 1e-4
    reach = speed * np.log(1.0 / wrap) / eps  # how far behind the waves reach
    cell = min(length, beam) / (20 if shape == "gaussian" else 40)
    ahead = 0.5 * length + 0.5 * 2 * np.pi * speed**2 / G
    size = (0.8 * reach + ahead, 0.4 * reach)
    grid = Grid.from_domain((ahead - 0.5 * size[0], 0.0), size, cell)
    ship = PressureShip.from_draught(
        Track.straight((0.0, 0.0), 0.0, speed), length, beam, 0.1 * min(length, beam), shape=shape
    )
    base = {"damping_per_s": eps, "wrap_tolerance": wrap}
    direct = LinearWake(grid, [ship], LinearParams(**base, lattice_cell_m=cell)).advance_to(0.0)
    cut = LinearWake(grid, [ship], LinearParams(**base, lattice_cell_m=refine * cell))
    kappa = np.pi / (refine * cell) * min(length, beam) / 2
    beyond = 2 * np.linspace(kappa, kappa + 60.0, 6001)  # |k| for L = B = 1 m
    unit = pressure_transform(beyond, np.zeros(1), 0.0, 1.0, 1.0, shape, 1.0)
    ratio = np.abs(unit).max() / footprint_volume_pa_m2(1.0, 1.0, shape, 1.0)
    error = np.abs(cut.advance_to(0.0) - direct).max() / np.abs(direct).max()
    return {
        "refine": refine,
        "kappa": float(kappa),
        "transform": float(abs(ratio)),
        "error": float(error),
    }


def cut_table() -> None:
    rows = []
    for shape, length, beam, froude in CUT_CASES:
        cuts = [cut_error(shape, length, beam, froude, m) for m in REFINES]
        rows.append({"case": [shape, length, beam, froude], "cuts": cuts})
        print(
            shape,
            length,
            beam,
            froude,
            [f"{c['kappa']:.1f}: {c['transform']:.1e} {c['error']:.1e}" for c in cuts],
            flush=True,
        )
    MEASURED["cut_errors"] = rows


def issue_case(cell: float) -> tuple[Grid, np.ndarray, LinearWake]:
    """The L = B = 10 m gaussian at Fr 1.5 on 1800 x 377 m, default parameters, at t = 20 s."""
    grid = Grid.from_domain((0.0, 0.0), (1800.0, 377.0), cell)
    ship = PressureShip.from_draught(
        Track.straight((200.0, 0.0), 0.0, 1.5 * np.sqrt(G * 10.0)),
        10.0,
        10.0,
        0.1,
        shape="gaussian",
    )
    wake = LinearWake(grid, [ship], LinearParams())
    return grid, wake.advance_to(20.0), wake


def half_metre_case() -> None:
    (gf, fine, wf), (gc, coarse, wc) = issue_case(0.5), issue_case(1.0)
    spline = RectBivariateSpline(gf.y_m()[::-1], gf.x_m(), fine[::-1].astype(np.float64))
    at_coarse = spline(gc.y_m()[::-1], gc.x_m())[::-1]
    peak = float(np.abs(coarse).max())
    MEASURED["half_metre"] = {
        "lattice_0.5": [*wf.lattice_shapes[0], wf._ships[0].plan.cell_m[0]],
        "lattice_1.0": [*wc.lattice_shapes[0], wc._ships[0].plan.cell_m[0]],
        "peak_m": peak,
        "max_difference_over_peak": float(np.abs(at_coarse - coarse).max() / peak),
    }
    print(MEASURED["half_metre"], flush=True)
    ship_x = 200.0 + 20.0 * 1.5 * np.sqrt(G * 10.0)
    fig = plt.figure(figsize=(13, 13), constrained_layout=True)
    grid_spec = fig.add_gridspec(4, 2, height_ratios=[1, 1, 1.3, 1])
    scale = 0.3 * peak
    views = [
        (grid_spec[0, :], gf, fine, "0.5 m cells: lattice 1.5 m, resampled", None, scale),
        (grid_spec[1, :], gc, coarse, "1.0 m cells: lattice 1.0 m", None, scale),
        (grid_spec[2, 0], gf, fine, "0.5 m cells, near the patch", ship_x, peak),
        (grid_spec[2, 1], gc, coarse, "1.0 m cells, near the patch", ship_x, peak),
        (grid_spec[3, :], gc, 1000 * (at_coarse - coarse), "difference x 1000", None, scale),
    ]
    for spec, grid, field, title, centre, vmax in views:
        ax = fig.add_subplot(spec)
        x, y = grid.x_m(), grid.y_m()
        if centre is not None:
            cols, rows = np.abs(x - centre + 50) < 70, np.abs(y) < 50
            field, x, y = field[np.ix_(rows, cols)], x[cols], y[rows]
        image = ax.imshow(
            field,
            extent=(x[0], x[-1], y[-1], y[0]),
            cmap="RdBu_r",
            vmin=-vmax,
            vmax=vmax,
            interpolation="nearest",
        )
        ax.set_title(title)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        fig.colorbar(image, ax=ax, label="height (m)", shrink=0.9)
    fig.savefig(OUT / "linear_lattice.png", dpi=72)
    plt.close(fig)


def frame_seconds(cell: float, repeats: int = 5) -> dict[str, float]:
    """Medians of the first frame (steady spectrum) and the next frame, interleaved runs."""
    first, later = [], []
    for _ in range(repeats):
        grid = Grid.from_domain((0.0, 0.0), (1800.0, 377.0), cell)
        ship = PressureShip.from_draught(
            Track.straight((200.0, 0.0), 0.0, 14.86), 10.0, 10.0, 0.1, shape="gaussian"
        )
        wake = LinearWake(grid, [ship], LinearParams())
        t0 = time.perf_counter()
        wake.advance_to(20.0)
        t1 = time.perf_counter()
        wake.advance_to(20.5)
        t2 = time.perf_counter()
        first.append(t1 - t0)
        later.append(t2 - t1)
    return {"first_s": float(np.median(first)), "next_s": float(np.median(later))}


def cost() -> None:
    results: dict[str, list[dict[str, float]]] = {"0.5": [], "1.0": []}
    for _ in range(3):  # interleaved
        for cell in ("0.5", "1.0"):
            results[cell].append(frame_seconds(float(cell), repeats=1))
    med = {
        cell: {k: float(np.median([r[k] for r in runs])) for k in runs[0]}
        for cell, runs in results.items()
    }
    for cell in med:
        grid = Grid.from_domain((0.0, 0.0), (1800.0, 377.0), float(cell))
        ship = PressureShip.from_draught(
            Track.straight((200.0, 0.0), 0.0, 14.86), 10.0, 10.0, 0.1, shape="gaussian"
        )
        (plan,) = plan_linear_wake(grid, [ship], LinearParams())
        med[cell]["lattice"] = [*plan.shape, plan.cell_m[0]]
    MEASURED["cost"] = med
    print(med, flush=True)


if __name__ == "__main__":
    cut_table()
    half_metre_case()
    cost()
    (OUT / "linear_lattice_measured.json").write_text(json.dumps(MEASURED, indent=1) + "\n")
