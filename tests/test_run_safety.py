"""What `check`, `run` and the Python API refuse before computing anything, and what they
never lose: colliding labels and names, names escaping --out, steps that do not divide the
duration, Scenario objects changed in Python, bad output paths; metrics written study by
study; FMUs cached by content and their unpacked copies removed at exit."""

from __future__ import annotations

import dataclasses
import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from conftest import ROOT, _ensure_built
from aerialarm import CONTROLLER_FMU, PLANT_FMU
from aerialarm import runner
from aerialarm.fmu import FmuError, describe
from aerialarm.hosts import HOVER_CONTROLLER_FMU
from aerialarm.runner import StudiesFailed, run_all, run_scenario
from aerialarm.scenario import ScenarioError, Variant, find, load
from aerialarm.study import build_tasks, run_study

SHORT = ROOT / "tests" / "data" / "study_short.toml"


@pytest.fixture(scope="module", autouse=True)
def fmus():
    return [_ensure_built(p) for p in (PLANT_FMU, CONTROLLER_FMU, HOVER_CONTROLLER_FMU)]


def aerialarm(*args) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "python")}
    return subprocess.run([sys.executable, "-m", "aerialarm", *map(str, args)], cwd=ROOT,
                          env=env, capture_output=True, text=True, timeout=300)


def scenario_file(tmp_path: Path, name="tiny", *, labels=("a", "b"), duration=0.2,
                  step=0.001, file="s.toml") -> Path:
    variants = "".join(f'\n[[variant]]\nlabel = "{label}"\n' for label in labels)
    path = tmp_path / file
    path.write_text(textwrap.dedent(f"""\
        name = "{name}"
        case = "R"
        trajectory = "hold"
        duration = {duration}
        step = {step}
        """) + variants)
    return path


BAD = {
    "labels a b / a_b": (dict(labels=("a b", "a_b")), "variant[1].label"),
    "labels k.m. / km": (dict(labels=("k.m.", "km")), "both name their files 'km'"),
    "name ../x": (dict(name="../escaped"), "name: '../escaped'"),
    "absolute name": (dict(name="/tmp/escaped"), "name: '/tmp/escaped'"),
    "name a/b": (dict(name="a/b"), "name: 'a/b'"),
    "step 0.3 in 1 s": (dict(duration=1.0, step=0.3), "step: 0.3 s does not divide"),
}


@pytest.mark.parametrize("case", BAD)
def test_check_and_run_refuse_alike(tmp_path, case):
    options, message = BAD[case]
    path = scenario_file(tmp_path, **options)
    with pytest.raises(ScenarioError, match=re.escape(message)):
        load(path)
    for command in (["check", path], ["run", path, "--out", tmp_path / "out"]):
        done = aerialarm(*command)
        assert done.returncode == 2, (command, done.stderr)
        assert message in done.stderr and "Traceback" not in done.stderr
    # Nothing was computed or written, and nothing outside --out either.
    assert not (tmp_path / "out").exists() and not Path("/tmp/escaped").exists()


def test_two_files_of_one_name_are_refused_before_any_run(tmp_path):
    one = scenario_file(tmp_path, file="one.toml")
    two = scenario_file(tmp_path, file="two.toml", labels=("c",))
    for command in (["check", one, two], ["run", one, two, "--out", tmp_path / "out"]):
        done = aerialarm(*command)
        assert done.returncode == 2
        assert "are both named 'tiny'" in done.stderr and "[1/" not in done.stderr


def test_output_path_problems_are_reported_before_any_run(tmp_path):
    file = tmp_path / "a-file"
    file.write_text("")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "study_short").write_text("")  # where the study's CSVs would go
    for out, message in ((file, "exists and is not a directory"),
                         (file / "sub", "cannot be written"),
                         (tmp_path / "out", "study directory")):
        done = aerialarm("run", SHORT, "--out", out)
        assert done.returncode == 2, done.stderr
        assert message in done.stderr and "Traceback" not in done.stderr
        assert "[1/" not in done.stderr  # no run computed


def test_one_failing_study_keeps_the_others_metrics(tmp_path, monkeypatch):
    good = find(SHORT)
    bad = dataclasses.replace(good, name="fails")
    real = runner.run_scenario

    def failing(scenario, **kw):
        if scenario.name == "fails":
            raise FmuError("AerialArmController: fmi2DoStep failed: a test's failure")
        return real(scenario, **kw)

    monkeypatch.setattr(runner, "run_scenario", failing)
    for order in ([bad, good], [good, bad]):
        out = tmp_path / "-".join(s.name for s in order)
        with pytest.raises(StudiesFailed, match="a test's failure"):
            run_all(order, out)
        metrics = json.loads((out / "metrics.json").read_text())
        assert list(metrics) == ["study_short"] and len(metrics["study_short"]) == 4
        assert "## study_short" in (out / "metrics.md").read_text()


@pytest.mark.parametrize("change, message", [
    (dict(step=-1.0), "step: -1.0 must be positive"),
    (dict(duration=1.0, step=0.3), "does not divide"),
    (dict(variants=[Variant("a b"), Variant("a_b")]), "variant[1].label"),
    (dict(name="../x"), "name: '../x'"),
    (dict(seed=-3), "sensors.seed"),
])
def test_scenario_objects_are_validated_wherever_they_enter(tmp_path, change, message):
    changed = dataclasses.replace(find(SHORT), **change)
    calls = [lambda: run_scenario(changed), lambda: run_all([changed], tmp_path / "out"),
             lambda: run_study(changed, 1, out=tmp_path, workers=0, progress=False),
             lambda: build_tasks(changed, [0], 1)]
    for call in calls:
        with pytest.raises(ScenarioError) as error:
            call()
        assert message in str(error.value)
    assert not (tmp_path / "out").exists() and not list(tmp_path.glob("*/runs.csv"))


def test_fmus_are_cached_by_content_not_by_path(tmp_path):
    mine = tmp_path / "Mine.fmu"
    shutil.copy(HOVER_CONTROLLER_FMU, mine)
    assert describe(mine).modelName == "AerialArmHoverController"
    shutil.copy(CONTROLLER_FMU, mine)  # rebuilt in place
    assert describe(mine).modelName == "AerialArmController"
    study = run_scenario(SHORT, controller_fmu=mine)
    hover = run_scenario(SHORT, controller_fmu=HOVER_CONTROLLER_FMU)
    own = run_scenario(SHORT)
    x1 = [r.signals["x1"][-1] for r in study.runs]
    assert x1 == [r.signals["x1"][-1] for r in own.runs]
    assert x1 != [r.signals["x1"][-1] for r in hover.runs]


def test_unpacked_fmus_are_removed_when_the_process_ends(tmp_path):
    script = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(ROOT / 'python')!r})
        from aerialarm.fmu import unpacked
        from aerialarm.runner import run_scenario
        study = run_scenario({str(SHORT)!r}, isolate=True)   # forked children too
        print(unpacked({str(PLANT_FMU)!r})[1]); print(unpacked({str(CONTROLLER_FMU)!r})[1])
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=300, env={**os.environ, "TMPDIR": str(tmp_path)})
    assert done.returncode == 0, done.stderr
    directories = done.stdout.split()
    assert len(directories) == 2 and all(d.startswith(str(tmp_path)) for d in directories)
    assert not any(Path(d).exists() for d in directories)
    assert list(tmp_path.iterdir()) == []
