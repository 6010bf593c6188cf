"""The native backend (the compiled master, python/aerialarm/native.py) against the FMPy
backend, the reference: every study gives the same verdicts, the same metrics and the same
signals (bit for bit: both run the same operations on the same FMUs in the same order); a
foreign controller, one that crashes and a refused start value are handled alike; the
checkout runs the extension the build just made."""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

import c_fmu
from conftest import ROOT
from aerialarm import CONTROLLER_FMU, PLANT_FMU, native
from aerialarm.errors import UserError
from aerialarm.fmu import FmuError
from aerialarm.master import RunSpec, co_simulate
from aerialarm.runner import run_scenario
from aerialarm.scenario import all_scenarios, find

SHORT = str(ROOT / "tests" / "data" / "study_short.toml")
#: Shortened so the suite stays fast, but past each study's events: the catch at
#: t_g = 2.67 s of the grasp studies, the 1 s split of the oscillation studies.
DURATION = {"grasp": 3.0, "oscillation": 1.5}
TOLERANCE = 1e-12


def shortened(scenario):
    kind = "grasp" if scenario.grasp else "oscillation"
    return replace(scenario, duration=min(scenario.duration, DURATION[kind]))


def run_with(backend: str, scenario, monkeypatch, **options):
    monkeypatch.setenv(native.BACKEND_VARIABLE, backend)
    return run_scenario(scenario, **options)


#: The one metric that is not a result of the run: how long it took.
TIMING = {"wall_time_s"}


def same_metrics(a: dict, b: dict) -> bool:
    def same(x, y):
        if isinstance(x, float) and isinstance(y, float) and math.isnan(x):
            return math.isnan(y)
        return x == y

    return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a if k not in TIMING)


def compare(fmpy_study, native_study) -> float:
    """Asserts the two studies' runs agree; returns the largest signal difference."""
    assert [r.spec.label for r in fmpy_study.runs] == [r.spec.label for r in native_study.runs]
    largest = 0.0
    for a, b in zip(fmpy_study.runs, native_study.runs):
        assert a.verdict == b.verdict, a.spec.label
        assert a.messages == b.messages and a.not_applied == b.not_applied
        assert list(a.signals) == list(b.signals)
        for name in a.signals:
            x, y = a.signals[name], b.signals[name]
            assert x.shape == y.shape and y.dtype == np.float64, (a.spec.label, name)
            if x.size:
                largest = max(largest, float(np.max(np.abs(x - y))))
            assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), (a.spec.label, name)
    for m, n in zip(fmpy_study.metrics, native_study.metrics):
        assert same_metrics(m, n), (m, n)
    return largest


@pytest.mark.parametrize("name", [s.name for s in all_scenarios()])
def test_every_study_is_the_same_with_both_backends(name, monkeypatch, capsys):
    scenario = shortened(find(name))
    reference = run_with("fmpy", scenario, monkeypatch)
    study = run_with("native", scenario, monkeypatch)
    largest = compare(reference, study)
    assert largest <= TOLERANCE
    with capsys.disabled():
        print(f"\n  {name}: {len(study.runs)} runs of {scenario.duration:g} s, largest "
              f"signal difference {largest:g} (bit-identical)", end="")


@pytest.fixture(scope="module")
def pd(tmp_path_factory):
    return c_fmu.build(tmp_path_factory.mktemp("pd"), "PDController")


def test_a_foreign_controller_runs_isolated_and_the_same(pd, monkeypatch):
    reference = run_with("fmpy", SHORT, monkeypatch, controller_fmu=pd)
    study = run_with("native", SHORT, monkeypatch, controller_fmu=pd)
    assert compare(reference, study) == 0.0
    assert any(r.signals["time"].size > 1000 for r in study.runs)


def test_a_crashing_controller_is_a_verdict_not_a_crash(tmp_path, monkeypatch):
    crashing = c_fmu.build(tmp_path, "Crashing", crash_after=5)
    study = run_with("native", SHORT, monkeypatch, controller_fmu=crashing)
    assert study.runs and all(r.verdict == "unstable: the controller FMU crashed: signal 11 "
                              "(SIGSEGV)" for r in study.runs)


def spec(**plant) -> RunSpec:
    return RunSpec(study="s", kind="actual", variant="v", plant=plant, controller={},
                   duration=0.05, step=0.001)


@pytest.mark.parametrize("controller", ["project", "pd"])
def test_a_refused_start_value_is_the_same_error_with_the_fmus_message(controller, pd):
    fmu = CONTROLLER_FMU if controller == "project" else pd
    errors = []
    for backend in native.BACKENDS:
        with pytest.raises(FmuError) as raised:
            co_simulate(spec(m1=-0.5), PLANT_FMU, fmu, backend=backend)
        errors.append((str(raised.value), raised.value.status))
    assert errors[0] == errors[1]
    assert errors[0][0].startswith("AerialArmPlant: fmi2SetReal(m1 = -0.5) failed: ")
    assert errors[0][1] == 3


def test_an_unknown_backend_is_refused():
    with pytest.raises(UserError, match="unknown backend 'ctypes'"):
        co_simulate(spec(), backend="ctypes")


def test_the_backend_option_is_taken_anywhere_on_the_line(monkeypatch):
    monkeypatch.delenv(native.BACKEND_VARIABLE, raising=False)
    assert native.default_backend() == "native"
    rest = native.take_backend_option(["run", "--backend", "fmpy", "grasp_case_r"])
    assert rest == ["run", "grasp_case_r"] and native.default_backend() == "fmpy"


def test_the_command_runs_a_study_with_either_backend(tmp_path):
    outputs = {}
    for backend in native.BACKENDS:
        out = tmp_path / backend
        done = subprocess.run([sys.executable, "-m", "aerialarm", "run", SHORT, "--backend",
                               backend, "--out", str(out)], capture_output=True, text=True,
                              cwd=tmp_path)
        assert done.returncode == 0, done.stderr[-3000:]
        outputs[backend] = {p.name: p.read_text() for p in (out / "study_short").glob("*.csv")}
    assert outputs["native"] == outputs["fmpy"] and outputs["native"]


def test_the_checkout_loads_the_extension_its_build_made():
    module = native.extension()
    assert module.__file__ == str(native.CHECKOUT_EXTENSION)
    # What the extension is built from (not the crates' tests, which cargo builds apart).
    sources = [p for crate in ("cosim_master", "cosim_master_py")
               for p in [ROOT / crate / "Cargo.toml", ROOT / crate / "build.rs",
                         *(ROOT / crate / "src").rglob("*")] if p.is_file()]
    newest = max(p.stat().st_mtime for p in sources)
    assert native.CHECKOUT_EXTENSION.stat().st_mtime >= newest, (
        "the native master is older than its sources: run `cargo run --release -p packaging`")
