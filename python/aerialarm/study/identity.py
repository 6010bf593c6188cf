"""What a study is, recorded in its study.json and checked whenever the study is resumed:
the scenario's content, the base seed, the bounds of the draws, the SHA-256 of both FMUs and
of the code that turns a task into a row. Rows computed under any other identity are another
study's, and are refused rather than mixed in."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path

from ..scenario import Scenario
from .draws import Bounds
from .staging import FmuRef

#: The modules whose code decides a row's values (the closed loop, the FMU handle, the
#: metrics, the draws, the tasks): a change in any of them makes new rows incomparable.
ROW_CODE = ("master.py", "fmu.py", "isolation.py", "metrics.py", "scenario.py",
            "runner.py", "free_swing.py", "study/draws.py", "study/tasks.py")


def scenario_digest(scenario: Scenario) -> str:
    """What the scenario makes the runs do, independent of its file's comments and of the
    noise seed (which each run draws)."""
    data = dataclasses.asdict(scenario)
    data.pop("source", None)
    data.pop("seed", None)
    text = json.dumps(data, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def code_digest() -> str:
    """SHA-256 over the sources of ROW_CODE, in that order."""
    package = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256()
    for name in ROW_CODE:
        digest.update(name.encode() + b"\0" + (package / name).read_bytes() + b"\0")
    return digest.hexdigest()


def identity(scenario: Scenario, base_seed: int, bounds: Bounds, plant: FmuRef,
             controller: FmuRef, variants: list[str]) -> dict:
    return {"format": 2, "scenario": scenario.name, "scenario_digest": scenario_digest(scenario),
            "variants": variants, "base_seed": base_seed, "bounds": bounds.as_dict(),
            "plant_fmu": plant.digest, "controller_fmu": controller.digest,
            "code": code_digest()}
