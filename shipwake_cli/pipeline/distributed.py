"""Frames spread over processes: ``--workers N`` (local) or ``--scheduler tcp://HOST:PORT`` (Dask).

The client plans the run as one process would (:func:`~shipwake_cli.pipeline.run.plan_run`),
splits the frames it computes into contiguous chunks (:func:`split_chunks`) and sends each
to a worker as a :class:`ChunkTask`. :func:`run_chunk` is a pure function of (scenario,
output folder, frames): it computes its frames (each a function of the scenario and its
number; the spray looks back at the frames before the chunk's first as it would in one
process), writes their per-frame files atomically (temp file, then rename) and returns
their :class:`~shipwake_cli.io.manifest.WrittenFile` entries and its stage seconds. So a
chunk that is retried (its worker died, or it raised) writes the same bytes again: nothing
is lost and nothing is written twice under two names.

When every chunk is back the client writes what belongs to the whole run, exactly as one
process does at its end (:func:`~shipwake_cli.pipeline.run.finish_run`): the value-clip
stage stitched from the tasks' clips, or the single stage assembled from the per-frame
parts the tasks wrote (:meth:`~shipwake_cli.io.usd.UsdWriter.absorb_parts`; the same bytes
as a single process's stage), the Blender layout's grid.json, and the manifest. It then
removes the parts and any temp file a killed task left behind (their names carry the run's
tag, :func:`~shipwake_cli.io.atomic.temp_tag`).

``--workers N`` starts a Dask ``LocalCluster`` of N single-threaded worker processes;
``--scheduler`` connects to a running Dask scheduler. Dask is an optional dependency
(``pip install 'shipwake[dask]'``) imported only here, only when asked for. pxr objects
never cross a process boundary: tasks import pxr themselves and return paths and hashes.
"""

from __future__ import annotations

import logging
import os
import secrets
import signal
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from shipwake_cli.errors import RunError, UsageError
from shipwake_cli.io.atomic import remove_tagged_temps, temp_tag
from shipwake_cli.io.context import RunContext
from shipwake_cli.io.manifest import WrittenFile
from shipwake_cli.io.writers import Writer, enabled_writers
from shipwake_cli.pipeline.allocator import run_memory
from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.frame_loop import compute_and_write
from shipwake_cli.pipeline.frames import split_chunks
from shipwake_cli.pipeline.run import Progress, RunPlan, RunReport, finish_run, writes_frame
from shipwake_cli.pipeline.ships import writer_hulls
from shipwake_cli.pipeline.timing import StageTimer
from shipwake_cli.scenario.model import Scenario

INSTALL_HINT = "pip install 'shipwake[dask]'"
PRE_SPAWN = "distributed.nanny.pre-spawn-environ"
RETRIES = 2
"""Times a chunk that raised is run again (a chunk whose worker died is rescheduled by Dask)."""
FAULT_ENV = "SHIPWAKE_TEST_KILL_MARKER"
"""Test hook: a path; the first task to claim that file (by renaming it) kills its own
process right after writing its first frame, to prove a killed chunk is retried cleanly."""


@dataclass(frozen=True)
class Cluster:
    """Where the chunks run: ``workers`` local processes, or the Dask ``scheduler`` at a URL."""

    workers: int | None = None
    scheduler: str | None = None

    def __post_init__(self) -> None:
        if (self.workers is None) == (self.scheduler is None):
            raise ValueError("give exactly one of workers and scheduler")
        if self.workers is not None and self.workers < 1:
            raise UsageError(f"--workers: {self.workers} is not a number of processes (>= 1)")

    def describe(self) -> str:
        return f"{self.workers} local workers" if self.workers else f"scheduler {self.scheduler}"


@dataclass(frozen=True)
class ChunkTask:
    """One chunk of a run: what a worker needs, all picklable.

    frames : the chunk's frames (consecutive, ascending), all computed
    write : per writer kind, the chunk's frames that writer is handed
    fft_workers : threads per inverse FFT; None: the worker's cores over its threads
    """

    scenario: Scenario
    outdir: str
    frames: tuple[int, ...]
    write: dict[str, tuple[int, ...]]
    tag: str
    fft_workers: int | None = None


@dataclass(frozen=True)
class ChunkResult:
    """What a chunk wrote, and the seconds it spent per stage."""

    frames: tuple[int, ...]
    files: tuple[WrittenFile, ...]
    seconds: dict[str, float]


