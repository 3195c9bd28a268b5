"""The frame loop: compute frames in order and hand each to its writers.

Frame k is written on background threads (one per writer) while the next
frames are computed, so encoding (EXR's ZIP, USD crate) overlaps the
simulation and the writers overlap each other. The encoders release the GIL,
so on two or more cores the two run at once. At most
``budget.FRAMES_WAITING`` frames wait to be written (two: a frame that
computes quickly and one that writes slowly then even out; the memory
estimate counts them), so memory holds three frames, never more. Each writer
sees the frames in order, from a thread of its own, exactly as before: the
bytes written do not change. A writer's exception is raised in the caller,
after the frame being computed alongside has finished; the frames handed to
the writers after the one that failed are not written.

The writer stages' seconds (``exr``, ``usd``) are measured on the writer
thread, so with the overlap the stages add up to more than the wall time.
Each write runs in a copy of the caller's context, so context variables
(the temp-file tag of a distributed task) hold there as they do here.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable, Iterable
from concurrent.futures import Future, ThreadPoolExecutor
from contextvars import copy_context

from shipwake_cli.budget import FRAMES_WAITING
from shipwake_cli.frame import Frame
from shipwake_cli.io.manifest import WrittenFile
from shipwake_cli.io.writers import Writer
from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.timing import StageTimer

WritersOf = Callable[[int], list[Writer]]
"""writers_of(frame_number): the writers that are handed that frame"""

Written = tuple[list[WrittenFile], dict[str, float]]


def _write_one(frame: Frame, writer: Writer, failed: threading.Event) -> Written:
    """Hand ``frame`` to one writer (on that writer's thread), unless a write has failed."""
    if failed.is_set():
        return [], {}
    start = time.perf_counter()
    try:
        files = writer.write_frame(frame)
    except BaseException:
        failed.set()
        raise
    return files, {writer.kind: time.perf_counter() - start}


def compute_and_write(
    computer: FrameComputer,
    numbers: Iterable[int],
    writers_of: WritersOf,
    timer: StageTimer,
    *,
    after_frame: Callable[[int], None] | None = None,
) -> list[WrittenFile]:
    """Compute ``numbers`` in order, writing each frame while the next is computed.

    Each writer has a thread of its own (EXR and USD encode side by side) and sees
    the frames in order from it; the files come back in frame order, writers in order.

    after_frame : called with the count of frames written so far, after each
        frame's files are in place (progress bars, fault injection)
    Returns the files written, in frame order.
    """
    files: list[WrittenFile] = []
    done = 0
    pools: dict[int, ThreadPoolExecutor] = {}
    failed = threading.Event()

    def collect(pending: list[Future[Written]]) -> None:
        nonlocal done
        results = [p.result() for p in pending]  # every writer's, before raising
        for written, seconds in results:
            files.extend(written)
            timer.add(seconds)
        done += 1
        if after_frame is not None:
            after_frame(done)

    def submit(frame: Frame, writers: list[Writer]) -> list[Future[Written]]:
        out = []
        for k, writer in enumerate(writers):
            pool = pools.setdefault(k, ThreadPoolExecutor(1, thread_name_prefix="shipwake-writer"))
            out.append(pool.submit(copy_context().run, _write_one, frame, writer, failed))
        return out

    pending: deque[list[Future[Written]]] = deque()
    try:
        for number in numbers:
            frame = computer.compute(number)
            if len(pending) >= FRAMES_WAITING:
                collect(pending.popleft())
            pending.append(submit(frame, writers_of(number)))
        while pending:
            collect(pending.popleft())
    finally:
        for pool in pools.values():
            pool.shutdown(wait=True)
    return files
