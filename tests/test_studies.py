"""The report's findings (Sec. II, Figs. 3-6), asserted on the studies of scenarios/ run
through FMPy exactly as `python -m aerialarm run` runs them.

Every assertion that involves sensor noise is checked for three noise seeds: a finding that
holds for one realization only is not a finding. Each (study, seed) is run once per session.
The numbers quoted in the comments are those measured with seeds 1-3 (docs/reproduction.md
has the full table); every bound leaves a margin over them.
"""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from aerialarm import __main__ as cli
from aerialarm.hosts import HOVER_CONTROLLER_FMU
from aerialarm.figures import study_figure
from aerialarm.metrics import json_table, markdown_table
from aerialarm.runner import identify_period, run_all, run_scenario
from aerialarm.scenario import Deviations, ScenarioError, find, load, parse

SEEDS = (1, 2, 3)

#: A deviation pattern other than the scenarios' own (Table II's magnitudes, every sign and
#: offset direction flipped): a finding must not hinge on which way the model is wrong.
OTHER_DEVIATIONS = Deviations(masses=-0.02, inertias=-0.10, d2=(0.01, 0.0), dG=(0.01, 0.0),
                              ke=-0.05)


@pytest.fixture(scope="session")
def study(plant_fmu, controller_fmu):
    """study(name, seed) -> StudyResult, each run once per session."""
    cache = {}

    def get(name: str, seed: int = 1, deviations: Deviations | None = None):
        key = (name, seed, repr(deviations))
        if key not in cache:
            scenario = dataclasses.replace(find(name), seed=seed)
            if deviations is not None:
                scenario = dataclasses.replace(scenario, deviations=deviations)
            cache[key] = run_scenario(scenario, plant_fmu=plant_fmu,
                                      controller_fmu=controller_fmu)
        return cache[key]

    return get


def controller_default(controller_fmu, name: str) -> float:
    """The start value the controller FMU declares for a parameter: trajectories 1 and 2
    are the report's by default, so the studies do not set them."""
    from fmpy import read_model_description

    variables = read_model_description(str(controller_fmu)).modelVariables
    return float(next(v.start for v in variables if v.name == name))


def metrics(study_result, label: str) -> dict:
    return next(m for m in study_result.metrics if m["run"] == label)


def after(run, start: float, name: str) -> np.ndarray:
    s = run.signals
    return s[name][s["time"] >= start]


# --- Link-velocity amplification, Case-E (Fig. 6) ----------------------------------------

@pytest.mark.parametrize("deviations", [None, OTHER_DEVIATIONS], ids=["table2", "other"])
@pytest.mark.parametrize("seed", SEEDS)
def test_oscillation_case_e_holds_the_position_about_a_centimetre(study, seed, deviations):
    # "A good position tracking performance, with less than 1 cm of maximum error" after the
    # transient (split at 1 s), with the link swinging the report's 0.2 rad and the torques
    # saturated. z1 is within 1 cm (~3 mm of it the steady offset of the mass error, the
    # rest the 30 Hz position noise); x1 is disturbed by the saturated u_r: measured
    # 0.7-1.6 cm over the seeds and both deviation patterns, asserted 2 cm (README lists it).
    s = study("oscillation_case_e", seed, deviations)
    for m in s.metrics:
        assert m["verdict"] == "stable", m
        assert m["z1_peak_error_after"] < 0.01, m
        assert m["x1_peak_error_after"] < 0.02, m
    # The Fig. 6 insets: x1 and z1 within ±1 cm over 2.5-3 s.
    for run in s.runs:
        for output in ("x1", "z1"):
            t, v = run.signals["time"], run.signals[output]
            window = v[(t >= 2.5) & (t <= 3.0)]
            assert np.max(np.abs(window)) < 0.01, (run.spec.label, output)


@pytest.mark.parametrize("deviations", [None, OTHER_DEVIATIONS], ids=["table2", "other"])
@pytest.mark.parametrize("seed", SEEDS)
def test_oscillation_case_e_amplifies_the_link_velocity_more_than_five_times(
        study, seed, deviations, controller_fmu):
    s = study("oscillation_case_e", seed, deviations)
    m = metrics(s, "actual limits on")
    assert m["velocity_ratio"] > 5.0, m  # measured 5.96-6.54 (Table II), 5.32-5.77 (other)
    # And it is the link that is fast: it reaches the desired velocity amplitude A ω, with
    # the report's A = 0.2 rad the controller's default.
    amplitude = controller_default(controller_fmu, "osc_amplitude")
    assert amplitude == pytest.approx(0.2)
    omega = 2 * math.pi / s.identified_period
    peak = np.max(np.abs(after(s.run("actual limits on"), 3.0, "theta12_dot")))
    assert peak > 0.9 * amplitude * omega, (peak, amplitude * omega)


