"""The report's studies flown with the Qbmove VSA as the joint, on AerialArm3DQbmove: the 3D
plant (`AerialArm3DPlant`, external joint) + QbmoveVSA + TorqueToPositionBridge + the
unchanged exact-linearizing controller (Plane-A), which believes the identified linear model
(Case-E with ke = the identified stiffness and Jm = the bridge's believed rotor), + the
Plane-B controller (`PlaneBHoverController`, Plane-B and yaw, with study3d's disturbance:
0.5 m to the side, yawing at 0.5 rad/s). Each run is compared with the same controllers on
the ideal torque-controlled linear-elastic joint the Plane-A controller believes in (the 3D
plant in Case-E with those very ke and Jm, the same disturbance): the difference is what the
device and the bridge add. `plant="planar"` flies the same on AerialArmPlant (no Plane-B),
for comparison.

Master (fixed step h, Gauss-Seidel, no algebraic loop): at each communication point t
1. the measured state goes to the bridge (link, attitude, rates) and, with the bridge's
   believed rotor in place of `theta1m_meas`, `theta1m_dot_meas`, to the controller; in the
   actual runs the link angle and rate are the device's own 500 Hz shaft encoder added to the
   plant's measured attitude (the joint's encoder is the Qbmove's), with its noise;
2. the controller's `u_t` goes to the plant, its `tau`, `u_r` to the bridge; the Plane-B
   controller reads the plant's Plane-B measurements and applied thrust, its `u_roll`,
   `u_yaw` go to the plant;
3. the bridge's `theta_eq`, `stiffness_ref` go to the QbmoveVSA, which also reads the plant's
   true link and attitude (the physical shaft);
4. the device's `tau_joint`, `joint_stiffness` go to the plant, and the bridge passes the
   controller's `u_r` on to the plant as `u_r_plant` = u_r − tau + tau_joint; all step.

Runs: "nominal (noise-free)" — the controller knows the plant, no sensor noise, no sampling,
the device's encoders noise-free; "actual" — Table I in the controller, Table II's
deviations in the plant, the plant's noise and sensor rates on and the device's encoder
noise on (Table II's levels), all seeded by the scenario's seed.

The oscillation at the report's 0.2 rad: `investigate()` asks, for each stiffness setting,
what torque the oscillation needs (the ideal joint's peak spring torque with the ke
identified at that setting) and what the device can give before a spring reaches its
deflection stop; `main()` flies the oscillation at the report's setting (8) and at the
stiffest setting that gives it (docs/qbmove.md).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import time as wallclock
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import fmu_dir
from .fmu import Fmu
from .master import (CONTROL, DESIRED, DIVERGED_ATTITUDE, DIVERGED_POSITION_ERROR, FLAT,
                     MEASURED, STATE, run_specs, table_one)
from .qbmove_loop import SHAFT, bench, link_inertia, plant_fmu, qbmove_fmu
from .scenario import resolve
from .study3d import DISTURBANCE, PLANE_B_CONTROL, PLANE_B_FILE, PLANE_B_MEASURED

BRIDGE_FILE = "TorqueToPositionBridge.fmu"
PLANT_FILES = {"3d": "AerialArm3DPlant.fmu", "planar": "AerialArmPlant.fmu"}
#: The identified joint (aerialarm identify at stiffness_ref = 8) and the believed rotor:
#: the bridge FMU's defaults, restated here for the controller's and the ideal plant's.
KE_ID, C_ID, JM_BELIEVED, STIFFNESS_SETTING = 7.789, 0.0022, 0.4100625, 8.0
#: The studies flown: the report's grasp and oscillation, elastic arm.
STUDIES = ("grasp_case_e", "oscillation_case_e")
#: The report's oscillation amplitude (the controller's default for trajectory 2).
REPORT_AMPLITUDE = 0.2
#: The stiffness settings the investigation tries [N.m/rad] (the device's range is
#: 0.034 - 9.32 at its defaults).
SETTINGS = (1.0, 2.0, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0, 8.0, 9.0)
#: The release angle whose fit gives the controller its ke (identify.py: the smallest).
RELEASE = math.radians(1.0)


@dataclass(frozen=True)
class Joint:
    """The device at one stiffness setting and the linear model identified there."""

    stiffness_ref: float
    ke: float
    c: float
    ke_std: float = 0.0


#: The report's setting and its identification (docs/qbmove.md).
REPORT_JOINT = Joint(STIFFNESS_SETTING, KE_ID, C_ID, 1e-4)


def bridge_fmu() -> Path:
    return fmu_dir() / BRIDGE_FILE


def plant_file(plant: str) -> Path:
    return fmu_dir() / PLANT_FILES[plant]


@lru_cache(maxsize=None)
def device_parameters() -> dict:
    """The QbmoveVSA's spring parameters as its modelDescription.xml declares them."""
    from fmpy import read_model_description

    starts = {v.name: v.start for v in read_model_description(str(qbmove_fmu())).modelVariables}
    return {name: float(starts[name]) for name in
            ("spring_k1", "spring_k2", "spring_a1", "spring_a2", "max_def", "preset_max")}


