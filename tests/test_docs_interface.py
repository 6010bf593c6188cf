"""docs/interface.md is the variable contract: every row of its tables is a variable of the
built FMU with that causality, type and unit; the plant's table is complete and gives its
defaults."""

from __future__ import annotations

import math
import re
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest

from conftest import _ensure_built
from aerialarm import CONTROLLER_FMU, PLANT_FMU
from aerialarm.hosts import HOVER_CONTROLLER_FMU

DOC = Path(__file__).resolve().parent.parent / "docs" / "interface.md"
FMUS = {"AerialArmPlant": PLANT_FMU, "AerialArmController": CONTROLLER_FMU,
        "AerialArmHoverController": HOVER_CONTROLLER_FMU}


def documented() -> dict[str, dict[str, list[str]]]:
    """The variable rows of each FMU's section: name -> [causality, type, unit, default]."""
    sections, current = {}, None
    for line in DOC.read_text().splitlines():
        heading = re.match(r"## (\w+)$", line)
        if heading:
            current = sections.setdefault(heading.group(1), {}) if heading.group(1) in FMUS \
                else None
        row = re.match(r"\| `(\w+)` \|(.*)\|$", line)
        if current is not None and row:
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", row.group(2))]  # "\|" is text
            assert len(cells) == 5, line
            current[row.group(1)] = cells[:4]
    return sections


def declared(fmu: Path) -> dict[str, list[str]]:
    with zipfile.ZipFile(_ensure_built(fmu)) as z:
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    out = {}
    for v in root.find("ModelVariables"):
        t = v[0]
        out[v.get("name")] = [v.get("causality"), t.tag, t.get("unit") or "—", t.get("start")]
    return out


def test_every_fmu_has_a_table():
    assert set(documented()) == set(FMUS)
    assert all(len(rows) >= 19 for rows in documented().values())  # the contract at least


@pytest.mark.parametrize("name", FMUS)
def test_every_documented_variable_is_declared_so(name):
    truth = declared(FMUS[name])
    for variable, (causality, ty, unit, _) in documented()[name].items():
        assert variable in truth, f"{name}: {variable} is documented but not declared"
        assert truth[variable][:3] == [causality, ty, unit], (name, variable, truth[variable])


def test_the_plant_table_is_complete_with_its_defaults():
    rows, truth = documented()["AerialArmPlant"], declared(PLANT_FMU)
    assert list(rows) == list(truth), "same variables, in the modelDescription's order"
    for variable, (*_, default) in rows.items():
        start = truth[variable][3]
        if start is None:
            assert default == "—", variable
        elif start in ("true", "false"):
            assert default == start, variable
        else:
            # The table rounds Jm's 0.41006249999999994 to its exact decimal, 0.4100625.
            assert math.isclose(float(default), float(start), rel_tol=1e-15), variable
