"""The controller contract of `docs/interface.md`, as data, and the check of an FMU
against it.

A replacement controller must declare these variables with these causalities and types to be
wired to AerialArmPlant and driven by the standard studies; it may declare anything else.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from fmpy import read_model_description

from .. import declared
from ..master import CONTROL, DESIRED, MODEL_PARAMETERS
MODEL_UNITS = ["m/s2", "kg", "kg", "kg", "kg.m2", "kg.m2", "kg.m2", "m", "m", "m", "m", "m",
               "m", "N.m/rad"]


@dataclass(frozen=True)
class Item:
    name: str
    causality: str
    type: str
    unit: str | None
    #: Which standard studies need it ("all" or a reason); a missing optional item is a
    #: warning, a missing required one an error.
    required: bool
    why: str


CONTRACT: list[Item] = (
    [Item(n, "input", "Real", u, True, "measured state, wired from the plant's *_meas")
     for n, u in zip(declared.STATE, declared.STATE_UNITS)]
    + [Item(n, "input", "Real", u, False, "reference inputs, used only with trajectory = 3")
       for n, u in zip(["x1_ref", "z1_ref", "theta12_ref"], ["m", "m", "rad"])]
    + [Item(n, "output", "Real", u, True, "plant inputs")
       for n, u in zip(CONTROL, ["N", "N.m", "N.m"])]
    + [Item(n, "output", "Real", u, True, "desired flat outputs, which the metrics compare")
       for n, u in zip(DESIRED, ["m", "m", "rad"])]
    + [Item(n, "parameter", "Real", u, True, "the controller's model (set by every study)")
       for n, u in zip(MODEL_PARAMETERS, MODEL_UNITS)]
    + [Item("elastic_joint", "parameter", "Boolean", None, True, "Case-R or Case-E"),
       Item("trajectory", "parameter", "Integer", None, True,
            "0 hold, 1 aerial grasp, 2 link oscillation, 3 follow *_ref"),
       Item("t_g", "parameter", "Real", "s", True, "grasp instant (grasp studies)"),
       Item("m_o", "parameter", "Real", "kg", True, "object mass (grasp studies)"),
       Item("known_object_mass", "parameter", "Boolean", None, True,
            "model switch at t_g (grasp studies)"),
       Item("osc_period", "parameter", "Real", "s", True,
            "oscillation period (oscillation studies)"),
       Item("osc_amplitude", "parameter", "Real", "rad", False, "oscillation amplitude")]
)


@dataclass
class Finding:
    level: str  # "error" or "warning"
    name: str
    message: str


def check(fmu: Path | str) -> tuple[list[Finding], object]:
    """Every deviation of `fmu` from the contract, and its model description (None if it
    could not be read at all)."""
    findings: list[Finding] = []
    try:
        description = read_model_description(str(fmu), validate=True)
    except Exception as error:
        return [Finding("error", "modelDescription.xml", f"cannot be read or is invalid: "
                                                         f"{error}")], None
    if description.fmiVersion != "2.0":
        findings.append(Finding("error", "fmiVersion",
                                f"is {description.fmiVersion}; the plant and hosts here use "
                                "FMI 2.0"))
    if description.coSimulation is None:
        findings.append(Finding("error", "CoSimulation",
                                "missing: the loop needs a Co-Simulation FMU"))
    variables = {v.name: v for v in description.modelVariables}
    for item in CONTRACT:
        v = variables.get(item.name)
        level = "error" if item.required else "warning"
        if v is None:
            findings.append(Finding(level, item.name,
                                    f"missing: a {item.type} {item.causality} ({item.why})"))
            continue
        if v.causality != item.causality or v.type != item.type:
            findings.append(Finding("error", item.name,
                                    f"is a {v.type} {v.causality}; the contract needs a "
                                    f"{item.type} {item.causality} ({item.why})"))
            continue
        if item.causality == "parameter" and v.variability == "constant":
            findings.append(Finding("error", item.name,
                                    "is constant; the studies must be able to set it"))
        declared = getattr(v, "unit", None) or (v.declaredType.unit
                                                if getattr(v, "declaredType", None) else None)
        if item.unit is not None and declared not in (None, item.unit):
            findings.append(Finding("warning", item.name,
                                    f"unit {declared!r}; the plant uses {item.unit!r}"))
        elif item.unit is not None and declared is None:
            findings.append(Finding("warning", item.name,
                                    f"declares no unit; the plant uses {item.unit!r}"))
    return findings, description


def report(fmu: Path | str, findings: list[Finding], description) -> str:
    """A human-readable report: one line per contract item, errors first."""
    lines = [f"Controller interface check: {fmu}"]
    if description is not None:
        lines.append(f"  model {description.modelName!r}, FMI {description.fmiVersion}, "
                     f"{len(description.modelVariables)} variables")
    by_name = {}
    for f in findings:
        by_name.setdefault(f.name, []).append(f)
    for item in CONTRACT:
        problems = by_name.pop(item.name, [])
        status = "ok" if not problems else problems[0].level.upper()
        text = "; ".join(f.message for f in problems) or f"{item.type} {item.causality}"
        lines.append(f"  [{status:7s}] {item.name:18s} {text}")
    for name, problems in by_name.items():
        for f in problems:
            lines.append(f"  [{f.level.upper():7s}] {name:18s} {f.message}")
    errors = sum(f.level == "error" for f in findings)
    warnings = sum(f.level == "warning" for f in findings)
    verdict = "conforms to the contract" if errors == 0 else "does NOT conform"
    lines.append(f"  => {verdict}: {errors} error(s), {warnings} warning(s)")
    return "\n".join(lines)
