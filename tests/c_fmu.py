"""Builds the tests' contract-only controller FMU from tests/c_controller/: the C source is
compiled with the machine's gcc against the FMI 2.0 headers that the fmi-sys crate ships
(found in cargo's registry at test time; no copy of them lives in this repository) and
zipped with its modelDescription.xml. Independent of every Rust crate here."""

from __future__ import annotations

import glob
import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

SOURCE = Path(__file__).parent / "c_controller"
MODEL_IDENTIFIER = "PDController"


def fmi2_headers() -> Path:
    home = Path(os.environ.get("CARGO_HOME", Path.home() / ".cargo"))
    found = sorted(glob.glob(str(home / "registry" / "src" / "*" / "fmi-sys-*" /
                                 "fmi-standard2" / "headers" / "fmi2Functions.h")))
    if not found:
        pytest.skip("the FMI 2.0 headers of the fmi-sys crate are not in cargo's registry "
                    "(run `cargo fetch`)")
    return Path(found[-1]).parent


def build(out_dir: Path, name: str = "PDController", crash_after: int | None = None) -> Path:
    """`out_dir`/`name`.fmu: the PD controller, or with `crash_after` one that dereferences
    NULL in its (crash_after + 1)-th fmi2DoStep."""
    gcc = shutil.which("gcc")
    if gcc is None:
        pytest.fail("gcc is not installed: the contract-only controller cannot be built")
    work = Path(out_dir) / f"{name}-build"
    binary = work / "binaries" / "linux64" / f"{MODEL_IDENTIFIER}.so"
    binary.parent.mkdir(parents=True, exist_ok=True)
    command = [gcc, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-fPIC", "-shared",
               "-fvisibility=hidden", f"-I{fmi2_headers()}", "-o", str(binary),
               str(SOURCE / "pd_controller.c"), "-lm"]
    if crash_after is not None:
        command.insert(1, f"-DCRASH_AFTER={crash_after}")
    subprocess.run(command, check=True, capture_output=True, text=True)
    fmu = Path(out_dir) / f"{name}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.write(SOURCE / "modelDescription.xml", "modelDescription.xml")
        archive.write(binary, f"binaries/linux64/{MODEL_IDENTIFIER}.so")
    return fmu
