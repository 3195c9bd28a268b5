"""Physics: plain functions and small dataclasses on numpy arrays, one subpackage per domain.

* :mod:`~shipwake_cli.physics.ocean`: the ambient sea (FFT tile, spectra, swell).
* :mod:`~shipwake_cli.physics.kelvin`: the paper's Kelvin-crest ship waves, stern foam.
* :mod:`~shipwake_cli.physics.linear`: linear pressure-patch ship waves.
* :mod:`~shipwake_cli.physics.spray`: spray emitters, droplets, landing foam.
* :mod:`~shipwake_cli.physics.motion`: ship motions in the sea's waves.

Shared by them, beside the subpackages: ``constants`` (g, sea-water density),
``track`` (a ship's path in time), ``hull`` (its dimensions) and the
:mod:`~shipwake_cli.physics.splat` subpackage (samples spread onto a grid).

Each subpackage's ``__init__`` names its public functions; its modules are
private to it (``tests/test_architecture.py`` checks that nothing outside a
subpackage imports them, and that no imports form a cycle). Nothing in this
package opens a file, prints, or knows about the scenario YAML; the frame
pipeline (:mod:`shipwake_cli.pipeline`) turns the scenario into the parameters
these functions take.
"""
