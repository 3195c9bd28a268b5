"""shipwake against Blender's Ocean modifier bake, on this machine, frames per second.

    python benchmarks/bench_vs_blender.py [--resolution 32] [--frames 48] [--repeats 3]
                                          [--workers 2] [--ocean-only] [--keep DIR]
                                          [--layout blender|shipwake]

Blender side: ``blender -b --factory-startup --python benchmarks/blender_ocean_bake.py``
bakes its Ocean modifier (Phillips, choppiness 1, normals and foam) at
``resolution`` r, which is r^2 x r^2 pixels in Blender 3.4 (32: 1024^2), for
frames 1..F: disp, normal and foam, RGBA half-float ZIP EXR.

shipwake side: ``python -m shipwake_cli run`` of a scenario with the same tile
(size, r^2 cells), the same frames and ``outputs.exr.layout: blender``, which
writes the same three maps per frame in the modifier's own cache layout, and
also the whole domain (here the tile's 1024^2 cells) with one destroyer's
wake and spray as world disp and foam maps: five 1024^2 half-float EXR per
frame against Blender's three. Runs once in one process and once with
``--workers N`` (a Dask LocalCluster of N processes) if Dask is installed.
The parts shipwake simulated (ocean, wake, spray) come from its ``--json``
report and are printed beside the timings.

Both sides are timed the same way: the wall time of the whole command,
startup included, repeated ``--repeats`` times in interleaved order (B, S, S2,
B, S, S2, ...) so load from other users of the machine falls on both;
medians are reported with the frames-per-second ratio shipwake / Blender.
Blender's own bake time (from the start of the bake to its last file) is
printed too.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BLENDER_SCRIPT = Path(__file__).resolve().parent / "blender_ocean_bake.py"

SCENARIO = """\
version: 1
seed: 1
time: {{fps: 24, frames: {frames}, start_frame: 1}}
domain: {{center: [0.0, 0.0], size: [{size}, {size}], cell: {cell}}}
ocean: {{spectrum: phillips, wind_speed: {wind}, choppiness: 1.0,
        tile_size: {size}, tile_cells: {cells}}}
ships: {ships}
wake: {{model: kelvin}}
spray: {{enabled: true}}
outputs:
  exr: {exr}
  usd: {{enabled: false}}
