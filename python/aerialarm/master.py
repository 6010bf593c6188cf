"""The master algorithm that couples the plant and the controller FMUs, and the runs a study
is made of.

Initialization: the plant is initialized first; its measured outputs at t = 0 are set as the
controller's inputs while the controller is still in initialization mode, so that the
controller's own states (its thrust and torque integrators) start consistent with the plant.

Fixed communication step h (1 ms by default). At each communication point t = k h:

1. the plant's measured outputs (`*_meas`) are read and set as the controller's inputs;
2. the controller's outputs `u_t`, `u_r`, `tau` — which depend on its inputs at t — are read
   and set as the plant's inputs;
3. both FMUs step from t to t + h.

The plant's measured outputs do not depend on its inputs at the same instant (declared so in
its ModelStructure), so this Gauss-Seidel order has no algebraic loop and no delay: the
controller acts on the measurement taken at t, the plant integrates the input computed at t.
"""

from __future__ import annotations

import math
import time as wallclock
from dataclasses import dataclass, field

import numpy as np
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from . import CONTROLLER_FMU, PLANT_FMU, declared, native
from .fmu import Fmu, describe, unpacked
from .isolation import FmuCrashed, run_in_child
from .scenario import Scenario, Variant, deviated, label_key, whole_steps

CONTROL = ["u_t", "u_r", "tau"]
APPLIED = [name + "_applied" for name in CONTROL]
DESIRED = ["x1_d", "z1_d", "theta12_d"]
MODEL_PARAMETERS = ["g", "m1", "mm", "m2", "J1", "J2", "Jm", "d2x", "d2z", "dex", "dez", "dGx",
                    "dGz", "ke"]
#: The flat outputs and their desired counterparts.
FLAT = [("x1", "x1_d"), ("z1", "z1_d"), ("theta12", "theta12_d")]


