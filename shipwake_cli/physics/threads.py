"""Work spread over the process's cores: one shared thread pool for the compiled passes.

The Kelvin pattern's sheets, the ship-frame lattices' row blocks and the stern
foam run their compiled (``nogil``) kernels through :func:`in_parallel`. Each
item's result does not depend on the thread it ran on, so the bits are the
same on any number of cores.
"""

from __future__ import annotations

import itertools
import os
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

import numpy as np

T = TypeVar("T")
R = TypeVar("R")

_POOLS: dict[str, ThreadPoolExecutor] = {}
SPLAT_PREFIX = "shipwake-splat"
"""The compiled passes' pool (:func:`in_parallel`'s default)."""

MOTION_SETS_PREFIX = "shipwake-motion-sets"
"""Threads that each compute whole sets of motion coefficients (a turning ship's frame
times, side by side): their passes over the modes run on the calling thread, block after
block (:mod:`shipwake_cli.physics.motion.kernels`)."""


def usable_cores() -> int:
    """The cores this process may run on (its CPU affinity where the system has one), >= 1."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(int(cores or 1), 1)


def in_parallel(
    fn: Callable[[T], R],
    items: Sequence[T],
    pool: str = SPLAT_PREFIX,
    most_threads: int | None = 4,
) -> list[R]:
    """``[fn(x) for x in items]`` on the threads of the pool named ``pool``: one per core,
    at most ``most_threads`` (None: no cap); one after the other where there is one core,
    or when called from one of that pool's threads. Pools of different names do not wait
    behind each other."""
    cores = usable_cores()
    nested = threading.current_thread().name.startswith(pool)
    if len(items) < 2 or cores < 2 or nested:
        return [fn(x) for x in items]
    if pool not in _POOLS:
        threads = cores if most_threads is None else min(cores, most_threads)
        _POOLS[pool] = ThreadPoolExecutor(threads, thread_name_prefix=pool)
    return list(_POOLS[pool].map(fn, items))


ROW_BLOCKS = 8
"""Row blocks a grid is evaluated in, on threads side by side (any number gives the same bits)."""


def row_blocks(ny: int, blocks: int = ROW_BLOCKS) -> list[tuple[int, int]]:
    """(r0, r1) of up to ``blocks`` contiguous row blocks covering ``ny`` rows."""
    edges = np.linspace(0, ny, min(blocks, max(ny, 1)) + 1).round().astype(int)
    return [(int(a), int(b)) for a, b in itertools.pairwise(edges) if b > a]
