"""The frame loop: compute frames in order and hand each to its writers.

Frame k is written on one background thread while frame k + 1 is computed,
so encoding (EXR's ZIP, USD crate) overlaps the simulation. The encoders
release the GIL, so on two or more cores the two run at once. At most one
frame waits to be written, so memory holds two frames, never more. Writers
see the frames in order, from a single thread, exactly as before: the bytes
written do not change. A writer's exception is raised in the caller, after
the frame being computed alongside has finished.

The writer stages' seconds (``exr``, ``usd``) are measured on the writer
thread, so with the overlap the stages add up to more than the wall time.
Each write runs in a copy of the caller's context, so context variables
(the temp-file tag of a distributed task) hold there as they do here.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from concurrent.futures import Future, ThreadPoolExecutor
from contextvars import copy_context

from shipwake_cli.frame import Frame
from shipwake_cli.io.manifest import WrittenFile
from shipwake_cli.io.writers import Writer
from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.timing import StageTimer

WritersOf = Callable[[int], list[Writer]]
"""writers_of(frame_number): the writers that are handed that frame"""

Written = tuple[list[WrittenFile], dict[str, float]]


def _write(frame: Frame, writers: list[Writer]) -> Written:
    """Hand ``frame`` to ``writers`` in order (on the writer thread)."""
    files: list[WrittenFile] = []
    seconds: dict[str, float] = {}
    for writer in writers:
        start = time.perf_counter()
        files.extend(writer.write_frame(frame))
        seconds[writer.kind] = seconds.get(writer.kind, 0.0) + time.perf_counter() - start
    return files, seconds


def compute_and_write(
    computer: FrameComputer,
    numbers: Iterable[int],
    writers_of: WritersOf,
    timer: StageTimer,
    *,
    after_frame: Callable[[int], None] | None = None,
) -> list[WrittenFile]:
    """Compute ``numbers`` in order, writing each frame while the next is computed.

    after_frame : called with the count of frames written so far, after each
        frame's files are in place (progress bars, fault injection)
    Returns the files written, in frame order.
    """
    files: list[WrittenFile] = []
    done = 0

    def collect(pending: Future[Written]) -> None:
        nonlocal done
        written, seconds = pending.result()
        files.extend(written)
        timer.add(seconds)
        done += 1
        if after_frame is not None:
            after_frame(done)

    pending: Future[Written] | None = None
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="shipwake-writer") as pool:
        for number in numbers:
            frame = computer.compute(number)
            if pending is not None:
                collect(pending)
            pending = pool.submit(copy_context().run, _write, frame, writers_of(number))
        if pending is not None:
            collect(pending)
    return files
