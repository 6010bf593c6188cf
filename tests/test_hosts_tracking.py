"""The closed loop tracks in every host, judged by the runner's metrics on the study of the
system files (the Case-R aerial grasp, Fig. 3, noise off)."""

from __future__ import annotations

import pytest

from conftest import _ensure_built
from aerialarm.hosts.compare import SYSTEMS, metrics, run

from aerialarm.hosts import HOVER_SSP, SIGNALS, SSP

HOSTS = ["master", "fmpy_ssp", "libcosim_ssp", "libcosim_api", "ecos_ssp", "ecos_api"]


@pytest.fixture(scope="module", autouse=True)
def system_files():
    return _ensure_built(SSP), _ensure_built(HOVER_SSP)


@pytest.mark.parametrize("system", SYSTEMS)
@pytest.mark.parametrize("host", HOSTS)
def test_every_host_runs_the_whole_study_and_records_every_signal(system, host):
    r = run(system, host)
    assert r.verdict == "stable", r.verdict
    assert set(SIGNALS) <= set(r.signals)
    t = r.signals["time"]
    assert abs(t[-1] - 10.0) < 1e-9 and len(t) >= 10_000
    # The desired trajectory is the grasp's: 10 m of travel.
    assert abs(r.signals["x1_d"][-1] - 10.0) < 1e-3


@pytest.mark.parametrize("system", SYSTEMS)
@pytest.mark.parametrize("host", HOSTS)
def test_the_grasp_is_tracked_in_every_host(system, host):
    m = metrics(system, host)
    # "Tracks": within 5 % of the 10 m travel along x, 10 cm in z (the dive is 0.36 m, the
    # rise 0.76 m) and half the 0.5 rad arm swing, after the catch.
    assert m["x1_peak_error_after"] < 0.5, m
    assert m["z1_peak_error_after"] < 0.1, m
    assert m["theta12_peak_error_after"] < 0.25, m
    assert m["x1_rms_error_after"] < 0.2, m
    # And it ends where it should: at rest at the end of the travel, the link on the
    # trajectory's 0.5 rad plateau.
    s = run(system, host).signals
    assert abs(s["x1"][-1] - 10.0) < 0.05 and abs(s["theta12"][-1] - 0.5) < 0.05


@pytest.mark.parametrize("system", SYSTEMS)
@pytest.mark.parametrize("host", HOSTS[1:])
def test_the_same_metrics_in_every_host(system, host):
    # All hosts couple alike (test_hosts_coupling), so their metrics agree with the master's
    # within the bound of the one-step delay.
    a, b = metrics(system, "master"), metrics(system, host)
    for key in ("x1_peak_error_after", "z1_peak_error_after", "theta12_peak_error_after",
                "x1_rms_error_after", "z1_rms_error_after", "theta12_rms_error_after"):
        assert abs(a[key] - b[key]) <= 0.05 * abs(a[key]) + 1e-3, (key, a[key], b[key])
