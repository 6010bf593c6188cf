"""Names the FMUs declare, read from their modelDescription.xml, so that Python repeats no list
the Rust declarations already hold.

The measured state is the controller's: its Real inputs for which the plant declares an
output ``<name>_meas``, in the controller's table order (``x1`` … ``theta1m_dot``).
"""

from __future__ import annotations

import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path


def _variables(fmu: Path) -> list[ET.Element]:
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    return list(root.find("ModelVariables"))


def state_names(plant_fmu: Path, controller_fmu: Path) -> list[str]:
    """The measured state the plant sends and the controller reads, in declaration order."""
    measured = {v.get("name") for v in _variables(plant_fmu) if v.get("causality") == "output"}
    return [v.get("name") for v in _variables(controller_fmu)
            if v.get("causality") == "input" and v.find("Real") is not None
            and f"{v.get('name')}_meas" in measured]