def __getattr__(name: str):
    """`STATE` and `MEASURED`: the plant FMU's own declaration (see `declared`)."""
    if name in ("STATE", "MEASURED"):
        return getattr(declared, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

#: Beyond these the closed loop has lost the vehicle: the run stops with an "unstable"
#: verdict instead of integrating a tumbling drone to overflow. The position bound counts
#: from the error at the start, since a study may start off its desired path on purpose (a
#: set point 1 m away is a step, not a divergence).
DIVERGED_POSITION_ERROR = 1.0  # m beyond the initial error, far outside any tracking band
DIVERGED_ATTITUDE = math.pi  # rad, upside down (the oscillation studies swing past 90°)

#: The controller parameters of the contract (README, "Bring your own controller"): the
#: only ones a study may expect of a controller. Everything else a scenario sets for the
#: controller (the project controller's gains, trajectory shapes, options) is applied only
#: to a controller that declares it, by name; a run notes what it could not apply
#: (`RunResult.not_applied`), and so do the metrics.
CONTRACT_PARAMETERS = (*MODEL_PARAMETERS, "elastic_joint", "trajectory", "t_g", "m_o",
                       "known_object_mass", "osc_period", "osc_amplitude")

#: What the project's FMUs say in their modelDescription.xml; any other FMU is foreign and
#: runs in a child process (isolation.py).
PROJECT_GENERATION_TOOL = "aerial_arm fmi_export"


def _declared(fmu_path) -> frozenset[str]:
    return frozenset(v.name for v in describe(fmu_path).modelVariables)


def is_project_fmu(fmu_path) -> bool:
    description = describe(fmu_path)
    return (description.generationTool == PROJECT_GENERATION_TOOL
            and description.modelName.startswith("AerialArm"))


def table_one(fmu_path=PLANT_FMU) -> dict:
    """Table I as the plant FMU declares it (the start values of its model parameters)."""
    description = read_model_description(str(fmu_path))
    starts = {v.name: v.start for v in description.modelVariables}
    return {name: float(starts[name]) for name in MODEL_PARAMETERS}


@dataclass
class RunSpec:
    """Everything one closed-loop run needs: the two FMUs' start values and the timing."""
    study: str
    kind: str  # "nominal" or "actual"
    variant: str
    plant: dict
    controller: dict
    duration: float
    step: float

    @property
    def label(self) -> str:
        return f"{self.kind} {self.variant}"

    @property
    def key(self) -> str:
        """The run's file name (scenario.label_key: unique among a scenario's variants)."""
        return label_key(f"{self.kind} {self.variant}")


@dataclass
class RunResult:
    spec: RunSpec
    signals: dict[str, np.ndarray]
    verdict: str  # "stable" or "unstable: why"
    wall_time: float
    messages: list[str] = field(default_factory=list)
    #: Controller parameters the scenario sets that this controller does not declare.
    not_applied: list[str] = field(default_factory=list)

    @property
    def stable(self) -> bool:
        return self.verdict == "stable"


def run_specs(scenario: Scenario, nominal: dict, osc_period: float | None = None,
              controller_fmu=CONTROLLER_FMU) -> list[RunSpec]:
    """The runs of a study: for each variant, "nominal" (the controller knows the real
    parameters and the object; no noise, no under-sampling) and "actual" (Table I in the
    controller, Table II's deviations in the plant, noise and sensor rates on). Nominal runs
    that coincide are run once."""
    specs, seen = [], set()
    for variant in scenario.variants:
        for kind in ("nominal", "actual"):
            spec = _spec(scenario, variant, kind, nominal, osc_period)
            key = repr((sorted(spec.plant.items()), sorted(spec.controller.items())))
            if key in seen:
                continue
            seen.add(key)
            specs.append(spec)
    return specs


def model_parameters(scenario: Scenario, variant: Variant, nominal: dict) -> tuple[dict, dict]:
    """(believed, real): Table I with the scenario's overrides, as the controller believes
    it, and the same plus Table II's deviations, as the plant is."""
    believed = {**nominal, **scenario.plant, **variant.plant}
    believed = {k: v for k, v in believed.items() if k in MODEL_PARAMETERS}
    return believed, deviated(believed, scenario.deviations, scenario.elastic)


def _spec(scenario: Scenario, variant: Variant, kind: str, nominal: dict,
          osc_period: float | None) -> RunSpec:
    believed, real = model_parameters(scenario, variant, nominal)
    initial = {k: v for k, v in {**scenario.plant, **variant.plant}.items()
               if k not in MODEL_PARAMETERS}
    limits = scenario.limits if variant.limits is None else variant.limits
    plant = {**real, **initial, "elastic_joint": scenario.elastic, "limits_enabled": limits}
    if scenario.grasp:
        plant.update(grasp_enabled=True, **scenario.grasp)
    actual = kind == "actual"
    plant.update(noise_enabled=actual and scenario.noise,
                 sampling_enabled=actual and scenario.sampling, noise_seed=scenario.seed)

    controller = dict(believed if actual else real)
    controller.update(elastic_joint=scenario.elastic, trajectory=scenario.trajectory)
    overrides = {**scenario.controller, **variant.controller}
    if overrides.get("osc_period") == "identified":
        if osc_period is None:
            raise ValueError(f"{scenario.name}: osc_period = \"identified\" needs the "
                             "free-swing identification")
        overrides["osc_period"] = osc_period
    controller.update(overrides)
    if scenario.grasp:
        controller.update(t_g=scenario.grasp["t_g"], m_o=scenario.grasp["m_o"])
        if not actual:
            controller["known_object_mass"] = True  # fully aware of the object
    return RunSpec(study=scenario.name, kind=kind, variant=variant.label, plant=plant,
                   controller=controller, duration=scenario.duration, step=scenario.step)


def co_simulate(spec: RunSpec, plant_fmu=PLANT_FMU, controller_fmu=CONTROLLER_FMU, *,
                isolate: bool | None = None, backend: str | None = None) -> RunResult:
    """Runs one closed loop with the master algorithm of this module's docstring.

    `isolate` (default: when either FMU is not one of this project's) runs it in a child
    process: an FMU that crashes gives the verdict "unstable: the controller FMU crashed:
    signal 11 (SIGSEGV)" and no samples, instead of taking the caller down.

    `backend`: "native" (the compiled master, native.py: the same algorithm, signals and
    verdicts) or "fmpy" (this module's loop, the reference); default AERIALARM_BACKEND,
    else native."""
    backend = native.resolve_backend(backend)
    loop = native.co_simulate if backend == "native" else _co_simulate
    if isolate is None:
        isolate = not (is_project_fmu(plant_fmu) and is_project_fmu(controller_fmu))
    if not isolate:
        return loop(spec, plant_fmu, controller_fmu)
    started = wallclock.perf_counter()
    # Unpacked here, not in the child: the copy is then this process's, cached for the
    # next run and removed at its exit (a child leaves without running exit handlers).
    unpacked(plant_fmu)
    unpacked(controller_fmu)
    if backend == "native":
        native.prepare(plant_fmu, controller_fmu)
    try:
        return run_in_child(loop, spec, plant_fmu, controller_fmu)
    except FmuCrashed as crash:
        which = "controller FMU" if is_project_fmu(plant_fmu) else \
            "plant FMU" if is_project_fmu(controller_fmu) else "plant or controller FMU"
        state = [n for n, _ in declared.plant_state(plant_fmu)]
        names = (["time"] + state + [f"{n}_meas" for n in state] + APPLIED + ["xe", "ze"]
                 + CONTROL + DESIRED)
        return RunResult(spec=spec, signals={n: np.empty(0) for n in names},
                         verdict=f"unstable: the {which} crashed: {crash.how}",
                         wall_time=wallclock.perf_counter() - started,
                         messages=[f"the {which} crashed ({crash.how}); the run has no "
                                   "samples"],
                         not_applied=not_applied(spec, controller_fmu))


def not_applied(spec: RunSpec, controller_fmu) -> list[str]:
    """The controller parameters of `spec` that the controller FMU does not declare."""
    declared = _declared(controller_fmu)
    return [k for k in spec.controller if k not in declared]


def _co_simulate(spec: RunSpec, plant_fmu, controller_fmu) -> RunResult:
    started = wallclock.perf_counter()
    skipped = not_applied(spec, controller_fmu)
    controller_values = {k: v for k, v in spec.controller.items() if k not in skipped}
    plant = Fmu(plant_fmu, spec.plant, stop_time=spec.duration, instance_name="plant")
    try:
        controller = Fmu(controller_fmu, controller_values, stop_time=spec.duration,
                         instance_name="controller", initialize=False)
    except BaseException:
        plant.free()
        raise
    # The state the plant being run declares; the controller reads it under the same names.
    state = [n for n, _ in declared.plant_state(plant_fmu)]
    measured = [f"{n}_meas" for n in state]
    recorded = state + measured + APPLIED + ["xe", "ze"]
    try:
        h = spec.step
        n = whole_steps(spec.duration, h)
        if n is None:
            raise ValueError(f"{spec.study}: step {h} s does not divide the duration "
                             f"{spec.duration} s")
        meas_vr = [plant.vr(name) for name in measured]
        record_vr = [plant.vr(name) for name in recorded]
        ctrl_in_vr = [controller.vr(name) for name in state]
        ctrl_out_vr = [controller.vr(name) for name in CONTROL + DESIRED]
        plant_in_vr = [plant.vr(name) for name in CONTROL]
        # Initial values propagate before the controller leaves initialization mode, so its
        # own states (thrust and torque integrators) start consistent with the plant.
        controller.set(**dict(zip(state, plant.reals(measured))))
        controller.exit_initialization()
    except BaseException:
        plant.free()
        controller.free()
        raise
    p_slave, c_slave = plant.slave, controller.slave
    rows = np.full((n + 1, 1 + len(recorded) + len(CONTROL) + len(DESIRED)), np.nan)
    verdict, last = "stable", n
    x1_i, z1_i, th1_i = state.index("x1"), state.index("z1"), state.index("theta1")
    bound = None
    try:
        for k in range(n + 1):
            t = k * h
            c_slave.setReal(ctrl_in_vr, p_slave.getReal(meas_vr))
            command = c_slave.getReal(ctrl_out_vr)
            p_slave.setReal(plant_in_vr, command[:3])
            outputs = p_slave.getReal(record_vr)
            rows[k, 0] = t
            rows[k, 1:1 + len(recorded)] = outputs
            rows[k, 1 + len(recorded):] = command
            error = math.hypot(command[3] - outputs[x1_i], command[4] - outputs[z1_i])
            if bound is None:
                bound = error + DIVERGED_POSITION_ERROR
            # Written so that a NaN state counts as diverged too.
            if not (error <= bound and abs(outputs[th1_i]) <= DIVERGED_ATTITUDE):
                verdict, last = f"unstable: diverged at t = {t:.3f} s", k
                break
            if k == n:
                break
            c_slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            p_slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    except FMICallException as error:
        failed = [m for _, _, m in plant.messages + controller.messages]
        verdict = f"unstable: {failed[-1] if failed else error} (t = {k * h:.3f} s)"
        last = k - 1
    finally:
        messages = [f"{controller.description.modelName} does not declare {k}: the "
                    "scenario's value is not applied" for k in skipped]
        messages += [m for _, _, m in plant.messages + controller.messages]
        plant.free()
        controller.free()
    rows = rows[:last + 1]
    names = ["time"] + recorded + CONTROL + DESIRED
    signals = {name: rows[:, i].copy() for i, name in enumerate(names)}
    return RunResult(spec=spec, signals=signals, verdict=verdict,
                     wall_time=wallclock.perf_counter() - started, messages=messages,
                     not_applied=skipped)