def capacity(stiffness: float) -> dict:
    """What the device can give at a stiffness setting (identical springs k, a, stop at
    max_def, preset p with 2 a k cosh(a p) = stiffness, the motors at e ± p): the deflection
    from the equilibrium before one spring reaches its stop, max_def − p; the torque there,
    k (sinh(a max_def) + sinh(a (max_def − 2p))) (neither spring past its stop: the most
    the device gives with the stiffness it was identified at); and the most it gives at all,
    2 k sinh(a max_def), both springs on their stops (zero stiffness), at every setting."""
    d = device_parameters()
    k, a, stop = d["spring_k1"], d["spring_a1"], d["max_def"]
    ratio = stiffness / (2.0 * a * k)
    if ratio < 1.0:
        raise ValueError(f"stiffness {stiffness} below the device's softest {2 * a * k:.4f}")
    preset = math.acosh(ratio) / a
    if preset > d["preset_max"]:
        raise ValueError(f"stiffness {stiffness} needs preset {preset:.3f} > preset_max")
    return {"stiffness_ref": stiffness, "preset": preset,
            "deflection_to_stop": stop - preset,
            "torque_to_stop": k * (math.sinh(a * stop) + math.sinh(a * (stop - 2.0 * preset))),
            "torque_max": 2.0 * k * math.sinh(a * stop),
            # The sinh hardening at a deflection δ: τ / (σ δ) = sinh(a δ) / (a δ).
            "hardening_at_0.2": math.sinh(a * 0.2) / (a * 0.2)}


def identify_joint(stiffness: float, release: float = RELEASE) -> Joint:
    """`aerialarm identify`'s fit at one setting: the free swing of QbmoveVSA + the arm
    (base clamped, g = 0) from `release`, over at least six periods."""
    from .identify import fit_swing

    inertia = link_inertia()
    period = 2.0 * math.pi * math.sqrt(inertia / stiffness)
    duration = max(1.0, math.ceil(6.0 * period))
    run = bench(release, stiffness, duration)
    fit = fit_swing(run.time, run["theta12"], inertia)
    return Joint(stiffness, fit.k, fit.c, fit.k_std)


