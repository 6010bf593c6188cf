"""The Python lists of the measured state are the FMUs' own: read from their XML, and no
Python source writes them out again."""

from pathlib import Path

from aerialarm import declared, master

PACKAGE = Path(declared.__file__).parent


def test_the_masters_state_is_the_declared_one(plant_fmu, controller_fmu):
    names = declared.state_names(plant_fmu, controller_fmu)
    assert len(names) == 10
    assert master.STATE == names == declared.STATE
    assert master.MEASURED == [f"{n}_meas" for n in names]
    assert declared.STATE_UNITS == ["m", "m", "rad", "rad", "rad",
                                    "m/s", "m/s", "rad/s", "rad/s", "rad/s"]


def test_no_python_source_repeats_the_state_list():
    # The list's last three rates in a row: a copy of the state list.
    for source in PACKAGE.rglob("*.py"):
        text = " ".join(source.read_text().split())  # a list broken over lines too
        assert '"theta1_dot", "theta12_dot", "theta1m_dot"' not in text, source
