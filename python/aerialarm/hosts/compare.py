"""One study, every way it can be run here, for comparing hosts.

`run(system, how)` runs the study of a system file (`"AerialArm"` or `"AerialArmHover"`) by
the project's master (Gauss-Seidel, FMPy's FMU API), by the Jacobi reference with consistent
or zero initial inputs, or by an independent host from the .ssp or through its API; each
result is made once per process. `state_difference` compares two results sample by sample.
"""

from __future__ import annotations

import functools

import numpy as np

from .. import CONTROLLER_FMU, PLANT_FMU, declared
from ..metrics import run_metrics
from ..runner import plant_limits
from . import HOVER_CONTROLLER_FMU, HOVER_SSP, SSP, ecos, fmpy_ssp, libcosim, reference
from . import spec_from_system
from .system_file import read

SYSTEMS = {"AerialArm": (SSP, CONTROLLER_FMU),
           "AerialArmHover": (HOVER_SSP, HOVER_CONTROLLER_FMU)}
#: Split for the metrics: the grasp instant of the system files' study.
SPLIT = 2.67
#: The flat outputs and the rest of the state compared between runs.
COMPARED = declared.STATE


#: The ways `run` knows.
WAYS = ["master", "jacobi", "jacobi_zero", "fmpy_ssp", "libcosim_ssp", "libcosim_api",
        "ecos_ssp", "ecos_api"]


@functools.lru_cache(maxsize=None)
def run(system: str, how: str):
    ssp, controller = SYSTEMS[system]
    spec = spec_from_system(read(ssp), how, system)
    drivers = {
        "master": lambda: fmpy_ssp.run_fmus(spec, PLANT_FMU, controller),
        "jacobi": lambda: reference.co_simulate_jacobi(spec, PLANT_FMU, controller),
        "jacobi_zero": lambda: reference.co_simulate_jacobi(spec, PLANT_FMU, controller,
                                                            initial="zero"),
        "fmpy_ssp": lambda: fmpy_ssp.run_ssp(ssp),
        "libcosim_ssp": lambda: libcosim.run_ssp(ssp),
        "libcosim_api": lambda: libcosim.run_api(spec, PLANT_FMU, controller),
        "ecos_ssp": lambda: ecos.run_ssp(ssp),
        "ecos_api": lambda: ecos.run_api(spec, PLANT_FMU, controller),
    }
    return drivers[how]()


def metrics(system: str, how: str) -> dict:
    r = run(system, how)
    return run_metrics(r, SPLIT, plant_limits(r.spec.plant, PLANT_FMU))


def state_difference(a, b) -> float:
    """Largest |a − b| over the compared state signals at the sample times both have."""
    ta, tb = np.round(a.signals["time"], 9), np.round(b.signals["time"], 9)
    common, ia, ib = np.intersect1d(ta, tb, return_indices=True)
    assert common.size > 0.9 * min(ta.size, tb.size), "the runs share too few sample times"
    return max(float(np.max(np.abs(a.signals[k][ia] - b.signals[k][ib]))) for k in COMPARED)
