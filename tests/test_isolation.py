"""What crosses the pipe from an isolated run: an error pickle refuses still reaches the
caller as what it is (an FmuError keeps its class, message and status), not as a bare
RuntimeError that `except FmuError` would miss."""

from __future__ import annotations

import pytest

from aerialarm.fmu import FmuError
from aerialarm.isolation import run_in_child


class _Unpicklable(FmuError):
    def __reduce__(self):
        raise TypeError("refused on purpose")


def _fmu_error():
    raise _Unpicklable("AerialArmPlant: fmi2SetReal(m1 = -0.5) failed: below its minimum", 3)


def _local_error():
    class Local(Exception):
        pass

    raise Local("from the child")


def test_an_unpicklable_fmu_error_arrives_as_an_fmu_error():
    with pytest.raises(FmuError) as raised:
        run_in_child(_fmu_error)
    assert str(raised.value).startswith("AerialArmPlant: fmi2SetReal(m1 = -0.5) failed")
    assert raised.value.status == 3


def test_any_other_unpicklable_error_says_what_it_was():
    with pytest.raises(RuntimeError, match=r"Local: from the child \(not picklable: "):
        run_in_child(_local_error)


def test_a_value_comes_back_as_it_was():
    assert run_in_child(sorted, [3, 1, 2]) == [1, 2, 3]
