"""What a writer knows about the run, and how it puts a file in place and describes it.

Shared by every writer (:mod:`shipwake_cli.io.writers` registers them); kept
apart from the registry so that the writers do not import the module that
imports them.
"""

from __future__ import annotations

import functools
import hashlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import fileseq

from shipwake_cli import __version__
from shipwake_cli.digest import sha256_file
from shipwake_cli.frame import HullMesh, ShipState
from shipwake_cli.io.atomic import write_bytes_atomic
from shipwake_cli.io.manifest import WrittenFile
from shipwake_cli.scenario.model import Scenario

ShipStates = Callable[[float], tuple[ShipState, ...]]
"""ship_states(t_s) -> every ship's state at that time (the run's own motion model)."""


@dataclass(frozen=True)
class RunContext:
    """What a writer knows about the run.

    frames : the frames this run computes, ascending
    hulls : hull meshes by ship name (ship frame, see :class:`HullMesh`); a ship
        without an entry gets a proxy hull of its length, beam and draught
    task : this is one task of a run spread over processes
        (:mod:`shipwake_cli.pipeline.distributed`): write each frame's files
        only; the run's client writes the whole-run files from them
    ship_states : the ships' states at any time, for a writer that covers frames
        the run did not compute (the motion tables); None: no such writer runs
    """

    scenario: Scenario
    outdir: Path
    frames: tuple[int, ...]
    version: str = __version__
    hulls: Mapping[str, HullMesh] = field(default_factory=dict)
    task: bool = False
    ship_states: ShipStates | None = field(default=None, compare=False)


def frame_path(pattern: str, frame: int) -> str:
    """``exr/ocean.####.exr`` at frame 7 -> ``exr/ocean.0007.exr`` (one digit per #)."""
    return _sequence(pattern).frame(frame)


@functools.lru_cache(maxsize=64)
def _sequence(pattern: str) -> fileseq.FileSequence:
    """The parsed pattern (fileseq's parser takes milliseconds, holding the GIL)."""
    return fileseq.FileSequence(pattern, pad_style=fileseq.PAD_STYLE_HASH1)


def describe(outdir: Path, rel: str, kind: str, frame: int | None) -> WrittenFile:
    """Describe a file already in place (for frames --resume keeps)."""
    path = outdir / rel
    return WrittenFile(rel, kind, path.stat().st_size, sha256_file(path), frame)


def record(outdir: Path, rel: str, data: bytes, kind: str, frame: int | None) -> WrittenFile:
    """Write ``data`` to ``outdir/rel`` atomically and describe it."""
    write_bytes_atomic(outdir / rel, data)
    return WrittenFile(rel, kind, len(data), hashlib.sha256(data).hexdigest(), frame)
