"""Faults of files and folders are one line naming the file and the cause; exit 1.

The library's own text (USD's error list, an OS error) is kept for ``--verbose``.
"""

from __future__ import annotations

import errno
import os
import resource
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from shipwake_cli import faults
from shipwake_cli.cli.app import main
from tests.conftest import REPO, run_cli, small_scenario, write_scenario
from tests.test_invalid_scenarios import INVALID

USD_AND_EXR = {"exr": {}, "usd": {}}


def _scenario(tmp_path: Path, outputs: dict, frames: int = 3) -> Path:
    data = small_scenario(outputs=outputs, time={"fps": 10, "frames": frames})
    return write_scenario(tmp_path / "s.yaml", data)


def _one_line(stderr: str) -> str:
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    return lines[0]


def _final_files(out: Path) -> list[Path]:
    return [p for p in out.rglob("*") if p.is_file() and not p.name.startswith(".")]


def _mount_tmpfs(where: Path, options: str) -> bool:
    where.mkdir()
    if os.geteuid() != 0 or shutil.which("mount") is None:
        return False
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(where)])
    return done.returncode == 0


@pytest.fixture
def small_disk(tmp_path: Path):
    disk = tmp_path / "disk"
    if not _mount_tmpfs(disk, "size=400k"):
        pytest.skip("needs root to mount a small tmpfs")
    yield disk
    subprocess.run(["umount", str(disk)])


def test_a_full_disk_is_one_line_and_leaves_no_partial_file(tmp_path: Path, small_disk: Path):
    out = small_disk / "out"
    result = run_cli("run", _scenario(tmp_path, USD_AND_EXR, frames=40), "-o", out)
    assert result.returncode == 1
    line = _one_line(result.stderr)
    assert line.startswith(f"shipwake: error: {out}/") and line.endswith(
        ": cannot write: no space left on device"
    ), line
    assert not (out / "manifest.json").exists()
    assert not [p for p in out.rglob(".*tmp*")]
    verbose = run_cli("run", _scenario(tmp_path, USD_AND_EXR, 40), "-o", out, "--overwrite", "-v")
    assert verbose.returncode == 1 and len(verbose.stderr.strip().splitlines()) > 1


def _run_with_file_size_limit(args: list[str], limit_bytes: int) -> subprocess.CompletedProcess:
    """The CLI with RLIMIT_FSIZE set: a write past it fails with EFBIG, like a full disk."""

    def limit() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))

    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run(
        [sys.executable, "-m", "shipwake_cli", *args],
        capture_output=True,
        text=True,
        env=env,
        preexec_fn=limit,
        timeout=300,
    )


@pytest.mark.parametrize("outputs", [{"exr": {}}, {"usd": {}}], ids=["exr", "usd"])
def test_a_failed_write_names_the_final_file_and_the_cause(tmp_path: Path, outputs: dict):
    out = tmp_path / "out"
    scenario = _scenario(tmp_path, outputs)
    result = _run_with_file_size_limit(["run", str(scenario), "-o", str(out)], 20_000)
    assert result.returncode == 1, result.stderr
    line = _one_line(result.stderr)
    assert line.startswith(f"shipwake: error: {out}/"), line
    assert line.endswith(f": cannot write: {os.strerror(errno.EFBIG).lower()}"), line
    assert ".tmp" not in line
    assert _final_files(out) == [] and not [p for p in out.rglob(".*tmp*")]


@pytest.fixture
def read_only_folder(tmp_path: Path):
    folder = tmp_path / "ro"
    if _mount_tmpfs(folder, "size=100k,ro"):
        yield folder, os.strerror(errno.EROFS).lower()
        subprocess.run(["umount", str(folder)])
    elif os.geteuid() != 0:
        folder.chmod(0o555)
        yield folder, os.strerror(errno.EACCES).lower()
        folder.chmod(0o755)
    else:
        pytest.skip("root without mount cannot make a read-only folder")


