"""The free-swing identification (aerialarm.identify): it recovers a linear mass-spring-
damper's k and c with an honest uncertainty, and the Qbmove's small-deflection stiffness."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import _ensure_built
from aerialarm.identify import fit_swing, validity, windowed_fits, main as identify_main

M, K, C = 0.016, 8.0, 0.01  # the arm's inertia about the joint, the report's ke, a light c


def swing(k=K, c=C, m=M, theta0=0.1, duration=2.0, h=1e-3):
    """The exact free response of m θ̈ + c θ̇ + k θ = 0 from rest at θ0."""
    s = c / (2 * m)
    wd = math.sqrt(k / m - s * s)
    t = np.arange(0.0, duration, h)
    return t, theta0 * np.exp(-s * t) * (np.cos(wd * t) + s / wd * np.sin(wd * t))


def test_recovers_k_and_c_exactly_without_noise():
    t, y = swing()
    fit = fit_swing(t, y, M, bootstrap=0)
    # The model is the data's: only the solver's convergence (relative 1e-13 steps) is left.
    assert fit.k == pytest.approx(K, rel=1e-9)
    assert fit.c == pytest.approx(C, rel=1e-7)


def test_recovers_k_and_c_within_their_stated_uncertainty_with_noise():
    # Encoder-like noise, σ = 1 mrad on a 0.1 rad swing (the report's joint noise level is
    # 1 mrad at 3σ, so this is three times worse). Over 20 seeds the errors must be
    # consistent with the stated standard deviations: |error| < 4 σ each (a 6e-5 chance per
    # draw for a calibrated σ), and the spread of the estimates within a factor 1.6 of the
    # mean stated σ (the sample standard deviation of 20 draws is within ±35 % of the
    # truth with 95 % probability, ±50 % far more).
    t, y = swing()
    fits = [fit_swing(t, y + np.random.default_rng(s).normal(0, 1e-3, y.shape), M,
                      bootstrap=0) for s in range(20)]
    for f in fits:
        assert abs(f.k - K) < 4 * f.k_std, (f.k, f.k_std)
        assert abs(f.c - C) < 4 * f.c_std, (f.c, f.c_std)
        # What 1 mrad of noise allows: k to 1e-4, c to 0.3 % here.
        assert f.k_std < 1e-4 * K and f.c_std < 5e-3 * C
    for name in ("k", "c"):
        spread = np.std([getattr(f, name) for f in fits], ddof=1)
        stated = np.mean([getattr(f, f"{name}_std") for f in fits])
        assert stated / 1.6 < spread < stated * 1.6, (name, spread, stated)


def test_gravity_stiffness_is_subtracted_and_bad_records_refused():
    kg = 0.3 * 9.81 * 0.2
    t, y = swing(k=K + kg)
    assert fit_swing(t, y, M, k_gravity=kg, bootstrap=0).k == pytest.approx(K, rel=1e-9)
    with pytest.raises(ValueError, match="two periods"):
        fit_swing(t[:50], y[:50], M)
    with pytest.raises(ValueError, match="inertia"):
        fit_swing(t, y, 0.0)
    with pytest.raises(ValueError, match="increase"):
        fit_swing(t[::-1], y, M)


def test_a_linear_joint_is_linear_at_every_amplitude_and_windows_agree():
    fits = [fit_swing(*swing(theta0=a), M, bootstrap=0) for a in (0.05, 0.2, 0.5)]
    assert validity(fits) == pytest.approx(0.5, rel=1e-6)
    windows = windowed_fits(*swing(duration=3.0), M)
    assert len(windows) == 3  # 3 s of a 0.28 s period: three windows of three periods
    assert all(f.k == pytest.approx(K, rel=1e-6) for f in windows)


@pytest.fixture(scope="module")
def fmus():
    from aerialarm.qbmove_loop import plant_fmu, qbmove_fmu

    return _ensure_built(plant_fmu()), _ensure_built(qbmove_fmu())


def qbmove_swing_stiffness(omega: float, stiffness_ref: float = 8.0) -> float:
    """The stiffness a swing at `omega` sees, from the device's model linearized: the preset
    the firmware sets for `stiffness_ref`, backed off by the servos under the springs'
    pretension (kp (p − p') = k sinh(a p')), each spring a k cosh(a p') in series with its
    motor's dynamic stiffness Z = kp + s − J ω² + i kd ω (the motor also feels the spring)."""
    k, a, kp, kd, jm = 0.0019, 8.9992, 250.0, 4.827, 0.0233
    p = math.acosh(stiffness_ref / (2 * a * k)) / a
    p_eff = p
    for _ in range(50):
        p_eff = p - k * math.sinh(a * p_eff) / kp
    spring = a * k * math.cosh(a * p_eff)
    z = kp + spring - jm * omega ** 2 + 1j * (kd + 0.0019) * omega
    return 2 * (spring * (1 - spring / z)).real


def test_qbmove_small_deflection_stiffness_is_recovered(fmus):
    from aerialarm.qbmove_loop import bench, link_inertia

    # The device set to 8 N.m/rad (its joint_stiffness output at the release deflection δ,
    # motors still at their references, is 8 cosh(a δ): the sinh spring's), swung by 0.5°
    # with the base clamped and g = 0. The swing identifies less than 8: the servos give way
    # under the springs' pretension (0.45 N.m: 1.7 mrad of preset lost, −1.5 % per spring)
    # and in series with the springs (−1.4 %): 7.77 N.m/rad. The sinh hardening at 0.5°,
    # (a A)²/8 = 0.08 %, is left out of the linearized model: the tolerance is 0.2 %.
    delta = math.radians(0.5)
    run = bench(delta, 8.0, 1.0)
    assert run["joint_stiffness"][0] == pytest.approx(8.0 * math.cosh(8.9992 * delta),
                                                      rel=1e-9)
    fit = fit_swing(run.time, run["theta12"], link_inertia(), bootstrap=0)
    expected = qbmove_swing_stiffness(fit.omega_n)
    assert fit.k == pytest.approx(expected, rel=2e-3), (fit.k, expected)
    assert fit.k_std < 1e-3 * fit.k
    # The damping is what the servos' kd passes through the springs: small and positive.
    assert 0.0 < fit.c < 0.01, fit.c


def test_identify_command_on_a_csv(tmp_path):
    t, y = swing()
    path = tmp_path / "swing.csv"
    np.savetxt(path, np.column_stack([t, y]), delimiter=",", header="time,theta12",
               comments="")
    assert identify_main(["--csv", str(path), "--out", str(tmp_path)]) == 0
    import json

    summary = json.loads((tmp_path / "identify.json").read_text())
    assert summary["controller_parameters"]["ke"] == pytest.approx(K, rel=1e-6)
    assert (tmp_path / "identify.png").stat().st_size > 10_000
