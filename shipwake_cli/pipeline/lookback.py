"""The spray's look-back, spread over helper processes when that pays.

The first frame of a run (or of a chunk, or a frame computed alone) needs the
surfaces of the ``(lifetime + foam_fade) fps`` frames before it, which its
droplets' lives span (:mod:`shipwake_cli.pipeline.surface`). With the
``kelvin`` wake each surface is a pure function of its frame, costing about
0.1 to 0.3 s per ship, so the look-back is split into contiguous parts: the
calling process computes the newest part while helper processes compute the
older ones. Every surface is computed by the same code from the same
scenario, so the values are those of one process, bit for bit (the FFT's
thread count does not change its result).

Helpers are spawned (not forked: the caller may hold threads) only when it
pays: the ``kelvin`` wake with ships (``linear`` steps forward in time and
cannot be split; the ocean alone costs less than starting a process), at
least :data:`MIN_FRAMES` surfaces, at least two cores available to this
process, and not inside a daemon process (a Dask worker, whose chunks are
already spread over processes). ``SHIPWAKE_LOOKBACK_PROCESSES`` overrides the
helper count (0: none) where helpers can be used at all.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from typing import TYPE_CHECKING

import numpy as np

from shipwake_cli.pipeline.frames import split_chunks
from shipwake_cli.pipeline.timing import StageTimer
from shipwake_cli.scenario.model import Scenario

if TYPE_CHECKING:
    from shipwake_cli.pipeline.compute import FrameComputer

MIN_FRAMES = 24
"""Fewest missing surfaces worth starting helpers for (a helper starts in about 2 s)."""

MAX_HELPERS = 8
PROCESSES_ENV = "SHIPWAKE_LOOKBACK_PROCESSES"

Heights = tuple[list[np.ndarray], dict[str, float]]


def helper_count(scenario: Scenario, n_frames: int, with_waves: bool = True) -> int:
    """How many helper processes to compute ``n_frames`` look-back surfaces with.

    with_waves : whether the surfaces include the ship waves (without them,
        as in a preview, the ocean alone costs less than starting a helper)
    """
    if not with_waves or scenario.wake.model != "kelvin" or not scenario.ships:
        return 0
    forced = os.environ.get(PROCESSES_ENV)
    if forced is not None and forced.strip().isdigit():
        return min(int(forced), max(n_frames - 1, 0))
    if n_frames < MIN_FRAMES or multiprocessing.current_process().daemon:
        return 0
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(0, min((cores or 1) - 1, MAX_HELPERS, n_frames // (MIN_FRAMES // 2) - 1))


_COMPUTER: FrameComputer | None = None


def _start_helper(scenario: Scenario, lookback_waves: bool) -> None:
    """Helper process set-up: its own frame computer (one FFT thread), Ctrl-C left to the caller."""
    from shipwake_cli.pipeline.compute import FrameComputer

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    global _COMPUTER
    _COMPUTER = FrameComputer(scenario, StageTimer(), 1, lookback_waves=lookback_waves)


def _helper_heights(frames: list[int]) -> Heights:
    assert _COMPUTER is not None
    _COMPUTER.timer = StageTimer()
    heights = [_COMPUTER.height_field(k) for k in frames]
    return heights, _COMPUTER.timer.as_dict()


def heights_in_parallel(
    computer: FrameComputer,
    frames: Sequence[int],
    helpers: int,
    put: Callable[[int, np.ndarray], None],
) -> None:
    """Compute the heights of ``frames`` (ascending) with ``helpers`` processes and hand
    each to ``put`` oldest first; the helpers' stage seconds go to the computer's timer."""
    parts = split_chunks(tuple(frames), helpers + 1)
    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(
        helpers,
        mp_context=context,
        initializer=_start_helper,
        initargs=(computer.scenario, computer.lookback_waves),
    )
    try:
        pending: list[Future[Heights]] = [pool.submit(_helper_heights, p) for p in parts[:-1]]
        mine = [computer.height_field(k) for k in parts[-1]]
        for part, future in zip(parts[:-1], pending, strict=True):
            heights, seconds = future.result()
            computer.timer.add(seconds)
            for k, h in zip(part, heights, strict=True):
                put(k, h)
        for k, h in zip(parts[-1], mine, strict=True):
            put(k, h)
    except BaseException:
        _stop(pool)
        raise
    pool.shutdown(wait=True)


def _stop(pool: ProcessPoolExecutor) -> None:
    """Stop the helpers now (an error or a signal in the caller)."""
    processes = list(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        p.terminate()
