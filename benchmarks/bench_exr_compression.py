"""What each ``outputs.exr.compression`` costs on a real frame: encode time and file size.

    python benchmarks/bench_exr_compression.py [--cells 1024] [--repeats 5]

Runs frame 30 of the one-destroyer scenario of ``bench_ships.py`` (half-float
EXR, shipwake layout), then encodes that frame's five channels with every
compression, in process as shipwake runs it (its allocator settings, its
encoder threads and OpenEXR's), and decodes each file back to check it is
lossless. Prints the median encode time (wall and processor) of ``--repeats``
and the size, as a markdown table (docs/outputs.md). ZIP and ZIPS are encoded
by the library's own encoder (``shipwake_cli.io.exr_zip``); their rows "OpenEXR's
writer" time the same files from ``OpenEXR.File``, interleaved with them, and
the bytes are checked equal.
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
from shipwake_cli.io import exr, exr_zip
from shipwake_cli.pipeline.allocator import reuse_freed_memory


def frame_image(folder: Path, cells: int) -> exr.ExrImage:
    """Frame 30 of a 48-frame one-destroyer scenario, read back from its EXR."""
    path = folder / "one.yaml"
    path.write_text(scenario_text(200.0, cells, 48, [(-20.0, 0.0)]))
    run_shipwake(path, folder / "out", None, ("--frames", "30"))
    data = (folder / "out" / "exr" / "ocean.0030.exr").read_bytes()
    return exr.from_bytes(data)


def measure(image: exr.ExrImage, repeats: int) -> list[str]:
    rows = ["| compression | encode, ms (median) | processor, ms | size, MiB "
            "| against zip: time, size |", "|---|---:|---:|---:|---|"]  # fmt: skip
    writers = {name: (name, exr.to_bytes) for name in exr.COMPRESSIONS}
    for name in exr_zip.LINES_PER_BLOCK:
        writers[f"{name}, OpenEXR's writer"] = (name, exr.openexr_bytes)
    times: dict[str, list[tuple[float, float]]] = {label: [] for label in writers}
    files = {}
    for _ in range(repeats):  # every writer once per round: the machine's drift hits all alike
        for label, (name, write) in writers.items():
            coded = exr.ExrImage(image.header, image.channels, name)
            wall, cpu = time.perf_counter(), time.process_time()
            files[label] = write(coded)
            times[label].append((time.perf_counter() - wall, time.process_time() - cpu))
    for label, (name, _) in writers.items():
        back = exr.from_bytes(files[label])
        for channel, values in image.channels.items():
            np.testing.assert_array_equal(back.channels[channel], values)
        assert files[label] == files[name], f"{label}: not the same bytes"
    z_wall = statistics.median(w for w, _ in times["zip"])
    z_size = len(files["zip"]) / 2**20
    for label in writers:
        wall = statistics.median(w for w, _ in times[label])
        cpu = statistics.median(c for _, c in times[label])
        size = len(files[label]) / 2**20
        rows.append(f"| `{label}` | {1e3 * wall:.0f} | {1e3 * cpu:.0f} | {size:.2f} | "
                    f"{wall / z_wall:.2f}x, {size / z_size:.2f}x |")  # fmt: skip
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cells", type=int, default=1024)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-exr-") as tmp:
        image = frame_image(Path(tmp), args.cells)
    reuse_freed_memory()  # as a run does: each frame's arrays reuse the last one's pages
    print(f"{os.cpu_count()} cores; load average {os.getloadavg()}; {args.cells}^2 cells, "
          f"channels {', '.join(image.channels)}")  # fmt: skip
    print("\n".join(measure(image, args.repeats)))


if __name__ == "__main__":
    main()