@pytest.mark.parametrize("seed", SEEDS)
def test_oscillation_case_e_applies_torques_within_the_limits(study, seed):
    s = study("oscillation_case_e", seed)
    run = s.run("actual limits on")
    assert run.spec.plant["limits_enabled"] is True
    sig = run.signals
    assert np.max(np.abs(sig["u_r_applied"])) <= s.limits["u_r_max"] + 1e-12
    assert np.max(np.abs(sig["tau_applied"])) <= s.limits["tau_max"] + 1e-12
    # "The PVTOL and motor torques are saturated in order to simulate the physical
    # limits": at 0.2 rad the demand exceeds them (a bound of the model, not of the
    # controller: u_r − τ = J1 θ̈1 − dGx u_t), and the loop stays stable on them.
    m = metrics(s, "actual limits on")
    assert m["verdict"] == "stable", m
    assert m["fraction_at_limit"] > 0.0, m


@pytest.mark.parametrize("seed", SEEDS)
def test_oscillation_case_e_tracks_theta12_within_half_its_amplitude(study, seed,
                                                                     controller_fmu):
    s = study("oscillation_case_e", seed)
    amplitude = controller_default(controller_fmu, "osc_amplitude")
    m = metrics(s, "actual limits on")
    # Measured 0.086 rad = 0.43 A: the saturated torques cost θ12 tracking.
    assert m["theta12_peak_error_after"] < 0.5 * amplitude, m
    # Bounded, not slowly growing: the last second's error is no larger than the bound.
    run = s.run("actual limits on")
    error = after(run, 4.0, "theta12_d") - after(run, 4.0, "theta12")
    assert np.max(np.abs(error)) < 0.5 * amplitude


def test_the_runner_identifies_the_free_swing_period_as_the_report(study, plant_fmu):
    # Table I's arm swings with the report's 0.255 s; the flown (deviated: +10 % inertias,
    # +5 % ke, d2 0.01 m longer) arm, which the studies identify and use, 3 % slower.
    assert identify_period(plant_fmu) == pytest.approx(0.255, rel=0.005)
    periods = {study(n).identified_period for n in ("oscillation_case_e", "oscillation_case_r")}
    assert len(periods) == 1, "both cases are driven at the same period"
    assert periods.pop() == pytest.approx(0.2628, rel=0.002)


# --- Link-velocity amplification, Case-R (Fig. 5) ----------------------------------------

@pytest.mark.parametrize("seed", SEEDS)
def test_oscillation_case_r_without_limits_tracks_better_than_case_e(study, seed):
    # "Here the tracking performance is even better than Case-E": Case-E's saturated
    # torques cost it x1 and θ12 (measured rigid/elastic 0.2-0.3); z1, which costs no
    # torque, is the same designed error ODE under the same noise in both (within 10 %).
    rigid = metrics(study("oscillation_case_r", seed), "actual limits off")
    elastic = metrics(study("oscillation_case_e", seed), "actual limits on")
    assert rigid["verdict"] == "stable", rigid
    for output in ("x1", "theta12"):
        key = f"{output}_peak_error_after"
        assert rigid[key] < 0.6 * elastic[key], (output, rigid[key], elastic[key])
    key = "z1_peak_error_after"
    assert rigid[key] <= 1.1 * elastic[key], (rigid[key], elastic[key])


