"""``shipwake check OUTDIR``: re-read every output a run recorded and say what is wrong.

Pure functions: each returns a list of :class:`Failure` records (the file,
relative to the output folder, and what is wrong with it); nothing prints.
What is checked:

* the manifest parses; every frame of the scenario is listed as complete;
* every file in the manifest exists with the recorded size and SHA-256;
* every per-frame file family (``exr/ocean.####.exr``, ``blender/world/disp_####.exr``,
  ``scene.clips/scene.####.usdc``) has a file for every complete frame;
* each EXR decodes fully, has the expected channels (height, wake, dx, dy,
  foam; or R, G, B, A in the blender layout), one of the compressions of
  ``outputs.exr.compression``, the shipwake
  header attributes of this scenario, version and frame, and no NaN or Inf;
* each USD stage passes :mod:`shipwake_cli.check_usd` (UsdValidation and the
  animated-data checks it skips) and carries this scenario's hash; each
  per-frame USD layer opens and is stamped with its frame;
* each motion table (``outputs.motion``) parses, has the documented columns,
  one row per frame of the scenario in order, each row's time
  ``(frame - start_frame) / fps``, and only finite numbers.
"""

from __future__ import annotations

import re
import time
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any

import numpy as np

from shipwake_cli.digest import sha256_file
from shipwake_cli.frame import SURFACE_CHANNELS
from shipwake_cli.io import exr
from shipwake_cli.io.manifest import MANIFEST_NAME, Manifest, WrittenFile
from shipwake_cli.pipeline.frames import parse_frames_between

BLENDER_CHANNELS = ("A", "B", "G", "R")
BLENDER_MAP = re.compile(r"^(disp|normal|foam)_-?\d+\.exr$")
USD_SUFFIXES = (".usd", ".usda", ".usdc")


@dataclass(frozen=True)
class Failure:
    """One thing wrong: ``file`` relative to the output folder."""

    file: str
    problem: str

    def __str__(self) -> str:
        return f"{self.file}: {self.problem}"


@dataclass
class CheckReport:
    outdir: Path
    failures: list[Failure] = field(default_factory=list)
    files_checked: int = 0
    frames: int = 0
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.failures

    def to_json(self) -> dict[str, Any]:
        return {
            "ok": self.ok,
            "outdir": str(self.outdir),
            "files_checked": self.files_checked,
            "frames": self.frames,
            "seconds": round(self.seconds, 3),
            "failures": [asdict(f) for f in self.failures],
        }


def load_manifest(outdir: Path) -> tuple[Manifest | None, list[Failure]]:
    path = outdir / MANIFEST_NAME
    if not path.is_file():
        return None, [Failure(MANIFEST_NAME, "missing: no shipwake run recorded here")]
    try:
        return Manifest.from_json(path.read_bytes()), []
    except (ValueError, KeyError, TypeError) as exc:
        return None, [Failure(MANIFEST_NAME, f"does not parse: {exc}")]


def check_hashes(outdir: Path, files: tuple[WrittenFile, ...]) -> list[Failure]:
    """Each recorded file exists with its size and SHA-256."""
    out = []
    for f in files:
        path = outdir / f.path
        if not path.is_file():
            out.append(Failure(f.path, "missing"))
        elif path.stat().st_size != f.size:
            out.append(Failure(f.path, f"size {path.stat().st_size} bytes, recorded {f.size}"))
        elif sha256_file(path) != f.sha256:
            out.append(Failure(f.path, "SHA-256 differs from the manifest (edited?)"))
    return out


def _family(rel: str, frame: int) -> tuple[str, int] | None:
    """``exr/ocean.0007.exr`` at frame 7 -> (``exr/ocean.{}.exr``, 4): the frame's digit run."""
    p = PurePosixPath(rel)
    runs = list(re.finditer(r"-?\d+", p.name))
    for m in reversed(runs):
        if int(m.group()) == frame:
            name = p.name[: m.start()] + "{}" + p.name[m.end() :]
            return str(p.with_name(name)), len(m.group().lstrip("-"))
    return None


def check_frames(manifest: Manifest, wanted: Sequence[int] | None = None) -> list[Failure]:
    """The wanted frames (default: every scenario frame) complete, and every
    per-frame family has a file for every complete frame."""
    out = []
    if wanted is None:
        wanted = range(manifest.start_frame, manifest.start_frame + manifest.frame_count)
    missing = sorted(set(wanted) - set(manifest.frames))
    if missing:
        shown = ", ".join(map(str, missing[:5])) + (" ..." if len(missing) > 5 else "")
        out.append(Failure(MANIFEST_NAME, f"{len(missing)} frames not complete: {shown}"))
    families: dict[tuple[str, int], set[int]] = defaultdict(set)
    for f in manifest.files:
        if f.frame is not None and (key := _family(f.path, f.frame)) is not None:
            families[key].add(f.frame)
    for (pattern, width), have in sorted(families.items()):
        for frame in sorted(set(manifest.frames) - have):
            digits = f"{'-' if frame < 0 else ''}{abs(frame):0{width}d}"
            out.append(Failure(pattern.format(digits), f"missing: frame {frame} has no file"))
    return out


