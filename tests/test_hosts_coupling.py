"""How each independent host couples the two FMUs, measured against re-implementations
whose every call is known (aerialarm.hosts.reference), and what the difference to the
project's master costs in the metrics.

Finding: libcosim, ecos and FMPy's simulate_ssp all pass an output to the connected input
one communication step late (Jacobi); libcosim and ecos start from inputs consistent with
the initial outputs, simulate_ssp from zero. The master (Gauss-Seidel) has no delay.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import _ensure_built
from aerialarm.hosts.compare import SYSTEMS, metrics, run, state_difference

from aerialarm.hosts import HOVER_SSP, SSP

CONSISTENT_START = ["libcosim_ssp", "libcosim_api", "ecos_ssp", "ecos_api"]
COMPARED_METRICS = [f"{y}_{kind}_error_{when}" for y in ("x1", "z1", "theta12")
                    for kind in ("peak", "rms") for when in ("before", "after")]


@pytest.fixture(scope="module", autouse=True)
def system_files():
    return _ensure_built(SSP), _ensure_built(HOVER_SSP)


# The same FMU binaries take the same steps with the same inputs, so a host that couples as
# the reference does reproduces it up to how it represents time (libcosim: integer
# nanoseconds; FMPy: a sum of steps), which moves the communication points by < 1e-12 s and
# only matters through event timing. 1e-9 leaves three orders of margin over the measured
# ~5e-12 and is still seven orders below any tracking error.
EXACT = 1e-9


@pytest.mark.parametrize("system", SYSTEMS)
@pytest.mark.parametrize("host", CONSISTENT_START)
def test_libcosim_and_ecos_pass_values_one_step_late_from_a_consistent_start(system, host):
    assert state_difference(run(system, host), run(system, "jacobi")) < EXACT


@pytest.mark.parametrize("system", SYSTEMS)
def test_fmpy_simulate_ssp_passes_values_one_step_late_from_zero(system):
    assert state_difference(run(system, "fmpy_ssp"), run(system, "jacobi_zero")) < EXACT


@pytest.mark.parametrize("system", SYSTEMS)
def test_fmpy_zero_start_is_one_step_without_thrust(system):
    # With every connector at 0 the plant's first step is a free fall: ż1(h) = g h exactly
    # (RK4 is exact on a constant acceleration), with the consistent start it is not.
    g, h = 9.81, 1e-3
    zero, consistent = run(system, "fmpy_ssp"), run(system, "libcosim_ssp")
    assert abs(zero.signals["z1_dot"][0] - g * h) < 1e-12
    assert abs(consistent.signals["z1_dot"][0] - g * h) > 1e-4
    # The loop absorbs it: the difference it leaves is of the order of that 9.8 mm/s.
    assert state_difference(zero, consistent) < 5 * g * h


@pytest.mark.parametrize("system", SYSTEMS)
def test_the_one_step_delay_is_real_and_its_effect_on_the_metrics_is_small(system):
    master, delayed = run(system, "master"), run(system, "jacobi")
    # Real: the trajectories differ well above rounding...
    assert state_difference(master, delayed) > 1e-4
    # ...but little. Two parts: 1 ms of extra delay is at most 0.02 rad of phase at the
    # loops' crossover (below 20 rad/s), a few percent of the error response; and where the
    # master tracks exactly (the report's grasp starts on its desired path, so its errors
    # before t_g are ~1e-6), the delayed loop lags the reference by a few times the distance
    # it moves in one step, |ẏ_d| h (x1: the TG's 10 m step peaks at 4.2 m/s, 4.2 mm per
    # step; measured lag 9.5 mm, 2.3 of them). Bound: 5 % + 3 |ẏ_d|max h + 0.1 mm.
    a, b = metrics(system, "master"), metrics(system, "jacobi")
    signals = master.signals
    h = float(signals["time"][1] - signals["time"][0])
    for key in COMPARED_METRICS:
        desired = signals[key.split("_")[0] + "_d"]
        lag = 3.0 * float(np.max(np.abs(np.diff(desired))))  # 3 |ẏ_d| h
        assert abs(a[key] - b[key]) <= 0.05 * abs(a[key]) + lag + 1e-4, (key, a[key], b[key])
    assert a["verdict"] == b["verdict"] == "stable"
    assert h == pytest.approx(1e-3)
