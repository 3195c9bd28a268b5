"""Memory estimate for a run, checked before anything is allocated.

The estimate counts what one frame holds at its peak (the output fields, the
working arrays of the ocean sampling and the wake splat), the frames waiting
to be written, the EXR encoder's copy when EXR is written, the ocean tile's
spectra, and what a single USD stage holds in memory over the frames a run
writes (nothing with value clips or without USD). It is deliberately on the
high side. ``shipwake validate`` counts every frame of the scenario;
``shipwake run`` only the frames it writes (``--frames``) and only the
formats it writes. ``SHIPWAKE_MEMORY_LIMIT`` (bytes, or with a KiB/MiB/GiB
suffix) replaces the machine's available memory as the limit, for farms that
give each task a fixed share.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass

import psutil

BYTES_PER_CELL_PER_FRAME = 140
"""Peak working bytes per grid cell while a frame is computed."""

EXR_BYTES_PER_CELL = 20
"""The EXR encoder's copy of a frame: five float32 channels per cell."""

FRAMES_WAITING = 2
"""Frames computed and waiting to be written, at most (the frame loop's queue)."""

WAITING_BYTES_PER_CELL = 20
"""Each waiting frame past the first (which the working bytes include): five float32 channels."""

BYTES_PER_TILE_CELL = 96
"""Bytes per ocean-tile cell: h0, omega, wavenumbers and the transforms' buffers."""

USD_BYTES_PER_CELL_PER_FRAME = 36
"""An in-memory USD stage keeps points, normals and two primvars for every frame."""

_UNITS = {"": 1, "b": 1, "kib": 2**10, "mib": 2**20, "gib": 2**30, "tib": 2**40}


@dataclass(frozen=True)
class MemoryEstimate:
    frame_bytes: int
    tile_bytes: int
    usd_bytes: int

    @property
    def total_bytes(self) -> int:
        return self.frame_bytes + self.tile_bytes + self.usd_bytes


def estimate(
    cells: int,
    tile_cells: int,
    frames: int,
    usd_in_memory: bool,
    extra_per_cell: int = 0,
    *,
    exr: bool = True,
) -> MemoryEstimate:
    """Peak bytes for a grid of ``cells`` cells, an ocean tile and ``frames`` frames.

    frames : the frames a single in-memory USD stage holds (those the run writes)
    usd_in_memory : a single USD stage is written (not value clips, not off)
    exr : EXR files are written
    """
    usd = USD_BYTES_PER_CELL_PER_FRAME * cells * frames if usd_in_memory else 0
    per_cell = BYTES_PER_CELL_PER_FRAME + extra_per_cell + (EXR_BYTES_PER_CELL if exr else 0)
    per_cell += WAITING_BYTES_PER_CELL * (FRAMES_WAITING - 1)
    return MemoryEstimate(per_cell * cells, BYTES_PER_TILE_CELL * tile_cells * tile_cells, usd)


def available_bytes() -> int:
    """The memory a run may use: ``SHIPWAKE_MEMORY_LIMIT`` or what the machine has free."""
    limit = os.environ.get("SHIPWAKE_MEMORY_LIMIT", "").strip().lower().replace(" ", "")
    if limit:
        match = re.fullmatch(r"(\d+(?:\.\d+)?)([kmgt]?i?b?)", limit)
        if match:
            unit = match.group(2)
            unit = unit if unit.endswith("b") or not unit else unit + "b"
            unit = unit.replace("kb", "kib").replace("mb", "mib").replace("gb", "gib")
            return int(float(match.group(1)) * _UNITS.get(unit.replace("tb", "tib"), 1))
    return int(psutil.virtual_memory().available)


def human_bytes(n: float) -> str:
    """1.5 GiB style."""
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if abs(n) < 1024 or unit == "PiB":
            return f"{n:.1f} {unit}" if unit != "B" else f"{int(n)} B"
        n /= 1024
    return f"{n:.1f} PiB"
