"""The report's grasp and oscillation on AerialArm3DQbmove (3D plant, external joint +
QbmoveVSA + TorqueToPositionBridge + the unchanged controller believing the identified ke +
PlaneBHoverController) against the ideal torque-controlled linear-elastic joint the controller
believes in (the same controllers on the 3D plant in Case-E with that ke).

The bounds come from the device's spring model (identical sinh springs k, a, stop max_def,
preset p: the torque is (σ/a) sinh(a δ) at a deflection δ from the equilibrium, σ = 2 a k
cosh(a p) the setting) and from the plant's geometry, not from the measured values; each
test's comment gives the measured value beside the bound."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import _ensure_built

#: The allowance for what the bridge leaves out besides the spring's shape: the device's
#: damping c q̇ (c ≤ 0.0022, |q̇| ≲ 5 rad/s: 0.011 N.m), the servo model's omitted PVTOL
#: acceleration ke θ̈1 / ω² (θ̈1 ≲ 20 rad/s², ω = 103.6 rad/s: 0.015 N.m), and the command
#: held over a 1 ms step, σ ė h / 2 (ė ≲ 5 rad/s: 0.02 N.m).
SERVO_ALLOWANCE = 0.05


@pytest.fixture(scope="module")
def built():
    from aerialarm import CONTROLLER_FMU, fmu_dir
    from aerialarm.qbmove_loop import plant_fmu, qbmove_fmu
    from aerialarm.qbmove_study import bridge_fmu, plant_file
    from aerialarm.study3d import PLANE_B_FILE

    for path in (plant_fmu(), plant_file("3d"), qbmove_fmu(), bridge_fmu(),
                 fmu_dir() / PLANE_B_FILE, CONTROLLER_FMU):
        _ensure_built(path)


@pytest.fixture(scope="module")
def investigation(built):
    """The sweep on three settings: the softest the investigation accepts, the next one it
    tries, and the report's."""
    from aerialarm.qbmove_study import investigate

    return {r["stiffness_ref"]: r for r in investigate((3.0, 3.5, 8.0))}


def hardening_bound(sigma: float, ke: float, deflection: float) -> float:
    """The largest |device torque − bridge's linear torque| at deflections up to
    `deflection`: the sinh spring's excess over its tangent, (σ/a)(sinh(aδ) − aδ), plus the
    identified-vs-true small-deflection stiffness |σ − ke| δ, plus the servo allowance."""
    from aerialarm.qbmove_study import device_parameters

    a = device_parameters()["spring_a1"]
    return (sigma / a * (math.sinh(a * deflection) - a * deflection)
            + abs(sigma - ke) * deflection + SERVO_ALLOWANCE)


def kinematic_bound(plant: dict, theta12_gap: float, grasp: bool) -> float:
    """The PVTOL's displacement when its link swings `theta12_gap` further under the same
    thrust: the system's centre of mass stays, so the vehicle moves by (static moment of
    the link and object about the joint) / (total mass) × the angle; a factor 1.5 for the
    position loop's correction, which first adds to the shift (the thrust turns against the
    link's push only once the position error has built up)."""
    moment = plant["m2"] * math.hypot(plant["d2x"], plant["d2z"])
    mass = plant["m1"] + plant["mm"] + plant["m2"]
    if grasp:
        reach = math.hypot(plant["d2x"] + plant["dex"], plant["d2z"] + plant["dez"])
        moment += plant["m_o"] * reach
        mass += plant["m_o"]
    return 1.5 * moment / mass * theta12_gap


