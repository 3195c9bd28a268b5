"""Sets of motion coefficients computed side by side on threads: the same bits, each once.

The motion stage computes a turning ship's sets (one per frame time) on
``MOTION_SETS_PREFIX`` threads, one set per thread, its blocks of modes one after the
other; a sea larger than ``SIDE_BY_SIDE_MODES`` takes turns with its blocks
on the pool; a set several threads ask for at once is computed once.
"""

from __future__ import annotations

import importlib
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from shipwake_cli.physics.motion import ClosedFormRao, SeaCoefficients, ShipHydro
from shipwake_cli.physics.motion import kernels as mk
from shipwake_cli.physics.ocean import OceanParams, OceanTile, tile_modes
from shipwake_cli.physics.threads import MOTION_SETS_PREFIX

DESTROYER = ShipHydro(155.0, 18.0, 9.3, block_coefficient=0.5, gm_m=1.5)


def _modes():
    params = OceanParams(spectrum="jonswap", wind_speed_mps=9.0, tile_size_m=400.0, tile_cells=128)
    return tile_modes(OceanTile(params))


def _bits(sets) -> list[bytes]:
    return [np.ascontiguousarray(a).tobytes() for a in sets]


def _on_sets_threads(fn, count: int) -> list:
    with ThreadPoolExecutor(2, thread_name_prefix=MOTION_SETS_PREFIX) as pool:
        return list(pool.map(fn, range(count)))


def test_sets_on_their_own_threads_are_the_pools_bits(monkeypatch):
    arrays, hydro = mk.ModeArrays(_modes()), mk.hydro_vector(DESTROYER)
    cases = [(0.3 * i, 2.0 + i) for i in range(6)]
    want = [_bits(mk.response_coefficients_all(arrays, hydro, h, u, 1e-6)) for h, u in cases]

    def one(i: int):
        assert threading.current_thread().name.startswith(MOTION_SETS_PREFIX)
        return _bits(mk.response_coefficients_all(arrays, hydro, *cases[i], 1e-6))

    assert _on_sets_threads(one, len(cases)) == want  # each set's blocks in its own thread
    monkeypatch.setattr(mk, "SIDE_BY_SIDE_MODES", 10)  # a "large" sea: turns, blocks on the pool
    from shipwake_cli.physics.motion import screening

    def turns(i: int):
        return _bits(screening.response_coefficients(arrays, hydro, *cases[i], 1e-6))

    assert _on_sets_threads(turns, len(cases)) == want


def test_a_set_asked_by_several_threads_at_once_is_computed_once(monkeypatch):
    response = importlib.import_module("shipwake_cli.physics.motion.response")  # the module
    sea, rao = SeaCoefficients(_modes()), ClosedFormRao(DESTROYER)
    calls, started = [], threading.Barrier(3)
    real = response.ResponseCoefficients.of

    def counted(*args, **kwargs):
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(response.ResponseCoefficients, "of", counted)

    def ask(_: int):
        started.wait()
        return sea.get(rao, 0.4, 9.0)

    with ThreadPoolExecutor(3) as pool:
        got = list(pool.map(ask, range(3)))
    assert len(calls) == 1
    assert got[0] is got[1] is got[2]
