"""Writers: take computed frames, put files in place atomically, report what they wrote.

Every writer follows :class:`Writer`; the run loop knows no format. A writer
is registered in :data:`WRITERS` under its ``outputs:`` key and built from the
:class:`~shipwake_cli.io.context.RunContext`; it is used only when its output
is enabled. Writers import what they share (the context, ``record``) from
:mod:`shipwake_cli.io.context`, never from this registry, which imports them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from shipwake_cli.frame import Frame
from shipwake_cli.io import exr
from shipwake_cli.io.context import RunContext, frame_path, record
from shipwake_cli.io.manifest import WrittenFile


class Writer(Protocol):
    """The interface every output format implements."""

    kind: str

    def planned_files(self) -> list[str]:
        """Paths (relative to the output folder) this run will write."""
        ...

    def frame_files(self, frame: int) -> list[str]:
        """The per-frame files of ``frame`` (relative paths); [] for whole-run formats."""
        ...

    def frame_is_done(self, frame: int) -> bool:
        """For --resume: this frame's files exist, decode cleanly and carry this scenario."""
        ...

    def needs_all_frames(self) -> bool:
        """True if the writer must see every frame even when --resume skips some."""
        ...

    def write_frame(self, frame: Frame) -> list[WrittenFile]:
        """Write (or keep in memory) one frame; return the files it finished."""
        ...

    def finish(self) -> list[WrittenFile]:
        """Write what is left once every frame was seen; return those files."""
        ...


def reads_frames(writer: Writer) -> bool:
    """Whether the writer needs the run to compute frames for it.

    A writer that makes its files from the scenario alone (the motion tables)
    says ``reads_frames() -> False`` (an optional method): a run whose writers
    are all such computes no surface at all. It is still handed every frame
    the run computes for the others, and may use what those hold.
    """
    method = getattr(writer, "reads_frames", None)
    return True if method is None else bool(method())


def shared_files(writer: Writer) -> list[str]:
    """Whole-run files that runs of one scenario over different frames all rewrite.

    Farm tasks writing frame ranges into one folder each rewrite these (the
    Blender layout's grid.json, the value-clip stage), so finding them is no
    reason to refuse a run; writers list them in an optional ``shared_files()``.
    """
    method = getattr(writer, "shared_files", None)
    return list(method()) if method is not None else []


class ExrWriter:
    """One EXR per frame: channels height, wake, dx, dy, foam; shipwake header attributes."""

    kind = "exr"

    def __init__(self, ctx: RunContext) -> None:
        self.ctx = ctx
        self.spec = ctx.scenario.outputs.exr

    def path_of(self, frame: int) -> str:
        return frame_path(self.spec.path, frame)

    def planned_files(self) -> list[str]:
        return [self.path_of(f) for f in self.ctx.frames]

    def frame_files(self, frame: int) -> list[str]:
        return [self.path_of(frame)]

    def frame_is_done(self, frame: int) -> bool:
        path = self.ctx.outdir / self.path_of(frame)
        try:
            image = exr.from_bytes(path.read_bytes())
        except Exception:
            return False
        return (
            image.header.get("shipwake:scenario") == self.ctx.scenario.scenario_hash
            and image.header.get("shipwake:version") == self.ctx.version
            and image.header.get("shipwake:frame") == frame
            and set(image.channels) == set(exr.expected_channels())
        )

    def needs_all_frames(self) -> bool:
        return False

    def write_frame(self, frame: Frame) -> list[WrittenFile]:
        image = exr.encode_frame(
            frame,
            self.ctx.version,
            self.ctx.scenario.scenario_hash,
            self.spec.half,
            self.spec.compression,
        )
        rel = self.path_of(frame.frame)
        return [record(self.ctx.outdir, rel, exr.to_bytes(image), self.kind, frame.frame)]

    def finish(self) -> list[WrittenFile]:
        return []


def _usd_writer(ctx: RunContext) -> Writer:
    from shipwake_cli.io.usd import UsdWriter  # pxr is imported only when USD is written

    return UsdWriter(ctx)


def _exr_writer(ctx: RunContext) -> Writer:
    if ctx.scenario.outputs.exr.layout == "blender":
        from shipwake_cli.io.blender_exr import BlenderExrWriter

        return BlenderExrWriter(ctx)
    return ExrWriter(ctx)


def _motion_writer(ctx: RunContext) -> Writer:
    from shipwake_cli.io.motion_table import MotionTableWriter

    return MotionTableWriter(ctx)


WRITERS: dict[str, Callable[[RunContext], Writer]] = {
    "exr": _exr_writer,
    "usd": _usd_writer,
    "motion": _motion_writer,
}
"""Writer factories by ``outputs:`` key."""


def register(kind: str, factory: Callable[[RunContext], Writer]) -> None:
    """Add an output format."""
    WRITERS[kind] = factory


def enabled_writers(ctx: RunContext) -> list[Writer]:
    """The writers of the enabled outputs."""
    outputs = ctx.scenario.outputs
    kinds = ("exr", "usd", "motion")
    return [WRITERS[kind](ctx) for kind in kinds if getattr(outputs, kind).enabled]