def test_the_device_gives_what_the_capacity_says(built):
    # capacity(): before a stop the device gives k (sinh(a max_def) + sinh(a (max_def −
    # 2p))) at the deflection max_def − p, and at most 2 k sinh(a max_def) = 2.54 N.m with
    # both springs on their stops, whatever the setting. The QbmoveVSA FMU, its motors at
    # their references, gives exactly these (to the 1e-6 rad the shaft is placed short of
    # the stop).
    from aerialarm.fmu import Fmu
    from aerialarm.qbmove_study import capacity, qbmove_fmu

    for setting in (3.0, 8.0):
        cap = capacity(setting)
        for deflection, expected, stiff in (
                (cap["deflection_to_stop"] - 1e-6, cap["torque_to_stop"], True),
                (0.8 + cap["preset"] + 0.01, cap["torque_max"], False)):
            device = Fmu(qbmove_fmu(), {"command_mode": 2, "theta_eq": 0.0,
                                        "stiffness_ref": setting, "theta12": deflection},
                         stop_time=1.0, instance_name="capacity")
            try:
                tau, sigma = device.reals(("tau_joint", "joint_stiffness"))
            finally:
                device.free()
            assert abs(-tau - expected) < 1e-4, (setting, deflection, tau, expected)
            assert (sigma > setting) if stiff else (sigma == 0.0), sigma
    assert abs(capacity(8.0)["torque_to_stop"] - 1.116) < 1e-3
    assert abs(capacity(8.0)["torque_max"] - 2.543) < 1e-3


def test_the_report_oscillation_needs_a_setting_of_3(investigation):
    # The report's 0.2 rad oscillation at the joint's own period needs, on the ideal joint
    # with the ke identified at each setting: at 8 (ke 7.79), 2.0 N.m and 0.245 rad of
    # deflection, against the 1.12 N.m and 0.117 rad the device has before a stop (ratio
    # 1.8: bound 1.5); at 3.5, 0.82 N.m (within the 1.24) but 0.224 rad of deflection
    # (beyond the 0.209): the bridge, believing the linear model, commands that deflection,
    # which puts a spring on its stop; at 3 (ke 2.974), 0.68 N.m and 0.219 rad, within both
    # (1.25 N.m, 0.226 rad). So 3 is the stiffest setting of the sweep that flies it off the
    # stops.
    from aerialarm.qbmove_study import chosen_setting

    r8, r35, r3 = investigation[8.0], investigation[3.5], investigation[3.0]
    for r in (r8, r35, r3):
        assert r["verdict"] == "stable", r
    assert r8["torque_needed"] > 1.5 * r8["torque_to_stop"], r8
    assert r8["deflection_needed"] > r8["deflection_to_stop"], r8
    assert not r8["within_stop"] and r35["torque_ok"] and not r35["deflection_ok"], r35
    assert r3["within_stop"], r3
    assert chosen_setting(list(investigation.values()))["stiffness_ref"] == 3.0
    # The identification at 3 (aerialarm identify's smallest release, 1°): ke 2.974, the
    # servo's give-way and series compliance as at 8 (−0.9 %, bound 2 %).
    assert 0.98 * 3.0 < r3["ke"] < 3.0, r3


def test_the_oscillation_at_setting_3_flies_off_the_stops(investigation):
    # The report's 0.2 rad at setting 3, with the ke and c identified there, noise-free
    # (a labelled variant) and actual (plant and device noise on, seed 1).
    from aerialarm.qbmove_study import Joint, capacity, device_parameters, run_case

    r3 = investigation[3.0]
    joint = Joint(3.0, r3["ke"], r3["c"])
    cap = capacity(3.0)
    for kind in ("nominal", "actual"):
        ideal, qb, m = run_case("oscillation_case_e", joint, kind=kind)
        assert m["ideal_verdict"] == "stable" and m["qbmove_verdict"] == "stable", m
        assert ("noise-free" in m["run"]) == (kind == "nominal"), m["run"]
        # No spring ever reaches its stop (largest spring deflection 0.78 of 0.8 rad).
        assert m["fraction_on_stop"] == 0.0, m
        # (b) Off the stops, the realized torque differs from the commanded by the sinh
        # spring's excess over the identified line up to the stop's deflection 0.226 rad:
        # (σ/a)(sinh(aδ) − aδ) = 0.57 N.m, + |σ − ke| δ + the servo allowance: 0.63 N.m;
        # measured 0.41 (nominal), 0.37 (actual).
        if kind == "nominal":
            bound = hardening_bound(3.0, joint.ke, cap["deflection_to_stop"])
            assert m["torque_max_error_off_stop"] < bound, (m, bound)
        # (a) That excess at the needed deflection (0.219 rad) is a factor
        # (σ/ke) sinh(aδ)/(aδ) = 1.80 on the link's torque: the link, driven at the joint's
        # own period, swings at most 80 % further than the 0.2 rad, Δθ12 ≤ 0.16 rad
        # (measured 0.108 nominal, 0.093 actual: 0.29 and 0.26 rad of swing).
        a = device_parameters()["spring_a1"]
        delta = r3["deflection_needed"]
        excess = 3.0 / joint.ke * math.sinh(a * delta) / (a * delta) - 1.0
        assert m["theta12_max_deviation"] < excess * 0.2, (m, excess)
        assert m["theta12_amplitude_qbmove"] > m["theta12_amplitude_ideal"], m
        # The PVTOL moves with the link's extra swing (kinematic bound 6.8 mm nominal, 5.9
        # actual; measured x1 4.5 mm and z1 1.4 mm nominal, 4.3 and 0.8 actual).
        spec_plant = qb["spec_plant"]
        xz = kinematic_bound(spec_plant, m["theta12_max_deviation"], grasp=False)
        assert m["x1_max_deviation"] < xz and m["z1_max_deviation"] < xz, (m, xz)
        # Plane-B converges as on the ideal joint (|y1| at 5 s: 0.2 mm nominal, 2.5 mm
        # actual, of the 0.5 m start; the ideal's 0.2 and 2.8).
        assert m["y1_final_qbmove"] < 0.01, m


