"""Every file in tests/invalid/ is a bad scenario that states the error it must produce.

The first line of each file is ``# expect: LINE:COL: field: message...``
(``NAME.expect`` beside an empty file holds it instead); the loader's message
must start with ``FILE:`` followed by that text. They are loaded as ``validate``
and ``run`` load them: the scenario's meaning, then what a run needs of the
machine (:func:`~shipwake_cli.pipeline.limits.load_checked`).
"""

from pathlib import Path

import pytest

from shipwake_cli.errors import ScenarioError
from shipwake_cli.pipeline.limits import load_checked

INVALID = Path(__file__).parent / "invalid"
CASES = sorted(INVALID.glob("*.yaml"))


def expected_message(path: Path) -> str:
    sidecar = path.with_suffix(".expect")
    if sidecar.exists():
        return sidecar.read_text().strip()
    first = path.read_text().splitlines()[0]
    assert first.startswith("# expect: "), f"{path.name} does not state its error"
    return first.removeprefix("# expect: ").strip()


def test_there_are_many_cases():
    assert len(CASES) >= 40


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_invalid_scenario_gives_its_positioned_error(path: Path):
    with pytest.raises(ScenarioError) as info:
        load_checked(path)
    message = str(info.value)
    assert message.startswith(f"{path}:{expected_message(path)}"), message
    assert "\n" not in message
