"""The C allocator's thresholds for a run: per-frame arrays reuse freed memory.

A frame allocates and frees a few dozen arrays of 4 to 30 MB. glibc's malloc
hands blocks that large to ``mmap`` and gives them back with ``munmap``, and
trims the heap's free top back to the system, so every frame's arrays are new
pages, zeroed by the kernel and faulted in one by one: at 1024^2 cells about
a second of system time for 24 frames (220 000 page faults). Blocks up to
32 MiB (glibc's largest mmap threshold) from the heap, and 256 MiB of padding
kept at the heap's top, let the next frame reuse the pages: the same bytes,
a fifth of the faults, no more resident memory (measured). Elsewhere than
glibc nothing is done.
"""

from __future__ import annotations

import ctypes
import ctypes.util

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
