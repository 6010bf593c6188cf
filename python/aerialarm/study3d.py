"""The report's 3D check as a study: AerialArm3DPlant flown by the planar AerialArmController
(unchanged, on the Plane-A outputs it shares with AerialArmPlant) and PlaneBHoverController
(Plane-B and yaw), against the planar loop of the same scenario.

Each run is the same scenario twice: planar (AerialArmPlant + AerialArmController) and 3D
(the three FMUs) with a Plane-B disturbance, an initial lateral offset and a yaw rate. At
each communication point every unit's inputs are set from the others' outputs at that point
(the plant's `*_meas` to both controllers, the applied thrust to the Plane-B controller, the
controllers' commands to the plant), then all step: the master of `master.py`, extended to
three units. The metrics say how much the planar design loses on the 3D plant (the largest
Plane-A deviation from the planar run) and whether Plane-B converges.

    from aerialarm.study3d import run_3d
    result = run_3d("grasp", elastic=False)
    result.metrics["x1_gap_max"], result.metrics["y1_final"]
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import declared, fmu_dir
from .fmu import Fmu

PLANT_3D_FILE = "AerialArm3DPlant.fmu"
PLANE_B_FILE = "PlaneBHoverController.fmu"
PLANT_FILE = "AerialArmPlant.fmu"
CONTROLLER_FILE = "AerialArmController.fmu"

CONTROL = ("u_t", "u_r", "tau")
#: What the Plane-B controller reads (as the plant's `<name>_meas`).
PLANE_B_MEASURED = ("y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot", "theta1", "theta12")
PLANE_B_CONTROL = ("u_roll", "u_yaw")
PLANE_A_SIGNALS = ("x1", "z1", "theta1", "theta12", "u_t_applied", "u_r_applied",
                   "tau_applied")
PLANE_B_SIGNALS = ("y1", "roll", "yaw", "y1_dot", "roll_dot", "yaw_dot", "u_roll_applied",
                   "u_yaw_applied")

#: The report's scenarios as the planar studies fly them (scenarios/*.toml, noise off):
#: the Case-R grasp with the limits on and the default poles, the Case-E grasp with the
#: limits off and the x1 pole at -8 rad/s; the oscillations with x1 at -12, z1 at -20 and
#: the zero-order-hold compensation off, Case-E with the limits on, Case-R off (its "limits
#: off" run: with them the planar Case-R loop itself diverges at the report's 0.2 rad,
#: model.md's bound of 0.17 rad).
SCENARIOS = {
    ("grasp", False): ({"grasp_enabled": True, "limits_enabled": True},
                       {"trajectory": 1, "known_object_mass": True}),
    ("grasp", True): ({"grasp_enabled": True, "limits_enabled": False},
                      {"trajectory": 1, "known_object_mass": True, "lc_pole_x1": -8.0}),
    ("oscillation", False): ({"limits_enabled": False},
                             {"trajectory": 2, "lc_pole_x1": -12.0, "lc_pole_z1": -20.0,
                              "zoh_compensation": False}),
    ("oscillation", True): ({"limits_enabled": True},
                            {"trajectory": 2, "lc_pole_x1": -12.0, "lc_pole_z1": -20.0,
                             "zoh_compensation": False}),
}

#: The Plane-B disturbance: 0.5 m to the side and yawing at 0.5 rad/s.
DISTURBANCE = {"y1_0": 0.5, "yaw_dot_0": 0.5}


@dataclass
class Run3D:
    scenario: str
    elastic: bool
    time: np.ndarray
    planar: dict = field(default_factory=dict)
    full: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)
    #: "" when the 3D run went to the end, else the FMU error that stopped it.
    failure: str = ""


def _closed_loop(plant: Fmu, controller: Fmu, plane_b: Fmu | None, n: int, h: float,
                 rec_a: dict, rec_b: dict) -> str:
    """Steps the loop n times, recording each point; returns "" or the error that ended it."""
    for k in range(n + 1):
        meas = plant.reals(declared.MEASURED)
        controller.set(**dict(zip(declared.STATE, meas)))
        u = controller.reals(CONTROL)
        plant.set(**dict(zip(CONTROL, u)))
        if plane_b is not None:
            b = plant.reals([f"{s}_meas" for s in PLANE_B_MEASURED])
            plane_b.set(**dict(zip(PLANE_B_MEASURED, b)), u_t=plant.real("u_t_applied"))
            plant.set(**dict(zip(PLANE_B_CONTROL, plane_b.reals(PLANE_B_CONTROL))))
        for name, value in zip(PLANE_A_SIGNALS, plant.reals(PLANE_A_SIGNALS)):
            rec_a.setdefault(name, []).append(value)
        if plane_b is not None:
            for name, value in zip(PLANE_B_SIGNALS, plant.reals(PLANE_B_SIGNALS)):
                rec_b.setdefault(name, []).append(value)
        if k == n:
            return ""
        try:
            controller.step(h)
            if plane_b is not None:
                plane_b.step(h)
            plant.step(h)
        except Exception as error:  # noqa: BLE001 - a diverged loop is a verdict, not a crash
            return str(error)
    return ""


def _run(plant_path: Path, plant_values: dict, controller_values: dict,
         plane_b_path: Path | None, duration: float, h: float) -> tuple[dict, str]:
    n = int(round(duration / h))
    plant = Fmu(plant_path, plant_values, stop_time=duration, instance_name="plant")
    units = [plant]
    try:
        controller = Fmu(fmu_dir() / CONTROLLER_FILE, controller_values, stop_time=duration,
                         instance_name="controller", initialize=False)
        units.append(controller)
        controller.set(**dict(zip(declared.STATE, plant.reals(declared.MEASURED))))
        controller.exit_initialization()
        plane_b = None
        if plane_b_path is not None:
            plane_b = Fmu(plane_b_path, {}, stop_time=duration, instance_name="plane_b",
                          initialize=False)
            units.append(plane_b)
            b = plant.reals([f"{s}_meas" for s in PLANE_B_MEASURED])
            plane_b.set(**dict(zip(PLANE_B_MEASURED, b)), u_t=plant.real("u_t_applied"))
            plane_b.exit_initialization()
        rec_a, rec_b = {}, {}
        failure = _closed_loop(plant, controller, plane_b, n, h, rec_a, rec_b)
    finally:
        for unit in reversed(units):
            unit.free()
    signals = {k: np.array(v) for k, v in {**rec_a, **rec_b}.items()}
    return signals, failure


def run_3d(scenario: str, elastic: bool, *, duration: float | None = None, h: float = 1e-3,
           disturbance: dict | None = None) -> Run3D:
    """The planar and the 3D run of `scenario` ("grasp" or "oscillation") in one case."""
    plant_values, controller_values = SCENARIOS[(scenario, elastic)]
    duration = duration or (10.0 if scenario == "grasp" else 5.0)
    common = {"elastic_joint": elastic, **plant_values}
    ctrl = {"elastic_joint": elastic, **controller_values}
    planar, failure = _run(fmu_dir() / PLANT_FILE, common, ctrl, None, duration, h)
    if failure:
        raise RuntimeError(f"the planar {scenario} run failed: {failure}")
    full, failure = _run(fmu_dir() / PLANT_3D_FILE,
                         {**common, **(DISTURBANCE if disturbance is None else disturbance)},
                         ctrl, fmu_dir() / PLANE_B_FILE, duration, h)
    m = min(len(full["x1"]), len(planar["x1"]))
    time = np.arange(len(planar["x1"])) * h
    run = Run3D(scenario, elastic, time, planar, full, failure=failure)
    gaps = {f"{s}_gap_max": float(np.max(np.abs(full[s][:m] - planar[s][:m])))
            for s in ("x1", "z1", "theta12")}
    # The runner's verdict (master.py): a position error beyond 1 m or an attitude past π/2
    # is an unstable run, not a crash.
    planar_unstable = (float(np.max(np.abs(planar["z1"]))) > 1.0
                       or float(np.max(np.abs(planar["theta1"]))) > np.pi)
    unstable = (max(gaps["x1_gap_max"], gaps["z1_gap_max"]) > 1.0
                or float(np.max(np.abs(full["y1"]))) > 1.0
                or float(np.max(np.abs(full["roll"]))) > np.pi / 2)
    run.metrics = {
        "scenario": scenario,
        "case": "E" if elastic else "R",
        "completed": not failure,
        "verdict": "unstable" if unstable or failure else "tracks",
        "planar_verdict": "unstable" if planar_unstable else "tracks",
        "failure": failure,
        **gaps,
        "roll_max": float(np.max(np.abs(full["roll"]))),
        "yaw_max": float(np.max(np.abs(full["yaw"]))),
        "y1_final": float(abs(full["y1"][-1])),
        "yaw_final": float(abs(full["yaw"][-1])),
        "u_roll_max": float(np.max(np.abs(full["u_roll_applied"]))),
    }
    return run


def coupling_bound(metrics: dict, pole: float = 5.0, g: float = 9.81) -> float:
    """The Plane-A deviation the out-of-plane motion can cause (docs/model3d.md): the thrust
    loses at most g (φ² + ψ²)/2 of acceleration to the tilt, and the planar loop answers an
    unmodelled acceleration a with at most 6 a / λ² on the output with poles at −λ (its
    static gain), times a peaking factor of 3."""
    a = g * (metrics["roll_max"] ** 2 + metrics["yaw_max"] ** 2) / 2.0
    return 3.0 * 6.0 * a / pole ** 2


def figure(run: Run3D, path: Path) -> None:
    """Plane-A (planar vs 3D) in the style of the planar figures, and Plane-B and yaw."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    t_full = run.time[:len(run.full["x1"])]
    for ax, name, unit in zip(axes[:, 0], ("x1", "z1", "theta12"), ("m", "m", "rad")):
        ax.plot(run.time, run.planar[name], label="planar plant")
        ax.plot(t_full, run.full[name], "--", label="3D plant")
        ax.set_ylabel(f"{name} [{unit}]")
        ax.grid(True)
    axes[0, 0].legend()
    for ax, names, unit in zip(axes[:, 1], (("y1",), ("roll", "yaw"),
                                            ("u_roll_applied", "u_yaw_applied")),
                               ("m", "rad", "N.m")):
        for name in names:
            ax.plot(t_full, run.full[name], label=name)
        ax.set_ylabel(unit)
        ax.legend()
        ax.grid(True)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    case = "E" if run.elastic else "R"
    fig.suptitle(f"3D check, {run.scenario}, Case-{case}: Plane-A by the planar controller, "
                 f"Plane-B and yaw by PlaneBHoverController"
                 + (f" (3D run stopped: {run.failure[:60]})" if run.failure else ""))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run_study(out: Path, scenarios=("grasp", "oscillation")) -> list[dict]:
    """Every scenario in both cases: figures `out/3d_<scenario>_case_<c>.png`, metrics
    `out/metrics3d.json` and `out/metrics3d.md`."""
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for scenario in scenarios:
        for elastic in (False, True):
            run = run_3d(scenario, elastic)
            case = "e" if elastic else "r"
            figure(run, out / f"3d_{scenario}_case_{case}.png")
            rows.append(run.metrics)
    (out / "metrics3d.json").write_text(json.dumps(rows, indent=2))
    lines = ["| scenario | case | planar | 3D | max Δx1 [m] | max Δz1 [m] | max Δθ12 [rad] | "
             "roll max [rad] | yaw max [rad] | final |y1| [m] | final |yaw| [rad] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['scenario']} | {r['case']} | {r['planar_verdict']} | {r['verdict']} "
                     f"| {r['x1_gap_max']:.2e} | {r['z1_gap_max']:.2e} "
                     f"| {r['theta12_gap_max']:.2e} | {r['roll_max']:.3f} | {r['yaw_max']:.3f} "
                     f"| {r['y1_final']:.2e} | {r['yaw_final']:.2e} |")
    (out / "metrics3d.md").write_text("\n".join(lines) + "\n")
    return rows