def check_exr(outdir: Path, f: WrittenFile, manifest: Manifest) -> list[Failure]:
    """Decodes fully; channels, header, compression as written; finite pixels."""
    try:
        image = exr.from_bytes((outdir / f.path).read_bytes())
    except Exception as exc:
        return [Failure(f.path, f"does not decode: {type(exc).__name__}: {exc}")]
    blender = BLENDER_MAP.match(PurePosixPath(f.path).name) is not None
    expected = BLENDER_CHANNELS if blender else tuple(sorted(SURFACE_CHANNELS))
    out = []
    if tuple(sorted(image.channels)) != expected:
        out.append(Failure(f.path, f"channels {sorted(image.channels)}, expected {list(expected)}"))
    head = image.header
    wanted = {
        "shipwake:scenario": manifest.scenario_hash,
        "shipwake:version": manifest.shipwake_version,
        "shipwake:frame": f.frame,
    }
    for key, value in wanted.items():
        if head.get(key) != value:
            out.append(Failure(f.path, f"header {key} is {head.get(key)!r}, expected {value!r}"))
    if head.get("compression") not in exr.COMPRESSIONS:
        allowed = ", ".join(exr.COMPRESSIONS)
        out.append(Failure(f.path, f"compression is not one shipwake writes ({allowed})"))
    for name, pixels in image.channels.items():
        bad = int(np.count_nonzero(~np.isfinite(pixels)))
        if bad:
            out.append(Failure(f.path, f"channel {name} has {bad} NaN or Inf pixels"))
        if blender and pixels.dtype != np.float16:
            out.append(Failure(f.path, f"channel {name} is {pixels.dtype}, expected half"))
    return out


def check_usd_file(outdir: Path, f: WrittenFile, manifest: Manifest) -> list[Failure]:
    """A stage: check_usd on the composed stage; a per-frame layer: opens, right stamp."""
    from shipwake_cli import check_usd
    from shipwake_cli.io import usd_clips
    from shipwake_cli.io.usd import read_stamp

    path = outdir / f.path
    stamp = read_stamp(str(path))
    if stamp is None:
        return [Failure(f.path, "does not open as a shipwake USD layer")]
    if stamp.get("scenario_hash") != manifest.scenario_hash:
        return [Failure(f.path, "customLayerData scenario_hash is not this run's")]
    if stamp.get("role") == "clip":
        ok = f.frame is not None and str(stamp.get("frames")) == str(f.frame)
        return [] if ok else [Failure(f.path, f"stamped {stamp.get('frames')}, not {f.frame}")]
    try:
        stage = usd_clips.open_fresh(path)
    except Exception as exc:
        return [Failure(f.path, f"does not open: {exc}")]
    return [Failure(f.path, problem) for problem in check_usd.check_stage(stage)]


def check_motion_table(outdir: Path, f: WrittenFile, manifest: Manifest) -> list[Failure]:
    """Columns, one row per scenario frame in order with its time, finite numbers."""
    from shipwake_cli.io.motion_table import COLUMNS, decode_table

    try:
        header, rows = decode_table((outdir / f.path).read_bytes())
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        return [Failure(f.path, f"does not parse as a motion table: {exc}")]
    if tuple(header) != COLUMNS:
        return [Failure(f.path, f"columns {header}, expected {list(COLUMNS)}")]
    frames = np.arange(manifest.start_frame, manifest.start_frame + manifest.frame_count)
    if len(rows) != len(frames) or not np.array_equal(rows[:, 0], frames):
        return [Failure(f.path, f"{len(rows)} rows, not one per frame {frames[0]}-{frames[-1]}")]
    out = []
    times = (frames - manifest.start_frame) / manifest.fps
    if np.abs(rows[:, 1] - times).max() > 1e-9 * max(1.0, float(times[-1])):
        out.append(Failure(f.path, "t_s is not (frame - start_frame) / fps"))
    bad = int(np.count_nonzero(~np.isfinite(rows)))
    if bad:
        out.append(Failure(f.path, f"{bad} values are NaN or infinite"))
    return out


def _is_companion(rel: str) -> bool:
    name = PurePosixPath(rel).name
    return ".topology." in name or ".manifest." in name


def check_contents(outdir: Path, manifest: Manifest, skip: set[str]) -> list[Failure]:
    out = []
    for f in manifest.files:
        if f.path in skip:
            continue
        suffix = PurePosixPath(f.path).suffix.lower()
        if suffix == ".exr":
            out += check_exr(outdir, f, manifest)
        elif suffix in USD_SUFFIXES and not _is_companion(f.path):
            out += check_usd_file(outdir, f, manifest)
        elif suffix == ".csv" and f.kind == "motion":
            out += check_motion_table(outdir, f, manifest)
    return out


def check_outdir(outdir: Path, frames: str | None = None) -> CheckReport:
    """Every check on the outputs in ``outdir``.

    frames : a frame range (``1-50``): only these frames must be complete
        (default: every frame of the scenario); every file recorded is checked
    """
    start = time.perf_counter()
    report = CheckReport(outdir)
    manifest, failures = load_manifest(outdir)
    report.failures += failures
    if manifest is not None:
        first, last = manifest.start_frame, manifest.start_frame + manifest.frame_count - 1
        wanted = None if frames is None else parse_frames_between(frames, first, last)
        report.frames = len(manifest.frames)
        report.files_checked = len(manifest.files)
        hashes = check_hashes(outdir, manifest.files)
        report.failures += hashes
        report.failures += check_frames(manifest, wanted)
        missing = {f.file for f in hashes if f.problem == "missing"}
        report.failures += check_contents(outdir, manifest, missing)
    report.seconds = time.perf_counter() - start
    return report