@pytest.mark.parametrize("deviations", [None, OTHER_DEVIATIONS], ids=["table2", "other"])
@pytest.mark.parametrize("seed", SEEDS)
def test_oscillation_case_r_needs_torques_far_beyond_the_limits(study, seed, deviations):
    s = study("oscillation_case_r", seed, deviations)
    m = metrics(s, "actual limits off")
    # Measured: u_r 56-65 N.m (~20 × 3), τ 47-54 N.m (~10 × 5), both deviation patterns.
    assert m["u_r_peak"] > 10 * s.limits["u_r_max"], m
    assert m["tau_peak"] > 5 * s.limits["tau_max"], m
    elastic = metrics(study("oscillation_case_e", seed, deviations), "actual limits on")
    assert m["u_r_peak"] > 5 * elastic["u_r_peak"] and m["tau_peak"] > 4 * elastic["tau_peak"]
    # Fig. 5's torque insets, u_r 62-63.5 and τ 51-54 N.m at the peaks once the amplitude is
    # reached: the nominal run's peaks after the ramp, within 5 % of those ranges, with the
    # report's deviations (the torque scales with the flown inertias: with the other
    # pattern, 10 % lighter, u_r is 55.5 N.m).
    run = s.run("nominal limits off")
    for name, lo, hi in (("u_r", 62.0, 63.5), ("tau", 51.0, 54.0)) if deviations is None else ():
        peak = np.max(np.abs(after(run, 3.0, name)))
        assert 0.95 * lo < peak < 1.05 * hi, (name, peak)


@pytest.mark.parametrize("deviations", [None, OTHER_DEVIATIONS], ids=["table2", "other"])
@pytest.mark.parametrize("seed", SEEDS)
def test_oscillation_case_r_with_limits_is_reported_unstable_cleanly(study, seed, deviations,
                                                                     tmp_path):
    s = study("oscillation_case_r", seed, deviations)
    for label in ("nominal limits on", "actual limits on"):
        run = s.run(label)
        assert run.verdict.startswith("unstable"), run.verdict
        assert run.signals["time"][-1] < s.scenario.duration
        # The run stops at the divergence: every recorded value is finite, so are the
        # metrics, and the tables and the figure are written.
        assert all(np.all(np.isfinite(v)) for v in run.signals.values()), label
        m = metrics(s, label)
        assert all(math.isfinite(v) for v in m.values() if isinstance(v, float)), m
    table = json.loads(json_table({s.scenario.name: s.metrics}))
    assert [r["verdict"] for r in table[s.scenario.name]][2:] == [
        s.run("nominal limits on").verdict, s.run("actual limits on").verdict]
    assert "unstable: diverged" in markdown_table({s.scenario.name: s.metrics},
                                                  {s.scenario.name: 1.0})
    figure = tmp_path / "oscillation_case_r.png"
    study_figure(s.scenario, s.runs, s.limits, figure)
    assert figure.stat().st_size > 10_000


# --- Aerial grasping, Case-R (Fig. 3) ----------------------------------------------------

@pytest.mark.parametrize("deviations", [None, OTHER_DEVIATIONS], ids=["table2", "other"])
@pytest.mark.parametrize("seed", SEEDS)
def test_grasp_case_r_unknown_mass_deviates_more_on_every_flat_output(study, seed,
                                                                       deviations):
    s = study("grasp_case_r", seed, deviations)
    assert all(m["verdict"] == "stable" for m in s.metrics), s.metrics
    known, unknown = metrics(s, "actual k.m."), metrics(s, "actual u.m.")
    # Measured (k.m. → u.m.): x1 10.4-10.6 → 10.9-11.1 cm, z1 2.7-3.0 → 22.3 cm, θ12 0.120
    # → 0.191 rad (Table II); 22.3 → 22.4-22.5 cm, 2.7 → 19.6 cm, 0.128 → 0.187 rad (the
    # other pattern: both runs share the noise before t_g, so the x1 gap is systematic).
    for output in ("x1", "z1", "theta12"):
        key = f"{output}_peak_error_after"
        assert unknown[key] > known[key], (output, known[key], unknown[key])


