"""Names the FMUs declare, read from their modelDescription.xml, so that Python repeats no list
the Rust declarations already hold.

The measured state is the plant's: the outputs it also sends measured, as ``<name>_meas``,
in the plant's table order (``x1`` … ``theta1m_dot``). A controller reads them under the
same names (the contract, docs/interface.md). ``STATE``, ``MEASURED`` and ``STATE_UNITS``
are read from the project's plant FMU when first used.
"""

from __future__ import annotations

import functools
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path


def _variables(fmu: Path) -> list[ET.Element]:
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    return list(root.find("ModelVariables"))


@functools.cache
def _plant_state(plant_fmu: Path) -> tuple[tuple[str, str], ...]:
    outputs = [v for v in _variables(plant_fmu) if v.get("causality") == "output"]
    names = {v.get("name") for v in outputs}
    return tuple((v.get("name"), v.find("Real").get("unit")) for v in outputs
                 if f"{v.get('name')}_meas" in names)


def plant_state(plant_fmu: Path) -> list[tuple[str, str]]:
    """The state `plant_fmu` sends measured, with units, in its declaration order."""
    return list(_plant_state(Path(plant_fmu).resolve()))


def state_names(plant_fmu: Path, controller_fmu: Path) -> list[str]:
    """The measured state the plant sends and the controller reads, in declaration order."""
    measured = {v.get("name") for v in _variables(plant_fmu) if v.get("causality") == "output"}
    return [v.get("name") for v in _variables(controller_fmu)
            if v.get("causality") == "input" and v.find("Real") is not None
            and f"{v.get('name')}_meas" in measured]


def _project_state() -> list[tuple[str, str]]:
    from . import PLANT_FMU, require_fmus

    require_fmus(PLANT_FMU)
    return plant_state(PLANT_FMU)


def __getattr__(name: str):
    if name == "STATE":
        return [n for n, _ in _project_state()]
    if name == "MEASURED":
        return [f"{n}_meas" for n, _ in _project_state()]
    if name == "STATE_UNITS":
        return [u for _, u in _project_state()]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
