"""The package as an outsider gets it: `pip install .` into a new virtualenv, then the command
and the README's Python examples run from a directory outside the checkout, with no
PYTHONPATH and no AERIALARM_FMU_DIR, on the FMUs and scenarios the package took with it.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, _ensure_built
from aerialarm import CONTROLLER_FMU, PLANT_FMU

README = ROOT / "README.md"
PYTHON_BLOCK = re.compile(r"```python\n(.*?)```", re.S)


@pytest.fixture(scope="module")
def venv(tmp_path_factory) -> Path:
    _ensure_built(PLANT_FMU)
    _ensure_built(CONTROLLER_FMU)
    where = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", str(where)], check=True)
    subprocess.run([str(where / "bin" / "pip"), "install", "-q", "--disable-pip-version-check",
                    f"{ROOT}[hosts]"], check=True, timeout=1200, env=_clean_env())
    return where


@pytest.fixture
def outside(tmp_path) -> Path:
    """A working directory that is not the checkout and has no path back to it."""
    assert ROOT not in tmp_path.parents
    return tmp_path


def _clean_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "AERIALARM_FMU_DIR", "VIRTUAL_ENV")}
    env["MPLBACKEND"] = "Agg"
    return env


def _run(venv: Path, args: list[str], cwd: Path, **env) -> subprocess.CompletedProcess:
    return subprocess.run([str(venv / "bin" / args[0]), *args[1:]], cwd=cwd,
                          env={**_clean_env(), **env}, capture_output=True, text=True,
                          timeout=600)


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_the_command_is_installed_and_helps(venv, outside):
    done = _run(venv, ["aerialarm", "--help"], outside)
    assert done.returncode == 0, done.stderr
    for command in ("run", "list", "check", "byoc", "study"):
        assert command in done.stdout
    listed = _run(venv, ["aerialarm", "list"], outside)
    assert listed.returncode == 0, listed.stderr
    names = {line.split()[0] for line in listed.stdout.splitlines()}
    assert names == {p.stem for p in (ROOT / "scenarios").glob("*.toml")}


def test_the_package_carries_the_builds_fmus(venv, outside):
    code = "import aerialarm; print(aerialarm.fmu_dir()); print(aerialarm.scenario_dir())"
    done = _run(venv, ["python", "-c", code], outside)
    assert done.returncode == 0, done.stderr
    fmus, scenarios = (Path(line) for line in done.stdout.split())
    assert venv in fmus.parents and venv in scenarios.parents, done.stdout
    for name in ("AerialArmPlant.fmu", "AerialArmController.fmu", "AerialArm.ssp"):
        assert _digest(fmus / name) == _digest(PLANT_FMU.parent / name), name


def test_a_short_study_runs_from_outside_the_checkout(venv, outside):
    scenario = outside / "study_short.toml"
    shutil.copy(ROOT / "tests" / "data" / "study_short.toml", scenario)
    done = _run(venv, ["aerialarm", "run", str(scenario), "--out", "out"], outside)
    assert done.returncode == 0, done.stdout + done.stderr
    metrics = (outside / "out" / "metrics.md").read_text()
    assert "study_short" in metrics
    assert (outside / "out" / "study_short.png").stat().st_size > 10_000


def test_the_fmu_directory_is_an_option_and_an_environment_variable(venv, outside):
    missing = outside / "nowhere"
    by_option = _run(venv, ["aerialarm", "run", "grasp_case_r", "--fmu-dir", str(missing)],
                     outside)
    by_variable = _run(venv, ["aerialarm", "run", "grasp_case_r"], outside,
                       AERIALARM_FMU_DIR=str(missing))
    for done in (by_option, by_variable):
        assert done.returncode == 2, done.stdout + done.stderr
        assert f"{missing}/AerialArmPlant.fmu does not exist" in done.stderr
        assert "Traceback" not in done.stderr
    code = "import aerialarm; print(aerialarm.PLANT_FMU)"
    chosen = _run(venv, ["python", "-c", code], outside,
                  AERIALARM_FMU_DIR=str(PLANT_FMU.parent))
    assert Path(chosen.stdout.strip()) == PLANT_FMU


@pytest.mark.parametrize("index", range(len(PYTHON_BLOCK.findall(README.read_text()))))
def test_every_readme_python_example_runs_outside_the_checkout(venv, outside, index):
    code = PYTHON_BLOCK.findall(README.read_text())[index]
    done = _run(venv, ["python", "-c", code], outside)
    assert done.returncode == 0, f"README example {index + 1}:\n{code}\n{done.stderr[-3000:]}"
