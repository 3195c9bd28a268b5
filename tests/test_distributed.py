"""Frames spread over processes give the files one process writes, hash for hash.

A Dask scheduler and two workers run on 127.0.0.1 as subprocesses (the
``dask`` command line); ``shipwake run --scheduler`` and ``--workers 2`` are
compared with a single-process run of the same scenario: the manifest bytes
and the SHA-256 of every file in the output folder. A worker killed in the
middle of its chunk has the chunk retried; render-farm splits plus
``shipwake assemble`` give the single run's result too.
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from shipwake_cli.cli.app import main
from shipwake_cli.io import exr
from shipwake_cli.io.manifest import read_manifest
from shipwake_cli.pipeline.distributed import FAULT_ENV
from shipwake_cli.pipeline.frames import split_chunks
from tests.conftest import REPO, run_cli

distributed = pytest.importorskip("distributed")

SCENARIO = """\
version: 1
seed: 11
time: {{fps: 12, frames: 8, start_frame: 1}}
domain: {{center: [0.0, 0.0], size: [96.0, 64.0], cell: 2.0}}
ocean: {{spectrum: pierson-moskowitz, wind_speed: 7.0, tile_size: 64.0, tile_cells: 32}}
ships:
  - name: boat
    type: speedboat
    track: {{start: [-30.0, 0.0], heading: 0.0, speed: 12.0}}
wake: {{model: kelvin}}
spray: {{enabled: true, lifetime: 1.0, foam_fade: 0.5}}
outputs:
{outputs}
"""
SINGLE_STAGE = "  exr: {path: exr/sea.####.exr}\n  usd: {path: scene.usdc}\n"
CLIPS_BLENDER = "  exr: {layout: blender}\n  usd: {path: scene.usdc, clips: true}\n"


def scenario(tmp_path: Path, outputs: str, name: str = "shot") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(SCENARIO.format(outputs=outputs))
    return path


def folder_hashes(outdir: Path) -> dict[str, str]:
    """SHA-256 of every file under ``outdir`` (the folder lock aside)."""
    return {
        p.relative_to(outdir).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(outdir.rglob("*"))
        if p.is_file() and p.name != ".shipwake.lock"
    }


def assert_same_outputs(expected: Path, actual: Path) -> None:
    want, got = folder_hashes(expected), folder_hashes(actual)
    assert sorted(got) == sorted(want)  # nothing lost, nothing extra (no temp files, no parts)
    assert got == want
    manifest = read_manifest(actual)
    assert manifest is not None
    on_disk = {f.path: f.sha256 for f in manifest.files}
    assert on_disk == {p: h for p, h in got.items() if p != "manifest.json"}


@pytest.fixture(scope="module")
def single_stage_reference(tmp_path_factory) -> tuple[Path, Path]:
    base = tmp_path_factory.mktemp("reference")
    shot = scenario(base, SINGLE_STAGE)
    assert main(["run", str(shot), "-o", str(base / "out"), "-q"]) == 0
    return shot, base / "out"


def _env() -> dict[str, str]:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    env.pop("SHIPWAKE_DEBUG", None)
    return env


def _stop(procs: list[subprocess.Popen]) -> None:
    """SIGTERM each process group (the worker's nanny and its worker), SIGKILL after 5 s."""
    for proc in reversed(procs):
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
    deadline = time.monotonic() + 5
    for proc in reversed(procs):
        try:
            proc.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def _start(args: list[str], log: Path, env: dict[str, str]) -> subprocess.Popen:
    with log.open("w") as out:
        return subprocess.Popen(
            ["dask", *args],
            stdout=out,
            stderr=subprocess.STDOUT,
            cwd=REPO,
            env=env,
            start_new_session=True,
        )


@pytest.fixture(scope="module")
def dask_cluster(tmp_path_factory):
    """A scheduler and two single-threaded workers on 127.0.0.1; yields (address, kill marker)."""
    base = tmp_path_factory.mktemp("cluster")
    info, marker = base / "scheduler.json", base / "kill-marker"
    env = {**_env(), FAULT_ENV: str(marker)}
    procs: list[subprocess.Popen] = []
    try:
        scheduler = ["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard"]
        procs.append(_start([*scheduler, "--scheduler-file", str(info)], base / "s.log", env))
        deadline = time.monotonic() + 60
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        address = json.loads(info.read_text())["address"]
        worker = ["worker", address, "--nthreads", "1", "--nworkers", "1", "--no-dashboard"]
        for i in (1, 2):
            args = [*worker, "--host", "127.0.0.1", "--name", f"w{i}"]
            procs.append(_start(args, base / f"w{i}.log", env))
        with distributed.Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=90)
        yield address, marker
    finally:
        _stop(procs)


