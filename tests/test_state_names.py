"""The Python lists of the measured state are the FMUs' own: read from their XML."""

from aerialarm import declared, master, study3d


def test_the_masters_state_is_the_declared_one(plant_fmu, controller_fmu):
    names = declared.state_names(plant_fmu, controller_fmu)
    assert len(names) == 10
    assert list(master.STATE) == names
    assert list(study3d.STATE) == names
