"""The bridged loop (plant + QbmoveVSA + TorqueToPositionBridge + the unchanged controller
believing the identified ke) against the ideal torque-controlled linear-elastic joint that
controller believes in: within the device's linear range the flat outputs stay close to the
ideal's; beyond its springs' stops the device cannot deliver the study's torques."""

from __future__ import annotations

import pytest

from conftest import _ensure_built


@pytest.fixture(scope="module")
def built():
    from aerialarm.qbmove_loop import plant_fmu, qbmove_fmu
    from aerialarm.qbmove_study import bridge_fmu

    for path in (plant_fmu(), qbmove_fmu(), bridge_fmu()):
        _ensure_built(path)


def runs(name, **controller):
    from aerialarm.master import co_simulate
    from aerialarm.qbmove_study import bridged, compare, ideal_specs

    _, specs = ideal_specs(name)
    spec = specs[0]
    spec.controller.update(controller)
    ideal = co_simulate(spec)
    qb = bridged(spec)
    return ideal, qb, compare(ideal.signals, qb["signals"])


def test_small_oscillation_follows_the_ideal_joint(built):
    # The report's link oscillation at 0.05 rad (a quarter of its 0.2): the joint torque
    # peaks at 0.55 N.m, a deflection of 0.07 rad where the sinh spring is ≈ 5 % stiffer
    # than linear ((a δ)²/8 with a = 9), and no spring reaches its stop (stiffness 7.87 to
    # 9.6 N.m/rad). The realized torque then differs from the commanded by that 5 %
    # (bound 10 %). Driven at the joint's own frequency, that torque error moves θ12 by up to
    # a third of the amplitude (measured 0.018 rad; bound 0.03); the PVTOL, which the bridge
    # makes feel the model's reaction, stays within 1 mm in x1 (0.8 mm measured; bound 2) and
    # 0.1 mm in z1 (bound 0.5).
    ideal, qb, m = runs("oscillation_case_e", osc_amplitude=0.05)
    assert ideal.verdict == "stable" and qb["verdict"] == "stable", qb["verdict"]
    assert m["torque_rms_error"] < 0.1 * m["torque_peak"], m
    assert 7.5 < m["stiffness_min"] and m["stiffness_max"] < 10.0, m
    assert m["theta12_max_deviation"] < 0.03, m
    assert m["x1_max_deviation"] < 2e-3, m
    assert m["z1_max_deviation"] < 5e-4, m


def test_grasp_is_flown_with_a_spring_on_its_stop(built):
    # The report's Case-E grasp: the 0.5 kg object at 0.4 m needs ≈ 1.2 N.m of holding
    # torque, past the 0.117 rad of deflection one spring has at the 8 N.m/rad setting:
    # that spring sits on its stop (stiffness falls to ≈ 1 N.m/rad, the other spring's) and
    # θ12 settles a few hundredths of a radian off. The loop stays stable and the flat
    # position outputs stay within 5 cm (x1, 3.2 measured) and 2 cm (z1, 0.9) of the ideal.
    ideal, qb, m = runs("grasp_case_e")
    assert ideal.verdict == "stable" and qb["verdict"] == "stable", qb["verdict"]
    assert m["stiffness_min"] < 2.0, m
    assert m["x1_max_deviation"] < 0.05, m
    assert m["z1_max_deviation"] < 0.02, m


def test_the_full_oscillation_exceeds_the_device(built):
    # At the report's 0.2 rad the ideal joint carries up to 1.9 N.m; the device's springs
    # reach their stops, the bridge's linear model no longer holds, and the equilibrium it
    # commands runs past the motors' range: the QbmoveVSA refuses it by name.
    ideal, qb, _ = runs("oscillation_case_e")
    assert ideal.verdict == "stable"
    assert "motor_ref" in qb["verdict"] and "QbmoveVSA" in qb["verdict"], qb["verdict"]
