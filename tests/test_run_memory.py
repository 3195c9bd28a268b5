"""A run pauses Python's cyclic collector while it sets up, and leaves it as it was; it
puts numpy's arrays on ordinary pages unless the environment says otherwise."""

from __future__ import annotations

import gc

import pytest

from shipwake_cli.pipeline.allocator import (
    arrays_on_small_pages,
    collector_paused,
    madvise_hugepage_setter,
    run_memory,
)


@pytest.fixture
def collector():
    was = gc.isenabled()
    gc.enable()
    yield
    gc.unfreeze()
    (gc.enable if was else gc.disable)()


class _Node:
    def __init__(self) -> None:
        self.me = self  # a reference cycle: only the cyclic collector frees it


def test_collector_paused_freezes_what_was_made_and_restores_the_collector(collector):
    frozen = gc.get_freeze_count()
    with collector_paused():
        assert not gc.isenabled()
        kept = [_Node() for _ in range(100)]
    assert gc.isenabled()
    assert gc.get_freeze_count() >= frozen + len(kept)
    gc.disable()
    with collector_paused():
        pass
    assert not gc.isenabled()  # as it was


def test_run_memory_pauses_until_set_up_then_unfreezes_on_leaving(collector):
    with run_memory() as set_up:
        assert not gc.isenabled()
        made = [_Node() for _ in range(50)]
        set_up()
        assert gc.isenabled()
        assert gc.get_freeze_count() >= len(made)
        set_up()  # a second call changes nothing
        assert gc.isenabled()
    assert gc.get_freeze_count() == 0
    del made
    assert gc.collect() >= 50  # the run's cycles are collected again


def test_run_memory_restores_the_collector_when_the_run_fails_in_set_up(collector):
    with pytest.raises(RuntimeError), run_memory():
        raise RuntimeError("set-up failed")
    assert gc.isenabled()
    assert gc.get_freeze_count() == 0


def test_a_run_puts_numpys_arrays_on_small_pages_unless_numpys_variable_is_set(monkeypatch):
    setter = madvise_hugepage_setter()
    assert setter is not None  # numpy 1.26 to 2.x have it
    monkeypatch.delenv("NUMPY_MADVISE_HUGEPAGE", raising=False)
    was = setter(True)
    try:
        with run_memory():
            inside = setter(False)  # what the run set (setting it again changes nothing)
        after = setter(True)
        assert inside is False  # the run turned numpy's huge pages off
        assert after is True  # and left them as they were
        monkeypatch.setenv("NUMPY_MADVISE_HUGEPAGE", "1")
        assert arrays_on_small_pages() is None
        assert setter(True) is True  # left as numpy had it
    finally:
        setter(was)


def _tiny_scenario(folder):
    """A two-frame 16^2 ocean without ships or USD: a run of a fraction of a second."""
    scenario = folder / "s.yaml"
    scenario.write_text(
        "version: 1\ntime: {fps: 24, frames: 2}\n"
        "domain: {size: [40.0, 40.0], cell: 2.0}\n"
        "ocean: {tile_size: 40.0, tile_cells: 16}\nships: []\n"
        "outputs: {usd: {enabled: false}}\n"
    )
    return scenario


def test_a_run_leaves_the_collector_on_and_nothing_frozen(collector, tmp_path):
    from shipwake_cli.cli.app import main

    scenario = _tiny_scenario(tmp_path)
    assert main(["run", str(scenario), "-o", str(tmp_path / "out"), "-q"]) == 0
    assert gc.isenabled()
    assert gc.get_freeze_count() == 0


def test_the_command_ends_with_every_object_frozen_and_mains_status(collector, monkeypatch):
    """entry() (the console script, python -m) exits with main's status, every object
    frozen so the interpreter's last collection has nothing to walk."""
    from shipwake_cli.cli import app

    made = [_Node() for _ in range(50)]
    monkeypatch.setattr(app, "main", lambda: 2)
    with pytest.raises(SystemExit) as stop:
        app.entry()
    assert stop.value.code == 2
    assert gc.get_freeze_count() >= len(made)
    assert gc.collect() == 0  # nothing left for a collection to walk


def test_python_m_runs_and_ends_with_its_status(tmp_path):
    import subprocess
    import sys

    scenario = _tiny_scenario(tmp_path)
    out = tmp_path / "out"
    run = [sys.executable, "-m", "shipwake_cli", "run", str(scenario), "-o", str(out), "-q"]
    assert subprocess.run(run, capture_output=True).returncode == 0
    assert (out / "manifest.json").is_file()
    missing = run.copy()
    missing[4] = str(tmp_path / "missing.yaml")
    bad = subprocess.run(missing, capture_output=True, text=True)
    assert bad.returncode == 2 and "missing.yaml" in bad.stderr
