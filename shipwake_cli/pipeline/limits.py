"""What a run needs of the machine, checked before any work: memory and the linear lattices.

A scenario that would not fit is bad input, refused like any other
(:class:`~shipwake_cli.errors.ScenarioError` at the key that would fix it,
exit status 2), by ``shipwake validate`` and before ``shipwake run`` computes
anything. ``validate`` counts every frame of the scenario; ``run`` only the
frames it writes (``--frames``) and only the formats it writes.

The checks live here, not in :mod:`shipwake_cli.scenario`, because they size
what the pipeline will build (the output grid, a USD stage's frames, each
ship's FFT lattice); the scenario package knows only what the YAML means.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from shipwake_cli import budget
from shipwake_cli.errors import ScenarioError
from shipwake_cli.physics import linear
from shipwake_cli.pipeline.ships import build_tracks
from shipwake_cli.pipeline.wake_stage import linear_params, pressure_ships
from shipwake_cli.scenario.loader import load_scenario
from shipwake_cli.scenario.messages import round_up_2_digits
from shipwake_cli.scenario.model import Scenario, ShipSpec, TimeSpec
from shipwake_cli.scenario.yamldoc import locate

RunFrames = Callable[[TimeSpec], Sequence[int]]
"""The frames a run writes, from the scenario's clock (its ``--frames``)."""


def load_checked(path: str | Path, run_frames: RunFrames | None = None) -> Scenario:
    """The scenario in ``path``, loaded and checked against the machine's limits.

    run_frames : for ``shipwake run``, the frames it will write (the memory
        estimate then counts only those); by default every frame (``validate``)
    """
    scenario = load_scenario(path)
    frames = scenario.time.frames if run_frames is None else len(run_frames(scenario.time))
    check_limits(scenario, frames)
    return scenario


def check_limits(scenario: Scenario, frames: int) -> None:
    """Refuse what would not fit: the linear lattices' cap, then the memory of it all.

    frames : how many frames the run writes (a single USD stage holds them all)
    """
    lattices = linear_lattice_bytes(scenario)
    check_memory(scenario, frames, lattices)


def _fail(scenario: Scenario, keys: tuple, problem: str, allowed: str) -> None:
    field = ".".join(str(k) for k in keys)
    raise ScenarioError(locate(scenario.source, keys), field, problem, allowed)


def check_memory(scenario: Scenario, frames: int, lattice_bytes: int = 0) -> None:
    """Refuse a run whose estimated peak memory exceeds what is available."""
    grid = scenario.domain.grid()
    outputs = scenario.outputs
    usd_in_memory = outputs.usd.enabled and not outputs.usd.clips
    need = budget.estimate(
        grid.nx * grid.ny, scenario.ocean.tile_cells, frames, usd_in_memory, exr=outputs.exr.enabled
    )
    have = budget.available_bytes()
    if need.total_bytes + lattice_bytes <= have:
        return
    if lattice_bytes > need.total_bytes:
        _lattices_too_large(scenario, lattice_bytes, need.total_bytes, have)
    hint = "a larger domain.cell or a smaller domain.size"
    if usd_in_memory and need.usd_bytes > need.frame_bytes:
        hint += (
            f"; a single USD stage holds all {frames} frames: outputs.usd.clips: true "
            "keeps USD memory flat, or write fewer frames with --frames"
        )
    total = budget.human_bytes(need.total_bytes + lattice_bytes)
    _fail(
        scenario,
        ("domain", "cell"),
        f"a {grid.nx} x {grid.ny} grid needs about {total}"
        f" over {frames} frame{'s' if frames != 1 else ''}, "
        f"more than the {budget.human_bytes(have)} available",
        hint,
    )


def _lattices_too_large(scenario: Scenario, need: int, grid_bytes: int, have: int) -> None:
    plans = _plans(scenario)[0]
    shapes = ", ".join(f"{p.shape[1]} x {p.shape[0]}" for p in plans)
    hint = "a larger wake.linear.damping or wake.linear.wrap_tolerance for a shorter wake"
    if any(p.refine == 1 for p in plans):
        hint += ", or a coarser domain.cell"
    _fail(
        scenario,
        ("wake", "linear", "damping"),
        f"the linear wake's FFT lattices ({shapes} cells) need about "
        f"{budget.human_bytes(need)} besides the grid's {budget.human_bytes(grid_bytes)}, "
        f"more than the {budget.human_bytes(have)} available",
        hint,
    )


def _plans(scenario: Scenario) -> tuple[list[linear.LatticePlan], list, linear.LinearParams, float]:
    params = linear_params(scenario.wake.linear, scenario.ocean.depth)
    ships = pressure_ships(scenario, build_tracks(scenario.ships))
    eps = linear.resolve_damping_per_s(ships, params)
    grid = scenario.domain.grid()
    plans = []
    for spec, ship in zip(scenario.ships, ships, strict=True):
        try:
            plans.append(linear.plan_lattice(grid, ship, params, eps))
        except linear.LatticeTooLarge as exc:
            fits = linear.damping_that_fits(grid, ship, params, eps)
            _fail(
                scenario,
                ("wake", "linear", "max_fft_cells"),
                f"ship {spec.name!r} needs a {exc.cells}-cell FFT lattice along {exc.axis} "
                f"({exc.extent_m:.0f} m of waves at {exc.cell_m:g} m cells), over the limit of "
                f"{exc.max_cells}",
                _lattice_hint(spec, exc, grid.cell_size_m, eps, fits),
            )
    return plans, ships, params, eps


def linear_lattice_bytes(scenario: Scenario) -> int:
    """The memory of every ship's linear-wake lattice (0 under another wake model).

    Sizes each lattice as the run will (nothing is allocated: about a
    millisecond per ship); a lattice over ``wake.linear.max_fft_cells`` is refused.
    """
    if scenario.wake.model != "linear" or not scenario.ships:
        return 0
    plans = _plans(scenario)[0]
    return int(linear.linear_wake_bytes(plans, scenario.domain.grid()))


def _lattice_hint(
    spec: ShipSpec, exc: linear.LatticeTooLarge, cell_m: float, eps: float, fits: float | None
) -> str:
    """Which keys shrink a lattice that is over ``max_fft_cells``, with the numbers that fit."""
    damping = "a larger wake.linear.damping"
    if fits is not None:
        damping = f"wake.linear.damping {round_up_2_digits(fits):g} or more, up from {eps:.3g}"
    hints = [
        damping,
        "a larger wake.linear.wrap_tolerance",
        f"wake.linear.max_fft_cells {exc.cells} or more",
    ]
    if exc.cell_m <= cell_m * (1 + 1e-9):
        coarser = "a coarser domain.cell"
        if spec.pressure.shape == "paraboloid":
            coarser += ": a paraboloid's lattice has the output cell, a gaussian's may be coarser"
        hints.append(coarser)
    return "; or ".join(hints)