def ideal_specs(name: str, ke: float = KE_ID, jm: float = JM_BELIEVED, *,
                duration: float | None = None, kind: str = "nominal",
                controller: dict | None = None):
    """The study's runs of `kind`, with the joint the controller believes: Case-E, ke and
    Jm as identified/believed (the scenario's other settings unchanged). The oscillation's
    period is the free swing of that joint; `controller` overrides the controller's
    settings (e.g. `osc_amplitude`)."""
    scenario = resolve(name)
    joint = {"ke": ke, "Jm": jm}
    # A variant's own ke (grasp_case_e's "ke=30") gives way to the identified joint too; the
    # variants that then coincide are run once (run_specs).
    variants = [dataclasses.replace(v, plant={**v.plant, **joint},
                                    label="ke identified" if "ke" in v.plant else v.label)
                for v in scenario.variants]
    scenario = dataclasses.replace(scenario, plant={**scenario.plant, **joint},
                                   variants=variants)
    if duration is not None:
        scenario = dataclasses.replace(scenario, duration=duration)
    period = None
    if scenario.identify_period:
        from .runner import identify_period

        period = identify_period(plant_fmu(), {"ke": ke, "Jm": jm})
    specs = [s for s in run_specs(scenario, table_one(plant_fmu()), period) if s.kind == kind]
    for spec in specs:
        spec.controller.update(controller or {})
    return scenario, specs


#: What a run records, one row per communication point: the true state, the commands, the
#: bridge's commanded torque `tau_model` = ke (θm − θ12) and the device's realized
#: `tau_joint` (on the ideal joint both are its spring torque), the device's stiffness, the
#: commanded equilibrium, the larger spring deflection |q − θ_i| (a spring is on its stop at
#: max_def), the link angle and rate the controller and the bridge read, the shaft angle
#: among them (the device's encoder in the actual runs), and Plane-B.
SIGNALS = (["time"] + STATE + CONTROL + DESIRED +
           ["tau_model", "tau_joint", "joint_stiffness", "theta_eq", "spring_deflection",
            "theta12_read", "theta12_dot_read", "shaft_read", "y1", "roll", "yaw"])


