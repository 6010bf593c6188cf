"""Every FMU declares what each initial unknown depends on, only on knowns of
Initialization Mode, and the closed loop the SSP files wire has no algebraic loop at
initialization (what OMSimulator reports when the lists are missing)."""

from __future__ import annotations

from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import _ensure_built
from aerialarm import CONTROLLER_FMU, FMU_DIR, PLANT_FMU
from aerialarm.hosts import HOVER_CONTROLLER_FMU, HOVER_SSP, SSP
from aerialarm.hosts.system_file import read

#: The Qbmove system (docs/qbmove.md) and the units it adds: the 3D plant, the Plane-B
#: controller, the device and the bridge.
QBMOVE_SSP = FMU_DIR / "AerialArm3DQbmove.ssp"
FMUS = [PLANT_FMU, CONTROLLER_FMU, HOVER_CONTROLLER_FMU] + [
    FMU_DIR / f"{name}.fmu" for name in
    ("AerialArm3DPlant", "PlaneBHoverController", "QbmoveVSA", "TorqueToPositionBridge")]


def initial_dependencies(fmu) -> dict[str, list[str] | None]:
    md = read_model_description(str(_ensure_built(fmu)))
    return {u.variable.name: None if u.dependencies is None else [v.name for v in u.dependencies]
            for u in md.initialUnknowns}


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_fmpy_finds_no_problem(fmu):
    assert validate_fmu(str(_ensure_built(fmu))) == []


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_every_initial_unknown_lists_knowns_only(fmu):
    md = read_model_description(str(_ensure_built(fmu)))
    assert md.initialUnknowns
    for unknown in md.initialUnknowns:
        assert unknown.dependencies is not None, unknown.variable.name
        for known in unknown.dependencies:
            # FMI 2.0: inputs, variables with initial="exact" and the independent variable.
            assert known.causality == "input" or known.initial == "exact", \
                (unknown.variable.name, known.name)


def test_the_plants_initial_measurements_do_not_depend_on_its_inputs():
    deps = initial_dependencies(PLANT_FMU)
    inputs = {"u_t", "u_r", "tau"}
    for name, knowns in deps.items():
        if name.endswith("_applied"):
            assert inputs & set(knowns), name
        else:
            assert not inputs & set(knowns), name


@pytest.mark.parametrize("ssp", [SSP, HOVER_SSP, QBMOVE_SSP], ids=lambda p: p.stem)
def test_the_closed_loop_has_no_algebraic_loop_at_initialization(ssp):
    system = read(_ensure_built(ssp))
    # Every component's FMU is the build's file of the same name (the archives ship those).
    sources = {name: FMU_DIR / Path(c.source).name for name, c in system.components.items()}
    # Edges known -> unknown inside each FMU, and output -> input along each connection.
    edges: dict[tuple[str, str], set[tuple[str, str]]] = {}
    for component, fmu in sources.items():
        for unknown, knowns in initial_dependencies(fmu).items():
            for known in knowns:
                edges.setdefault((component, known), set()).add((component, unknown))
    for start, end in system.connections:
        edges.setdefault(start, set()).add(end)
    # Depth-first search for a cycle.
    state: dict[tuple[str, str], str] = {}

    def visit(node, path):
        state[node] = "open"
        for nxt in edges.get(node, ()):
            assert state.get(nxt) != "open", f"loop: {path + [nxt]}"
            if nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = "done"

    for node in list(edges):
        if node not in state:
            visit(node, [node])
    # The loop is closed through the plant's measured outputs, which are connected.
    assert (("plant", "x1_meas"), ("controller", "x1")) in system.connections
