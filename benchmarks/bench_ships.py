"""What ships cost against the same run without them (issue "ships at the cost of the ocean").

    python benchmarks/bench_ships.py [--goal alone|eval|fleet|readme|turning|all] [--repeats 3]
                                     [--quick]

Every ratio is the wall time of a whole ``shipwake run`` command, startup
included, against the same scenario with ``ships: []``, median of
``--repeats`` runs interleaved (ship, no ship, ship, ...), so load from other
users of the machine falls on both. The scenarios: destroyers at 9 m/s with
the ``kelvin`` wake, stern foam and spray on, a JONSWAP sea, 1024^2 cells,
half-float EXR in the shipwake layout, no USD. ``--quick`` runs 256^2 cells
and one repeat (a smoke test of the benchmark, not a measurement).

* ``alone``: ``--frames 30`` of a 48-frame scenario with one destroyer
  (the first frame of any run, chunk or farm task; goal: at most 3x).
* ``eval``: one Kelvin wake plus stern foam evaluation of a destroyer on a
  200 x 200 m domain at 1024^2 cells, in process, as the pipeline evaluates them
  on a straight track (the waves' and the stern strip's ship-frame lattices): the
  first (which builds the lattices) and the median of the next 10 frame times
  (goal: 30 ms), beside the per-time path (``kelvin_wake_m`` + ``stern_foam``) on
  the same grid.
* ``fleet``: 8 destroyers that do not overlap (four lanes 100 m apart, two
  ships 200 m apart in each), frames 1 to 12, 400 m domain (goal: at most 4x).
* ``readme``: ``shipwake run examples/two_ships.yaml -o OUT`` (goal: 20 s),
  and the same without ships.
* ``turning`` (not in ``all``): one destroyer on the README's turn (the
  destroyer's waypoints of ``examples/two_ships.yaml`` moved 250 m west and 100 m
  north, through the middle of the domain), 24 frames, 200 m domain:
  a ship with no frame in which its waves stand still, its motion a set of
  coefficients per frame time.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_vs_blender import run_shipwake  # noqa: E402

SCENARIO = """\
version: 1
seed: 3
time: {{fps: 24, frames: {frames}, start_frame: 1}}
domain: {{center: [0.0, 0.0], size: [{size}, {size}], cell: {cell}}}
ocean: {{spectrum: jonswap, wind_speed: 8.0, tile_size: {size}, tile_cells: {cells}}}
ships: {ships}
wake: {{model: kelvin}}
spray: {{enabled: true}}
outputs:
  exr: {{half: true, compression: {compression}}}
  usd: {{enabled: false}}
"""
SHIP = """
  - name: {name}
    type: destroyer
    track: {{start: [{x}, {y}], heading: 0.0, speed: 9.0}}"""


TURNING = """
  - name: d0
    type: destroyer
    track:
      waypoints:
        - {t: -90.0, x: -694.6, y: -188.9}
        - {t: -60.0, x: -450.0, y: -346.4}
        - {t: -30.0, x: -170.9, y: -264.6}
        - {t: 0.0, x: -50.0, y: 0.0}
        - {t: 30.0, x: -170.9, y: 264.6}
        - {t: 60.0, x: -450.0, y: 346.4}"""
"""The README destroyer's turn (``examples/two_ships.yaml``) moved by (-250, 100) m."""

OPTIONS = {"compression": "zip"}
"""``--compression``: the scenarios' ``outputs.exr.compression``."""


def scenario_text(size: float, cells: int, frames: int, ships: list[tuple[float, float]]) -> str:
    listed = "".join(SHIP.format(name=f"d{i}", x=x, y=y) for i, (x, y) in enumerate(ships))
    return SCENARIO.format(
        frames=frames,
        size=size,
        cell=size / cells,
        cells=cells,
        ships=listed or "[]",
        compression=OPTIONS["compression"],
    )


def run(args: list[str], out: Path) -> float:
    wall, _ = run_shipwake(Path(args[0]), out, None, tuple(args[1:]))
    shutil.rmtree(out, ignore_errors=True)
    return wall


def paired(folder: Path, name: str, ship: list[str], bare: list[str], repeats: int) -> list[str]:
    """Interleaved runs of a command with ships and without; a table row of medians."""
    walls: dict[str, list[float]] = {"ships": [], "none": []}
    run(ship, folder / "warm")  # compiled kernels cached, files in the page cache
    for rep in range(repeats):
        for key, argv in (("ships", ship), ("none", bare)):
            walls[key].append(run(argv, folder / f"out-{key}"))
            print(f"  {name} {key} run {rep + 1}: {walls[key][-1]:.1f} s", file=sys.stderr)
    a, b = statistics.median(walls["ships"]), statistics.median(walls["none"])
    runs = ", ".join(f"{w:.1f}" for w in walls["ships"])
    bare_runs = ", ".join(f"{w:.1f}" for w in walls["none"])
    return [f"| {name} | {a:.1f} ({runs}) | {b:.1f} ({bare_runs}) | {a / b:.2f}x |"]


def write(folder: Path, name: str, text: str) -> str:
    path = folder / name
    path.write_text(text)
    return str(path)


def goal_alone(folder: Path, cells: int, repeats: int) -> list[str]:
    ship = write(folder, "alone.yaml", scenario_text(200.0, cells, 48, [(-20.0, 0.0)]))
    bare = write(folder, "alone0.yaml", scenario_text(200.0, cells, 48, []))
    return paired(folder, "one destroyer, --frames 30", [ship, "--frames", "30"],
                  [bare, "--frames", "30"], repeats)  # fmt: skip


