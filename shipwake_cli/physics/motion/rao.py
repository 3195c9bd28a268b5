"""Transfer functions (RAOs) of ship motions in regular waves: the interface and the closed form.

Conventions (the ship frame: x forward, y to port, z up, origin at the
mid-waterline reference point)

* A wave of the sea meets the ship at ``beta = (direction of travel of the
  wave) - heading``: 0 is following seas, 90 deg waves from starboard
  travelling to port (beam seas), 180 deg head seas. In the ship frame its
  wave vector is ``k (cos beta, sin beta)``.
* Its encounter frequency is ``omega_e = omega - k U cos(beta)``.
* The six degrees of freedom, in this order (:data:`DOFS`): surge (m, +x),
  sway (m, +y, to port), heave (m, +z, up), roll (rad, right-handed about +x:
  **positive starboard-down**), pitch (rad, right-handed about +y: **positive
  bow-down**), yaw (rad, right-handed about +z, counter-clockwise from above).
* A transfer function ``H`` is complex, per unit wave amplitude at the
  reference point, for the time factor ``exp(-i |omega_e| t)``: a wave
  ``Re[A exp(-i |omega_e| t)]`` there gives the response
  ``Re[H A exp(-i |omega_e| t)]``. A RAO is only asked about
  ``omega_e >= 0``: where the ship overtakes a wave (``omega_e < 0``) the
  caller (:func:`shipwake_cli.physics.motion.response.overtaken_as_met`) asks about
  the reversed wave at ``|omega_e|`` and conjugates the answer.

The interface is :class:`RaoModel`: anything with ``transfer(waves) -> (6, n)
complex``. :class:`ClosedFormRao` is the default; a table of RAOs computed
from the hull mesh by a boundary-element solver can implement the same
method later.

The closed form
    Heave and pitch are Jensen, Mansour and Olsen (2004), "Estimation of ship
    motions using closed-form expressions", Ocean Eng. 31, 61-85: a box of
    length L, breadth ``B = C_B B_0`` (so it displaces the ship's volume) and
    draught T, its strips' added mass ``rho B T`` and radiation damping from
    the generated-wave amplitude ``A = 2 sin(k B alpha^2 / 2) exp(-k T alpha^2)``,
    ``alpha = omega_e / omega``, ``kappa = exp(-k_e T)`` with the effective wave
    number ``k_e = |k cos beta|``, ``sigma = k_e L / 2``. They give the
    amplitudes; here the same equations are kept complex. The strips'
    equation ``(m + a) z'' + b z' + c z = c eta + a eta'' + b eta'`` (the
    excitation's derivatives at ``omega``, the motion's at ``omega_e``) gives,
    with ``D = A^2 / (k B alpha^2)``::

        E = (1 - k T) - i D / alpha                (excitation, |E| = JMO's f)
        Q = (1 - 2 k T alpha^2) - i D               (oscillator, 1/|Q| = JMO's eta)
        H_heave = kappa sinc(sigma) E / Q
        H_pitch = -i k cos(beta) kappa P(sigma) E / Q,   P(s) = 3 (sin s - s cos s) / s^3

    whose magnitudes are JMO's ``eta F`` and ``eta G`` (``G = kappa f k_e P``);
    the signs of ``sinc`` and ``cos beta`` are the signed excitation, and
    ``E / Q`` the damped oscillator's phase (a lag, for this time factor an
    argument in (0, pi)). Long waves give ``H_heave -> 1`` and
    ``H_pitch -> -i k cos(beta)``: the ship follows the surface and its slope
    (pitch bow-down = minus the slope along x). In finite depth the mode's own
    ``k`` is used for ``k_e``, ``sigma`` and ``kappa`` (where the wave is)
    and ``omega^2 / g`` for the ``k`` of the dynamic terms (added mass and
    damping, derived for deep water).

    Roll is one degree of freedom, as in Fossen's MSS ``waveresponse345``:
    restoring ``C44 = rho g V GM`` (which the transfer function divides out),
    natural period from the IMO 2008 Intact Stability Code (Part A, 2.3, the
    weather criterion), ``T = 2 C B / sqrt(GM)`` with
    ``C = 0.373 + 0.023 B / d - 0.043 L / 100``, and a linear damping ratio
    zeta. Its excitation is the Froude-Krylov wave-slope moment: a small ship
    follows the slope of the surface across it, ``C44 k sin(beta)``, the
    long-wave limit of the wave pressure on a wall-sided section with its
    centre of gravity at the waterline. MSS ties the moment to the damping
    (Haskind's relation); here zeta stands mostly for viscous damping (bilge
    keels, eddies), which excites nothing, so the slope is used. The slope is
    averaged over the waterplane as JMO average the pitch excitation over the
    length: ``P(s)`` across the beam, ``sinc(sigma)`` along the length, and the
    pressure decay ``exp(-|k sin beta| T)``::

        H_roll = i k sin(beta) exp(-|k sin beta| T) P(s) sinc(sigma) / (1 - r^2 - 2 i zeta r)

    with ``s = |k sin beta| B / 2`` and ``r = |omega_e| / omega_roll``. At
    resonance a long wave gives ``|H_roll| = k / (2 zeta)``.

    Surge, sway and yaw (``horizontal``) have no restoring force. The hull
    follows the horizontal motion of the water around it: the particle
    displacement ``i (k / |k|) cosh(k (z + d)) / sinh(k d)`` per unit height,
    averaged over the draught (``chi``) and over the waterplane box
    (``sinc(sigma) sinc(s)``); yaw is the least-squares slope of the sway
    along the length (``i k cos(beta) P(sigma)``), as pitch is of the heave.
    With choppiness 1 this is how far the drawn surface moves; it is a
    kinematic model (no surf-riding).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
"""The degrees of freedom, in the order of every (6, ...) array."""
SURGE, SWAY, HEAVE, ROLL, PITCH, YAW = range(6)


@dataclass(frozen=True, eq=False)
class EncounteredWaves:
    """The modes of the sea as one ship meets them: (n,) float64 arrays.

    omega_rad_s : absolute frequency; k_rad_m : wavenumber
    beta_rad : wave direction - heading; omega_e_rad_s : encounter frequency
        (signed as met; >= 0 when a RAO is asked)
    depth_m : water depth, m, or None for deep water
    """

    omega_rad_s: np.ndarray
    k_rad_m: np.ndarray
    beta_rad: np.ndarray
    omega_e_rad_s: np.ndarray
    depth_m: float | None = None


class RaoModel(Protocol):
    """A source of transfer functions: the one interface the motion sum needs."""

    def transfer(self, waves: EncounteredWaves) -> np.ndarray:
        """(6, n) complex128 H of :data:`DOFS` per unit wave amplitude (``omega_e >= 0``)."""
        ...


# A model may also have ``coefficients(arrays, heading_rad, speed_mps, dropped_variance)``
# giving ResponseCoefficients' arrays in one pass over a sea's modes (ClosedFormRao
# has it, compiled); ResponseCoefficients.of uses it where it exists, transfer elsewhere.


def imo_roll_coefficient(length_m: float, beam_m: float, draft_m: float) -> float:
    """IMO's ``C = 0.373 + 0.023 B / d - 0.043 L / 100`` (L in metres)."""
    return 0.373 + 0.023 * beam_m / draft_m - 0.043 * length_m / 100.0


