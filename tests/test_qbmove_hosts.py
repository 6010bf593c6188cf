"""AerialArm3DQbmove.ssp in the three SSP hosts: libcosim and ecos run it to the end of its
grasp and agree with each other to rounding; FMPy's simulate_ssp, which starts every
connected input at zero instead of at its source's initial output, lands where they do once
that start's transient has died out."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import _ensure_built
from aerialarm import fmu_dir

SSP_QBMOVE = "AerialArm3DQbmove.ssp"
#: The flat outputs and the link, compared across hosts.
COMPARED = ("x1", "z1", "theta12", "theta1")


@pytest.fixture(scope="module")
def ssp():
    return _ensure_built(fmu_dir() / SSP_QBMOVE)


@pytest.fixture(scope="module")
def runs(ssp):
    from aerialarm.hosts import ecos, libcosim

    return {host.__name__.rsplit(".", 1)[1]: host.run_ssp(ssp) for host in (libcosim, ecos)}


def test_libcosim_and_ecos_apply_the_devices_preset(ssp):
    # ecos merges the components' parameter sets by name; the Qbmove's (command_mode 1 and
    # the preset) and the controller's identified ke must reach their FMUs in both hosts:
    # command_mode 2 with the default stiffness_ref of 8 would fly almost the same run.
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from ecospy import EcosSimulation

    from aerialarm.hosts.system_file import read

    preset = read(ssp).components["qbmove"].parameters["preset"]
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=1_000_000)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    q = execution.slave_index_from_instance_name("qbmove")
    c = execution.slave_index_from_instance_name("controller")
    qv = {v.name.decode(): v.reference for v in execution.slave_variables(q)}
    cv = {v.name.decode(): v.reference for v in execution.slave_variables(c)}
    assert execution.step()
    assert observer.last_integer_values(q, [qv["command_mode"]]) == [1]
    assert observer.last_real_values(q, [qv["preset"]]) == [preset]
    assert observer.last_real_values(c, [cv["ke"]]) == [7.789]
    sim = EcosSimulation(step_size=1e-3, ssp_path=str(ssp))
    try:
        assert sim.init(parameter_set="aerial_grasp_qbmove")
        sim.step()
        assert sim.get_integer("qbmove::command_mode") == 1
        assert sim.get_real("qbmove::preset") == preset
        assert sim.get_real("controller::ke") == 7.789
        sim.terminate()
    finally:
        sim.free()


def test_libcosim_and_ecos_fly_the_grasp_to_its_end_alike(runs):
    for name, r in runs.items():
        assert r.stable, (name, r.verdict)
        # All 10 s (10 000 steps), and the grasp's end: x1 → 10 m, z1 → −0.4 m; θ12 short of
        # its 0.5 rad by the spring on its stop (docs/qbmove.md: 0.475 in FMPy's run).
        assert len(r.signals["time"]) == 10_000, name
        assert abs(r.signals["x1"][-1] - 10.0) < 1e-2 and abs(r.signals["z1"][-1] + 0.4) < 1e-2
        assert 0.45 < r.signals["theta12"][-1] < 0.5, (name, r.signals["theta12"][-1])
    a, b = runs["libcosim"], runs["ecos"]
    for n in COMPARED:
        # Both step the five FMUs from t to t + h on the inputs they hold and then pass every
        # output on (Jacobi), from inputs consistent with the initial outputs: the same
        # arithmetic, so rounding apart (measured at most 4.8e-13 over the 10 s).
        assert np.max(np.abs(a.signals[n] - b.signals[n])) < 1e-9, n


def test_fmpy_lands_where_libcosim_does(ssp, runs):
    from fmpy.ssp.simulation import simulate_ssp

    from aerialarm.hosts.fmpy_ssp import parameter_set
    from aerialarm.hosts.system_file import read

    h, n = 1e-3, 10_000
    # As hosts/fmpy_ssp.py: half a step short of the end makes exactly n steps, and the row
    # labelled t holds the values at t + h, so row k is libcosim's sample k.
    table = simulate_ssp(str(ssp), stop_time=(n - 0.5) * h, step_size=h,
                         parameter_set=parameter_set(read(ssp)))
    lc = runs["libcosim"].signals
    t = lc["time"]
    for name in COMPARED:
        fmpy = np.asarray(table[f"plant.{name}"])
        assert len(fmpy) == n, name
        gap = np.abs(fmpy - lc[name])
        # FMPy's first step runs every unit on zero inputs (the plant without thrust and
        # torque, the device without a shaft angle), a kick the loop then removes: measured
        # up to 0.7 mm (x1), 1.4 mm (z1), 0.5 mrad (θ12), 1.7 mrad (θ1) in the first second.
        # It must be a start transient, not a different run: two orders below that peak
        # past t = 5 s and three at the end, a decay of ln(100) / 4.4 s ≈ 1/s, a third of
        # the slowest designed pole (Plane-B's 3 rad/s), leaving room for the lightly damped
        # joint's ringing (measured: at most 1.2e-7 past 5 s, 4e-9 at the end).
        assert gap.max() > 1e-4, name
        assert gap[t > 5.0].max() < 1e-5, (name, gap[t > 5.0].max())
        assert gap[-1] < 1e-6, (name, gap[-1])
