"""Runs studies: identification, the closed-loop runs, metrics, CSV, figures.

    from aerialarm.runner import run_scenario
    study = run_scenario("oscillation_case_e")          # a name in scenarios/, a path, or a
    study.runs[0].signals["theta12"]                    # Scenario object
    study.metrics[0]["x1_peak_error_after"]
"""

from __future__ import annotations

import csv
import sys
import time as wallclock
from dataclasses import dataclass
from pathlib import Path

from . import CONTROLLER_FMU, PLANT_FMU
from .errors import UserError
from .free_swing import simulate_free_swing, swing_period
from .master import RunResult, co_simulate, model_parameters, run_specs, table_one
from .metrics import run_metrics
from .outputs import prepare_outputs
from .scenario import Scenario, deviated, distinct, resolve


class StudiesFailed(UserError):
    """Some studies of a `run_all` could not be run; the others' outputs are written."""


@dataclass
class StudyResult:
    scenario: Scenario
    runs: list[RunResult]
    metrics: list[dict]
    identified_period: float | None
    limits: dict

    def run(self, label: str) -> RunResult:
        for r in self.runs:
            if r.spec.label == label:
                return r
        raise KeyError(f"{self.scenario.name} has no run {label!r} "
                       f"(runs: {[r.spec.label for r in self.runs]})")


def identify_period(plant_fmu=PLANT_FMU, parameters: dict | None = None) -> float:
    """The report's identification: the Case-E arm released from 60° with gravity off and
    no input, PVTOL and rotor free; the period of the swing of the plant with `parameters`
    (Table I when None: the report's 0.255 s)."""
    values = {k: v for k, v in (parameters or {}).items() if k != "g"}
    swing = simulate_free_swing(plant_fmu, stop_time=2.0, step=1e-4, start_values=values)
    return swing_period(swing["time"], swing["theta12"])


def plant_limits(spec_plant: dict, plant_fmu=PLANT_FMU) -> dict:
    from fmpy import read_model_description

    starts = {v.name: v.start for v in read_model_description(str(plant_fmu)).modelVariables}
    limits = {k: float(spec_plant.get(k, starts[k]))
              for k in ("u_t_min", "u_t_max", "u_r_max", "tau_max")}
    limits["enabled"] = bool(spec_plant.get("limits_enabled", True))
    return limits


def run_scenario(scenario: Scenario | str | Path, *, plant_fmu=PLANT_FMU,
                 controller_fmu=CONTROLLER_FMU, progress=None,
                 isolate: bool | None = None) -> StudyResult:
    """Runs every run of one study and computes its metrics.

    `progress(done, total, label, seconds)` is called after each run, if given. `isolate`:
    see master.co_simulate (default: foreign FMUs run in a child process). Each metrics row
    has `not_applied`: the scenario's controller parameters this controller does not
    declare, comma-separated ("" when every one was applied)."""
    scenario = resolve(scenario)
    period = None
    nominal = table_one(plant_fmu)
    if scenario.identify_period:
        # As an experimenter would: the arm that is flown is the one that is swung, so the
        # identification sees the real (deviated) parameters, not Table I. It is always the
        # elastic arm's swing (a rigid joint has none): a Case-R study is driven at the same
        # period as Case-E, so that both cases track the same desired θ12.
        believed, _ = model_parameters(scenario, scenario.variants[0], nominal)
        period = identify_period(plant_fmu, deviated(believed, scenario.deviations, True))
    specs = run_specs(scenario, nominal, period)
    runs, metrics = [], []
    limits = None
    for i, spec in enumerate(specs):
        result = co_simulate(spec, plant_fmu, controller_fmu, isolate=isolate)
        run_limits = plant_limits(spec.plant, plant_fmu)
        limits = limits or run_limits
        runs.append(result)
        metrics.append({**run_metrics(result, scenario.split_time, run_limits),
                        "not_applied": ", ".join(result.not_applied)})
        if progress:
            progress(i + 1, len(specs), f"{scenario.name}: {spec.label}", result.wall_time)
    return StudyResult(scenario=scenario, runs=runs, metrics=metrics,
                       identified_period=period, limits=limits)


