"""Measurements on computed wakes, for the tests and the validation report (docs/validation/).

* ``wake_metrics``: angles, wavelengths and amplitudes measured on a wake field.
"""
