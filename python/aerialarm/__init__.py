"""Python tools around the AerialArm FMUs: the scenario runner, the studies, the host drivers.

Everything here drives the packaged FMUs through their FMI interface, exactly as a user's
script would. Where the FMUs and the scenario files are:

* `AERIALARM_FMU_DIR` (or the command's `--fmu-dir`), when set, names the FMU directory;
* otherwise, run from a checkout (an editable install, or `python/` on `sys.path`), the
  build's own `target/fmu`, so a rebuild is seen at once;
* otherwise (`pip install .`), the copy of `target/fmu` the package took when it was built.

Scenario files come from the checkout's `scenarios/`, or the copy the package took.
`PLANT_FMU`, `CONTROLLER_FMU` and `FMU_DIR` are resolved when they are read, so setting the
variable before importing the modules that use them as defaults is enough.
"""

from __future__ import annotations

import os
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
_CHECKOUT = _PACKAGE.parents[1]
#: Where `setup.py` puts the copies of target/fmu and scenarios/ in a built package.
BUNDLED = _PACKAGE / "data"
ENVIRONMENT_VARIABLE = "AERIALARM_FMU_DIR"

#: The files of the build, by the name this package exports them under.
FMU_FILES = {
    "PLANT_FMU": "AerialArmPlant.fmu",
    "CONTROLLER_FMU": "AerialArmController.fmu",
}


def in_checkout() -> bool:
    """True when this package runs from the source tree it was built from."""
    return (_CHECKOUT / "Cargo.toml").is_file() and (_CHECKOUT / "scenarios").is_dir()


def fmu_dir() -> Path:
    """The directory the FMUs are read from (see the module's docstring)."""
    chosen = os.environ.get(ENVIRONMENT_VARIABLE)
    if chosen:
        return Path(chosen).expanduser().resolve()
    if in_checkout():
        return _CHECKOUT / "target" / "fmu"
    return BUNDLED / "fmu"


def scenario_dir() -> Path:
    """The directory of the standard studies' TOML files."""
    return _CHECKOUT / "scenarios" if in_checkout() else BUNDLED / "scenarios"


class MissingFmus(RuntimeError):
    """The FMU directory lacks a file a command needs; the message says how to get it."""


def require_fmus(*paths: Path) -> None:
    """Raises MissingFmus naming the first missing file and the ways to provide it."""
    for path in paths:
        if not Path(path).is_file():
            raise MissingFmus(
                f"{path} does not exist: build the FMUs with `cargo run --release -p packaging`"
                f" in the checkout, or point {ENVIRONMENT_VARIABLE} (or --fmu-dir) at a "
                "directory holding AerialArmPlant.fmu and AerialArmController.fmu")


def __getattr__(name: str):
    if name == "FMU_DIR":
        return fmu_dir()
    if name in FMU_FILES:
        return fmu_dir() / FMU_FILES[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
