"""A run's memory: the C allocator's thresholds, so per-frame arrays reuse freed memory,
Python's cyclic collector paused while a run sets up, and spared at the process's end.

A frame allocates and frees a few dozen arrays of 4 to 30 MB. glibc's malloc
hands blocks that large to ``mmap`` and gives them back with ``munmap``, and
trims the heap's free top back to the system, so every frame's arrays are new
pages, zeroed by the kernel and faulted in one by one: at 1024^2 cells about
a second of system time for 24 frames (220 000 page faults). Blocks up to
32 MiB (glibc's largest mmap threshold) from the heap, and 256 MiB of padding
kept at the heap's top, let the next frame reuse the pages: the same bytes,
a fifth of the faults, no more resident memory (measured). Elsewhere than
glibc nothing is done.

numpy also asks the kernel for transparent huge pages (2 MiB) for every array
of 4 MiB or more. The kernel then zeroes each huge page whole at its first
touch, also where an array is written in parts (the look-back's tile heights,
of which the droplets read a few hundred rows) and in each thread's own heap.
A run's arrays are reused frame after frame, so the huge pages buy little; a
run turns them off for numpy's arrays (:func:`arrays_on_small_pages`), unless
``NUMPY_MADVISE_HUGEPAGE`` is set: a 24-frame 1024^2 run with a destroyer
spent 0.74 s of system time instead of 1.26 s, the ocean alone 0.47 instead of
0.64 (medians of five, interleaved).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import gc
import os
from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager

_M_TRIM_THRESHOLD = -1
_M_TOP_PAD = -2
_M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD_BYTES = 32 * 2**20
"""glibc's largest mmap threshold on 64-bit systems (DEFAULT_MMAP_THRESHOLD_MAX)."""
TOP_PAD_BYTES = 256 * 2**20

_DONE = False


def reuse_freed_memory() -> bool:
    """Raise glibc's mmap threshold, trim threshold and top padding once per process;
    whether it was done."""
    global _DONE
    if _DONE:
        return True
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    ok = mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1
    ok = mallopt(_M_TRIM_THRESHOLD, 2 * TOP_PAD_BYTES) == 1 and ok
    ok = mallopt(_M_TOP_PAD, TOP_PAD_BYTES) == 1 and ok
    _DONE = ok
    return ok


def arrays_on_small_pages() -> bool | None:
    """numpy's arrays on the system's ordinary pages from now on in this process (numpy's
    ``madvise(MADV_HUGEPAGE)`` off), unless ``NUMPY_MADVISE_HUGEPAGE`` is set, which
    numpy honours itself; the setting it replaced (None: nothing done). Memory only: no
    value changes."""
    setter = madvise_hugepage_setter()
    if "NUMPY_MADVISE_HUGEPAGE" in os.environ or setter is None:
        return None
    return bool(setter(False))


def madvise_hugepage_setter() -> Callable[[bool], bool] | None:
    """numpy's ``_set_madvise_hugepage`` (it returns the setting it replaces), or None."""
    try:
        from numpy._core.multiarray import _set_madvise_hugepage  # numpy 2
    except ImportError:
        try:
            from numpy.core.multiarray import _set_madvise_hugepage  # numpy 1.26
        except ImportError:
            return None
    return _set_madvise_hugepage


@contextmanager
def collector_paused() -> Iterator[None]:
    """Python's cyclic collector off inside; on leaving, the objects made so far frozen
    (never scanned again: :func:`gc.freeze`) and the collector as it was.

    For what a process makes once and keeps, such as the modules it imports: the
    imports of numpy, scipy, numba and the library make about a million objects and
    no garbage, and the collector scans them over and over (0.09 s of the command's
    start, on its one busy core).
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        gc.freeze()
        if was_enabled:
            gc.enable()


@contextmanager
def run_memory() -> Iterator[Callable[[], None]]:
    """The memory of a run: :func:`reuse_freed_memory`, :func:`arrays_on_small_pages`,
    and the cyclic collector paused (:func:`collector_paused`) while the run sets up
    (its compiled kernels loaded, tile and tracks built: 0.1 s of collections finding
    nothing), until it calls the function
    this yields. The objects made so far are then frozen, and unfrozen when the run
    leaves, so a process that runs again collects them as usual; numpy's pages are as
    they were when it leaves. Process-wide, as the collector is.
    """
    reuse_freed_memory()
    pages_were = arrays_on_small_pages()
    try:
        with ExitStack() as set_up:
            set_up.enter_context(collector_paused())
            yield set_up.close  # closing twice closes nothing more
    finally:
        gc.unfreeze()
        setter = madvise_hugepage_setter()
        if pages_were is not None and setter is not None:
            setter(pages_were)


def spare_final_collection() -> None:
    """For the end of a process: every object frozen, so the interpreter's collection
    at exit does not walk them.

    A command's objects (numba's types, the library's modules, the run's caches) are
    a few million; Python's shutdown walks them all and frees their cycles one by
    one, 0.3 s after a 1024^2 run with the ocean alone and 0.4 s with a ship, for
    memory the system takes back at once. Objects still die when their last
    reference goes, and the exit handlers run as before; only cycles left at exit
    are not finalized. The command's files are closed and renamed before this.
    """
    gc.freeze()
