"""The frame loop writes on background threads: in order, at most two waiting, errors raised."""

from __future__ import annotations

import threading
from pathlib import Path

import pytest

from shipwake_cli.budget import FRAMES_WAITING
from shipwake_cli.io.atomic import temp_path_for, temp_tag
from shipwake_cli.io.manifest import WrittenFile
from shipwake_cli.pipeline.frame_loop import compute_and_write
from shipwake_cli.pipeline.timing import StageTimer


class FakeComputer:
    """Frames are their numbers; records how far computing ran ahead of writing."""

    def __init__(self, log: list[tuple[str, int]], fail_at: int | None = None) -> None:
        self.log = log
        self.fail_at = fail_at

    def compute(self, number: int) -> int:
        if number == self.fail_at:
            raise RuntimeError(f"compute failed at {number}")
        self.log.append(("compute", number))
        return number


class FakeWriter:
    kind = "fake"

    def __init__(self, log: list[tuple[str, int]], fail_at: int | None = None) -> None:
        self.log = log
        self.fail_at = fail_at
        self.threads: set[str] = set()
        self.temp_names: list[str] = []

    def write_frame(self, frame: int) -> list[WrittenFile]:
        if frame == self.fail_at:
            raise OSError(f"disk full at {frame}")
        self.threads.add(threading.current_thread().name)
        self.temp_names.append(temp_path_for(Path(f"f{frame}.exr")).name)
        self.log.append(("write", frame))
        return [WrittenFile(f"f{frame}.exr", self.kind, 1, "0" * 64, frame)]


def run(computer: FakeComputer, writer: FakeWriter, numbers: list[int], **kw) -> list[int]:
    files = compute_and_write(computer, numbers, lambda n: [writer], StageTimer(), **kw)  # type: ignore[arg-type]
    return [f.frame for f in files]


def test_frames_written_in_order_with_two_waiting_at_most():
    log: list[tuple[str, int]] = []
    writer = FakeWriter(log)
    assert run(FakeComputer(log), writer, [3, 4, 5, 6, 7]) == [3, 4, 5, 6, 7]
    assert [n for kind, n in log if kind == "write"] == [3, 4, 5, 6, 7]
    for kind, n in log:  # frame n + 3 is never computed before frame n is written
        if kind == "compute":
            written = {m for k, m in log[: log.index((kind, n))] if k == "write"}
            assert all(m in written for m in range(3, 8) if m <= n - 1 - FRAMES_WAITING)
    assert writer.threads and all(t.startswith("shipwake-writer") for t in writer.threads)


def test_writer_error_reaches_the_caller():
    log: list[tuple[str, int]] = []
    with pytest.raises(OSError, match="disk full at 2"):
        run(FakeComputer(log), FakeWriter(log, fail_at=2), [1, 2, 3, 4])
    assert ("write", 3) not in log and ("write", 4) not in log


def test_compute_error_lets_the_pending_frame_finish():
    log: list[tuple[str, int]] = []
    with pytest.raises(RuntimeError, match="compute failed at 3"):
        run(FakeComputer(log, fail_at=3), FakeWriter(log), [1, 2, 3, 4])
    assert [n for kind, n in log if kind == "write"] == [1, 2]


def test_progress_after_each_written_frame_and_temp_tag_on_writer_thread():
    log: list[tuple[str, int]] = []
    writer = FakeWriter(log)
    seen: list[tuple[int, int]] = []

    def after(done: int) -> None:
        seen.append((done, sum(1 for kind, _ in log if kind == "write")))

    with temp_tag("run42"):
        run(FakeComputer(log), writer, [1, 2, 3], after_frame=after)
    assert [done for done, _ in seen] == [1, 2, 3]
    assert all(written >= done for done, written in seen)  # called once that frame is written
    assert all(".run42-" in name for name in writer.temp_names)
