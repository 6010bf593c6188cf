"""The SSP archives the build writes: layout, schema, wiring, parameters, and the one-line
controller swap."""

from __future__ import annotations

import difflib
import hashlib
import zipfile
from xml.etree import ElementTree

import pytest
from fmpy.ssp.ssd import read_ssd

from conftest import _ensure_built
from aerialarm import CONTROLLER_FMU, PLANT_FMU
from aerialarm.hosts import HOVER_CONTROLLER_FMU, HOVER_SSP, SSP, ecos
from aerialarm.hosts.system_file import read
from aerialarm.master import CONTROL, STATE

SOURCE = "resources/AerialArmController.fmu"
HOVER_SOURCE = "resources/AerialArmHoverController.fmu"


@pytest.fixture(scope="module", autouse=True)
def system_files():
    return _ensure_built(SSP), _ensure_built(HOVER_SSP)


def ssd_text(ssp) -> str:
    with zipfile.ZipFile(ssp) as z:
        return z.read("SystemStructure.ssd").decode()


@pytest.mark.parametrize("ssp, fmu, source", [(SSP, CONTROLLER_FMU, SOURCE),
                                              (HOVER_SSP, HOVER_CONTROLLER_FMU, HOVER_SOURCE)])
def test_archive_holds_the_ssd_and_both_fmus_byte_for_byte(ssp, fmu, source):
    with zipfile.ZipFile(ssp) as z:
        files = sorted(n for n in z.namelist() if not n.endswith("/"))
        assert files == sorted(["SystemStructure.ssd", "resources/AerialArmPlant.fmu", source])
        for name, original in [("resources/AerialArmPlant.fmu", PLANT_FMU), (source, fmu)]:
            digest = hashlib.sha256(z.read(name)).hexdigest()
            assert digest == hashlib.sha256(original.read_bytes()).hexdigest(), name


@pytest.mark.parametrize("ssp", [SSP, HOVER_SSP])
def test_ssd_validates_against_the_ssp_1_0_schema(ssp):
    # FMPy ships the SSP 1.0 XSDs and validates with lxml by default.
    ssd = read_ssd(str(ssp), validate=True)
    assert ssd.version == "1.0"
    assert not ssd.system.connectors, "no system-level connectors"


SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSC = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
OSP = "{http://opensimulationplatform.com/SSP/OSPAnnotations}"
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
OMS = "{" + OMS_NS + "}"


def fmu_step_size(fmu) -> float:
    with zipfile.ZipFile(fmu) as z:
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    return float(root.find("DefaultExperiment").get("stepSize"))


@pytest.mark.parametrize("ssp, fmu", [(SSP, CONTROLLER_FMU), (HOVER_SSP, HOVER_CONTROLLER_FMU)])
def test_system_carries_the_fixed_step_master_omsimulator_reads(ssp, fmu):
    text = ssd_text(ssp)
    # OMSimulator (pugixml) matches qualified names, so the prefixes are part of the format.
    assert f'xmlns:oms="{OMS_NS}"' in text
    assert "<oms:FixedStepMaster " in text and '<ssc:Annotation type="org.openmodelica">' in text
    system = ElementTree.fromstring(text).find(f"{SSD}System")
    # SSP 1.0 order: the system's annotations come last, after the connections.
    assert [c.tag for c in system] == [f"{SSD}Elements", f"{SSD}Connections", f"{SSD}Annotations"]
    # What OMSimulator looks at: the first ssc:Annotation, its type, then
    # oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster.
    annotation = system.find(f"{SSD}Annotations").find(f"{SSC}Annotation")
    assert annotation.get("type") == "org.openmodelica"
    assert [c.tag for c in annotation] == [f"{OMS}Annotations"]
    information = annotation.find(f"{OMS}Annotations").findall(f"{OMS}SimulationInformation")
    assert len(information) == 1 and not information[0].attrib
    masters = list(information[0])
    assert [m.tag for m in masters] == [f"{OMS}FixedStepMaster"]
    # The three attributes OMSimulator's schema (oms.xsd) requires, and no others.
    master = masters[0]
    assert set(master.attrib) == {"description", "stepSize", "relativeTolerance"}
    assert master.get("description") == "oms-ma"  # the only fixed-step master it knows
    assert float(master.get("relativeTolerance")) > 0
    # The same step as the one libcosim reads and as both FMUs' DefaultExperiment.
    step = float(master.get("stepSize"))
    experiment = ElementTree.fromstring(text).find(f"{SSD}DefaultExperiment")
    osp = experiment.find(f"{SSD}Annotations/{SSC}Annotation/{OSP}Algorithm/{OSP}FixedStepAlgorithm")
    assert step == float(osp.get("baseStepSize")) == 1e-3
    assert step == fmu_step_size(PLANT_FMU) == fmu_step_size(fmu)


def test_loop_is_wired_component_to_component_as_the_contract_says():
    system = read(SSP)
    wired = set(system.connections)
    expected = {(("plant", f"{n}_meas"), ("controller", n)) for n in STATE} | \
        {(("controller", n), ("plant", n)) for n in CONTROL}
    assert wired == expected
    plant, controller = system.components["plant"], system.components["controller"]
    assert {n for n, k in controller.connectors.items() if k == "input"} == set(STATE)
    assert {n for n, k in plant.connectors.items() if k == "input"} == set(CONTROL)


def test_parameter_sets_are_the_case_r_grasp_and_contract_names_only():
    system = read(SSP)
    assert system.components["plant"].parameters == {
        "elastic_joint": False, "limits_enabled": True, "grasp_enabled": True, "t_g": 2.67,
        "m_o": 0.5, "T_i": 0.01}
    # Only contract parameters (interface.md), so any conforming controller accepts them.
    assert system.components["controller"].parameters == {
        "elastic_joint": False, "trajectory": 1, "t_g": 2.67, "m_o": 0.5,
        "known_object_mass": True}
    assert {c.parameter_set for c in system.components.values()} == {"aerial_grasp"}
    assert (system.stop_time, system.step_size) == (10.0, 1e-3)


def test_the_two_files_differ_in_the_controller_source_line_and_the_name_only():
    a, b = ssd_text(SSP).splitlines(), ssd_text(HOVER_SSP).splitlines()
    changed = [line for line in difflib.unified_diff(a, b, lineterm="", n=0)
               if line[:1] in "+-" and not line.startswith(("+++", "---"))]
    body = [line for line in changed if "<ssd:Component" in line]
    assert len(body) == 2, changed
    assert SOURCE in body[0] and HOVER_SOURCE in body[1]
    header = [line for line in changed if line not in body]
    assert all("SystemStructureDescription" in line or "<ssd:System " in line
               for line in header), header


def test_swapping_the_controller_is_one_line(tmp_path):
    # What the README tells a user: add the FMU under resources/, change `source`.
    swapped = tmp_path / "Swapped.ssp"
    text = ssd_text(SSP)
    assert text.count(SOURCE) == 1
    with zipfile.ZipFile(SSP) as original, zipfile.ZipFile(swapped, "w") as out:
        for item in original.infolist():
            data = original.read(item)
            if item.filename == "SystemStructure.ssd":
                data = text.replace(SOURCE, HOVER_SOURCE).encode()
            out.writestr(item, data)
        out.write(HOVER_CONTROLLER_FMU, HOVER_SOURCE)
    mine, shipped = ecos.run_ssp(swapped), ecos.run_ssp(HOVER_SSP)
    assert mine.verdict == shipped.verdict == "stable"
    for key in ("x1", "z1", "theta12", "u_t"):
        assert (mine.signals[key] == shipped.signals[key]).all(), key