"""
EXR = {
    "blender": "{{layout: blender, compression: {compression}}}",
    "shipwake": "{{layout: shipwake, half: true, compression: {compression}}}",
}
WRITES = {
    "blender": "the same 3 tile maps plus world disp and foam of a {cells}^2 domain with "
    "the ship's wake and spray (5 RGBA half EXR)",
    "shipwake": "one half EXR of a {cells}^2 domain with the ship's wake and spray "
    "(height, wake, dx, dy, foam)",
}
"""What shipwake writes per frame in each layout, said under the table."""
ONE_SHIP = """
  - name: destroyer
    type: destroyer
    track: {start: [-150.0, 0.0], heading: 0.0, speed: 10.0}"""


def machine() -> str:
    model = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = ", ".join(f"{v:.2f}" for v in os.getloadavg())
    return f"{os.cpu_count()} cores ({model}), {platform.system()}; load average {load}"


def write_scenario(folder: Path, args: argparse.Namespace, ships: bool) -> Path:
    cells = args.resolution**2
    text = SCENARIO.format(
        frames=args.frames,
        size=args.size,
        cell=args.size / cells,
        wind=args.wind,
        cells=cells,
        ships=ONE_SHIP if ships else "[]",
        exr=EXR[args.layout].format(compression=args.compression),
    )
    path = folder / ("ship.yaml" if ships else "ocean.yaml")
    path.write_text(text)
    return path


def run_blender(out: Path, args: argparse.Namespace) -> tuple[float, float]:
    cmd = [args.blender, "-b", "--factory-startup", "--python", str(BLENDER_SCRIPT), "--"]
    cmd += [str(out), str(args.resolution), str(args.frames), str(args.size), str(args.wind)]
    start = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - start
    bake = [ln for ln in done.stdout.splitlines() if ln.startswith("BAKE_SECONDS")]
    if done.returncode != 0 or not bake:
        raise SystemExit(f"blender failed:\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
    count = len(list(out.glob("*.exr")))
    if count != 3 * args.frames:
        raise SystemExit(f"blender wrote {count} EXR files, expected {3 * args.frames}")
    return wall, float(bake[0].split()[1])


def run_shipwake(
    scenario: Path, out: Path, workers: int | None, extra: tuple[str, ...] = ()
) -> tuple[float, dict]:
    """Wall time of ``shipwake run SCENARIO -o OUT`` (this checkout) and its --json report."""
    cmd = [sys.executable, "-m", "shipwake_cli", "run", str(scenario), *extra, "-o", str(out)]
    cmd += ["--overwrite", "-q", "--json"] + (["--workers", str(workers)] if workers else [])
    # as Python runs an installed tool by default: its modules' bytecode cached (this
    # machine's environment sets PYTHONDONTWRITEBYTECODE, which recompiles the package's
    # source, about 0.2 s, at every run)
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    start = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, env=env, check=False)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"shipwake failed:\n{done.stderr[-3000:]}")
    return wall, json.loads(done.stdout)


def has_dask() -> bool:
    try:
        import distributed  # noqa: F401
    except ImportError:
        return False
    return True


def variants(args: argparse.Namespace, folder: Path) -> list[tuple[str, object]]:
    ship = write_scenario(folder, args, ships=True)
    out: list[tuple[str, object]] = [("blender", None)]
    if args.ocean_only:
        out.append(("shipwake ocean only, 1 process", (write_scenario(folder, args, False), None)))
    out.append(("shipwake, 1 process", (ship, None)))
    if args.workers and has_dask():
        out.append((f"shipwake, --workers {args.workers}", (ship, args.workers)))
    return out


def measure(args: argparse.Namespace, folder: Path) -> dict[str, dict]:
    results: dict[str, dict] = {}
    plan = variants(args, folder)
    warm(plan, folder / "warm", args)
    for rep in range(args.repeats):
        for name, spec in plan:
            out = folder / f"out-{len(results)}-{rep}"
            shutil.rmtree(out, ignore_errors=True)
            entry = results.setdefault(name, {"wall": [], "bake": [], "report": None})
            if spec is None:
                wall, bake = run_blender(out, args)
                entry["bake"].append(bake)
            else:
                scenario, workers = spec  # type: ignore[misc]
                wall, report = run_shipwake(scenario, out, workers)
                entry["report"] = report
            entry["wall"].append(wall)
            print(f"  {name:34s} run {rep + 1}: {wall:6.1f} s", file=sys.stderr, flush=True)
            if not args.keep:
                shutil.rmtree(out, ignore_errors=True)
    return results


def warm(plan: list[tuple[str, object]], out: Path, args: argparse.Namespace) -> None:
    """Each command once, untimed: compiled kernels and bytecode cached and the programs'
    files in the page cache, as after a first run."""
    for _, spec in plan:
        shutil.rmtree(out, ignore_errors=True)
        if spec is None:
            run_blender(out, args)
        else:
            scenario, workers = spec  # type: ignore[misc]
            run_shipwake(scenario, out, workers)
    shutil.rmtree(out, ignore_errors=True)


def table(results: dict[str, dict], frames: int) -> list[str]:
    base = statistics.median(results["blender"]["wall"])
    lines = [
        "| command | median wall (s) | runs (s) | frames/s | ratio to Blender | parts |",
        "|---|---:|---|---:|---:|---|",
    ]
    for name, entry in results.items():
        med = statistics.median(entry["wall"])
        runs = ", ".join(f"{w:.1f}" for w in entry["wall"])
        report = entry["report"]
        parts = (
            ", ".join(f"{k} {v}" for k, v in report["parts"].items())
            if report
            else "ocean (disp, normal, foam)"
        )
        lines.append(
            f"| {name} | {med:.1f} | {runs} | {frames / med:.2f} | {base / med:.2f}x | {parts} |"
        )
    bake = results["blender"]["bake"]
    lines.append("")
    lines.append(
        f"Blender's bake alone (start of bake to last file): median {statistics.median(bake):.1f} s"
        f" = {frames / statistics.median(bake):.2f} frames/s; the rest of its wall time is startup."
    )
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolution", type=int, default=32, help="Blender resolution r (32)")
    parser.add_argument("--frames", type=int, default=48)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--size", type=float, default=500.0, help="tile size, m (500)")
    parser.add_argument("--wind", type=float, default=10.0, help="wind speed, m/s (10)")
    parser.add_argument("--workers", type=int, default=2, help="also run --workers N (0: no)")
    parser.add_argument("--ocean-only", action="store_true", help="also shipwake without ships")
    parser.add_argument("--blender", default=shutil.which("blender") or "blender")
    parser.add_argument("--keep", type=Path, help="keep the outputs in this folder")
    parser.add_argument(
        "--layout",
        choices=sorted(EXR),
        default="blender",
        help="shipwake's EXR layout: blender (the modifier's maps plus world maps, 5 files "
        "a frame) or shipwake (one half-float file a frame)",
    )
    parser.add_argument(
        "--compression",
        default="zip",
        help="shipwake's outputs.exr.compression (zip, as Blender writes; rle, ...)",
    )
    args = parser.parse_args()
    folder = args.keep or Path(tempfile.mkdtemp(prefix="bench-blender-"))
    folder.mkdir(parents=True, exist_ok=True)
    cells = args.resolution**2
    print(f"machine: {machine()}")
    print(
        f"tile {args.size:g} m, {cells}^2 cells, {args.frames} frames, layout {args.layout}, "
        f"compression {args.compression}, "
        f"{args.repeats} repeats, interleaved"
    )
    try:
        results = measure(args, folder)
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)
    print(
        f"Blender writes disp, normal, foam of the {cells}^2 tile per frame (3 RGBA half "
        f"EXR, ZIP); shipwake writes {WRITES[args.layout].format(cells=cells)}, "
        f"compression {args.compression}."
    )
    print("\n".join(table(results, args.frames)))
    print(f"machine after: {machine()}")


if __name__ == "__main__":
    main()