FLEET = [(x + (100.0 if lane % 2 else 0.0), -150.0 + 100.0 * lane)
         for lane in range(4) for x in (-150.0, 50.0)]  # fmt: skip


def goal_fleet(folder: Path, cells: int, repeats: int) -> list[str]:
    ship = write(folder, "fleet.yaml", scenario_text(400.0, cells, 48, FLEET))
    bare = write(folder, "fleet0.yaml", scenario_text(400.0, cells, 48, []))
    return paired(folder, "8 destroyers, --frames 1-12", [ship, "--frames", "1-12"],
                  [bare, "--frames", "1-12"], repeats)  # fmt: skip


def goal_turning(folder: Path, cells: int, repeats: int) -> list[str]:
    text = scenario_text(200.0, cells, 24, [])
    ship = write(folder, "turning.yaml", text.replace("ships: []", "ships:" + TURNING))
    bare = write(folder, "turning0.yaml", text)
    return paired(folder, "a turning destroyer, 24 frames", [ship], [bare], repeats)


def goal_readme(folder: Path, repeats: int) -> list[str]:
    text = (REPO / "examples" / "two_ships.yaml").read_text()
    head, rest = re.split(r"^ships:", text, maxsplit=1, flags=re.MULTILINE)
    tail = re.split(r"^wake:", rest, maxsplit=1, flags=re.MULTILINE)[1]
    bare = write(folder, "two0.yaml", head + "ships: []\nwake:" + tail)
    return paired(folder, "examples/two_ships.yaml", ["examples/two_ships.yaml"], [bare], repeats)


def goal_eval(cells: int) -> list[str]:
    sys.path.insert(0, str(REPO))
    import numpy as np

    from shipwake_cli.grid import Grid
    from shipwake_cli.physics.hull import HullDims
    from shipwake_cli.physics.kelvin import (
        KelvinParams,
        KelvinShip,
        SternFoamParams,
        SternFoamShip,
        is_stationary,
        kelvin_wake_m,
        stern_foam,
    )
    from shipwake_cli.physics.track import Track
    from shipwake_cli.ship_types import SHIP_TYPES

    d = SHIP_TYPES["destroyer"]
    hull = HullDims(d.length_m, d.beam_m, d.draft_m)
    grid = Grid.from_domain((0.0, 0.0), (200.0, 200.0), 200.0 / cells)
    track = Track.straight((-20.0, 0.0), 0.0, 9.0)
    kp, fp = KelvinParams(), SternFoamParams()
    ship = KelvinShip(track, hull, kp, grid)
    strip = SternFoamShip(track, hull, fp, grid, is_stationary(track))  # as the pipeline has it

    def pattern(t: float) -> None:
        out = np.zeros(grid.shape, np.float32)
        ship.add_to(out, t)
        strip.foam(t)

    def per_time(t: float) -> None:
        kelvin_wake_m(grid, track, hull, t, kp)
        stern_foam(grid, track, hull, t, fp)

    rows = []
    for name, fn in (("ship-frame pattern", pattern), ("computed at each time", per_time)):
        start, cpu = time.perf_counter(), time.process_time()
        fn(1.0)
        first = (time.perf_counter() - start, time.process_time() - cpu)
        walls, cpus = [], []
        for k in range(10):
            start, cpu = time.perf_counter(), time.process_time()
            fn(1.0 + (k + 1) / 24.0)
            walls.append(time.perf_counter() - start)
            cpus.append(time.process_time() - cpu)
        rows.append(
            f"| {name} | {1e3 * first[0]:.0f} ({1e3 * first[1]:.0f}) "
            f"| {1e3 * statistics.median(walls):.0f} ({1e3 * statistics.median(cpus):.0f}) |"
        )
    return [f"| Kelvin wake + stern foam, {cells}^2 | first: wall (CPU), ms "
            "| median of 10: wall (CPU), ms |", "|---|---:|---:|", *rows]  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--goal", default="all", choices=["alone", "eval", "fleet", "readme", "turning", "all"]
    )
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="256^2 cells, one repeat")
    parser.add_argument("--compression", default="zip", help="outputs.exr.compression (zip)")
    args = parser.parse_args()
    OPTIONS["compression"] = args.compression
    cells, repeats = (256, 1) if args.quick else (1024, args.repeats)
    folder = Path(tempfile.mkdtemp(prefix="bench-ships-"))
    print(
        f"{os.cpu_count()} cores; load average {os.getloadavg()}; {cells}^2 cells; "
        f"EXR compression {args.compression}"
    )
    head = ["| case | with ships: median (runs), s | ships: []: median (runs), s | ratio |",
            "|---|---|---|---:|"]  # fmt: skip
    try:
        rows: list[str] = []
        if args.goal in ("alone", "all"):
            rows += goal_alone(folder, cells, repeats)
        if args.goal in ("fleet", "all"):
            rows += goal_fleet(folder, cells, repeats)
        if args.goal in ("readme", "all"):
            rows += goal_readme(folder, repeats)
        if args.goal == "turning":
            rows += goal_turning(folder, cells, repeats)
        if rows:
            print("\n".join(head + rows))
        if args.goal in ("eval", "all"):
            print("\n".join(goal_eval(cells)))
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