def test_the_oscillation_at_the_report_setting_ends_on_the_stops(built):
    # At setting 8 (ke 7.789) the bridge commands 2.0 N.m from a device that has 1.12
    # before a stop: the springs go onto their stops (19 % of the run), the realized torque
    # caps at one spring's k sinh(a max_def) = 1.27 N.m while the bridge's command grows to
    # 5.6 N.m, the link swings out to 1.4 rad, and the equilibrium the bridge commands
    # passes the motors' ±π: the QbmoveVSA refuses it by name at 2.2 s.
    from aerialarm.qbmove_study import REPORT_JOINT, capacity, run_case

    _, _, m = run_case("oscillation_case_e", REPORT_JOINT, kind="nominal")
    assert m["ideal_verdict"] == "stable", m
    assert "QbmoveVSA" in m["qbmove_verdict"] and "motor_ref" in m["qbmove_verdict"], m
    assert m["fraction_on_stop"] > 0.1, m
    assert m["torque_peak_realized"] < capacity(8.0)["torque_max"] / 2 + 1e-3, m
    assert m["torque_peak"] > 2 * m["torque_peak_realized"], m
    assert m["theta12_peak_error_qbmove"] > 0.5, m


def test_the_grasp_is_flown_with_a_spring_on_its_stop(built):
    # The report's Case-E grasp at setting 8, nominal and actual: the object at 0.4 m needs
    # up to 2.3 N.m (impact) and 1.27 N.m to hold; at 8 the device gives 1.12 before a stop,
    # so a spring sits on its stop from the catch on (61 % of the run, stiffness down to
    # 0.26 N.m/rad) and the device gives at most 1.24 N.m.
    from aerialarm.qbmove_study import REPORT_JOINT, capacity, run_case

    cap = capacity(8.0)
    for kind in ("nominal", "actual"):
        ideal, qb, m = run_case("grasp_case_e", REPORT_JOINT, kind=kind)
        assert m["ideal_verdict"] == "stable" and m["qbmove_verdict"] == "stable", m
        assert m["fraction_on_stop"] > 0.3 and m["stiffness_min"] < 1.0, m
        plant = qb["spec_plant"]
        # (a) θ12: what the bridge commands and the device does not give (on its stop),
        # P = ∫ |tau_model − tau_joint| dt up to the largest gap, is an angular impulse the
        # link (with the object, J = J2 + m2 d2² + m_o l²) does not get; the device then
        # holds the link with no more than its remaining stiffness (≥ stiffness_min) and
        # gravity (m2 d2 + m_o l) g cos θ12 (≥ at the 0.5 rad plateau), an oscillator of
        # ω_r = √(k_r / J) whose response to impulses is at most their sum / (J ω_r):
        # 0.40 rad nominal, 0.43 actual; measured 0.240 (0.24 rad below the ideal 0.05 s
        # after the impulse's end).
        s, sq = ideal["signals"], qb["signals"]
        h = s["time"][1] - s["time"][0]
        gap = np.abs(sq["theta12"] - s["theta12"])
        peak = int(np.argmax(gap))
        impulse = float(np.sum(np.abs(sq["tau_model"] - sq["tau_joint"])[:peak + 1]) * h)
        reach = math.hypot(plant["d2x"] + plant["dex"], plant["d2z"] + plant["dez"])
        d2 = math.hypot(plant["d2x"], plant["d2z"])
        inertia = plant["J2"] + plant["m2"] * d2 ** 2 + plant["m_o"] * reach ** 2
        restoring = m["stiffness_min"] + (plant["m2"] * d2 + plant["m_o"] * reach) * \
            plant["g"] * math.cos(0.5)
        swing = impulse / (inertia * math.sqrt(restoring / inertia))
        assert m["theta12_max_deviation"] < swing, (m, impulse, swing)
        # The PVTOL moves with the link (kinematic bound 4.8 cm; measured x1 3.2 / 3.4 cm,
        # z1 0.9 cm).
        xz = kinematic_bound(plant, m["theta12_max_deviation"], grasp=True)
        assert m["x1_max_deviation"] < xz and m["z1_max_deviation"] < xz, (m, xz)
        # (b) Off the stop (before the catch, and in the actual run also across the noise),
        # the torque follows within the sinh excess up to the stop's 0.117 rad: 0.26 N.m
        # (measured 0.13 nominal).
        if kind == "nominal":
            bound = hardening_bound(8.0, REPORT_JOINT.ke, cap["deflection_to_stop"])
            assert m["torque_max_error_off_stop"] < bound, (m, bound)
        assert m["y1_final_qbmove"] < 0.01, m


