"""The ship-wave stage: scenario ``wake:`` -> each ship's waves and stern foam on the world grid.

The waves of several ships add; their stern foam strips combine as
independent coverages. ``wake.model: none`` gives no waves (stern foam still
follows ``wake.stern_foam.enabled``).

``kelvin`` is a pure function of the time. ``linear`` steps a simulation: it
is advanced frame after frame, and restarted cold (with the pre-roll its
memory time needs) whenever a time earlier than the last one is asked for, so
a chunk of frames computed alone matches a full run to ``memory_tolerance``.
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import G
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.kelvin import (
    KelvinParams,
    KelvinShip,
    SternFoamParams,
    SternFoamShip,
    is_stationary,
)
from shipwake_cli.physics.linear import LinearParams, LinearWake, PressureShip
from shipwake_cli.physics.spray import combine_foam
from shipwake_cli.physics.threads import in_parallel
from shipwake_cli.physics.track import Track
from shipwake_cli.pipeline.params import physics_params
from shipwake_cli.pipeline.ships import hull_dims
from shipwake_cli.scenario.model import KelvinSpec, LinearSpec, Scenario, SternFoamSpec


def kelvin_params(spec: KelvinSpec) -> KelvinParams:
    """The physics parameters of the scenario's ``wake.kelvin`` section."""
    return physics_params(KelvinParams, spec)


def linear_params(spec: LinearSpec, depth_m: float | None) -> LinearParams:
    """The physics parameters of ``wake.linear``; the depth is the ocean's."""
    return physics_params(LinearParams, spec, depth_m=depth_m)


def pressure_ships(scenario: Scenario, tracks: dict[str, Track]) -> list[PressureShip]:
    """The ships as pressure patches: p0 from the scenario, or rho g draught."""
    rho = scenario.wake.linear.rho
    out = []
    for ship in scenario.ships:
        dims = hull_dims(ship)
        p0 = ship.pressure.p0 if ship.pressure.p0 is not None else rho * G * dims.draft_m
        out.append(
            PressureShip(
                track=tracks[ship.name],
                length_m=dims.length_m,
                beam_m=dims.beam_m,
                p0_pa=p0,
                shape=ship.pressure.shape,
            )
        )
    return out


def stern_foam_params(spec: SternFoamSpec) -> SternFoamParams:
    """The physics parameters of the scenario's ``wake.stern_foam`` section."""
    return physics_params(SternFoamParams, spec, ignore=("enabled",))


class WakeStage:
    """Every ship's waves and stern foam at any time (a pure function of the time)."""

    def __init__(self, scenario: Scenario, tracks: dict[str, Track]) -> None:
        self.model = scenario.wake.model if scenario.ships else "none"
        self.ships: list[tuple[Track, HullDims]] = [
            (tracks[s.name], hull_dims(s)) for s in scenario.ships
        ]
        self.kelvin = kelvin_params(scenario.wake.kelvin)
        self.linear = linear_params(scenario.wake.linear, scenario.ocean.depth)
        self.pressure = pressure_ships(scenario, tracks) if self.model == "linear" else []
        self._kelvin: dict[Grid, list[KelvinShip]] = {}
        self._foam: dict[Grid, list[SternFoamShip]] = {}
        self._sim: LinearWake | None = None
        self._sim_t = -np.inf
        foam = scenario.wake.stern_foam
        self.foam_params = stern_foam_params(foam) if foam.enabled and self.ships else None

    @property
    def pure(self) -> bool:
        """Whether the waves are a pure function of the time that cells can be evaluated at."""
        return self.model in ("kelvin", "none")

    def _kelvin_ships(self, grid: Grid) -> list[KelvinShip]:
        if grid not in self._kelvin:
            self._kelvin[grid] = [KelvinShip(t, h, self.kelvin, grid) for t, h in self.ships]
        return self._kelvin[grid]

    def waves_m(self, grid: Grid, t_s: float) -> np.ndarray:
        """All ships' waves, (ny, nx) float32 metres."""
        out = np.zeros(grid.shape, np.float32)
        if self.model == "kelvin":
            for ship in self._kelvin_ships(grid):  # in order: out = ((0 + a) + b) + ...
                ship.add_to(out, t_s)
            return out
        if self.model == "linear":
            return self._linear_m(grid, t_s)
        return out

    def waves_at_cells_m(
        self, grid: Grid, t_s: float, rows: np.ndarray, cols: np.ndarray
    ) -> np.ndarray:
        """``waves_m(grid, t_s)[rows, cols]``, the same bits, for a pure model: (n,) float32."""
        out = np.zeros(len(rows), np.float32)
        if self.model == "kelvin":
            for ship in self._kelvin_ships(grid):
                ship.add_at_cells(out, t_s, rows, cols)
        elif self.model != "none":
            raise ValueError(f"the {self.model} wake is not evaluated at cells alone")
        return out

    def _linear_m(self, grid: Grid, t_s: float) -> np.ndarray:
        if self._sim is None or t_s < self._sim_t:
            self._sim = LinearWake(grid, self.pressure, self.linear)
        self._sim_t = t_s
        return self._sim.advance_to(t_s)

    def foam(self, grid: Grid, t_s: float, foam: np.ndarray) -> np.ndarray:
        """``foam`` with every ship's stern strip added as an independent coverage."""
        if self.foam_params is None:
            return foam
        if grid not in self._foam:
            p = self.foam_params
            self._foam[grid] = [
                SternFoamShip(track, dims, p, grid, is_stationary(track))
                for track, dims in self.ships
            ]
        for strip in in_parallel(lambda ship: ship.foam(t_s), self._foam[grid]):
            foam = combine_foam(foam, strip)
        return foam