@pytest.mark.parametrize("seed", SEEDS)
def test_grasp_case_r_runs_stay_bounded_and_recover(study, seed):
    s = study("grasp_case_r", seed)
    for run in s.runs:  # nominal k.m., actual k.m., actual u.m.
        assert run.verdict == "stable", (run.spec.label, run.verdict)
        error = {o: after(run, 8.0, f"{o}_d") - after(run, 8.0, o)
                 for o in ("x1", "z1", "theta12")}
        # Back on the path and at rest for the last two seconds: x1 within 2 cm (the 30 Hz
        # noise is 1 cm 3σ); θ12 within 0.02 rad when the mass is known. Unknown, the
        # object's torque m_o g L sin θ12 on the 0.5 rad plateau is unmodelled and the LC,
        # without integral action, leaves θ12 a steady offset (measured 0.14 rad): steady,
        # not drifting.
        assert np.max(np.abs(error["x1"])) < 0.02, run.spec.label
        if run.spec.controller.get("known_object_mass", False):
            assert np.max(np.abs(error["theta12"])) < 0.02, run.spec.label
        else:
            assert np.ptp(error["theta12"]) < 0.02, run.spec.label
        # z1 settles where an LC without integral action must: 6 δ / λ² from its
        # reference, δ = g (m_real / m_model − 1) the unmodelled weight per model mass.
        believed = sum(run.spec.controller[k] for k in ("m1", "mm", "m2"))
        real = sum(run.spec.plant[k] for k in ("m1", "mm", "m2")) + s.scenario.grasp["m_o"]
        if run.spec.controller.get("known_object_mass", False):
            believed += s.scenario.grasp["m_o"]
        lam = s.scenario.controller.get("lc_pole_z1", -10.0)
        offset = 6 * 9.81 * (real / believed - 1) / lam**2
        # Sign: heavier than believed, the plant sags (+z is down), so z1_d − z1 < 0.
        assert np.mean(error["z1"]) == pytest.approx(-offset, abs=0.1 * abs(offset) + 0.005)


@pytest.mark.parametrize("deviations", [None, OTHER_DEVIATIONS], ids=["table2", "other"])
def test_grasp_case_r_flies_the_reports_trajectory_through_fig_3s_insets(study, deviations):
    s = study("grasp_case_r", 1, deviations)
    for run in s.runs:
        assert run.verdict == "stable", (run.spec.label, run.verdict)
        t, sig = run.signals["time"], run.signals

        def window(name, t0, t1):
            return sig[name][(t >= t0) & (t <= t1)]
        # The desired path is the report's: x1_d 7.40 m at t_g and 9.84 m at 5 s, through
        # both x1 insets (their ticks, not their edges: 7.4-8 m over 2.63-2.95 s, where x1_d
        # is 7.29-8.05 m; 9.5-9.9 m over 4.5-5.5 s, 9.70-9.92 m), z1_d passing 0.36 m just
        # after t_g, θ12_d on its 0.5 rad plateau through the catch.
        at = lambda name, when: float(np.interp(when, t, sig[name]))  # noqa: E731
        assert at("x1_d", 2.67) == pytest.approx(7.40, abs=0.01)
        assert at("x1_d", 5.0) == pytest.approx(9.84, abs=0.01)
        assert 7.25 < window("x1_d", 2.63, 2.95).min() and window("x1_d", 2.63, 2.95).max() < 8.1
        assert 9.5 < window("x1_d", 4.5, 5.5).min() and window("x1_d", 4.5, 5.5).max() < 9.95
        z = window("z1_d", 2.62, 3.3)
        assert abs(z.max() - 0.36) < 0.002 and z.min() < 0.3
        assert np.all(np.abs(window("theta12_d", 2.5, 2.7) - 0.5) < 1e-3)
        # And the vehicle with it: x1 within 15 cm of the inset band (the 30 Hz positions
        # lag 7 cm at 2.6 m/s), θ12 within Fig. 3's 0.4-0.5 rad inset less the impact dip.
        x = window("x1", 2.63, 2.95)
        assert 7.15 < x.min() and x.max() < 8.15, run.spec.label
        assert window("theta12", 2.5, 3.5).min() > 0.25, run.spec.label


# --- Aerial grasping, Case-E (Fig. 4 and the ke = 50 remark) ------------------------------

