"""The report's studies flown with the Qbmove VSA as the joint: plant (external joint) +
QbmoveVSA + TorqueToPositionBridge + the unchanged exact-linearizing controller, which
believes the identified linear model (Case-E with ke = the identified stiffness and Jm = the
bridge's believed rotor). Each run is compared with the same controller on the ideal
torque-controlled linear-elastic joint it believes in (the plant in Case-E with those very
ke and Jm): the difference is what the device and the bridge add.

Master (fixed step h, Gauss-Seidel, no algebraic loop): at each communication point t
1. the plant's measured outputs go to the bridge (link, attitude, rates) and, with the
   bridge's believed rotor in place of `theta1m_meas`, `theta1m_dot_meas`, to the controller;
2. the controller's `u_t`, `u_r` go to the plant and its `tau` to the bridge;
3. the bridge's `theta_eq`, `stiffness_ref` go to the QbmoveVSA, which also reads the plant's
   true link and attitude (the physical shaft);
4. the device's `tau_joint`, `joint_stiffness` go to the plant, and the bridge passes the
   controller's `u_r` on to the plant as `u_r_plant` = u_r − tau + tau_joint (the believed
   rotor's reaction on the PVTOL, which the device does not produce); all four step.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import time as wallclock
from pathlib import Path

import numpy as np

from . import fmu_dir
from .fmu import Fmu
from .master import (CONTROL, DESIRED, DIVERGED_ATTITUDE, DIVERGED_POSITION_ERROR, FLAT,
                     MEASURED, STATE, co_simulate, run_specs, table_one)
from .qbmove_loop import SHAFT, plant_fmu, qbmove_fmu
from .scenario import resolve

BRIDGE_FILE = "TorqueToPositionBridge.fmu"
#: The identified joint (aerialarm identify at stiffness_ref = 8) and the believed rotor:
#: the bridge FMU's defaults, restated here for the controller's and the ideal plant's.
KE_ID, C_ID, JM_BELIEVED, STIFFNESS_SETTING = 7.789, 0.0022, 0.4100625, 8.0
#: The studies flown: the report's grasp and oscillation, elastic arm.
STUDIES = ("grasp_case_e", "oscillation_case_e")


def bridge_fmu() -> Path:
    return fmu_dir() / BRIDGE_FILE


def ideal_specs(name: str, ke: float = KE_ID, jm: float = JM_BELIEVED, *,
                duration: float | None = None, kind: str = "nominal"):
    """The study's runs of `kind`, with the joint the controller believes: Case-E, ke and
    Jm as identified/believed (the scenario's other settings unchanged). The oscillation's
    period is the free swing of that joint."""
    scenario = resolve(name)
    joint = {"ke": ke, "Jm": jm}
    # A variant's own ke (grasp_case_e's "ke=30") gives way to the identified joint too; the
    # variants that then coincide are run once (run_specs).
    variants = [dataclasses.replace(v, plant={**v.plant, **joint},
                                    label=f"{v.label} (ke identified)" if "ke" in v.plant
                                    else v.label)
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
    return scenario, specs


def bridged(spec, *, c: float = C_ID, stiffness: float = STIFFNESS_SETTING,
            controller_path: Path | None = None) -> dict:
    """One run of the Qbmove system with the controller and settings of `spec` (an ideal
    run's): the signals, one row per communication point, and the verdict."""
    from . import CONTROLLER_FMU

    h, n = spec.step, int(round(spec.duration / spec.step))
    plant_values = {k: v for k, v in spec.plant.items()
                    if k not in ("theta1m_0", "theta1m_dot_0")}
    plant_values.update(elastic_joint=False, external_joint=True)
    ctrl = spec.controller
    bridge_values = {"ke": ctrl["ke"], "c": c, "Jm": ctrl["Jm"], "stiffness_setting": stiffness,
                     "theta1m_0": spec.plant.get("theta1m_0", 0.0),
                     "theta1m_dot_0": spec.plant.get("theta1m_dot_0", 0.0)}
    units = []
    try:
        plant = Fmu(plant_fmu(), plant_values, stop_time=spec.duration, instance_name="plant")
        units.append(plant)
        bridge = Fmu(bridge_fmu(), bridge_values, stop_time=spec.duration,
                     instance_name="bridge", initialize=False)
        units.append(bridge)
        controller = Fmu(controller_path or CONTROLLER_FMU, ctrl, stop_time=spec.duration,
                         instance_name="controller", initialize=False)
        units.append(controller)
        qb = Fmu(qbmove_fmu(), {"command_mode": 2, "stiffness_ref": stiffness},
                 stop_time=spec.duration, instance_name="qbmove", initialize=False)
        units.append(qb)
        bridge_in = ("theta12", "theta1", "theta12_dot", "theta1_dot")
        meas_of = ("theta12_meas", "theta1_meas", "theta12_dot_meas", "theta1_dot_meas")

        def measured() -> np.ndarray:
            m = plant.reals(MEASURED)
            bridge.set(**dict(zip(bridge_in, m[[MEASURED.index(x) for x in meas_of]])))
            m[4], m[9] = bridge.reals(("theta1m_meas", "theta1m_dot_meas"))
            return m

        m = measured()
        bridge.exit_initialization()
        controller.set(**dict(zip(STATE, m)))
        controller.exit_initialization()
        bridge.set(tau=controller.real("tau"))
        qb.set(**dict(zip(SHAFT, plant.reals(SHAFT))))
        qb.set(**dict(zip(("theta_eq", "stiffness_ref"),
                          bridge.reals(("theta_eq", "stiffness_ref")))))
        qb.exit_initialization()
        names = (["time"] + STATE + CONTROL + DESIRED +
                 ["tau_model", "tau_joint", "joint_stiffness", "theta_eq", "theta1m_model"])
        rows = []
        verdict = "stable"
        bound = None
        for k in range(n + 1):
            t = k * h
            m = measured()
            controller.set(**dict(zip(STATE, m)))
            command = controller.reals(CONTROL + DESIRED)
            bridge.set(tau=command[2], u_r=command[1])
            theta_eq, stiff_ref, tau_model, rotor = bridge.reals(
                ("theta_eq", "stiffness_ref", "tau_model", "theta1m_meas"))
            qb.set(**dict(zip(SHAFT, plant.reals(SHAFT))))
            qb.set(theta_eq=theta_eq, stiffness_ref=stiff_ref)
            tau_joint, sigma = qb.reals(("tau_joint", "joint_stiffness"))
            bridge.set(tau_joint=tau_joint)
            plant.set(u_t=command[0], u_r=bridge.real("u_r_plant"), tau_joint=tau_joint,
                      joint_stiffness=sigma)
            state = plant.reals(STATE)
            rows.append([t, *state, *command, tau_model, tau_joint, sigma, theta_eq, rotor])
            error = math.hypot(command[3] - state[0], command[4] - state[1])
            bound = error + DIVERGED_POSITION_ERROR if bound is None else bound
            if not (error <= bound and abs(state[2]) <= DIVERGED_ATTITUDE):
                verdict = f"unstable: diverged at t = {t:.3f} s"
                break
            if k == n:
                break
            for unit in (controller, bridge, qb, plant):
                unit.step(h)
    except Exception as error:  # an FMU's refusal (e.g. a command out of range) ends the run
        verdict = f"unstable: {error}"
    finally:
        for unit in units:
            unit.free()
    data = np.array(rows) if rows else np.zeros((0, len(names)))
    signals = {name: data[:, i] for i, name in enumerate(names)}
    return {"signals": signals, "verdict": verdict}


def compare(ideal: dict, qb: dict) -> dict:
    """Metrics of the bridged run against the ideal one over their common length."""
    n = min(len(ideal["time"]), len(qb["time"]))
    out = {}
    for flat, desired in FLAT:
        diff = qb[flat][:n] - ideal[flat][:n]
        out[f"{flat}_max_deviation"] = float(np.max(np.abs(diff)))
        out[f"{flat}_rms_error_ideal"] = float(np.sqrt(np.mean((ideal[flat][:n] -
                                                                 ideal[desired][:n]) ** 2)))
        out[f"{flat}_rms_error_qbmove"] = float(np.sqrt(np.mean((qb[flat][:n] -
                                                                  qb[desired][:n]) ** 2)))
    torque_error = qb["tau_joint"][:n] - qb["tau_model"][:n]
    out["torque_rms_error"] = float(np.sqrt(np.mean(torque_error ** 2)))
    out["torque_max_error"] = float(np.max(np.abs(torque_error)))
    out["torque_peak"] = float(np.max(np.abs(qb["tau_model"][:n])))
    out["stiffness_min"] = float(np.min(qb["joint_stiffness"][:n]))
    out["stiffness_max"] = float(np.max(qb["joint_stiffness"][:n]))
    return out


def figure(name: str, label: str, ideal: dict, qb: dict, ke: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    t_i, t_q = ideal["time"], qb["time"]
    spring_ideal = ke * (ideal["theta1m"] - ideal["theta12"])
    axes[0].plot(t_i, spring_ideal, label="ideal joint: ke (θ1m − θ12)", lw=1)
    axes[0].plot(t_q, qb["tau_model"], "--", label="bridge: commanded ke (θm − θ12)", lw=1)
    axes[0].plot(t_q, qb["tau_joint"], ":", label="Qbmove: realized tau_joint", lw=1.2)
    axes[0].set_ylabel("joint torque [N.m]")
    axes[1].plot(t_q, qb["joint_stiffness"], label="Qbmove joint_stiffness")
    axes[1].axhline(ke, ls="--", color="k", lw=0.8, label=f"identified ke = {ke:.3f}")
    axes[1].set_ylabel("stiffness [N.m/rad]")
    for ax, (flat, desired), unit in zip(axes[2:], FLAT, ("m", "m", "rad")):
        ax.plot(t_i, ideal[desired], color="0.6", lw=0.8, label="desired")
        ax.plot(t_i, ideal[flat], label="ideal linear-elastic joint", lw=1)
        ax.plot(t_q, qb[flat], "--", label="Qbmove + bridge", lw=1)
        ax.set_ylabel(f"{flat} [{unit}]")
    for ax in axes:
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title(f"{name} ({label}): Qbmove VSA + torque bridge vs ideal joint")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run_study(name: str, out: Path, *, duration: float | None = None,
              kind: str = "nominal", controller: dict | None = None) -> list[dict]:
    """Each run of the study ideal and bridged; `controller` overrides the controller's
    settings (e.g. `osc_amplitude`)."""
    scenario, specs = ideal_specs(name, duration=duration, kind=kind)
    rows = []
    for spec in specs:
        spec.controller.update(controller or {})
        started = wallclock.perf_counter()
        ideal = co_simulate(spec)
        qb = bridged(spec)
        metrics = {"study": name, "run": spec.label, "ideal_verdict": ideal.verdict,
                   "qbmove_verdict": qb["verdict"], **(controller or {}),
                   **compare(ideal.signals, qb["signals"]),
                   "wall_time": wallclock.perf_counter() - started}
        suffix = "".join(f"_{k}={v}" for k, v in (controller or {}).items())
        figure(name, spec.label + suffix.replace("_", " "), ideal.signals, qb["signals"],
               KE_ID, out / f"{name}_{spec.key}{suffix}.png")
        rows.append(metrics)
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m aerialarm.qbmove_study",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", default=list(STUDIES))
    parser.add_argument("--out", type=Path, default=Path("results") / "qbmove")
    parser.add_argument("--kind", choices=("nominal", "actual"), default="nominal")
    parser.add_argument("--duration", type=float)
    parser.add_argument("--osc-amplitude", type=float,
                        help="the oscillation's θ12 amplitude [rad] (default: the study's)")
    args = parser.parse_args(argv)
    controller = {} if args.osc_amplitude is None else {"osc_amplitude": args.osc_amplitude}
    rows = []
    for name in args.names:
        rows += run_study(name, args.out, duration=args.duration, kind=args.kind,
                          controller=controller)
    args.out.mkdir(parents=True, exist_ok=True)
    suffix = "".join(f"_{k}={v}" for k, v in controller.items())
    (args.out / f"metrics_{args.kind}{suffix}.json").write_text(json.dumps(rows, indent=2))
    for r in rows:
        print(json.dumps(r))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
