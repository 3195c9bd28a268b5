"""A round-trip test base every writer's tests inherit: write frames, read them back, compare.

A subclass says which outputs its scenario turns on (``outputs``), how to
read a written frame back (``read_back``) and what must hold
(``compare``). The frames are synthetic, with every field different, so a
swapped axis or channel shows.
"""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import pytest

from shipwake_cli.frame import Frame, OceanTileFields, ShipState, SprayParticles, SurfaceFields
from shipwake_cli.io.context import RunContext
from shipwake_cli.io.writers import WRITERS
from shipwake_cli.scenario.loader import load_scenario
from shipwake_cli.scenario.model import Scenario

BASE_SCENARIO = """\
version: 1
seed: 3
time: {{fps: 24, frames: {frames}, start_frame: {start}}}
domain: {{center: [10.0, -20.0], size: [64.0, 48.0], cell: 4.0}}
ocean: {{tile_size: 40.0, tile_cells: 16}}
ships:
  - {{name: alpha, type: speedboat, track: {{start: [0.0, 0.0], heading: 30.0, speed: 5.0}}}}
  - {{name: bravo, type: custom, length: 40.0, beam: 8.0, draft: 3.0,
     track: {{start: [5.0, 5.0], heading: 200.0, speed: 3.0}}}}
spray: {{enabled: true}}
outputs:
{outputs}
"""


def make_scenario(tmp_path: Path, outputs: str, frames: int = 4, start: int = 1) -> Scenario:
    """A small scenario with the given ``outputs:`` block (YAML, indented by two)."""
    text = BASE_SCENARIO.format(frames=frames, start=start, outputs=textwrap.indent(outputs, "  "))
    path = tmp_path / "scenario.yaml"
    path.write_text(text)
    return load_scenario(path)


def synthetic_surface(grid: Any, frame: int) -> SurfaceFields:
    """Distinct, frame-dependent fields (metres; foam in 0..1)."""
    x, y = grid.mesh_m()
    t = 0.1 * frame
    height = 0.8 * np.sin(0.2 * x + t) * np.cos(0.15 * y)
    wake = 0.3 * np.exp(-((x - 10.0) ** 2 + (y + 20.0) ** 2) / 200.0) * (1 + t)
    dx = 0.25 * np.cos(0.2 * x + t)
    dy = -0.15 * np.sin(0.1 * y - t)
    foam = np.clip(0.5 + 0.5 * np.sin(0.3 * x - y * 0.05 + t), 0, 1)
    return SurfaceFields(*(a.astype(np.float32) for a in (height + wake, wake, dx, dy, foam)))


def synthetic_spray(ship: str, frame: int, seed: int) -> SprayParticles:
    """A droplet set whose size changes per frame; ids stable (id k is born at frame k // 3)."""
    n = 3 * frame + seed
    ids = np.arange(seed * 1000, seed * 1000 + n, dtype=np.int64)
    rng = np.random.default_rng(seed * 100 + frame)
    return SprayParticles(
        ship,
        ids,
        rng.normal(0, 5, (n, 3)).astype(np.float32) + np.float32([0, 0, 2]),
        rng.normal(0, 2, (n, 3)).astype(np.float32),
        rng.uniform(0.01, 0.05, n).astype(np.float32),
    )


def synthetic_tile(frame: int, size_m: float = 40.0, n: int = 16) -> OceanTileFields:
    """Periodic tile fields at the tile's cell centres ([i, j] at y = (i + 1/2) d,
    x = (j + 1/2) d), as :class:`OceanTileFields` holds them."""
    d = size_m / n
    centres = (np.arange(n) + 0.5) * d
    y, x = np.meshgrid(centres, centres, indexing="ij")
    k = 2 * np.pi / size_m
    h = np.sin(k * x + 0.1 * frame) + 0.5 * np.cos(2 * k * y)
    dx = 0.3 * np.cos(k * x)
    dy = 0.2 * np.sin(k * y)
    foam = np.clip(h / 2 + 0.5, 0, 1)
    normal = np.stack([-k * np.cos(k * x), k * np.sin(2 * k * y), np.ones_like(x)], -1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    f32 = np.float32
    return OceanTileFields(
        size_m, h.astype(f32), dx.astype(f32), dy.astype(f32), foam.astype(f32), normal.astype(f32)
    )


def synthetic_frame(scenario: Scenario, number: int) -> Frame:
    grid = scenario.domain.grid()
    ships = (
        ShipState("alpha", (1.0 + number, 2.0), 0.3 + 0.05 * number, (5.0, 1.0)),
        ShipState("bravo", (-4.0, 3.0 - number), -2.0, (0.0, -3.0)),
    )
    spray = (synthetic_spray("alpha", number, 1), synthetic_spray("bravo", number, 2))
    return Frame(
        number,
        scenario.time.time_s(number),
        grid,
        synthetic_surface(grid, number),
        ships,
        spray,
        {"ocean": "simulated"},
        synthetic_tile(number),
    )


class WriterRoundTrip:
    """Inherit, set ``outputs`` and the writer ``kind``, implement read_back and compare."""

    kind: ClassVar[str]
    outputs: ClassVar[str]
    frames: ClassVar[int] = 4

    @pytest.fixture
    def written(self, tmp_path: Path) -> tuple[RunContext, dict[int, Frame], list]:
        scenario = make_scenario(tmp_path, self.outputs, frames=self.frames)
        outdir = tmp_path / "out"
        ctx = RunContext(scenario, outdir, tuple(scenario.time.frame_numbers))
        writer = WRITERS[self.kind](ctx)
        frames = {f: synthetic_frame(scenario, f) for f in ctx.frames}
        files = []
        for f in ctx.frames:
            files += writer.write_frame(frames[f])
        files += writer.finish()
        return ctx, frames, files

    def read_back(self, ctx: RunContext, frame: int) -> Any:
        raise NotImplementedError

    def compare(self, original: Frame, read: Any, ctx: RunContext) -> None:
        raise NotImplementedError

    def test_roundtrip(self, written: tuple[RunContext, dict[int, Frame], list]) -> None:
        ctx, frames, _ = written
        for number, frame in frames.items():
            self.compare(frame, self.read_back(ctx, number), ctx)

    def test_files_recorded_exist_with_their_hash(self, written) -> None:
        from shipwake_cli.digest import sha256_file

        ctx, _, files = written
        assert files
        for f in files:
            assert sha256_file(ctx.outdir / f.path) == f.sha256
        leftovers = [p for p in ctx.outdir.rglob(".*") if ".tmp" in p.name]
        assert not leftovers

    def test_every_frame_is_done(self, written) -> None:
        ctx, _, _ = written
        writer = WRITERS[self.kind](ctx)
        assert all(writer.frame_is_done(f) for f in ctx.frames)