def test_the_actual_runs_read_the_devices_noisy_encoders(built):
    # Actual runs: the joint angle the controller and the bridge read is the device's
    # 500 Hz shaft encoder (+ the plant's measured attitude), with Table II's noise
    # (σ = 0.001/3 rad) seeded by the scenario's seed. At the encoder's sampling instants
    # the shaft reading minus the true shaft is that noise (measured σ 3.38e-4 over 250
    # samples; bound ±15 %, 3 standard errors of a 250-sample σ); with the device's noise
    # switched off it is the sampling alone (3.9e-6); the same seed gives the same run; the
    # nominal run reads the true shaft.
    from aerialarm.qbmove_study import Joint, fly, ideal_specs

    joint = Joint(3.0, 2.974, 0.00034)
    _, specs = ideal_specs("oscillation_case_e", joint.ke, kind="actual", duration=0.5)
    spec = specs[0]
    assert spec.plant["noise_enabled"] and spec.plant["sampling_enabled"], spec.plant

    def shaft_error(run):
        s = run["signals"]
        at_samples = np.round(s["time"] * 1000).astype(int) % 2 == 0
        return (s["shaft_read"] - (s["theta12"] - s["theta1"]))[at_samples][1:]

    noisy = fly(spec, joint)
    again = fly(spec, joint)
    quiet = fly(spec, joint, device_noise=False)
    sigma = 0.001 / 3
    e = shaft_error(noisy)
    assert abs(e.std() / sigma - 1.0) < 0.15, e.std()
    assert abs(e.mean()) < 3 * sigma / math.sqrt(len(e)), e.mean()
    assert shaft_error(quiet).std() < 0.05 * sigma
    assert np.array_equal(noisy["signals"]["shaft_read"], again["signals"]["shaft_read"])
    _, nominal = ideal_specs("oscillation_case_e", joint.ke, kind="nominal", duration=0.1)
    s = fly(nominal[0], joint)["signals"]
    assert np.array_equal(s["theta12_read"], s["theta12"])


def test_the_qbmove_subcommand_runs_the_study_module(capsys):
    # `aerialarm qbmove` hands its options to the study's own parser (as run.sh calls it).
    from aerialarm.__main__ import main

    with pytest.raises(SystemExit) as done:
        main(["qbmove", "--help"])
    assert done.value.code == 0
    assert "aerialarm.qbmove_study" in capsys.readouterr().out