def fly(spec, joint: Joint | None = None, *, plant: str = "3d",
        controller_path: Path | None = None, device_noise: bool | None = None) -> dict:
    """One run with the controller and settings of `spec` (an ideal run's): on the ideal
    linear-elastic joint (`joint` None) or on the Qbmove at `joint`'s setting through the
    bridge with `joint`'s identified model. Returns the signals (SIGNALS, one row per
    communication point), the verdict and the plant's parameters. The device's encoder
    noise is on in the actual runs (`device_noise` overrides), seeded by the plant's
    `noise_seed`. The verdict is the runner's (master.py: the position error 1 m beyond
    its initial value, the attitude past π) and, in 3D, study3d's (Plane-B off by 1 m beyond
    the 0.5 m start, the roll past π/2)."""
    from . import CONTROLLER_FMU

    qbmove = joint is not None
    three_d = plant == "3d"
    actual = spec.kind == "actual"
    device_noise = actual if device_noise is None else device_noise
    h, n = spec.step, int(round(spec.duration / spec.step))
    plant_values = dict(spec.plant)
    if three_d:
        plant_values.update(DISTURBANCE)
    if qbmove:
        for name in ("theta1m_0", "theta1m_dot_0"):
            plant_values.pop(name, None)
        plant_values.update(elastic_joint=False, external_joint=True)
    ctrl = spec.controller
    ke = ctrl["ke"]
    units = []
    rows = []
    verdict = "stable"
    try:
        p = Fmu(plant_file(plant), plant_values, stop_time=spec.duration, instance_name="plant")
        units.append(p)
        controller = Fmu(controller_path or CONTROLLER_FMU, ctrl, stop_time=spec.duration,
                         instance_name="controller", initialize=False)
        units.append(controller)
        plane_b = bridge = qb = None
        if three_d:
            plane_b = Fmu(fmu_dir() / PLANE_B_FILE, {}, stop_time=spec.duration,
                          instance_name="plane_b", initialize=False)
            units.append(plane_b)
        if qbmove:
            bridge = Fmu(bridge_fmu(), {"ke": ke, "c": joint.c, "Jm": ctrl["Jm"],
                                        "stiffness_setting": joint.stiffness_ref,
                                        "theta1m_0": spec.plant.get("theta1m_0", 0.0),
                                        "theta1m_dot_0": spec.plant.get("theta1m_dot_0", 0.0)},
                         stop_time=spec.duration, instance_name="bridge", initialize=False)
            units.append(bridge)
            qb = Fmu(qbmove_fmu(), {"command_mode": 2, "stiffness_ref": joint.stiffness_ref,
                                    "noise_enabled": device_noise,
                                    "noise_seed": int(spec.plant.get("noise_seed", 0))},
                     stop_time=spec.duration, instance_name="qbmove", initialize=False)
            units.append(qb)
        i_th1, i_th12 = STATE.index("theta1"), STATE.index("theta12")
        i_th1d, i_th12d = STATE.index("theta1_dot"), STATE.index("theta12_dot")
        i_m, i_md = STATE.index("theta1m"), STATE.index("theta1m_dot")
        bridge_in = ("theta12", "theta1", "theta12_dot", "theta1_dot")

        def measured(encoders: bool) -> np.ndarray:
            m = p.reals(MEASURED)
            if qbmove:
                if encoders:  # the joint's encoder is the device's (noise in actual runs)
                    shaft, shaft_dot = qb.reals(("shaft_meas", "shaft_dot_meas"))
                    m[i_th12] = m[i_th1] + shaft
                    m[i_th12d] = m[i_th1d] + shaft_dot
                bridge.set(**dict(zip(bridge_in, m[[i_th12, i_th1, i_th12d, i_th1d]])))
                m[i_m], m[i_md] = bridge.reals(("theta1m_meas", "theta1m_dot_meas"))
            return m

        def plane_b_inputs() -> None:
            b = p.reals([f"{s}_meas" for s in PLANE_B_MEASURED])
            plane_b.set(**dict(zip(PLANE_B_MEASURED, b)), u_t=p.real("u_t_applied"))

        # Initialization: the device's encoders have no sample before it is initialized, so
        # the bridge and the controller start from the plant's measurement (equal at t = 0
        # up to one noise draw); from the first communication point on they read the device.
        m = measured(False)
        if qbmove:
            bridge.exit_initialization()
        controller.set(**dict(zip(STATE, m)))
        controller.exit_initialization()
        if three_d:
            plane_b_inputs()
            plane_b.exit_initialization()
        if qbmove:
            bridge.set(tau=controller.real("tau"))
            qb.set(**dict(zip(SHAFT, p.reals(SHAFT))))
            qb.set(**dict(zip(("theta_eq", "stiffness_ref"),
                              bridge.reals(("theta_eq", "stiffness_ref")))))
            qb.exit_initialization()
        bound = None
        three_d_out = ("y1", "roll", "yaw") if three_d else ()
        for k in range(n + 1):
            t = k * h
            m = measured(qbmove and actual)
            controller.set(**dict(zip(STATE, m)))
            command = controller.reals(CONTROL + DESIRED)
            if three_d:
                plane_b_inputs()
                p.set(**dict(zip(PLANE_B_CONTROL, plane_b.reals(PLANE_B_CONTROL))))
            if qbmove:
                bridge.set(tau=command[2], u_r=command[1])
                theta_eq, stiff_ref, tau_model = bridge.reals(
                    ("theta_eq", "stiffness_ref", "tau_model"))
                qb.set(**dict(zip(SHAFT, p.reals(SHAFT))))
                qb.set(theta_eq=theta_eq, stiffness_ref=stiff_ref)
                tau_joint, sigma, m1, m2 = qb.reals(
                    ("tau_joint", "joint_stiffness", "motor_1", "motor_2"))
                bridge.set(tau_joint=tau_joint)
                p.set(u_t=command[0], u_r=bridge.real("u_r_plant"), tau_joint=tau_joint,
                      joint_stiffness=sigma)
            else:
                p.set(**dict(zip(CONTROL, command[:3])))
            state = p.reals(STATE)
            if qbmove:
                q = state[i_th12] - state[i_th1]
                deflection = max(abs(q - m1), abs(q - m2))
            else:
                tau_model = tau_joint = ke * (state[i_m] - state[i_th12])
                sigma, theta_eq, deflection = ke, state[i_m] - state[i_th1], 0.0
            extra = list(p.reals(three_d_out)) if three_d else [0.0, 0.0, 0.0]
            rows.append([t, *state, *command, tau_model, tau_joint, sigma, theta_eq,
                         deflection, m[i_th12], m[i_th12d], m[i_th12] - m[i_th1], *extra])
            error = math.hypot(command[3] - state[0], command[4] - state[1])
            bound = error + DIVERGED_POSITION_ERROR if bound is None else bound
            lost = three_d and not (abs(extra[0]) <= DIVERGED_POSITION_ERROR + 0.5
                                    and abs(extra[1]) <= math.pi / 2)
            if not (error <= bound and abs(state[i_th1]) <= DIVERGED_ATTITUDE) or lost:
                verdict = f"unstable: diverged at t = {t:.3f} s"
                break
            if k == n:
                break
            for unit in units[1:] + units[:1]:
                unit.step(h)
    except Exception as error:  # an FMU's refusal (e.g. a command out of range) ends the run
        verdict = f"unstable: {error}"
    finally:
        for unit in reversed(units):
            unit.free()
    data = np.array(rows) if rows else np.zeros((0, len(SIGNALS)))
    signals = {name: data[:, i] for i, name in enumerate(SIGNALS)}
    return {"signals": signals, "verdict": verdict, "spec_plant": dict(spec.plant)}


