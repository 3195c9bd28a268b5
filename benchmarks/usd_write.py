"""USD write time, peak memory and check time for a 512 x 512 ocean mesh.

    python benchmarks/usd_write.py single|clips [FRAMES] [OUTDIR]

Synthetic frames (tests.io.roundtrip) on a 1024 m domain with 2 m cells
(512 x 512 vertices), two ships with spray; writes through the USD writer
as the pipeline would, then runs the USD checks of ``shipwake check``.
Prints one JSON line. Run each mode in its own process: peak RSS is per
process.
"""

from __future__ import annotations

import json
import resource
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from shipwake_cli import check_usd
from shipwake_cli.io import usd_clips
from shipwake_cli.io.context import RunContext
from shipwake_cli.io.writers import WRITERS
from tests.io import roundtrip


def main() -> None:
    mode = sys.argv[1]
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 48
    out = Path(sys.argv[3]) if len(sys.argv) > 3 else Path(tempfile.mkdtemp())
    out.mkdir(parents=True, exist_ok=True)
    roundtrip.BASE_SCENARIO = roundtrip.BASE_SCENARIO.replace(
        "size: [64.0, 48.0], cell: 4.0", "size: [1024.0, 1024.0], cell: 2.0"
    )
    clips = "true" if mode == "clips" else "false"
    scenario = roundtrip.make_scenario(
        out, f"exr: {{enabled: false}}\nusd: {{path: scene.usdc, clips: {clips}}}\n", frames
    )
    ctx = RunContext(scenario, out / "out", tuple(scenario.time.frame_numbers))
    writer = WRITERS["usd"](ctx)
    compute = write = 0.0
    for f in ctx.frames:
        t0 = time.perf_counter()
        frame = roundtrip.synthetic_frame(scenario, f)
        t1 = time.perf_counter()
        writer.write_frame(frame)
        compute += t1 - t0
        write += time.perf_counter() - t1
    t2 = time.perf_counter()
    files = writer.finish()
    finish = time.perf_counter() - t2
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    t3 = time.perf_counter()
    problems = check_usd.check_stage(usd_clips.open_fresh(ctx.outdir / "scene.usdc"))
    check = time.perf_counter() - t3
    size = sum(p.stat().st_size for p in ctx.outdir.rglob("*.usdc"))
    print(
        json.dumps(
            {
                "mode": mode,
                "vertices": scenario.domain.grid().nx * scenario.domain.grid().ny,
                "frames": frames,
                "write_s_per_frame": round(write / frames, 4),
                "finish_s": round(finish, 3),
                "peak_rss_mib": round(rss),
                "usd_mib": round(size / 2**20, 1),
                "check_s": round(check, 2),
                "check_problems": len(problems),
                "files": len(files),
                "synthetic_frame_s": round(compute / frames, 4),
            }
        )
    )


if __name__ == "__main__":
    main()
