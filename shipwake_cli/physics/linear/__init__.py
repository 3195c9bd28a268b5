"""Physically exact ship waves: linear theory of moving pressure patches (wake model linear).

Modules (private to this package; import from ``shipwake_cli.physics.linear``):

* ``pressure``: the ship as a pressure patch and its analytic transform.
* ``spectral``: the Fourier-space core (dispersion, exact step, steady state,
  sampling the lattice at the output pixels).
* ``domain``: where a ship's waves can be, its lattice and time step.
* ``wake``: each ship's waves over time (:class:`LinearWake`) and the planning
  of its lattice without allocating it (:func:`plan_linear_wake`).
* ``reference``: independent reference solutions for the checks.
"""

from shipwake_cli.physics.linear.domain import LatticeTooLarge
from shipwake_cli.physics.linear.pressure import (
    footprint_pa,
    footprint_volume_pa_m2,
    pressure_transform,
)
from shipwake_cli.physics.linear.reference import (
    deep_wave_height_m,
    finite_depth_wedge_deg,
    line_wake_m,
)
from shipwake_cli.physics.linear.spectral import (
    Lattice,
    exact_step,
    sample_field,
    steady_modes,
    surface_modes,
)
from shipwake_cli.physics.linear.wake import (
    LatticePlan,
    LinearParams,
    LinearWake,
    PressureShip,
    damping_that_fits,
    linear_wake_bytes,
    linear_wake_frames,
    memory_time_s,
    plan_lattice,
    plan_linear_wake,
    resolve_damping_per_s,
)

__all__ = [
    "Lattice",
    "LatticePlan",
    "LatticeTooLarge",
    "LinearParams",
    "LinearWake",
    "PressureShip",
    "damping_that_fits",
    "deep_wave_height_m",
    "exact_step",
    "finite_depth_wedge_deg",
    "footprint_pa",
    "footprint_volume_pa_m2",
    "line_wake_m",
    "linear_wake_bytes",
    "linear_wake_frames",
    "memory_time_s",
    "plan_lattice",
    "plan_linear_wake",
    "pressure_transform",
    "resolve_damping_per_s",
    "sample_field",
    "steady_modes",
    "surface_modes",
]