def bridged(spec, joint: Joint = REPORT_JOINT, *, plant: str = "3d",
            controller_path: Path | None = None) -> dict:
    """The Qbmove run of `spec` (compatibility name for `fly` with a joint)."""
    return fly(spec, joint, plant=plant, controller_path=controller_path)


def compare(ideal: dict, qb: dict, *, split_time: float = 1.0) -> dict:
    """Metrics of the bridged run against the ideal one over their common length. Torque
    tracking counts only the samples with neither spring on its stop; the flat outputs'
    tracking errors count after `split_time`."""
    n = min(len(ideal["time"]), len(qb["time"]))
    stop = device_parameters()["max_def"]
    out = {"duration_flown": float(qb["time"][n - 1]) if n else 0.0}
    after = qb["time"][:n] >= split_time
    for flat, desired in FLAT:
        diff = qb[flat][:n] - ideal[flat][:n]
        out[f"{flat}_max_deviation"] = float(np.max(np.abs(diff)))
        for which, run in (("ideal", ideal), ("qbmove", qb)):
            err = run[flat][:n] - run[desired][:n]
            out[f"{flat}_rms_error_{which}"] = float(np.sqrt(np.mean(err[after] ** 2))) \
                if after.any() else math.nan
            out[f"{flat}_peak_error_{which}"] = float(np.max(np.abs(err[after]))) \
                if after.any() else math.nan
    on_stop = qb["spring_deflection"][:n] >= stop
    off = ~on_stop
    torque_error = qb["tau_joint"][:n] - qb["tau_model"][:n]
    out["fraction_on_stop"] = float(np.mean(on_stop))
    out["spring_deflection_max"] = float(np.max(qb["spring_deflection"][:n]))
    out["torque_rms_error"] = float(np.sqrt(np.mean(torque_error ** 2)))
    out["torque_max_error"] = float(np.max(np.abs(torque_error)))
    out["torque_rms_error_off_stop"] = float(np.sqrt(np.mean(torque_error[off] ** 2)))
    out["torque_max_error_off_stop"] = float(np.max(np.abs(torque_error[off])))
    out["torque_peak"] = float(np.max(np.abs(qb["tau_model"][:n])))
    out["torque_peak_realized"] = float(np.max(np.abs(qb["tau_joint"][:n])))
    out["torque_peak_ideal"] = float(np.max(np.abs(ideal["tau_joint"][:n])))
    out["stiffness_min"] = float(np.min(qb["joint_stiffness"][:n]))
    out["stiffness_max"] = float(np.max(qb["joint_stiffness"][:n]))
    # The oscillation's realized amplitude over the last period-ish second.
    last = qb["time"][:n] >= qb["time"][n - 1] - 1.0
    out["theta12_amplitude_qbmove"] = float(np.max(np.abs(qb["theta12"][:n][last])))
    out["theta12_amplitude_ideal"] = float(np.max(np.abs(ideal["theta12"][:n][last])))
    if "y1" in qb:
        out["y1_final_qbmove"] = float(abs(qb["y1"][n - 1]))
        out["y1_final_ideal"] = float(abs(ideal["y1"][n - 1]))
        out["roll_max_qbmove"] = float(np.max(np.abs(qb["roll"][:n])))
    return out


