"""The 3D check through the packaged FMUs: AerialArm3DPlant validates, AerialArm3D.ssp is
SSP 1.0 and FMPy runs it, and on the report's grasp with a Plane-B disturbance the planar
controller keeps Plane-A within the coupling bound of the planar run while the Plane-B
controller removes the lateral offset and the yaw rate."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd
from fmpy.validation import validate_fmu

from aerialarm import fmu_dir
from aerialarm.study3d import coupling_bound, run_3d

SSP_3D = "AerialArm3D.ssp"


@pytest.fixture(scope="module")
def fmus(plant_fmu, controller_fmu):
    d = fmu_dir()
    for name in ("AerialArm3DPlant.fmu", "PlaneBHoverController.fmu", SSP_3D):
        assert (d / name).exists(), f"packaging writes {name}"
    return d


def test_both_new_fmus_validate(fmus):
    for name in ("AerialArm3DPlant.fmu", "PlaneBHoverController.fmu"):
        assert validate_fmu(str(fmus / name)) == [], name


def test_the_3d_system_file_is_ssp_1_0_with_the_three_units(fmus):
    ssd = read_ssd(str(fmus / SSP_3D), validate=True)
    assert {c.name for c in ssd.system.elements} == {"plant", "controller", "plane_b"}
    with zipfile.ZipFile(fmus / SSP_3D) as z:
        names = set(z.namelist())
        text = z.read("SystemStructure.ssd").decode()
    assert {"resources/AerialArm3DPlant.fmu", "resources/AerialArmController.fmu",
            "resources/PlaneBHoverController.fmu"} <= names
    # The planar controller's FMU is the very file the planar system ships.
    with zipfile.ZipFile(fmus / "AerialArm.ssp") as z:
        planar = z.read("resources/AerialArmController.fmu")
    with zipfile.ZipFile(fmus / SSP_3D) as z:
        assert z.read("resources/AerialArmController.fmu") == planar
    assert "oms-ma" in text


def test_fmpy_runs_the_3d_system_file(fmus):
    from fmpy.ssp.simulation import simulate_ssp

    from aerialarm.hosts.fmpy_ssp import parameter_set
    from aerialarm.hosts.system_file import read

    # FMPy's runner takes the file's parameter bindings as an argument (hosts/fmpy_ssp.py).
    system = read(fmus / SSP_3D)
    result = simulate_ssp(str(fmus / SSP_3D), stop_time=3.0, step_size=1e-3,
                          parameter_set=parameter_set(system))
    y = np.asarray(result["plant.y1"])
    x = np.asarray(result["plant.x1"])
    # Started 0.5 m to the side: the Plane-B loop brings it in while Plane-A flies the grasp.
    assert abs(y[-1]) < 0.5 * 0.5
    assert x[-1] > 5.0


@pytest.mark.parametrize("scenario, elastic, duration, settled", [
    # Quadruple pole at −3 rad/s: 8 s leave ~1e-7 of the 0.5 m offset in the linear model;
    # 1 mm and 1 mrad allow for the coupling (the Rust test of the same loop measures 2e-4).
    ("grasp", False, 8.0, 1e-3),
    ("grasp", True, 8.0, 1e-3),
    # 5 s leave ~1e-4 m in the linear model; the link swinging at 0.2 rad keeps exciting
    # roll through the coupling (measured 1.2e-3 m): 5 mm.
    ("oscillation", True, 5.0, 5e-3),
    # Case-R's rigid link passes its reaction to the body undamped and Plane-B settles
    # slowly (measured 1.8 cm at 5 s, 6 mm at 8 s): a tenth of the offset.
    ("oscillation", False, 5.0, 5e-2),
])
def test_plane_a_within_the_coupling_bound_and_plane_b_converges(fmus, scenario, elastic,
                                                                 duration, settled):
    run = run_3d(scenario, elastic, duration=duration)
    m = run.metrics
    assert m["completed"] and m["verdict"] == "tracks", m
    assert m["y1_final"] < settled and m["yaw_final"] < settled, m
    bound = coupling_bound(m)
    for name in ("x1_gap_max", "z1_gap_max", "theta12_gap_max"):
        assert m[name] < bound, (name, m[name], bound)


def test_libcosim_and_ecos_run_the_3d_system_file_alike(fmus):
    from aerialarm.hosts import ecos, libcosim

    runs = {host.__name__: host.run_ssp(fmus / SSP_3D) for host in (ecos, libcosim)}
    for name, r in runs.items():
        assert r.stable, (name, r.verdict)
        # The grasp flown to its end (x1 → 10 m, z1 → −0.4 m) although the vehicle started
        # 0.5 m aside and yawing: Plane-B was held, or Plane-A could not track.
        assert abs(r.signals["x1"][-1] - 10.0) < 1e-2 and abs(r.signals["z1"][-1] + 0.4) < 1e-2
    a, b = (runs[n].signals["x1"] for n in sorted(runs))
    # Both hosts run the same fixed-step Jacobi loop on the same FMUs: rounding apart.
    assert np.max(np.abs(a - b)) < 1e-9