@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("label", ["actual high stiffness ke=30", "actual low stiffness ke=8"])
def test_grasp_case_e_tracks_the_position_about_as_well_as_case_r(study, seed, label):
    rigid = metrics(study("grasp_case_r", seed), "actual k.m.")
    elastic = metrics(study("grasp_case_e", seed), label)
    assert elastic["verdict"] == "stable", elastic
    # "About as well": within 1.5 × Case-R's post-grasp peak position errors (measured
    # 0.7-1.15 ×).
    for output in ("x1", "z1"):
        key = f"{output}_peak_error_after"
        assert elastic[key] < 1.5 * rigid[key], (output, rigid[key], elastic[key])
    # "With a clear difference in the absolute link orientation θ12" (measured 2.3-5 ×).
    assert elastic["theta12_peak_error_after"] > 1.5 * rigid["theta12_peak_error_after"]


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("label", ["actual high stiffness ke=30", "actual low stiffness ke=8"])
def test_grasp_case_e_costs_much_more_control_effort_than_case_r(study, seed, label):
    s = study("grasp_case_e", seed)
    rigid = metrics(study("grasp_case_r", seed), "actual k.m.")
    elastic = metrics(s, label)
    # Measured: τ 15-26 N.m and u_r 15-31 N.m against Case-R's 2.4 and 3.0 (≥ 5 ×); as in
    # the report's Fig. 4, beyond the (not enforced) limits.
    for name, limit in (("u_r", "u_r_max"), ("tau", "tau_max")):
        assert elastic[f"{name}_peak"] > 3 * rigid[f"{name}_peak"], (name, elastic, rigid)
        assert elastic[f"{name}_peak"] > s.limits[limit], name


@pytest.mark.parametrize("seed", SEEDS)
def test_grasp_case_e_with_ke_50_grasps_with_the_limits_enforced(study, seed):
    s = study("grasp_case_e_ke50", seed)
    rigid = metrics(study("grasp_case_r", seed), "actual k.m.")
    for label in ("nominal ke=50", "actual ke=50"):
        run = s.run(label)
        assert run.spec.plant["limits_enabled"] is True
        assert run.verdict == "stable", (label, run.verdict)
        sig = run.signals
        assert np.max(np.abs(sig["u_r_applied"])) <= s.limits["u_r_max"] + 1e-12
        assert np.max(np.abs(sig["tau_applied"])) <= s.limits["tau_max"] + 1e-12
        m = metrics(s, label)
        # The grasp holds: position within 15 cm / 6 cm after the catch (measured 12.5 / 4.5),
        # and back on the path, link hanging, for the last two seconds.
        assert m["x1_peak_error_after"] < 0.15 and m["z1_peak_error_after"] < 0.06, m
        # θ12 holds the object on its 0.5 rad plateau through the spring, whose stiffness the
        # actual run's model has 5 % wrong: a steady offset (measured 0.056-0.061 rad).
        for output, bound in (("x1", 0.02), ("theta12", 0.08)):
            error = after(run, 8.0, f"{output}_d") - after(run, 8.0, output)
            assert np.max(np.abs(error)) < bound, (label, output)
            assert np.ptp(error) < 0.03, (label, output)
    # "A less performant tracking of θ12" than the rigid arm (measured 0.70 vs 0.12 rad).
    assert metrics(s, "actual ke=50")["theta12_peak_error_after"] > \
        2 * rigid["theta12_peak_error_after"]
    # The stiffness is what makes it possible: under the same limits ke = 8 diverges.
    for label in ("nominal ke=8", "actual ke=8"):
        assert s.run(label).verdict.startswith("unstable"), s.run(label).verdict


# --- Scenario files: a bad file is rejected, naming the key -------------------------------

GOOD = {"name": "t", "case": "E", "trajectory": "grasp", "duration": 5.0,
        "grasp": {"t_g": 2.0}, "controller": {"lc_pole_x1": -8.0}}


def with_(path: str, value):
    data = json.loads(json.dumps(GOOD))
    *tables, key = path.split(".")
    node = data
    for t in tables:
        node = node.setdefault(t, {})
    node[key] = value
    return data


def test_a_good_scenario_parses():
    s = parse(GOOD)
    assert s.elastic and s.grasp["t_g"] == 2.0 and s.controller["lc_pole_x1"] == -8.0