def figure(name: str, label: str, ideal: dict, qb: dict, joint: Joint, path: Path) -> None:
    """Commanded vs realized joint torque, the device's stiffness, the flat outputs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    t_i, t_q = ideal["time"], qb["time"]
    axes[0].plot(t_i, ideal["tau_joint"], label="ideal joint: ke (θ1m − θ12)", lw=1)
    axes[0].plot(t_q, qb["tau_model"], "--", label="bridge: commanded ke (θm − θ12)", lw=1)
    axes[0].plot(t_q, qb["tau_joint"], ":", label="Qbmove: realized tau_joint", lw=1.2)
    stop = capacity(joint.stiffness_ref)
    for sign in (1, -1):
        axes[0].axhline(sign * stop["torque_to_stop"], color="r", lw=0.6, ls="-.",
                        label="a spring at its stop" if sign == 1 else None)
    axes[0].set_ylabel("joint torque [N.m]")
    axes[1].plot(t_q, qb["joint_stiffness"], label="Qbmove joint_stiffness")
    axes[1].axhline(joint.ke, ls="--", color="k", lw=0.8,
                    label=f"identified ke = {joint.ke:.3f} (setting {joint.stiffness_ref:g})")
    axes[1].set_ylabel("stiffness [N.m/rad]")
    for ax, (flat, desired), unit in zip(axes[2:], FLAT, ("m", "m", "rad")):
        ax.plot(t_i, ideal[desired], color="0.6", lw=0.8, label="desired")
        ax.plot(t_i, ideal[flat], label="ideal linear-elastic joint", lw=1)
        ax.plot(t_q, qb[flat], "--", label="Qbmove + bridge", lw=1)
        ax.set_ylabel(f"{flat} [{unit}]")
    for ax in axes:
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title(f"{name}, {label}: Qbmove + bridge vs ideal joint", fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run_case(name: str, joint: Joint = REPORT_JOINT, *, kind: str = "nominal",
             plant: str = "3d", duration: float | None = None,
             controller: dict | None = None) -> tuple[dict, dict, dict]:
    """One study's first run of `kind`, ideal and through the Qbmove at `joint`:
    (ideal signals, Qbmove run, metrics)."""
    scenario, specs = ideal_specs(name, joint.ke, duration=duration, kind=kind,
                                  controller=controller)
    spec = specs[-1]  # grasp_case_e: the identified-ke variant; one run otherwise
    started = wallclock.perf_counter()
    ideal = fly(spec, plant=plant)
    qb = fly(spec, joint, plant=plant)
    metrics = {"study": name, "run": spec.label + (" (noise-free)" if kind == "nominal"
                                                    else " (plant and device noise on)"),
               "kind": kind, "plant": plant, "stiffness_ref": joint.stiffness_ref,
               "ke": joint.ke, "c": joint.c, "osc_amplitude": spec.controller.get(
                   "osc_amplitude", REPORT_AMPLITUDE if "oscillation" in name else None),
               "noise_seed": int(spec.plant.get("noise_seed", 0)),
               "ideal_verdict": ideal["verdict"], "qbmove_verdict": qb["verdict"],
               **compare(ideal["signals"], qb["signals"], split_time=scenario.split_time),
               "wall_time": wallclock.perf_counter() - started}
    return ideal, qb, metrics


def torque_needed(joint: Joint, *, plant: str = "3d", amplitude: float = REPORT_AMPLITUDE,
                  duration: float | None = None) -> dict:
    """The ideal joint's peak spring torque and deflection in the report's oscillation with
    `joint`'s identified ke (the oscillation at that joint's own free-swing period)."""
    _, specs = ideal_specs("oscillation_case_e", joint.ke, duration=duration,
                           controller={"osc_amplitude": amplitude})
    run = fly(specs[0], plant=plant)
    s = run["signals"]
    return {"verdict": run["verdict"], "torque_needed": float(np.max(np.abs(s["tau_joint"]))),
            "deflection_needed": float(np.max(np.abs(s["theta1m"] - s["theta12"]))),
            "osc_period": float(specs[0].controller["osc_period"])}


def investigate(settings=SETTINGS, *, plant: str = "3d", duration: float | None = None
                ) -> list[dict]:
    """For each stiffness setting: the identified ke, c, what the report's 0.2 rad
    oscillation needs with that ke (the ideal joint's peak spring torque and deflection), and
    what the device gives. Two conditions, both needed to fly it off the stops: the torque
    (the device gives the needed torque before a spring reaches its stop, `torque_ok`) and
    the deflection (the bridge, believing the linear model, commands the equilibrium the
    needed deflection τ/ke away from the link; past max_def − p that command puts a spring
    on its stop, `deflection_ok`)."""
    rows = []
    for s in settings:
        joint = identify_joint(s)
        need = torque_needed(joint, plant=plant, duration=duration)
        cap = capacity(s)
        a = device_parameters()["spring_a1"]
        torque_ok = need["torque_needed"] <= cap["torque_to_stop"]
        deflection_ok = need["deflection_needed"] <= cap["deflection_to_stop"]
        rows.append({**cap, "ke": float(joint.ke), "ke_std": float(joint.ke_std),
                     "c": float(joint.c), **need,
                     # The device's own deflection for the needed torque (sinh spring).
                     "device_deflection_for_need": math.asinh(need["torque_needed"] * a / s) / a,
                     "torque_ok": torque_ok, "deflection_ok": deflection_ok,
                     "within_stop": torque_ok and deflection_ok})
    return rows


def chosen_setting(rows: list[dict]) -> dict | None:
    """The stiffest setting at which the oscillation needs neither more torque nor more
    deflection than the device has before a stop."""
    ok = [r for r in rows if r["within_stop"]]
    return max(ok, key=lambda r: r["stiffness_ref"]) if ok else None


def _markdown(rows: list[dict], investigation: list[dict]) -> str:
    lines = ["| study | run | setting | ke | ideal | Qbmove | max Δx1 [m] | max Δz1 [m] | "
             "max Δθ12 [rad] | torque err. off stop RMS / peak [N.m] | on stop | "
             "θ12 amplitude ideal / Qbmove [rad] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| {r['study']} ({r['osc_amplitude'] or '-'}) | {r['run']} | {r['stiffness_ref']:g}"
            f" | {r['ke']:.3f} | {r['ideal_verdict'][:40]} | {r['qbmove_verdict'][:60]} | "
            f"{r['x1_max_deviation']:.2e} | {r['z1_max_deviation']:.2e} | "
            f"{r['theta12_max_deviation']:.3f} | {r['torque_rms_error_off_stop']:.3f} / "
            f"{r['torque_max_error_off_stop']:.3f} | {100 * r['fraction_on_stop']:.1f} % | "
            f"{r['theta12_amplitude_ideal']:.3f} / {r['theta12_amplitude_qbmove']:.3f} |")
    if investigation:
        lines += ["", "| setting [N.m/rad] | preset [rad] | ke [N.m/rad] | c [N.m.s/rad] | "
                  "osc. period [s] | torque needed [N.m] | deflection needed [rad] | "
                  "deflection to stop [rad] | torque to stop [N.m] | device max [N.m] | "
                  "torque / deflection within stop |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in investigation:
            lines.append(
                f"| {r['stiffness_ref']:g} | {r['preset']:.3f} | {r['ke']:.3f} | {r['c']:.4f} | "
                f"{r['osc_period']:.3f} | {r['torque_needed']:.3f} | "
                f"{r['deflection_needed']:.3f} | {r['deflection_to_stop']:.3f} | "
                f"{r['torque_to_stop']:.3f} | {r['torque_max']:.3f} | "
                f"{'yes' if r['torque_ok'] else 'no'} / "
                f"{'yes' if r['deflection_ok'] else 'no'} |")
    return "\n".join(lines) + "\n"


def run_all(out: Path, *, plant: str = "3d", kinds=("nominal", "actual"),
            names=STUDIES, investigate_settings=SETTINGS) -> dict:
    """The whole study: the investigation of the oscillation's setting, then the grasp and
    the report's oscillation at the report's setting (8) and at the chosen one, each kind;
    figures `out/<study>_<kind>_<setting>.png`, metrics `out/metrics_<plant>.{json,md}`."""
    investigation = investigate(investigate_settings, plant=plant) \
        if "oscillation_case_e" in names and investigate_settings else []
    best = chosen_setting(investigation) if investigation else None
    chosen = Joint(best["stiffness_ref"], best["ke"], best["c"], best["ke_std"]) \
        if best else None
    rows = []
    for name in names:
        joints = [REPORT_JOINT]
        if name == "oscillation_case_e" and chosen is not None \
                and chosen.stiffness_ref != REPORT_JOINT.stiffness_ref:
            joints.append(chosen)
        for joint in joints:
            for kind in kinds:
                ideal, qb, metrics = run_case(name, joint, kind=kind, plant=plant)
                figure(name, f"{metrics['run']}, setting {joint.stiffness_ref:g}",
                       ideal["signals"], qb["signals"], joint,
                       out / f"{name}_{kind}_setting_{joint.stiffness_ref:g}_{plant}.png")
                rows.append(metrics)
                print(json.dumps({k: metrics[k] for k in ("study", "run", "stiffness_ref",
                                                          "qbmove_verdict")}), flush=True)
    out.mkdir(parents=True, exist_ok=True)
    summary = {"plant": plant, "runs": rows, "investigation": investigation,
               "chosen_setting": best}
    (out / f"metrics_{plant}.json").write_text(json.dumps(summary, indent=2))
    (out / f"metrics_{plant}.md").write_text(_markdown(rows, investigation))
    return summary


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m aerialarm.qbmove_study",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", default=list(STUDIES))
    parser.add_argument("--out", type=Path, default=Path("results") / "qbmove")
    parser.add_argument("--plant", choices=tuple(PLANT_FILES), default="3d")
    parser.add_argument("--kind", choices=("nominal", "actual", "both"), default="both")
    parser.add_argument("--settings", default=",".join(f"{s:g}" for s in SETTINGS),
                        help="the stiffness settings the oscillation's investigation tries, "
                             "comma-separated [N.m/rad] (empty: none, the report's setting "
                             "only)")
    args = parser.parse_args(argv)
    kinds = ("nominal", "actual") if args.kind == "both" else (args.kind,)
    settings = tuple(float(x) for x in args.settings.split(",") if x.strip())
    run_all(args.out, plant=args.plant, kinds=kinds, names=tuple(args.names),
            investigate_settings=settings)
    print(f"metrics: {args.out / f'metrics_{args.plant}.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
