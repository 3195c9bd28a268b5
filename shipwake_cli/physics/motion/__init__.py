"""Ship motions in the sea's own waves, by linear seakeeping: pure functions of time.

Modules (private to this package; import from ``shipwake_cli.physics.motion``):

* ``rao``: the transfer functions (the :class:`RaoModel` interface and the
  closed form of Jensen, Mansour and Olsen with a 1-DOF roll).
* ``response``: the sum over the sea's modes (:class:`ShipResponse`), the
  attitude and the rigid motion of hull points.
* ``kernels``: the closed form and the motion coefficients, compiled (numba).
* ``screening``: the motion coefficients of the modes that can matter, found by
  bounds without the closed form of the rest (the same bits as every mode's).
"""

from shipwake_cli.physics.motion.rao import (
    DOFS,
    HEAVE,
    PITCH,
    ROLL,
    SURGE,
    SWAY,
    YAW,
    ClosedFormRao,
    RaoModel,
    ShipHydro,
    imo_roll_coefficient,
    imo_roll_period_s,
)
from shipwake_cli.physics.motion.response import (
    HullMotion,
    ResponseCoefficients,
    SeaCoefficients,
    ShipResponse,
    attitude_matrix,
    attitude_quaternion,
    euler_from_matrix,
    hermite,
    response,
    response_block,
    rigid_motion,
)

__all__ = [
    "DOFS",
    "HEAVE",
    "PITCH",
    "ROLL",
    "SURGE",
    "SWAY",
    "YAW",
    "ClosedFormRao",
    "HullMotion",
    "RaoModel",
    "ResponseCoefficients",
    "SeaCoefficients",
    "ShipHydro",
    "ShipResponse",
    "attitude_matrix",
    "attitude_quaternion",
    "euler_from_matrix",
    "hermite",
    "imo_roll_coefficient",
    "imo_roll_period_s",
    "response",
    "response_block",
    "rigid_motion",
]
