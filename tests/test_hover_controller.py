"""AerialArmHoverController against AerialArmController on the same plant and studies: both
hold hover and reach a set point; the studies that leave hover show what exact
linearization buys."""

from __future__ import annotations

import pytest

from conftest import _ensure_built
from aerialarm import CONTROLLER_FMU
from aerialarm.hosts import HOVER_CONTROLLER_FMU
from aerialarm.runner import run_scenario
from aerialarm.scenario import parse

CONTROLLERS = {"exact": CONTROLLER_FMU, "hover": HOVER_CONTROLLER_FMU}


@pytest.fixture(scope="module", autouse=True)
def fmus():
    return {k: _ensure_built(v) for k, v in CONTROLLERS.items()}


def hold(case: str, controller: dict | None = None):
    data = {"name": f"hold_{case}", "case": case, "trajectory": "hold", "duration": 6.0,
            "metrics": {"split_time": 3.0}}
    if controller:
        data["controller"] = controller
    return parse(data)


_studies = {}


def study(name_or_scenario, which: str):
    key = (getattr(name_or_scenario, "name", name_or_scenario),
           repr(getattr(name_or_scenario, "controller", None)), which)
    if key not in _studies:
        _studies[key] = run_scenario(name_or_scenario, controller_fmu=CONTROLLERS[which])
    return _studies[key]


# With Table II's deviations in the plant (2 % heavier: ~0.3 N of unmodelled weight) and no
# integral action in either controller, a steady z1 offset of about a centimetre remains, and
# the 30 Hz positions carry 1 cm (3σ) of noise: 3 cm and 1° bound "holds".
HELD = dict(position=0.03, link=0.02)


@pytest.mark.parametrize("which", CONTROLLERS)
@pytest.mark.parametrize("case", ["R", "E"])
def test_both_controllers_hold_hover(which, case):
    for m in study(hold(case), which).metrics:
        assert m["verdict"] == "stable", m
        for when in ("before", "after"):
            assert m[f"x1_peak_error_{when}"] < HELD["position"], m
            assert m[f"theta12_peak_error_{when}"] < HELD["link"], m
        assert m["z1_peak_error_after"] < HELD["position"], m


@pytest.mark.parametrize("which", CONTROLLERS)
@pytest.mark.parametrize("case", ["R", "E"])
def test_both_controllers_reach_a_set_point(which, case):
    # The desired start lies 1 m ahead and 0.5 m above the plant's start: a step.
    for m in study(hold(case, {"x1_d0": 1.0, "z1_d0": -0.5}), which).metrics:
        assert m["verdict"] == "stable", m
        assert m["x1_peak_error_before"] > 0.99, "the run starts 1 m from the set point"
        assert m["x1_peak_error_after"] < HELD["position"], m
        assert m["z1_peak_error_after"] < HELD["position"], m
        assert m["theta12_peak_error_after"] < HELD["link"], m


def test_hover_controller_uses_the_object_mass_when_it_is_known():
    # Its LQR is redesigned for the model with the object and switched in at t_g: the
    # gravity compensation then carries the 0.5 kg, so z1 does not sag after the catch.
    runs = {m["run"]: m for m in study("grasp_case_r", "hover").metrics}
    known, unknown = runs["actual k.m."], runs["actual u.m."]
    assert known["verdict"] == unknown["verdict"] == "stable"
    assert known["z1_peak_error_after"] < 0.5 * unknown["z1_peak_error_after"]


@pytest.mark.parametrize("name", ["grasp_case_r", "grasp_case_e"])
def test_exact_linearization_tracks_the_fast_approach_to_the_grasp_more_closely(name):
    # Before t_g the PVTOL accelerates to 4.2 m/s while it dives and swings the arm: far
    # from hover. The linear controller lags the desired x1 by its feedback alone; exact
    # linearization feeds the whole nonlinear dynamics forward.
    exact = {m["run"]: m for m in study(name, "exact").metrics}
    hover = {m["run"]: m for m in study(name, "hover").metrics}
    for run, h in hover.items():
        e = exact[run]
        assert e["x1_peak_error_before"] < 0.5 * h["x1_peak_error_before"], (run, e, h)


def test_exact_linearization_follows_the_fast_link_oscillation():
    # θ12 at the study's amplitude and ~24 rad/s (limits off): the near-hover LQR cannot
    # follow it (its RMS error is a large fraction of the amplitude: a sinusoid missed
    # entirely has an RMS of 0.71 of its amplitude); exact linearization does.
    exact_study = study("oscillation_case_r", "exact")
    # The study leaves the amplitude at the controller's default (the report's 0.2 rad).
    from fmpy import read_model_description

    amplitude = float(next(v.start for v in read_model_description(str(CONTROLLER_FMU))
                           .modelVariables if v.name == "osc_amplitude"))
    exact = {m["run"]: m for m in exact_study.metrics}
    hover = {m["run"]: m for m in study("oscillation_case_r", "hover").metrics}
    for run in ("nominal limits off", "actual limits off"):
        assert exact[run]["verdict"] == "stable", exact[run]
        assert exact[run]["theta12_rms_error_after"] < 0.2 * hover[run]["theta12_rms_error_after"]
        assert hover[run]["theta12_rms_error_after"] > 0.4 * amplitude, "the LQR follows it"


def test_exact_linearization_exploits_the_elastic_joint_within_the_limits():
    # Report Sec. II-B, Fig. 6: with the elastic joint the oscillation is tracked within the
    # torque limit; the hover LQR, driving the link directly, is not.
    exact = study("oscillation_case_e", "exact").metrics[-1]
    hover = study("oscillation_case_e", "hover").metrics[-1]
    assert exact["verdict"] == "stable", exact
    assert exact["theta12_rms_error_after"] < 0.5 * hover["theta12_rms_error_after"]
