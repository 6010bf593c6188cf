"""Shared fixtures: the packaged FMUs, built on demand so that `pytest tests` works alone."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from aerialarm import CONTROLLER_FMU, PLANT_FMU  # noqa: E402


_packaged = False


def _ensure_built(path: Path) -> Path:
    """The FMU at `path`, current with the sources when it is the build's own.

    An FMU under `target/` is repackaged once per session even when it exists: cargo decides
    whether anything changed (a no-op build when nothing did), so a test never runs an FMU
    older than the code it is meant to check. FMUs from elsewhere (`AERIALARM_FMU_DIR`) are
    the caller's and used as they are.
    """
    global _packaged
    if path.resolve().is_relative_to(ROOT / "target") and not _packaged:
        subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "packaging"], cwd=ROOT,
                       check=True)
        _packaged = True
    assert path.exists(), f"packaging did not write {path}"
    return path


@pytest.fixture(scope="session")
def plant_fmu() -> Path:
    return _ensure_built(PLANT_FMU)


@pytest.fixture(scope="session")
def controller_fmu() -> Path:
    return _ensure_built(CONTROLLER_FMU)
