"""The scenario: its JSON Schema, the YAML loader, the checks of meaning, the frozen dataclasses.

:func:`shipwake_cli.scenario.loader.load_scenario` reads a file into a
:class:`shipwake_cli.scenario.model.Scenario`, the data model every other part
reads; what a run of it needs of the machine is checked by the pipeline
(:mod:`shipwake_cli.pipeline.limits`).
"""
