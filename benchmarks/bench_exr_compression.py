"""What each ``outputs.exr.compression`` costs on a real frame: encode time and file size.

    python benchmarks/bench_exr_compression.py [--cells 1024] [--repeats 5]

Runs frame 30 of the one-destroyer scenario of ``bench_ships.py`` (half-float
EXR, shipwake layout), then encodes that frame's five channels with every
compression, in process with OpenEXR's thread pool on as shipwake runs it,
and decodes each file back to check it is lossless. Prints the median encode
time of ``--repeats`` and the size, as a markdown table (docs/outputs.md).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_ships import scenario_text
from bench_vs_blender import REPO, run_shipwake

sys.path.insert(0, str(REPO))
from shipwake_cli.io import exr


def frame_image(folder: Path, cells: int) -> exr.ExrImage:
    """Frame 30 of a 48-frame one-destroyer scenario, read back from its EXR."""
    path = folder / "one.yaml"
    path.write_text(scenario_text(200.0, cells, 48, [(-20.0, 0.0)]))
    run_shipwake(path, folder / "out", None, ("--frames", "30"))
    data = (folder / "out" / "exr" / "ocean.0030.exr").read_bytes()
    return exr.from_bytes(data)


def measure(image: exr.ExrImage, repeats: int) -> list[str]:
    rows = ["| compression | encode, ms (median) | size, MiB | against zip: time, size |",
            "|---|---:|---:|---|"]  # fmt: skip
    results = {}
    for name in exr.COMPRESSIONS:
        coded = exr.ExrImage(image.header, image.channels, name)
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            data = exr.to_bytes(coded)
            times.append(time.perf_counter() - start)
        back = exr.from_bytes(data)
        for channel, values in image.channels.items():
            np.testing.assert_array_equal(back.channels[channel], values)
        results[name] = (statistics.median(times), len(data) / 2**20)
    t0, s0 = results["zip"]
    for name, (t, s) in results.items():
        rows.append(f"| `{name}` | {1e3 * t:.0f} | {s:.2f} | {t / t0:.2f}x, {s / s0:.2f}x |")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cells", type=int, default=1024)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-exr-") as tmp:
        image = frame_image(Path(tmp), args.cells)
    print(f"{os.cpu_count()} cores; load average {os.getloadavg()}; {args.cells}^2 cells, "
          f"channels {', '.join(image.channels)}")  # fmt: skip
    print("\n".join(measure(image, args.repeats)))


if __name__ == "__main__":
    main()
