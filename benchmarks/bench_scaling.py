"""Per-frame cost against grid size and ship count: close to linear in cells.

    python benchmarks/bench_scaling.py [--sizes 256 512 1024 2048] [--ships 1 2 4 8 16]
                                       [--ship-cells 512] [--frames 3] [--no-usd]

One process, in-process timing (the pipeline's own stage timer): for each
case a scenario with a square domain of N x N cells (1 m cells; FFT ocean on
a 500 m tile of 512 cells; destroyers at 10 m/s with spray, spread over the
domain) writes EXR (float32, five channels) and, unless ``--no-usd``, USD
value clips (a mesh of N x N vertices per frame). The first frame is timed
apart (it computes the ocean and waves of the 96 frames its spray looks
back at, ``(spray.lifetime + spray.foam_fade) * fps``); then
``--frames`` frames are timed and their median per stage is reported, with
the cost per cell (nanoseconds per cell per frame), which stays about
constant when the cost is linear in cells.
"""

from __future__ import annotations

import argparse
import math
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.run import finish_run, plan_run, writes_frame
from shipwake_cli.pipeline.timing import StageTimer
from shipwake_cli.scenario.loader import load_scenario

STAGES = ("ocean", "wake", "spray", "exr", "usd")

SCENARIO = """\
version: 1
seed: 5
time: {{fps: 24, frames: {frames}, start_frame: 1}}
domain: {{center: [0.0, 0.0], size: [{size}, {size}], cell: 1.0}}
ocean: {{spectrum: jonswap, wind_speed: 9.0, tile_size: 500.0, tile_cells: 512}}
ships:
{ships}
wake: {{model: kelvin}}
spray: {{enabled: true}}
outputs:
  exr: {{path: exr/sea.####.exr}}
  usd: {{enabled: {usd}, path: scene.usdc, clips: true}}
"""


def ships_yaml(count: int, size: float) -> str:
    """``count`` destroyers on a grid over the domain, headings spread around the compass."""
    side = math.ceil(math.sqrt(count))
    step = size / side
    lines = []
    for k in range(count):
        x = -size / 2 + step * (k % side + 0.5)
        y = -size / 2 + step * (k // side + 0.5)
        heading = (360.0 * k / count) % 360.0
        lines.append(
            f"  - {{name: s{k}, type: destroyer, "
            f"track: {{start: [{x:.1f}, {y:.1f}], heading: {heading:.1f}, speed: 10.0}}}}"
        )
    return "\n".join(lines)


def measure(folder: Path, cells: int, ships: int, frames: int, usd: bool) -> dict:
    size = float(cells)
    text = SCENARIO.format(
        frames=frames + 1,
        size=size,
        ships=ships_yaml(ships, size),
        usd="true" if usd else "false",
    )
    path = folder / f"case_{cells}_{ships}.yaml"
    path.write_text(text)
    scenario = load_scenario(path)
    out = folder / "out"
    shutil.rmtree(out, ignore_errors=True)
    plan = plan_run(scenario, out, tuple(scenario.time.frame_numbers), "overwrite")
    timer = StageTimer()
    computer = FrameComputer(scenario, timer)
    files, per_frame, first = [], [], 0.0
    for i, number in enumerate(plan.compute):
        before = dict(timer.seconds)
        start = time.perf_counter()
        frame = computer.compute(number)
        for writer in plan.writers:
            if writes_frame(plan, writer, number):
                with timer.stage(writer.kind):
                    files.extend(writer.write_frame(frame))
        wall = time.perf_counter() - start
        if i == 0:
            first = wall
            continue
        stages = {k: timer.seconds.get(k, 0.0) - before.get(k, 0.0) for k in STAGES}
        per_frame.append({"wall": wall, **stages})
    finish_run(plan, files, timer)
    shutil.rmtree(out, ignore_errors=True)
    row = {k: statistics.median(f[k] for f in per_frame) for k in ("wall", *STAGES)}
    row.update(cells=cells, ships=ships, first=first, parts=computer.parts())
    return row


def table(rows: list[dict]) -> list[str]:
    head = "| cells | ships | first frame (s) | ocean | wake | spray | EXR | USD clips "
    head += "| total per frame (ms) | ns per cell |"
    lines = [head, "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        n = r["cells"]
        ms = {k: f"{1000 * r[k]:.0f}" for k in ("wall", *STAGES)}
        lines.append(
            f"| {n}^2 | {r['ships']} | {r['first']:.1f} | {ms['ocean']} | {ms['wake']} "
            f"| {ms['spray']} | {ms['exr']} | {ms['usd']} | {ms['wall']} "
            f"| {1e9 * r['wall'] / (n * n):.0f} |"
        )
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[256, 512, 1024, 2048])
    parser.add_argument("--ships", type=int, nargs="+", default=[1, 2, 4, 8, 16])
    parser.add_argument("--ship-cells", type=int, default=512, help="grid of the ships sweep")
    parser.add_argument("--frames", type=int, default=3, help="frames timed after the first")
    parser.add_argument("--no-usd", action="store_true", help="EXR only")
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="bench-scaling-"))
    cases = [(n, 1) for n in args.sizes]
    cases += [(args.ship_cells, s) for s in args.ships if (args.ship_cells, s) not in cases]
    rows = []
    try:
        for cells, ships in cases:
            row = measure(folder, cells, ships, args.frames, not args.no_usd)
            print(
                f"  {cells}^2 cells, {ships} ships: {1000 * row['wall']:.0f} ms per frame",
                file=sys.stderr,
                flush=True,
            )
            rows.append(row)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    parts = ", ".join(f"{k} {v}" for k, v in rows[0]["parts"].items())
    print(f"per-frame medians over {args.frames} frames after the first; parts: {parts}")
    print("\n".join(table(rows)))


if __name__ == "__main__":
    main()