@pytest.mark.parametrize("path, value, named", [
    # unknown keys, at the top, in a table, in a variant
    ("durration", 5.0, "durration"),
    ("controller.lc_pole_x", -8.0, "controller.lc_pole_x"),
    ("sensors.noise_level", 0.1, "sensors.noise_level"),
    ("variant", [{"label": "a", "plant": {"kee": 8.0}}], "variant[0].plant.kee"),
    # wrong types
    ("duration", "10", "duration"),
    ("limits.enabled", 1, "limits.enabled"),
    ("sensors.seed", 1.5, "sensors.seed"),
    ("deviations.d2", 0.01, "deviations.d2"),
    ("controller.known_object_mass", "yes", "controller.known_object_mass"),
    # impossible values
    ("duration", -1.0, "duration"),
    ("step", 10.0, "step"),
    ("grasp.t_g", 7.0, "grasp.t_g"),
    ("grasp.m_o", -0.5, "grasp.m_o"),
    ("controller.lc_pole_z1", 5.0, "controller.lc_pole_z1"),
    ("deviations.masses", -1.5, "deviations.masses"),
    ("plant.ke", 0.0, "plant.ke"),
    ("case", "X", "case"),
    ("duration", math.inf, "duration"),
])
def test_a_bad_scenario_is_rejected_with_a_message_naming_the_key(path, value, named):
    with pytest.raises(ScenarioError) as error:
        parse(with_(path, value))
    assert str(error.value).startswith(named + ":"), str(error.value)


def test_a_bad_scenario_file_is_rejected_by_the_command_line_naming_file_and_key(
        tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\ncase = "R"\ntrajectory = "hold"\nduration = 2.0\n'
                   '[controller]\nlc_pole_x1 = "fast"\n')
    with pytest.raises(ScenarioError, match=r"^bad\.toml: controller\.lc_pole_x1: expected a "
                                            r"number, got 'fast'"):
        load(bad)
    assert cli.main(["check", str(bad)]) == 2
    assert "controller.lc_pole_x1" in capsys.readouterr().err
    broken = tmp_path / "broken.toml"
    broken.write_text('name = "broken\n')
    with pytest.raises(ScenarioError, match=r"^broken\.toml: not valid TOML"):
        load(broken)


def test_every_shipped_scenario_is_valid():
    for name in ("grasp_case_r", "grasp_case_e", "grasp_case_e_ke50", "oscillation_case_e",
                 "oscillation_case_r"):
        assert find(name).name == name


# --- The main command's outputs -----------------------------------------------------------

def test_the_main_command_writes_figure_csv_and_tables(plant_fmu, controller_fmu, tmp_path):
    studies = run_all(["oscillation_case_e"], tmp_path, plant_fmu=plant_fmu,
                      controller_fmu=controller_fmu)
    assert (tmp_path / "oscillation_case_e.png").stat().st_size > 10_000
    for run in studies[0].runs:
        csv = tmp_path / "oscillation_case_e" / f"{run.spec.key}.csv"
        header, first = csv.read_text().splitlines()[:2]
        assert header.split(",")[0] == "time" and "theta1m_dot" in header
        assert len(first.split(",")) == len(header.split(","))
    table = json.loads((tmp_path / "metrics.json").read_text())
    assert {r["run"] for r in table["oscillation_case_e"]} == {
        "nominal limits on", "actual limits on"}
    text = (tmp_path / "metrics.md").read_text()
    assert "## oscillation_case_e" in text and "actual limits on | stable" in text
    # The report-vs-ours table, for the studies run: every row names the report's value,
    # ours and whether ours is inside; the claims of Fig. 6 are among them.
    rows = json.loads((tmp_path / "report_table.json").read_text())
    assert rows and all({"figure", "item", "report", "ours", "inside"} <= set(r) for r in rows)
    claims = {r["item"]: r for r in rows if r["figure"] == "Fig. 6"}
    assert claims["link velocity / motor velocity"]["inside"] is True
    assert "| Fig. 6 |" in (tmp_path / "report_table.md").read_text()


def test_the_studies_tuning_is_left_out_for_a_controller_without_those_gains(plant_fmu):
    # The LC poles and the hold option are the project controller's own ("named and
    # documented by the implementation"); another controller FMU runs the same scenario
    # without them, and the run says so. A set point 1 m away is a step, not a divergence.
    from conftest import _ensure_built

    hover = _ensure_built(HOVER_CONTROLLER_FMU)
    scenario = parse({"name": "step", "case": "R", "trajectory": "hold", "duration": 2.0,
                      "controller": {"x1_d0": 1.0, "lc_pole_x1": -8.0,
                                     "zoh_compensation": False}, "variant": [{"label": "a"}]})
    study = run_scenario(scenario, plant_fmu=plant_fmu, controller_fmu=hover)
    for run in study.runs:
        assert run.verdict == "stable", run.verdict
        notes = [m for m in run.messages if "does not declare" in m]
        assert len(notes) == 2 and any("lc_pole_x1" in m for m in notes), run.messages