def test_a_read_only_output_folder_fails_before_any_work(tmp_path: Path, read_only_folder):
    folder, cause = read_only_folder
    out = folder / "out"
    result = run_cli("run", _scenario(tmp_path, USD_AND_EXR), "-o", out)
    assert result.returncode == 1
    assert _one_line(result.stderr) == f"shipwake: error: {out}: cannot write: {cause}"


def test_permission_denied_is_one_line(tmp_path: Path, monkeypatch, capsys):
    """Root cannot be refused a write, so the OS's answer is injected where files are renamed."""

    def refuse(src, dst):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(dst))

    monkeypatch.setattr("shipwake_cli.io.atomic.os.replace", refuse)
    out = tmp_path / "out"
    assert main(["run", str(_scenario(tmp_path, {"exr": {}})), "-o", str(out), "-q"]) == 1
    line = _one_line(capsys.readouterr().err)
    assert line == f"shipwake: error: {out}/exr/ocean.0001.exr: cannot write: permission denied"


def test_usd_errors_become_their_cause(tmp_path: Path):
    from pxr import Sdf, Tf

    broken = tmp_path / "x.usdc"
    broken.write_bytes(b"PXR-USDC" + bytes(200))
    with pytest.raises(Tf.ErrorException) as info:
        Sdf.Layer.FindOrOpen(str(broken))
    fault = faults.fault(broken, "read", info.value)
    assert str(fault).startswith(f"{broken}: cannot read: ")
    assert "\n" not in str(fault) and "pxrInternal" not in str(fault)
    assert "pxrInternal" in fault.detail


@pytest.mark.parametrize(
    ("case", "tail"),
    [
        ("hull_not_a_mesh", "not_a_mesh.ply: not a readable PLY mesh (trimesh: "),
        ("prototype_does_not_open", "broken_prototype.usda: USD cannot open it ("),
        ("prototype_without_default_prim", ": it has no defaultPrim to reference"),
    ],
)
def test_unreadable_input_files_are_bad_input(tmp_path: Path, case: str, tail: str):
    out = tmp_path / "out"
    result = run_cli("run", INVALID / f"{case}.yaml", "-o", out)
    assert result.returncode == 2
    line = _one_line(result.stderr)
    assert tail in line and "pxrInternal" not in line, line
    assert not out.exists()


@pytest.mark.parametrize(
    ("blocked", "command", "status", "named", "hint"),
    [
        ("networkx", "run", 1, "'networkx'", "pip install --force-reinstall shipwake"),
        ("distributed", "workers", 2, "Dask", "pip install 'shipwake[dask]'"),
        ("pyvista", "preview", 2, "'pyvista'", "pip install 'shipwake[preview]'"),
    ],
)
def test_a_missing_package_is_one_line_with_what_to_install(
    tmp_path: Path, blocked: str, command: str, status: int, named: str, hint: str
):
    """As in an environment without the package: a finder answers as Python does for it."""
    scenario = _scenario(tmp_path, {"exr": {}})
    args = ["run", str(scenario), "-o", str(tmp_path / "out"), "-q"]
    if command == "workers":
        args += ["--workers", "1"]
    if blocked == "networkx":  # trimesh needs it for a hull mesh's sections
        args = ["run", str(REPO / "examples" / "hull_mesh.yaml"), "--frames", "1"]
        args += ["-o", str(tmp_path / "out"), "-q"]
    if command == "preview":
        args = ["preview", str(scenario), "-o", str(tmp_path / "p.png"), "-q"]
    code = f"""
import sys

class Absent:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] == {blocked!r}:
            raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)

sys.meta_path.insert(0, Absent())
from shipwake_cli.cli.app import main
sys.exit(main({args!r}))
"""
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300
    )
    assert result.returncode == status, result.stderr
    line = _one_line(result.stderr)
    assert named in line and hint in line, line
