"""Peak memory of a run against its number of frames: flat when frames stream to disk.

    python benchmarks/bench_memory.py [--cells 1024] [--short 24] [--long 240] [--quick]

Each configuration runs ``shipwake run`` in a fresh process (one process, no
workers) on a square domain of CELLS x CELLS cells with the FFT ocean and one
ship with spray, for SHORT and for LONG frames, and reads the process's peak
resident set size (``ru_maxrss`` from ``wait4``). Configurations:

* EXR only: one float32 EXR per frame, written as it is computed.
* EXR + USD clips (``outputs.usd.clips: true``): one USD layer per frame too,
  stitched at the end; the flat mode for big meshes.
* USD single stage: every frame's mesh is held in one in-memory stage until
  the end, so memory grows with frames by design; it is run for SHORT and
  2 x SHORT frames only and its growth per frame is extrapolated to LONG
  (at 1024^2 cells a frame's mesh is about 32 MB).

The peak also holds the spray's height cache (the surfaces of the frames a
droplet's life spans, at most 512 MB), which the first frame fills and which
then stays the same size.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

SCENARIO = """\
version: 1
seed: 3
time: {{fps: 24, frames: {frames}, start_frame: 1}}
domain: {{center: [0.0, 0.0], size: [{size}, {size}], cell: 1.0}}
ocean: {{spectrum: jonswap, wind_speed: 9.0, tile_size: 500.0, tile_cells: 512}}
ships:
  - name: destroyer
    type: destroyer
    track: {{start: [{start}, 0.0], heading: 0.0, speed: 10.0}}
wake: {{model: kelvin}}
spray: {{enabled: true}}
outputs:
{outputs}
"""
CONFIGS = {
    "EXR only": "  exr: {path: exr/sea.####.exr}\n  usd: {enabled: false}\n",
    "EXR + USD clips": "  exr: {path: exr/sea.####.exr}\n  usd: {path: scene.usdc, clips: true}\n",
    "USD single stage": "  exr: {enabled: false}\n  usd: {path: scene.usdc}\n",
}


def peak_rss_mib(scenario: Path, out: Path) -> tuple[float, float]:
    """(peak RSS in MiB, wall seconds) of one ``shipwake run`` in a fresh process."""
    cmd = [sys.executable, "-m", "shipwake_cli", "run", str(scenario), "-o", str(out), "-q"]
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=REPO, env=env, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        err = proc.stderr.read().decode() if proc.stderr else ""
        raise SystemExit(f"shipwake failed ({proc.returncode}): {err[-2000:]}")
    return usage.ru_maxrss / 1024.0, wall


def run(folder: Path, name: str, outputs: str, frames: int, cells: int) -> tuple[float, float]:
    size = float(cells)
    text = SCENARIO.format(frames=frames, size=size, start=-0.3 * size, outputs=outputs)
    scenario = folder / f"{name.replace(' ', '_').replace('+', 'and')}_{frames}.yaml"
    scenario.write_text(text)
    out = folder / "out"
    shutil.rmtree(out, ignore_errors=True)
    try:
        return peak_rss_mib(scenario, out)
    finally:
        shutil.rmtree(out, ignore_errors=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cells", type=int, default=1024, help="grid cells per side (1024)")
    parser.add_argument("--short", type=int, default=24)
    parser.add_argument("--long", type=int, default=240)
    parser.add_argument("--quick", action="store_true", help="256^2 cells, 12 and 48 frames")
    args = parser.parse_args()
    if args.quick:
        args.cells, args.short, args.long = 256, 12, 48
    folder = Path(tempfile.mkdtemp(prefix="bench-memory-"))
    rows = []
    try:
        for name, outputs in CONFIGS.items():
            second = 2 * args.short if name == "USD single stage" else args.long
            a, ta = run(folder, name, outputs, args.short, args.cells)
            b, tb = run(folder, name, outputs, second, args.cells)
            slope = (b - a) / (second - args.short)
            print(
                f"  {name}: {args.short} frames {a:.0f} MiB ({ta:.0f} s), "
                f"{second} frames {b:.0f} MiB ({tb:.0f} s)",
                file=sys.stderr,
                flush=True,
            )
            rows.append((name, a, b, second, slope))
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(f"{args.cells}^2 cells, FFT ocean + one ship with spray, one process")
    print(
        f"| outputs | peak RSS, {args.short} frames | peak RSS, {args.long} frames "
        "| growth per frame |"
    )
    print("|---|---:|---:|---:|")
    for name, a, b, second, slope in rows:
        if second == args.long:
            long = f"{b:.0f} MiB"
        else:
            extrapolated = a + slope * (args.long - args.short)
            long = f"{extrapolated:.0f} MiB (extrapolated from {second} frames: {b:.0f} MiB)"
        print(f"| {name} | {a:.0f} MiB | {long} | {slope:+.2f} MiB |")


if __name__ == "__main__":
    main()
