"""A controller that implements the contract and nothing else, built here from C with gcc
(tests/c_controller), independently of the project's Rust FMUs: `aerialarm byoc` runs every
standard study on it, what a scenario sets beyond the contract is noted, not imposed; a
crashing controller ends its run with a verdict; the FMU's own reason reaches the user; a
controller failing during setup leaks no instance."""

from __future__ import annotations

import ctypes
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import c_fmu
from conftest import ROOT, _ensure_built
from aerialarm import CONTROLLER_FMU, PLANT_FMU
from aerialarm.fmu import FmuError, describe, unpacked
from aerialarm.master import RunSpec, co_simulate, run_specs, table_one
from aerialarm.runner import run_all, run_scenario
from aerialarm.scenario import all_scenarios, find

SHORT = ROOT / "tests" / "data" / "study_short.toml"


@pytest.fixture(scope="module", autouse=True)
def fmus():
    return [_ensure_built(p) for p in (PLANT_FMU, CONTROLLER_FMU)]


@pytest.fixture(scope="module")
def pd(tmp_path_factory) -> Path:
    return c_fmu.build(tmp_path_factory.mktemp("pd"))


@pytest.fixture(scope="module")
def crashing(tmp_path_factory) -> Path:
    """Segfaults in its 6th fmi2DoStep."""
    return c_fmu.build(tmp_path_factory.mktemp("crash"), "Crashing", crash_after=5)


def aerialarm(*args) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "python")}
    return subprocess.run([sys.executable, "-m", "aerialarm", *map(str, args)], cwd=ROOT,
                          env=env, capture_output=True, text=True, timeout=600)


def test_byoc_runs_every_study_on_a_contract_only_controller(pd):
    done = aerialarm("byoc", pd)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    out = done.stdout
    assert "conforms to the contract: 0 error(s)" in out
    assert "Traceback" not in done.stderr
    for scenario in all_scenarios():
        assert f"## {scenario.name} " in out
        actual = [line for line in out.split(f"## {scenario.name} ")[1].split("##")[0]
                  .splitlines() if line.startswith("| actual")]
        assert len(actual) == len(scenario.variants), scenario.name
    # What the studies set beyond what this controller declares is named, study by study,
    # not imposed (the scenario files are being tuned: read what they set).
    declared = {v.name for v in describe(pd).modelVariables}
    notes = {line.split(":")[1].strip(): line for line in out.splitlines()
             if line.startswith("note:")}
    expected = {}
    for scenario in all_scenarios():
        specs = run_specs(scenario, table_one(), osc_period=0.25)
        missing = sorted({k for spec in specs for k in spec.controller} - declared)
        if missing:
            expected[scenario.name] = missing
    assert expected, "no standard study sets anything beyond this controller's contract"
    assert set(notes) == set(expected), notes
    for name, missing in expected.items():
        assert f"does not declare {', '.join(missing)}; not applied" in notes[name]


def test_metrics_note_the_parameters_not_applied(pd, tmp_path):
    studies = run_all([SHORT], tmp_path, controller_fmu=pd)
    rows = json.loads((tmp_path / "metrics.json").read_text())["study_short"]
    assert {frozenset(r["not_applied"].split(", ")) for r in rows} == {
        frozenset({"grasp_x_travel", "lc_pole_x1", "zoh_compensation"}),
        frozenset({"grasp_x_travel", "lc_pole_x1", "lc_pole_z1", "zoh_compensation"})}
    text = (tmp_path / "metrics.md").read_text()
    assert "Scenario parameters not applied" in text and "lc_pole_z1" in text
    assert all(r.not_applied for r in studies[0].runs)
    # The project's controller declares all of them: nothing to note.
    own = run_scenario(SHORT)
    assert all(m["not_applied"] == "" for m in own.metrics)


def test_a_crashing_controller_ends_its_run_with_a_verdict(crashing):
    study = run_scenario(SHORT, controller_fmu=crashing)
    assert study.runs and all(r.verdict == "unstable: the controller FMU crashed: signal 11 "
                                           "(SIGSEGV)" for r in study.runs)
    done = aerialarm("byoc", crashing, "--studies", SHORT)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "the controller FMU crashed: signal 11" in done.stdout


def test_runs_that_all_fail_at_t0_still_write_their_metrics(tmp_path):
    at_once = c_fmu.build(tmp_path, "AtOnce", crash_after=0)
    done = aerialarm("run", SHORT, "--controller", at_once, "--out", tmp_path / "out")
    assert done.returncode == 0, done.stderr[-3000:]
    assert "figure not drawn" in done.stderr and "Traceback" not in done.stderr
    rows = json.loads((tmp_path / "out" / "metrics.json").read_text())["study_short"]
    assert len(rows) == 4 and all("crashed" in r["verdict"] for r in rows)


def spec(**controller) -> RunSpec:
    study = find(SHORT)
    from aerialarm.master import run_specs, table_one

    base = run_specs(study, table_one())[1]
    return RunSpec(study="s", kind="actual", variant="v", plant=base.plant,
                   controller={**base.controller, **controller}, duration=0.05, step=0.001)


@pytest.mark.parametrize("isolate", [False, True])
def test_an_fmi_error_carries_the_fmus_own_message(pd, isolate):
    with pytest.raises(FmuError, match=r"PDController: fmi2SetReal\(m1 = -0.5\) failed: "
                                       r"PD controller: mass/inertia \(vr 21\) = -0.5 must be "
                                       "positive"):
        co_simulate(spec(m1=-0.5), PLANT_FMU, pd, isolate=isolate, backend="fmpy")


def test_the_plants_message_too():
    bad = spec()
    bad.plant["m1"] = -0.5
    with pytest.raises(FmuError, match=r"AerialArmPlant: fmi2SetReal\(m1 = -0.5\) failed: .*"
                                       "below its minimum"):
        co_simulate(bad, PLANT_FMU, CONTROLLER_FMU, backend="fmpy")


def test_a_controller_failing_during_setup_leaks_no_instance(pd):
    # The FMPy loop (backend="fmpy"), whose Fmu handle this is about; the library it loads
    # is the one unpacked by aerialarm.fmu.
    _, directory = unpacked(pd)
    # The same library FMPy loads (dlopen returns the loaded copy); held open here, so its
    # instance count survives FMPy unloading it after each run.
    library = ctypes.CDLL(str(Path(directory) / "binaries" / "linux64" / "PDController.so"))
    assert co_simulate(spec(), PLANT_FMU, pd, isolate=False, backend="fmpy").stable
    assert library.pd_live_instances() == 0
    for _ in range(3):
        with pytest.raises(FmuError):
            co_simulate(spec(J1=0.0), PLANT_FMU, pd, isolate=False, backend="fmpy")
    assert library.pd_live_instances() == 0


def test_run_checks_the_controller_interface_first(tmp_path):
    done = aerialarm("run", SHORT, "--controller", PLANT_FMU, "--out", tmp_path)
    assert done.returncode == 1
    assert "does NOT conform" in done.stderr and "Traceback" not in done.stderr
    assert "[1/" not in done.stderr and not (tmp_path / "metrics.md").exists()
