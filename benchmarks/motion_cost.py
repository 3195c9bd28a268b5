"""What ship motion costs: H A once per heading and speed, one sum per frame (docs/motion.md).

A destroyer at 10 m/s in examples/one_ship.yaml's wind sea (6 m/s), on tiles
of 128 to 1024 cells (the kept modes grow much slower than the tile's), and
beside it one frame of the ocean stage on the example's world grid (the
ratio says what motion adds to a frame). Medians of interleaved repeats.

    python benchmarks/motion_cost.py
"""

from __future__ import annotations

import dataclasses
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from shipwake_cli.physics.motion import ResponseCoefficients, response  # noqa: E402
from shipwake_cli.physics.ocean import tile_modes  # noqa: E402
from shipwake_cli.pipeline.motion_stage import rao_model  # noqa: E402
from shipwake_cli.pipeline.ocean_stage import OceanStage  # noqa: E402
from shipwake_cli.scenario.loader import load_scenario  # noqa: E402

REPEATS = 5


def main() -> None:
    base = load_scenario(ROOT / "examples" / "one_ship.yaml")
    grid = base.domain.grid()
    print("| tile cells | modes | kept | H A once | motion per frame | ocean per frame | ratio |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for cells in (128, 256, 512, 1024):
        ocean = dataclasses.replace(base.ocean, tile_cells=cells)
        stage = OceanStage(ocean, base.seed)
        modes = tile_modes(stage.tile)
        rao = rao_model(base.ships[0])
        coefficient_s, motion_s, ocean_s = [], [], []
        kept = 0
        for r in range(REPEATS):
            start = time.perf_counter()
            c = ResponseCoefficients.of(rao, modes, 0.0, 10.0)
            coefficient_s.append(time.perf_counter() - start)
            kept = c.real.shape[1]
            start = time.perf_counter()
            for i in range(10):
                response(c, (10.0 * i / 24, 0.0), i / 24 + r)
            motion_s.append((time.perf_counter() - start) / 10)
            start = time.perf_counter()
            stage.on_grid(grid, 1.0 + r / 24)
            ocean_s.append(time.perf_counter() - start)
        once, per, sea = (statistics.median(x) for x in (coefficient_s, motion_s, ocean_s))
        print(
            f"| {cells} | {len(modes):,} | {kept:,} | {once * 1e3:.0f} ms | {per * 1e3:.1f} ms "
            f"| {sea * 1e3:.0f} ms | {per / sea:.3f} |"
        )


if __name__ == "__main__":
    main()