def test_split_chunks():
    assert split_chunks(tuple(range(1, 11)), 2) == [(1, 2, 3, 4, 5), (6, 7, 8, 9, 10)]
    assert split_chunks((1, 2, 3, 7, 8, 9, 10, 11, 12), 3) == [(1, 2, 3), (7, 8, 9), (10, 11, 12)]
    assert split_chunks((1, 2), 5) == [(1,), (2,)]
    assert split_chunks((4, 6), 1) == [(4,), (6,)]  # never a chunk with a gap
    assert split_chunks((), 3) == []


def test_scheduler_matches_one_process(tmp_path, dask_cluster, single_stage_reference):
    address, _ = dask_cluster
    shot, reference = single_stage_reference
    out = tmp_path / "out"
    done = run_cli("run", shot, "-o", out, "--scheduler", address, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["chunks"] == [[1, 4], [5, 8]]
    assert report["parts"]["spray"] == "simulated"
    assert_same_outputs(reference, out)


def test_killed_worker_chunk_is_retried(tmp_path, dask_cluster, single_stage_reference):
    address, marker = dask_cluster
    shot, reference = single_stage_reference
    marker.write_text("kill the first task that takes this\n")
    out = tmp_path / "out"
    done = run_cli("run", shot, "-o", out, "--scheduler", address, "-q")
    assert done.returncode == 0, done.stderr
    assert not marker.exists() and Path(f"{marker}.taken").exists()  # a worker did die
    assert_same_outputs(reference, out)


def test_local_workers_match_one_process(tmp_path):
    shot = scenario(tmp_path, CLIPS_BLENDER)
    assert main(["run", str(shot), "-o", str(tmp_path / "one"), "-q"]) == 0
    done = run_cli("run", shot, "-o", tmp_path / "two", "--workers", "2", "-q")
    assert done.returncode == 0, done.stderr
    assert_same_outputs(tmp_path / "one", tmp_path / "two")


LINEAR = """\
version: 1
time: {fps: 5, frames: 8}
domain: {center: [0.0, 0.0], size: [520.0, 240.0], cell: 4.0}
ocean: {spectrum: none}
ships:
  - name: d
    type: destroyer
    track:
      waypoints:
        - {t: -30.0, x: -300.0, y: -60.0}
        - {t: 0.0, x: 0.0, y: 0.0}
        - {t: 20.0, x: 180.0, y: 60.0}
wake: {model: linear, stern_foam: {enabled: false}}
spray: {enabled: false}
outputs: {exr: {path: exr/sea.####.exr}, usd: {enabled: false}}
"""


def test_linear_wake_split_matches_within_its_tolerance(tmp_path):
    """A chunk starting late on a curved track pre-rolls from an approximate state
    (docs/determinism.md): its frames agree with one process's to 1e-4 of the peak."""
    shot = tmp_path / "linear.yaml"
    shot.write_text(LINEAR)
    assert main(["run", str(shot), "-o", str(tmp_path / "one"), "-q"]) == 0
    done = run_cli("run", shot, "-o", tmp_path / "two", "--workers", "2", "-q")
    assert done.returncode == 0, done.stderr
    one, two = folder_hashes(tmp_path / "one"), folder_hashes(tmp_path / "two")
    assert sorted(one) == sorted(two)
    for f in range(1, 9):
        rel = f"exr/sea.{f:04d}.exr"
        a = exr.from_bytes((tmp_path / "one" / rel).read_bytes()).channels
        b = exr.from_bytes((tmp_path / "two" / rel).read_bytes()).channels
        peak = np.abs(a["wake"]).max()
        assert peak > 0.01
        assert np.abs(a["wake"] - b["wake"]).max() <= 1e-4 * peak
        if f <= 4:  # the first chunk starts where the single run does: the same bytes
            assert one[rel] == two[rel]


def test_farm_split_then_assemble_matches_one_run(tmp_path):
    shot = scenario(tmp_path, CLIPS_BLENDER)
    one, farm = tmp_path / "one", tmp_path / "farm"
    assert main(["run", str(shot), "-o", str(one), "-q"]) == 0
    assert main(["run", str(shot), "-o", str(farm), "--frames", "5-8", "-q"]) == 0
    assert main(["run", str(shot), "-o", str(farm), "--frames", "1-4", "-q"]) == 0
    assert main(["assemble", str(farm)]) == 0
    assert_same_outputs(one, farm)


def test_without_dask_the_hint_and_exit_2(tmp_path, monkeypatch, capsys):
    shot = scenario(tmp_path, SINGLE_STAGE)
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    assert main(["run", str(shot), "-o", str(tmp_path / "out"), "--workers", "2"]) == 2
    assert "pip install 'shipwake[dask]'" in capsys.readouterr().err
    assert not (tmp_path / "out" / "manifest.json").exists()


def test_workers_and_scheduler_exclusive(tmp_path, capsys):
    shot = scenario(tmp_path, SINGLE_STAGE)
    args = ["run", str(shot), "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"]
    assert main(args) == 2
    assert "not allowed with" in capsys.readouterr().err
