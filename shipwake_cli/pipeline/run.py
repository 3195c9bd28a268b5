"""Run a scenario: plan the frames, compute them in order, hand them to the writers.

Nothing here prints: progress goes to a callback the CLI provides, and the
result is a :class:`RunReport`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from shipwake_cli import __version__
from shipwake_cli.errors import UsageError
from shipwake_cli.io.atomic import check_writable
from shipwake_cli.io.context import RunContext, describe
from shipwake_cli.io.manifest import (
    MANIFEST_NAME,
    Manifest,
    WrittenFile,
    read_manifest,
    write_manifest,
)
from shipwake_cli.io.writers import Writer, enabled_writers, reads_frames, shared_files
from shipwake_cli.pipeline.allocator import run_memory
from shipwake_cli.pipeline.compute import FrameComputer, simulated_parts
from shipwake_cli.pipeline.frame_loop import compute_and_write
from shipwake_cli.pipeline.motion_stage import scenario_ship_states
from shipwake_cli.pipeline.ships import writer_hulls
from shipwake_cli.pipeline.timing import StageTimer
from shipwake_cli.scenario.model import Scenario

Progress = Callable[[int, int], None]
"""progress(frames_done, frames_total)"""

MODES = ("new", "overwrite", "resume")


@dataclass(frozen=True)
class RunPlan:
    """What a run will do.

    frames : the frames asked for; compute : the frames that will be computed;
    write : per writer kind, the frames it writes
    """

    scenario: Scenario
    outdir: Path
    frames: tuple[int, ...]
    compute: tuple[int, ...]
    skipped: tuple[int, ...]
    writers: tuple[Writer, ...]
    write: dict[str, frozenset[int]] = field(default_factory=dict)


@dataclass
class RunReport:
    """What a run did (``--json`` prints this)."""

    outdir: Path
    frames_written: list[int]
    frames_skipped: list[int]
    files: list[WrittenFile]
    stage_seconds: dict[str, float]
    parts: dict[str, str]
    manifest: Manifest | None = None
    chunks: list[tuple[int, ...]] | None = None
    """The frame chunks of a run spread over processes (None for one process)."""


def _existing_outputs(scenario: Scenario, outdir: Path, writers: list[Writer]) -> list[str]:
    """Files this run would replace, and a manifest of another scenario.

    A manifest of the same scenario is fine: farm tasks write disjoint frame
    ranges into one folder and their entries merge. So are the whole-run
    files such tasks all rewrite (:func:`~shipwake_cli.io.writers.shared_files`),
    unless the folder's manifest is another scenario's.
    """
    other = False
    if (outdir / MANIFEST_NAME).exists():
        manifest = read_manifest(outdir)
        other = manifest is None or manifest.scenario_hash != scenario.scenario_hash
    shared = set() if other else {p for w in writers for p in shared_files(w)}
    paths = [p for w in writers for p in w.planned_files() if p not in shared]
    found = [p for p in paths if (outdir / p).exists()]
    if other:
        found.insert(0, MANIFEST_NAME)  # the reason: another scenario's run is here
    return found


def plan_run(scenario: Scenario, outdir: Path, frames: tuple[int, ...], mode: str) -> RunPlan:
    """Decide which frames to compute and write; refuse to overwrite without being told."""
    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}")
    if outdir.exists() and not outdir.is_dir():
        raise UsageError(f"-o {outdir}: exists and is not a folder")
    check_writable(outdir)
    ctx = RunContext(
        scenario,
        outdir,
        frames,
        hulls=writer_hulls(scenario),
        ship_states=scenario_ship_states(scenario),
    )
    writers = enabled_writers(ctx)
    if mode == "new":
        found = _existing_outputs(scenario, outdir, writers)
        if found:
            raise UsageError(
                f"-o {outdir}: already holds outputs ({found[0]}"
                f"{f' and {len(found) - 1} more' if len(found) > 1 else ''}); "
                "use --overwrite to replace them or --resume to finish them"
            )
    write: dict[str, frozenset[int]] = {}
    for w in writers:
        todo = [f for f in frames if mode != "resume" or not w.frame_is_done(f)]
        write[w.kind] = frozenset(todo) if reads_frames(w) else frozenset()
    needs_all = any(w.needs_all_frames() and write[w.kind] for w in writers)
    compute = (
        frames if needs_all else tuple(f for f in frames if any(f in s for s in write.values()))
    )
    skipped = tuple(f for f in frames if not any(f in s for s in write.values()))
    return RunPlan(scenario, outdir, frames, compute, skipped, tuple(writers), write)


def writes_frame(plan: RunPlan, writer: Writer, number: int) -> bool:
    """Whether ``writer`` is handed frame ``number`` (written, or held for a whole-run file;
    a writer that reads no frames is handed those computed for the others)."""
    return (
        number in plan.write[writer.kind] or writer.needs_all_frames() or not reads_frames(writer)
    )


def execute(plan: RunPlan, progress: Progress | None = None) -> RunReport:
    """Compute and write the planned frames; then the writers' final files and the manifest."""
    total = len(plan.compute)

    def writers_of(number: int) -> list[Writer]:
        return [w for w in plan.writers if writes_frame(plan, w, number)]

    def after_frame(done: int) -> None:
        if progress is not None:
            progress(done, total)

    timer = StageTimer()
    with run_memory() as set_up:
        computer = FrameComputer(plan.scenario, timer)
        set_up()
        files = compute_and_write(
            computer, plan.compute, writers_of, timer, after_frame=after_frame
        )
    return finish_run(plan, files, timer)


def finish_run(plan: RunPlan, files: list[WrittenFile], timer: StageTimer) -> RunReport:
    """After every frame: the writers' whole-run files, the kept frames, the manifest."""
    for writer in plan.writers:
        with timer.stage(writer.kind):
            files.extend(writer.finish())
    with timer.stage("resume"):
        files.extend(_kept_files(plan))
    with timer.stage("manifest"):
        manifest = _write_manifest(plan, files)
    return RunReport(
        plan.outdir,
        [f for f in plan.compute if any(f in s for s in plan.write.values())],
        list(plan.skipped),
        files,
        timer.as_dict(),
        simulated_parts(plan.scenario),
        manifest,
    )


def _kept_files(plan: RunPlan) -> list[WrittenFile]:
    """The per-frame files --resume kept, described for the manifest."""
    kept = []
    for writer in plan.writers:
        for f in plan.frames:
            if f not in plan.write[writer.kind]:
                kept.extend(
                    describe(plan.outdir, rel, writer.kind, f) for rel in writer.frame_files(f)
                )
    return kept


def _write_manifest(plan: RunPlan, files: list[WrittenFile]) -> Manifest:
    s = plan.scenario
    new = Manifest(
        shipwake_version=__version__,
        scenario_hash=s.scenario_hash,
        scenario=s.source.name,
        seed=s.seed,
        fps=s.time.fps,
        start_frame=s.time.start_frame,
        frame_count=s.time.frames,
        frames=(),
        files=tuple(files),
    )
    return write_manifest(plan.outdir, new, plan.frames)