def imo_roll_period_s(length_m: float, beam_m: float, draft_m: float, gm_m: float) -> float:
    """Natural roll period ``T = 2 C B / sqrt(GM)``, s (IMO 2008 IS Code, Part A 2.3)."""
    return 2.0 * imo_roll_coefficient(length_m, beam_m, draft_m) * beam_m / float(np.sqrt(gm_m))


@dataclass(frozen=True)
class ShipHydro:
    """What the closed form needs of a ship (SI units).

    length_m, beam_m, draft_m : waterline length, beam, draught
    block_coefficient : C_B = V / (L B T)
    gm_m : transverse metacentric height
    roll_damping : roll damping ratio zeta (of critical)
    roll_period_s : natural roll period; None: the IMO formula
    horizontal : surge, sway and yaw too (else they are zero)
    """

    length_m: float
    beam_m: float
    draft_m: float
    block_coefficient: float = 0.6
    gm_m: float = 1.0
    roll_damping: float = 0.05
    roll_period_s: float | None = None
    horizontal: bool = True

    def __post_init__(self) -> None:
        positive = (self.length_m, self.beam_m, self.draft_m, self.gm_m, self.block_coefficient)
        if not all(v > 0 for v in positive):
            raise ValueError("length, beam, draft, gm and block_coefficient must be > 0")
        if not 0 < self.roll_damping < 1:
            raise ValueError("roll_damping must be in (0, 1)")
        if self.roll_period_s is not None and not self.roll_period_s > 0:
            raise ValueError("roll_period_s must be > 0")

    @property
    def natural_roll_period_s(self) -> float:
        """The roll period in use: as given, or IMO's."""
        if self.roll_period_s is not None:
            return self.roll_period_s
        return imo_roll_period_s(self.length_m, self.beam_m, self.draft_m, self.gm_m)


@dataclass(frozen=True)
class ClosedFormRao:
    """Jensen, Mansour and Olsen's heave and pitch, 1-DOF roll, water-following surge,
    sway and yaw (see the module notes; compiled in :mod:`shipwake_cli.physics.motion.kernels`).

    Equal ships give equal models (a frozen dataclass): ships of one type share their
    coefficients.
    """

    ship: ShipHydro

    def transfer(self, waves: EncounteredWaves) -> np.ndarray:
        from shipwake_cli.physics.motion import kernels as mk

        k = np.ascontiguousarray(waves.k_rad_m, dtype=np.float64)
        out = np.zeros((6, len(k)), np.complex128)
        depth = np.nan if waves.depth_m is None else float(waves.depth_m)
        mk.transfer_into(
            k,
            np.ascontiguousarray(waves.omega_rad_s, dtype=np.float64),
            np.ascontiguousarray(waves.beta_rad, dtype=np.float64),
            np.abs(np.asarray(waves.omega_e_rad_s, dtype=np.float64)),
            mk.hydro_vector(self.ship),
            depth,
            out,
        )
        return out

    def coefficients(
        self, arrays: object, heading_rad: float, speed_mps: float, dropped_variance: float
    ) -> tuple[np.ndarray, ...]:
        """The kept modes' ``H A`` in one compiled pass (``ResponseCoefficients.of``)."""
        from shipwake_cli.physics.motion import kernels as mk
        from shipwake_cli.physics.motion.screening import response_coefficients

        hydro = mk.hydro_vector(self.ship)
        return response_coefficients(arrays, hydro, heading_rad, speed_mps, dropped_variance)
