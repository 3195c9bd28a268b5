"""The ``shipwake`` command: argument parsing, dispatch, and every exit status.

Exit statuses: 0 success; 2 invalid input or usage; 1 a runtime failure;
130 after SIGINT; 143 after SIGTERM. This module is the only one that maps
exceptions to them. Every failure is one line on stderr; ``--verbose`` adds
the library's own text below it (USD's errors, an exception's whole message).
The commands themselves live in :mod:`shipwake_cli.cli.commands` and raise
instead of exiting.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import sys
from collections.abc import Sequence
from types import FrameType
from typing import NoReturn

from shipwake_cli import __version__, faults
from shipwake_cli.cli.console import Console
from shipwake_cli.errors import RunError, ScenarioError, Terminated, UsageError
from shipwake_cli.io.atomic import remove_live_temps
from shipwake_cli.pipeline.allocator import collector_paused, spare_final_collection

with collector_paused():  # the commands' imports: numpy, scipy, numba, the library
    from shipwake_cli.cli import commands

EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_USAGE = 2
EXIT_SIGINT = 130
EXIT_SIGTERM = 143


class _Parser(argparse.ArgumentParser):
    """argparse that raises UsageError instead of exiting, so one place owns exit codes."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{self.prog}: {message}")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="shipwake",
        description="Ship wakes over an FFT ocean, written as USD and EXR.",
    )
    parser.add_argument("--version", action="version", version=f"shipwake {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    commands.add_commands(sub)
    return parser


def _on_sigterm(signum: int, frame: FrameType | None) -> None:
    raise Terminated()


OPTIONAL_PACKAGES = {
    "pyvista": "preview",
    "vtk": "preview",
    "vtkmodules": "preview",
    "imageio": "preview",
    "imageio_ffmpeg": "preview",
    "matplotlib": "preview",
    "dask": "dask",
    "distributed": "dask",
}
"""The optional packages, by the extra of shipwake that installs them."""


def missing_module_name(exc: ModuleNotFoundError) -> str:
    """The module a ModuleNotFoundError names; libraries that re-raise one (trimesh does,
    for the packages its mesh sections need) may leave only the message."""
    if exc.name:
        return exc.name
    found = re.search(r"No module named '([^']+)'", str(exc))
    return found.group(1) if found else str(exc)


def missing_package(module: str) -> str:
    """One line for a package that is not installed: the extra to install, or a reinstall."""
    top = module.split(".")[0]
    extra = OPTIONAL_PACKAGES.get(top)
    if extra is not None:
        return (
            f"the Python package {top!r} is not installed; it comes with shipwake's "
            f"{extra!r} extra: pip install 'shipwake[{extra}]'"
        )
    return (
        f"the Python package {top!r}, which shipwake needs, is not installed; "
        "reinstall shipwake: pip install --force-reinstall shipwake"
    )


def _one_line(exc: BaseException) -> str:
    """An unexpected error as one line: a file fault's cause, else its type and first line."""
    if faults.is_file_fault(exc):
        path = getattr(exc, "filename", None)
        cause = faults.cause_of(exc)
        return f"{path}: {cause}" if path else cause
    lines = [line for line in str(exc).splitlines() if line.strip()]
    more = " (--verbose shows the rest)" if len(lines) > 1 else ""
    return f"{type(exc).__name__}: {lines[0].strip() if lines else ''}{more}"


def entry() -> NoReturn:
    """The ``shipwake`` command and ``python -m shipwake_cli``: :func:`main`, then the
    process's end without the interpreter's walk over every object
    (:func:`~shipwake_cli.pipeline.allocator.spare_final_collection`)."""
    status = main()
    spare_final_collection()
    raise SystemExit(status)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    console = Console(quiet="--quiet" in argv or "-q" in argv)
    verbose = "--verbose" in argv or "-v" in argv
    previous = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        args = build_parser().parse_args(argv)
        args.handler(args, console)
        return EXIT_OK
    except SystemExit as exc:  # --version and --help
        return int(exc.code or 0)
    except ScenarioError as exc:
        console.error(str(exc))
        return EXIT_USAGE
    except UsageError as exc:
        text = str(exc)
        console.error(text if text.startswith("shipwake") else f"shipwake: {text}")
        return EXIT_USAGE
    except RunError as exc:
        console.error(f"shipwake: error: {exc}")
        if verbose and exc.detail:
            console.error(exc.detail)
        return EXIT_FAILURE
    except ModuleNotFoundError as exc:
        console.error(f"shipwake: error: {missing_package(missing_module_name(exc))}")
        return EXIT_USAGE if (exc.name or "").split(".")[0] in OPTIONAL_PACKAGES else EXIT_FAILURE
    except KeyboardInterrupt:
        remove_live_temps()
        console.error("shipwake: interrupted")
        return EXIT_SIGINT
    except Terminated:
        remove_live_temps()
        console.error("shipwake: terminated")
        return EXIT_SIGTERM
    except Exception as exc:
        if os.environ.get("SHIPWAKE_DEBUG"):
            raise
        console.error(f"shipwake: error: {_one_line(exc)}")
        if verbose:
            console.error(str(exc))
        return EXIT_FAILURE
    finally:
        console.flush()
        signal.signal(signal.SIGTERM, previous)
