"""The unit of work of a study: one actual run of one variant for one draw.

Only the scenario's "actual" runs are Monte Carlo'd: they are the ones the report's
question is about (Table I in the controller, the real plant deviated, noise and sensor
rates on). The "nominal" run is the ideal reference in which the controller knows the real
plant and there is no noise; a distribution of it says nothing about robustness.

Tasks are built on the submitting machine, from the scenario file and the FMU there; a
worker only needs the task and the two FMUs. A diverging run is an outcome (its verdict),
returned like any other; only an error of the machinery raises.
"""

from __future__ import annotations

import copy
import functools
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from .. import PLANT_FMU
from ..master import RunSpec, co_simulate, model_parameters, run_specs, table_one
from ..metrics import run_metrics
from ..runner import identify_period, plant_limits
from ..scenario import Scenario, label_key, resolve
from .draws import Bounds, Draw, apply_draw, draw


@dataclass(frozen=True)
class RunTask:
    """One run: the actual run spec of `variant` with run `index`'s draw applied."""
    study: str
    index: int
    variant: str
    spec: RunSpec
    split_time: float
    limits: dict
    draw: Draw
    #: The real plant whose free swing sets the θ12 oscillation period, when the scenario
    #: asks for the identified period (None otherwise).
    identify: dict | None = None

    @property
    def key(self) -> tuple[int, str]:
        return self.index, self.variant

    @property
    def dask_key(self) -> str:
        """Unique per (index, variant): scenario validation refuses labels whose keys
        collide, which would make Dask treat two runs as one."""
        return f"aerialarm-study-{self.study}-{self.index}-{label_key(self.variant)}"


def _wants_identified(scenario: Scenario, variant) -> bool:
    return {**scenario.controller, **variant.controller}.get("osc_period") == "identified"


def variant_labels(scenario: Scenario) -> list[str]:
    return [v.label for v in scenario.variants]


def build_tasks(scenario: Scenario, indices, base_seed: int, bounds: Bounds | None = None, *,
                variants: list[str] | None = None, plant_fmu=PLANT_FMU) -> list[RunTask]:
    """The tasks of runs `indices` (every variant of the scenario, or those named)."""
    scenario = resolve(scenario)
    bounds = bounds or Bounds.from_deviations(scenario.deviations)
    labels = variants or variant_labels(scenario)
    unknown = set(labels) - set(variant_labels(scenario))
    if unknown:
        raise ValueError(f"{scenario.name} has no variant {sorted(unknown)} "
                         f"(variants: {variant_labels(scenario)})")
    nominal = table_one(plant_fmu)
    # NaN stands in for an identified period until the worker has identified it: a spec
    # that somehow missed the identification fails loudly instead of flying a guess.
    actual = {s.variant: s for s in run_specs(scenario, nominal, osc_period=math.nan)
              if s.kind == "actual"}
    by_label = {v.label: v for v in scenario.variants}
    believed = {label: model_parameters(scenario, by_label[label], nominal)[0]
                for label in labels}
    swing_believed = model_parameters(scenario, scenario.variants[0], nominal)[0]
    limits = {label: plant_limits(actual[label].plant, plant_fmu) for label in labels}
    tasks = []
    for index in indices:
        d = draw(base_seed, index, bounds)
        for label in labels:
            spec = copy.deepcopy(actual[label])
            spec.plant.update(apply_draw(believed[label], d, scenario.elastic))
            spec.plant["noise_seed"] = d.noise_seed
            identify = None
            if _wants_identified(scenario, by_label[label]):
                # As the runner does: the arm that is flown is the one that is swung, and
                # the swing is always the elastic arm's (a rigid joint has none).
                identify = apply_draw(swing_believed, d, True)
            tasks.append(RunTask(study=scenario.name, index=index, variant=label, spec=spec,
                                 split_time=scenario.split_time, limits=limits[label],
                                 draw=d, identify=identify))
    return tasks


@functools.lru_cache(maxsize=64)
def _identified(plant_fmu: str, parameters: tuple) -> float:
    """Cached per process: the variants of one draw share their swing."""
    return identify_period(plant_fmu, dict(parameters))


def within_limits(signals: dict, limits: dict) -> bool:
    """Whether the controller never commanded more than the actuators can give (whether or
    not the plant enforced the limits in this run)."""
    u_t, u_r, tau = signals["u_t"], signals["u_r"], signals["tau"]
    if not u_t.size:
        return False
    # Written so that a NaN command counts as outside.
    return bool(np.all((u_t >= limits["u_t_min"]) & (u_t <= limits["u_t_max"]))
                and np.all(np.abs(u_r) <= limits["u_r_max"])
                and np.all(np.abs(tau) <= limits["tau_max"]))


def run_task(task: RunTask, plant_fmu: Path | str, controller_fmu: Path | str, *,
             backend: str | None = None) -> dict:
    """Runs one task and returns its row: the draw, the outcome and the runner's metrics."""
    spec = task.spec
    # Every row has the same columns: NaN when the period is the scenario's own.
    row = {"index": task.index, "variant": task.variant, **task.draw.columns(),
           "osc_period": math.nan}
    if task.identify is not None:
        period = _identified(str(plant_fmu), tuple(sorted(task.identify.items())))
        spec = replace(spec, controller={**spec.controller, "osc_period": period})
        row["osc_period"] = period
    result = co_simulate(spec, plant_fmu, controller_fmu, backend=backend)
    within = within_limits(result.signals, task.limits)
    row.update(success=result.stable and within, within_limits=within,
               limits_enforced=bool(task.limits["enabled"]))
    row.update(run_metrics(result, task.split_time, task.limits))
    # The scenario's controller settings this controller does not declare (not part of the
    # contract), so that a study of a foreign controller says what it did not apply.
    row["not_applied"] = ", ".join(result.not_applied)
    return row
