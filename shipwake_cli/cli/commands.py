"""The subcommands: thin shells over the library, talking only through the Console."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from shipwake_cli import __version__
from shipwake_cli.cli.console import Console
from shipwake_cli.errors import CheckFailed, UsageError
from shipwake_cli.pipeline.frames import RANGE_HELP, all_frames, parse_frame_range
from shipwake_cli.pipeline.limits import load_checked
from shipwake_cli.pipeline.run import RunReport, execute, plan_run
from shipwake_cli.preview.camera import Framing
from shipwake_cli.scenario.model import Scenario, TimeSpec
from shipwake_cli.scenario.schema import schema_text


def add_commands(sub: Any) -> None:
    """Register every subcommand on an argparse subparsers object."""
    run = sub.add_parser("run", help="simulate a scenario and write its frames")
    run.add_argument("scenario", type=Path, help="scenario YAML file")
    run.add_argument("-o", "--outdir", type=Path, default=Path("out"), help="output folder")
    run.add_argument("--frames", metavar="RANGE", help=f"frames to write ({RANGE_HELP})")
    run.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    run.add_argument("-q", "--quiet", action="store_true", help="no progress or summary")
    mode = run.add_mutually_exclusive_group()
    mode.add_argument("--overwrite", action="store_true", help="replace existing outputs")
    mode.add_argument(
        "--resume", action="store_true", help="skip frames already written for this scenario"
    )
    where = run.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="compute frame chunks in N local processes (a Dask LocalCluster; shipwake[dask])",
    )
    where.add_argument(
        "--scheduler",
        metavar="URL",
        help="send frame chunks to a running Dask scheduler, e.g. tcp://HOST:8786",
    )
    run.set_defaults(handler=cmd_run)

    validate = sub.add_parser("validate", help="check a scenario without simulating")
    validate.add_argument("scenario", type=Path)
    validate.add_argument("--json", action="store_true", help="print a JSON summary")
    validate.set_defaults(handler=cmd_validate)

    schema = sub.add_parser("schema", help="print the scenario JSON Schema")
    schema.add_argument(
        "--markdown", action="store_true", help="print the scenario reference page instead"
    )
    schema.set_defaults(handler=cmd_schema)

    check = sub.add_parser(
        "check", help="re-read a run's outputs: hashes, frames, EXR and USD contents (for CI)"
    )
    check.add_argument("outdir", type=Path, help="output folder of a run")
    check.add_argument(
        "--frames",
        metavar="RANGE",
        help=f"only these frames must be complete ({RANGE_HELP}; default: every frame)",
    )
    check.add_argument("--json", action="store_true", help="print one JSON document on stdout")
    check.set_defaults(handler=cmd_check)

    assemble = sub.add_parser(
        "assemble", help="stitch per-frame USD layers (outputs.usd.clips) into the clip stage"
    )
    assemble.add_argument("outdir", type=Path, help="output folder of a run")
    assemble.add_argument(
        "--flatten", action="store_true", help="bake the clips into plain time samples"
    )
    assemble.add_argument("--json", action="store_true", help="print a JSON report on stdout")
    assemble.set_defaults(handler=cmd_assemble)
    _add_preview(sub)
    for parser in sub.choices.values():
        parser.add_argument(
            "-v",
            "--verbose",
            action="store_true",
            help="on a failure, also print the libraries' own messages (USD, OpenEXR, the OS)",
        )


def _add_preview(sub: Any) -> None:
    preview = sub.add_parser(
        "preview",
        help="render a picture or movie of a scenario or an output folder (needs pyvista)",
        description="Render off-screen with pyvista: one frame to .png, a range to .mp4 or .gif.",
    )
    preview.add_argument(
        "source", type=Path, metavar="SCENARIO|OUTDIR", help="scenario YAML, or a run's folder"
    )
    which = preview.add_mutually_exclusive_group()
    which.add_argument("--frame", type=int, metavar="N", help="the frame of a picture (last)")
    which.add_argument(
        "--frames", metavar="RANGE", help=f"the frames of a movie ({RANGE_HELP}; all)"
    )
    preview.add_argument(
        "-o", "--output", type=Path, required=True, help="preview.png, preview.mp4 or preview.gif"
    )
    preview.add_argument("--size", default="1280x720", metavar="WxH", help="pixels (1280x720)")
    preview.add_argument(
        "--cell",
        type=float,
        metavar="C",
        help="grid cell in metres for a scenario (default: coarse, about 256k vertices)",
    )
    preview.add_argument("--top", action="store_true", help="orthographic map view from above")
    preview.add_argument(
        "--elevation",
        type=float,
        default=Framing.elevation_deg,
        metavar="DEG",
        help=f"camera height above the horizon, degrees ({Framing.elevation_deg:g}; 5 is low)",
    )
    preview.add_argument(
        "--azimuth",
        type=float,
        default=Framing.azimuth_offset_deg,
        metavar="DEG",
        help="camera direction from the ships' heading, degrees "
        f"({Framing.azimuth_offset_deg:g}: astern to starboard; 90 abeam to port)",
    )
    preview.add_argument(
        "--astern",
        type=float,
        default=Framing.wake_lengths,
        metavar="L",
        help=f"ship lengths of water astern to keep in view ({Framing.wake_lengths:g}; "
        "0 frames the hulls alone)",
    )
    preview.add_argument("-q", "--quiet", action="store_true", help="no progress or summary")
    preview.set_defaults(handler=cmd_preview)


def _summary(scenario: Scenario) -> dict[str, Any]:
    grid = scenario.domain.grid()
    return {
        "scenario": str(scenario.source),
        "scenario_hash": scenario.scenario_hash,
        "frames": scenario.time.frames,
        "first_frame": scenario.time.start_frame,
        "last_frame": scenario.time.last_frame,
        "fps": scenario.time.fps,
        "grid": {"nx": grid.nx, "ny": grid.ny, "cell_m": grid.cell_size_m},
        "ships": [
            {
                "name": s.name,
                "type": s.type,
                "length_m": s.length,
                "beam_m": s.beam,
                "draft_m": s.draft,
            }
            for s in scenario.ships
        ],
    }


def cmd_validate(args: argparse.Namespace, console: Console) -> None:
    scenario = load_checked(args.scenario)
    summary = _summary(scenario)
    if args.json:
        console.json({"valid": True, **summary})
        return
    grid = summary["grid"]
    console.result(
        f"{args.scenario}: valid: {summary['frames']} frames at {scenario.time.fps:g} fps, "
        f"{grid['nx']} x {grid['ny']} grid of {grid['cell_m']:g} m cells, "
        f"{len(scenario.ships)} ship{'s' if len(scenario.ships) != 1 else ''}"
    )


def cmd_schema(args: argparse.Namespace, console: Console) -> None:
    if args.markdown:
        from shipwake_cli.scenario.docgen import render

        console.result(render().rstrip("\n"))
        return
    console.result(schema_text().rstrip("\n"))


def cmd_check(args: argparse.Namespace, console: Console) -> None:
    from shipwake_cli.check import check_outdir

    report = check_outdir(args.outdir, args.frames)
    if args.json:
        console.json(report.to_json())
    else:
        for failure in report.failures:
            console.result(f"FAIL {failure}")
        if report.ok:
            console.result(
                f"{args.outdir}: ok: {report.files_checked} files, {report.frames} frames "
                f"checked in {report.seconds:.1f} s"
            )
    if not report.ok:
        raise CheckFailed(args.outdir, report.failures)


def cmd_assemble(args: argparse.Namespace, console: Console) -> None:
    from shipwake_cli.io.usd_assemble import assemble

    report = assemble(args.outdir, flatten=args.flatten)
    if args.json:
        console.json(
            {
                "outdir": str(report.outdir),
                "stages": {k: len(v) for k, v in report.stages.items()},
                "flattened": report.flattened,
                "written": [f.path for f in report.written],
                "removed": report.removed,
                "manifest_updated": report.manifest_updated,
            }
        )
        return
    for stage, frames in report.stages.items():
        how = "flattened" if report.flattened else "stitched"
        console.info(f"{stage}: {how} {len(frames)} frames ({frames[0]}-{frames[-1]})")
    if not report.manifest_updated:
        console.info(f"{args.outdir}: no manifest to update")


def _report_json(report: RunReport) -> dict[str, Any]:
    return {
        "shipwake_version": __version__,
        "outdir": str(report.outdir),
        "frames_written": report.frames_written,
        "frames_skipped": report.frames_skipped,
        "files": [
            {"path": f.path, "kind": f.kind, "frame": f.frame, "size": f.size, "sha256": f.sha256}
            for f in report.files
        ],
        "seconds": report.stage_seconds,
        "parts": report.parts,
        "manifest": str(report.outdir / "manifest.json"),
        **({"chunks": [[c[0], c[-1]] for c in report.chunks]} if report.chunks is not None else {}),
    }


def cmd_run(args: argparse.Namespace, console: Console) -> None:

    def frames_of(time: TimeSpec) -> tuple[int, ...]:
        return parse_frame_range(args.frames, time) if args.frames is not None else all_frames(time)

    scenario = load_checked(args.scenario, run_frames=frames_of)
    frames = frames_of(scenario.time)
    mode = "overwrite" if args.overwrite else "resume" if args.resume else "new"
    cluster = None
    if args.workers is not None or args.scheduler is not None:
        from shipwake_cli.pipeline.distributed import Cluster

        cluster = Cluster(args.workers, args.scheduler)
    plan = plan_run(scenario, args.outdir, frames, mode)
    if cluster is None:
        report = execute(plan, console.progress("shipwake"))
    else:
        from shipwake_cli.pipeline.distributed import execute_distributed

        console.info(f"shipwake: {len(plan.compute)} frames on {cluster.describe()}")
        report = execute_distributed(plan, cluster, console.progress("shipwake"))
    if args.json:
        console.json(_report_json(report))
        return
    total = sum(report.stage_seconds.values())
    console.info(
        f"wrote {len(report.frames_written)} frames ({len(report.files)} files) "
        f"to {report.outdir} in {total:.1f} s"
        + (f"; kept {len(report.frames_skipped)} finished frames" if report.frames_skipped else "")
    )
    console.info("parts: " + ", ".join(f"{k} {v}" for k, v in report.parts.items()))


def cmd_preview(args: argparse.Namespace, console: Console) -> None:
    from shipwake_cli.preview import deps
    from shipwake_cli.preview.movie import PreviewRequest, check_request, make_preview, output_kind
    from shipwake_cli.preview.options import check_cell, choose_frames, parse_size
    from shipwake_cli.preview.sources import open_source

    kind = output_kind(args.output)
    size = parse_size(args.size)
    source = open_source(args.source, check_cell(args.cell))
    is_movie = kind != "png"
    frames = choose_frames(source, is_movie, args.frame, args.frames)
    if not 0.0 < args.elevation < 90.0:
        raise UsageError(f"--elevation {args.elevation:g}: give an angle between 0 and 90 degrees")
    if args.astern < 0:
        raise UsageError(f"--astern {args.astern:g}: give 0 or more ship lengths")
    framing = Framing(
        elevation_deg=args.elevation, azimuth_offset_deg=args.azimuth, wake_lengths=args.astern
    )
    request = PreviewRequest(args.output, frames, size, args.top, framing)
    check_request(request)
    deps.require(kind)
    console.info(f"preview of {source.label}")
    for note in source.notes():
        console.info(note)
    report = make_preview(source, request, console.progress("preview"))
    what = f"{len(frames)} frames" if is_movie else f"frame {frames[0]}"
    console.info(
        f"wrote {report.output} ({size[0]}x{size[1]}, {what}) in {report.seconds:.1f} s "
        f"({report.render_seconds_per_frame:.2f} s rendering per frame, {report.backend})"
    )