def _fft_workers(task: ChunkTask) -> int:
    if task.fft_workers is not None:
        return task.fft_workers
    try:
        from distributed import get_worker

        threads = max(1, int(get_worker().state.nthreads))
    except (ImportError, ValueError, AttributeError):
        threads = 1
    return max(1, (os.cpu_count() or 1) // threads)


def _fault_hook() -> None:
    """See :data:`FAULT_ENV`."""
    marker = os.environ.get(FAULT_ENV)
    if not marker:
        return
    try:
        os.rename(marker, f"{marker}.taken")
    except OSError:
        return
    os.kill(os.getpid(), signal.SIGKILL)


def run_chunk(task: ChunkTask) -> ChunkResult:
    """Compute the chunk's frames and write their per-frame files (runs in a worker)."""
    timer = StageTimer()
    with temp_tag(task.tag), run_memory() as set_up:
        computer = FrameComputer(task.scenario, timer, _fft_workers(task))
        hulls = writer_hulls(task.scenario)
        ctx = RunContext(task.scenario, Path(task.outdir), task.frames, hulls=hulls, task=True)
        writers = enabled_writers(ctx)
        set_up()

        def writers_of(number: int) -> list[Writer]:
            return [w for w in writers if number in task.write.get(w.kind, ())]

        def after_frame(done: int) -> None:
            if done == 1:
                _fault_hook()

        files = compute_and_write(computer, task.frames, writers_of, timer, after_frame=after_frame)
    return ChunkResult(task.frames, tuple(files), timer.as_dict())


def _tasks(
    plan: RunPlan, chunks: list[tuple[int, ...]], tag: str, fft: int | None
) -> list[ChunkTask]:
    tasks = []
    for chunk in chunks:
        write = {w.kind: tuple(f for f in chunk if writes_frame(plan, w, f)) for w in plan.writers}
        tasks.append(ChunkTask(plan.scenario, str(plan.outdir), chunk, write, tag, fft))
    return tasks


def _import_distributed() -> Any:
    try:
        import distributed
    except ImportError:
        raise UsageError(f"--workers and --scheduler need Dask: {INSTALL_HINT}") from None
    return distributed


@contextmanager
def dask_client(cluster: Cluster) -> Iterator[Any]:
    """A Dask client: on a new LocalCluster (``--workers``) or an existing scheduler."""
    distributed = _import_distributed()
    if cluster.scheduler is not None:
        try:
            client = distributed.Client(cluster.scheduler, timeout="20s")
        except (OSError, TimeoutError) as exc:
            raise RunError(f"--scheduler {cluster.scheduler}: cannot connect ({exc})") from None
        with client:
            yield client
        return
    import dask

    # Dask's nanny sets MALLOC_TRIM_THRESHOLD_=65536 in its workers, which makes
    # every large numpy temporary a fresh mmap and page-faults the frame loop
    # (about 2x the system time here); the workers keep glibc's default instead.
    with dask.config.set({f"{PRE_SPAWN}.MALLOC_TRIM_THRESHOLD_": None}):
        local = distributed.LocalCluster(
            n_workers=cluster.workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=logging.ERROR,
        )
    with local, distributed.Client(local) as client:
        yield client


def _parallelism(client: Any, cluster: Cluster) -> int:
    if cluster.workers is not None:
        return cluster.workers
    client.wait_for_workers(1, timeout=60)
    return max(1, sum(client.nthreads().values()))


def _run_chunks(
    client: Any, tasks: list[ChunkTask], total: int, progress: Progress | None
) -> list[ChunkResult]:
    distributed = _import_distributed()
    futures = [
        client.submit(run_chunk, t, retries=RETRIES, pure=False, key=f"shipwake-{t.tag}-{i}")
        for i, t in enumerate(tasks)
    ]
    by_key = {f.key: i for i, f in enumerate(futures)}
    results: list[ChunkResult | None] = [None] * len(tasks)
    done = 0
    for future in distributed.as_completed(futures):
        i = by_key[future.key]
        frames = tasks[i].frames
        try:
            results[i] = future.result()
        except distributed.client.FutureCancelledError:
            raise RunError(f"frames {frames[0]}-{frames[-1]}: the task was cancelled") from None
        except Exception as exc:
            raise RunError(f"frames {frames[0]}-{frames[-1]}: {type(exc).__name__}: {exc}") from exc
        done += len(frames)
        if progress is not None:
            progress(done, total)
    return [r for r in results if r is not None]


def execute_distributed(
    plan: RunPlan, cluster: Cluster, progress: Progress | None = None
) -> RunReport:
    """:func:`~shipwake_cli.pipeline.run.execute`, with the frames computed by ``cluster``."""
    tag = f"sw{secrets.token_hex(4)}"
    timer = StageTimer()
    results: list[ChunkResult] = []
    chunks: list[tuple[int, ...]] = []
    try:
        if plan.compute:
            with timer.stage("cluster"), dask_client(cluster) as client:
                chunks = split_chunks(plan.compute, _parallelism(client, cluster))
                fft = max(1, (os.cpu_count() or 1) // cluster.workers) if cluster.workers else None
                tasks = _tasks(plan, chunks, tag, fft)
                results = _run_chunks(client, tasks, len(plan.compute), progress)
        for result in results:
            timer.add(result.seconds)
        files = [f for r in results for f in r.files]
        for writer in plan.writers:
            absorb = getattr(writer, "absorb_parts", None)
            if absorb is not None:
                with timer.stage(writer.kind):
                    absorb(list(plan.compute))
        report = finish_run(plan, files, timer)
    finally:
        remove_tagged_temps(plan.outdir, tag)
        if plan.scenario.outputs.usd.enabled:
            from shipwake_cli.io.usd import remove_parts

            remove_parts(plan.outdir, plan.scenario.outputs.usd.path)
    report.chunks = chunks
    return report