def write_csv(result: RunResult, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    names = list(result.signals)
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        columns = [result.signals[n] for n in names]
        for row in zip(*columns):
            writer.writerow([repr(float(v)) for v in row])


def print_progress(done: int, total: int, label: str, seconds: float) -> None:
    print(f"  [{done}/{total}] {label} ({seconds:.1f} s)", file=sys.stderr, flush=True)


def write_study(study: StudyResult, out: Path) -> str | None:
    """The study's CSV files and figure; returns why the figure could not be drawn (a
    study whose runs have no samples, e.g. all failed at t = 0), or None. The CSV files and
    the metrics never depend on the figure."""
    from .figures import study_figure

    for r in study.runs:
        write_csv(r, out / study.scenario.name / f"{r.spec.key}.csv")
    note = ""
    if study.identified_period is not None:
        note = (f"θ12 oscillation at the identified free-swing period "
                f"{study.identified_period:.4f} s (report: 0.255 s)")
    if not any(r.signals["time"].size > 1 for r in study.runs):
        return "no run has samples to draw"
    try:
        study_figure(study.scenario, study.runs, study.limits,
                     out / f"{study.scenario.name}.png", note=note)
    except Exception as error:  # the figure is a view of the data, never worth the data
        return f"{type(error).__name__}: {error}"
    return None


def not_applied_notes(studies: list[StudyResult], controller_fmu) -> str:
    """A Markdown note per study of the controller parameters that were not applied."""
    lines = []
    for s in studies:
        names = sorted({n for m in s.metrics for n in m.get("not_applied", "").split(", ")
                        if n})
        if names:
            lines.append(f"* {s.scenario.name}: {Path(controller_fmu).name} does not declare "
                         f"{', '.join(names)}; the scenario's values were not applied "
                         "(not part of the controller contract).")
    if not lines:
        return ""
    return "\n".join(["## Scenario parameters not applied", ""] + lines + [""])


def write_metrics(studies: list[StudyResult], out: Path, controller_fmu) -> None:
    """metrics.md and metrics.json of the studies so far (rewritten after each study, so
    that a study that fails later never takes the earlier ones' metrics with it)."""
    from .metrics import json_table, markdown_table

    rows = {s.scenario.name: s.metrics for s in studies}
    splits = {s.scenario.name: s.scenario.split_time for s in studies}
    notes = not_applied_notes(studies, controller_fmu)
    (out / "metrics.md").write_text(markdown_table(rows, splits) + ("\n" + notes if notes
                                                                    else ""))
    (out / "metrics.json").write_text(json_table(rows))


def run_all(names: list, out: Path, *, plant_fmu=PLANT_FMU,
            controller_fmu=CONTROLLER_FMU) -> list[StudyResult]:
    """Runs the named studies (names, .toml paths or Scenario objects) and writes their CSV,
    figures and metrics under `out`, study by study. Every scenario and the output
    directory are checked before the first run; a study that fails is reported and the
    others are still run and written (then StudiesFailed is raised at the end)."""
    started = wallclock.perf_counter()
    scenarios = distinct([resolve(name) for name in names])
    out = Path(out)
    prepare_outputs(out, [s.name for s in scenarios])
    studies, failures = [], []
    for n, scenario in enumerate(scenarios, 1):
        print(f"[{n}/{len(scenarios)}] {scenario.name}: {scenario.title}", file=sys.stderr,
              flush=True)
        try:
            study = run_scenario(scenario, plant_fmu=plant_fmu, controller_fmu=controller_fmu,
                                 progress=print_progress)
        except (UserError, ValueError, OSError) as error:
            print(f"  error: {scenario.name}: {error}", file=sys.stderr, flush=True)
            failures.append(f"{scenario.name}: {error}")
            continue
        if study.identified_period is not None:
            print(f"  identified free-swing period: {study.identified_period:.5f} s "
                  "(report 0.255 s)", file=sys.stderr)
        problem = write_study(study, out)
        if problem:
            print(f"  {scenario.name}: figure not drawn ({problem}); CSV and metrics are "
                  "written", file=sys.stderr)
        studies.append(study)
        write_metrics(studies, out, controller_fmu)
    if studies:
        from . import report_table

        # The report's own identification (Table I's arm) for the table's period row.
        report_table.write(studies, out, identify_period(plant_fmu))
        print(f"wrote {out / 'report_table.md'} (the report's numbers against ours)",
              file=sys.stderr)
    print(f"wrote {out / 'metrics.md'}, {out / 'metrics.json'}, figures and CSV "
          f"in {wallclock.perf_counter() - started:.0f} s", file=sys.stderr)
    if failures:
        raise StudiesFailed(f"{len(failures)} of {len(scenarios)} studies failed (the others' "
                            "results are written): " + "; ".join(failures))
    return studies
