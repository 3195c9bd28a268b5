"""``OUTDIR/manifest.json``: what a run wrote, so a pipeline can check it.

It records the scenario hash, the tool version, the seed, the frames whose
outputs are complete, and every file with its size and SHA-256. Runs that
write different frame ranges into one folder (render-farm tasks) merge their
entries under a lock; the manifest holds no timestamps, so the same outputs
give the same manifest bytes.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
from collections.abc import Iterable, Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from shipwake_cli.faults import reported
from shipwake_cli.io.atomic import write_bytes_atomic

MANIFEST_NAME = "manifest.json"
LOCK_NAME = ".shipwake.lock"
FORMAT = "shipwake-manifest"
FORMAT_VERSION = 1


@dataclass(frozen=True)
class WrittenFile:
    """One output file: ``path`` relative to the output folder, POSIX separators."""

    path: str
    kind: str
    size: int
    sha256: str
    frame: int | None = None


@dataclass(frozen=True)
class Manifest:
    shipwake_version: str
    scenario_hash: str
    scenario: str
    seed: int
    fps: float
    start_frame: int
    frame_count: int
    frames: tuple[int, ...]
    files: tuple[WrittenFile, ...]

    def to_json(self) -> bytes:
        body: dict[str, Any] = {"format": FORMAT, "format_version": FORMAT_VERSION}
        body.update(asdict(self))
        body["frames"] = list(self.frames)
        body["files"] = [asdict(f) for f in self.files]
        return (json.dumps(body, indent=2, sort_keys=False) + "\n").encode("utf-8")

    @classmethod
    def from_json(cls, data: bytes) -> Manifest:
        body = json.loads(data)
        if body.get("format") != FORMAT:
            raise ValueError("not a shipwake manifest")
        files = tuple(WrittenFile(**f) for f in body["files"])
        fields = {k: body[k] for k in cls.__dataclass_fields__ if k not in ("files", "frames")}
        return cls(**fields, frames=tuple(body["frames"]), files=files)

    def file(self, path: str) -> WrittenFile | None:
        return next((f for f in self.files if f.path == path), None)


def read_manifest(outdir: Path) -> Manifest | None:
    """The manifest in ``outdir``, or None if there is none or it does not parse."""
    path = outdir / MANIFEST_NAME
    try:
        return Manifest.from_json(path.read_bytes())
    except (OSError, ValueError, KeyError, TypeError):
        return None


@contextlib.contextmanager
def locked(outdir: Path) -> Iterator[None]:
    """An exclusive lock on the output folder while its manifest is read and replaced."""
    with reported(outdir / LOCK_NAME):
        outdir.mkdir(parents=True, exist_ok=True)
        fh = (outdir / LOCK_NAME).open("a")
    with fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def merge(base: Manifest | None, new: Manifest, complete_frames: Iterable[int]) -> Manifest:
    """``new`` with ``base``'s entries kept where they are for the same scenario and version.

    complete_frames : frames whose every per-frame output is in place after this run
    """
    files: dict[str, WrittenFile] = {}
    frames = set(complete_frames)
    same = (
        base is not None
        and base.scenario_hash == new.scenario_hash
        and base.shipwake_version == new.shipwake_version
    )
    if same and base is not None:
        files.update({f.path: f for f in base.files})
        frames.update(base.frames)
    files.update({f.path: f for f in new.files})
    ordered = tuple(sorted(files.values(), key=lambda f: (f.frame is None, f.frame or 0, f.path)))
    return Manifest(**{**asdict(new), "frames": tuple(sorted(frames)), "files": ordered})


def write_manifest(outdir: Path, new: Manifest, complete_frames: Iterable[int]) -> Manifest:
    """Merge ``new`` into the folder's manifest under the lock and replace it atomically."""
    with locked(outdir):
        merged = merge(read_manifest(outdir), new, complete_frames)
        write_bytes_atomic(outdir / MANIFEST_NAME, merged.to_json())
    return merged


def replace_files(
    outdir: Path, written: Iterable[WrittenFile], removed: Iterable[str]
) -> Manifest | None:
    """Record ``written`` and forget ``removed`` in the folder's manifest (None if it has none)."""
    gone = set(removed)
    with locked(outdir):
        base = read_manifest(outdir)
        if base is None:
            return None
        files = {f.path: f for f in base.files if f.path not in gone}
        files.update({f.path: f for f in written})
        ordered = tuple(
            sorted(files.values(), key=lambda f: (f.frame is None, f.frame or 0, f.path))
        )
        new = Manifest(**{**asdict(base), "frames": base.frames, "files": ordered})
        write_bytes_atomic(outdir / MANIFEST_NAME, new.to_json())
    return new
