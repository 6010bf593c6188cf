"""Identification of the joint's equivalent linear stiffness and damping from a free swing,
as in the report (Sec. III): "first assuming it as a simple mass-damper system, and then
letting the arm swing from an initial condition, without any control action".

Model: with the link's inertia M about the joint known (from the geometry, as the report
does), a linear joint of stiffness k and damping c swings as

    θ(t) = e^(−σ t) (a cos ω_d t + b sin ω_d t) + θ_0,   σ = c / 2M,  ω_d² = k/M − σ²

(minus the gravity stiffness m2 g |d2| about the hanging equilibrium when g ≠ 0). The five
parameters are fitted by Levenberg–Marquardt on the whole record; k = M (ω_d² + σ²) − k_g and
c = 2 M σ, with standard deviations from the fit's covariance (delta method) and, because the
residual of a nonlinear spring is not white noise, from a moving-block bootstrap of the
residual; the larger of the two is reported.

Range of validity: the equivalent stiffness of a hardening spring grows with the swing's
amplitude. Fitting swings (or windows of one swing) of different amplitudes gives k(A); the
linear model holds, within `tolerance`, up to the largest amplitude whose k stays within
that fraction of the smallest-amplitude one. The report takes ±20° for its Qbmove.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np


@dataclass
class Fit:
    """One fitted swing."""

    k: float
    c: float
    k_std: float
    c_std: float
    omega_n: float
    zeta: float
    offset: float
    amplitude: float  # the largest |θ − θ_0| of the fitted record
    rms_residual: float
    params: tuple  # (a, b, θ_0, σ, ω_d)

    def model(self, t: np.ndarray) -> np.ndarray:
        return _model(np.asarray(self.params), t)


def _model(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    a, b, c0, s, w = p
    e = np.exp(-s * t)
    return e * (a * np.cos(w * t) + b * np.sin(w * t)) + c0


def _jacobian(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    a, b, _, s, w = p
    e = np.exp(-s * t)
    cw, sw = np.cos(w * t), np.sin(w * t)
    osc = a * cw + b * sw
    return np.column_stack([e * cw, e * sw, np.ones_like(t), -t * e * osc,
                            e * t * (-a * sw + b * cw)])


def _initial_guess(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """ω_d from the mean spacing of upward mean crossings, σ from the log of the envelope,
    (a, b, θ_0) by linear least squares at those."""
    centred = y - y.mean()
    ups = [t[i] + (t[i + 1] - t[i]) * (-centred[i]) / (centred[i + 1] - centred[i])
           for i in range(len(y) - 1) if centred[i] < 0.0 <= centred[i + 1]]
    if len(ups) < 2:
        raise ValueError("the record holds fewer than two periods of swing: cannot identify")
    w = 2.0 * math.pi / float(np.diff(ups).mean())
    # The envelope's decay: peaks of |centred| per half period, a line through their logs.
    half = max(1, int(round(math.pi / w / np.median(np.diff(t)))))
    peaks_t, peaks = [], []
    for start in range(0, len(y) - half, half):
        j = start + int(np.argmax(np.abs(centred[start:start + half])))
        peaks_t.append(t[j])
        peaks.append(abs(centred[j]))
    s = 0.0
    if len(peaks) >= 3 and min(peaks) > 0.0:
        s = max(0.0, -float(np.polyfit(peaks_t, np.log(peaks), 1)[0]))
    e = np.exp(-s * t)
    basis = np.column_stack([e * np.cos(w * t), e * np.sin(w * t), np.ones_like(t)])
    a, b, c0 = np.linalg.lstsq(basis, y, rcond=None)[0]
    return np.array([a, b, c0, s, w])


def _levenberg_marquardt(t: np.ndarray, y: np.ndarray, p: np.ndarray,
                         iterations: int = 200) -> np.ndarray:
    lam = 1e-3
    r = y - _model(p, t)
    cost = float(r @ r)
    for _ in range(iterations):
        j = _jacobian(p, t)
        jtj, g = j.T @ j, j.T @ r
        step = np.linalg.solve(jtj + lam * np.diag(np.diag(jtj)), g)
        trial = p + step
        r_trial = y - _model(trial, t)
        cost_trial = float(r_trial @ r_trial)
        if cost_trial < cost:
            converged = cost - cost_trial <= 1e-15 * max(cost, 1e-300)
            p, r, cost, lam = trial, r_trial, cost_trial, lam / 3.0
            if converged or np.all(np.abs(step) <= 1e-13 * (np.abs(p) + 1e-12)):
                break
        else:
            lam *= 4.0
            if lam > 1e12:
                break
    return p


def _derived(p: np.ndarray, inertia: float, k_gravity: float) -> tuple[float, float]:
    s, w = p[3], p[4]
    return inertia * (w * w + s * s) - k_gravity, 2.0 * inertia * s


def fit_swing(time, angle, inertia: float, *, k_gravity: float = 0.0,
              bootstrap: int = 30, seed: int = 0) -> Fit:
    """Fits one free swing: `angle` [rad] against `time` [s] of a joint of known `inertia`
    [kg m²]; `k_gravity` is the gravity stiffness to subtract (0 with g = 0)."""
    t = np.asarray(time, dtype=float)
    y = np.asarray(angle, dtype=float)
    if t.shape != y.shape or t.ndim != 1 or len(t) < 10:
        raise ValueError("time and angle must be 1-D records of the same length (≥ 10)")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(y))):
        raise ValueError("the record holds non-finite values")
    if not np.all(np.diff(t) > 0):
        raise ValueError("time must increase strictly")
    if not inertia > 0:
        raise ValueError(f"inertia = {inertia} must be positive")
    t = t - t[0]
    p = _levenberg_marquardt(t, y, _initial_guess(t, y))
    r = y - _model(p, t)
    dof = max(1, len(t) - 5)
    s2 = float(r @ r) / dof
    jac = _jacobian(p, t)
    cov = s2 * np.linalg.pinv(jac.T @ jac)
    s, w = p[3], p[4]
    grad_k = np.array([0, 0, 0, 2 * inertia * s, 2 * inertia * w])
    grad_c = np.array([0, 0, 0, 2 * inertia, 0])
    k_std = math.sqrt(max(0.0, float(grad_k @ cov @ grad_k)))
    c_std = math.sqrt(max(0.0, float(grad_c @ cov @ grad_c)))
    k, c = _derived(p, inertia, k_gravity)
    if bootstrap > 0:
        kb, cb = _block_bootstrap(t, p, r, inertia, k_gravity, bootstrap, seed)
        k_std, c_std = max(k_std, kb), max(c_std, cb)
    omega_n = math.sqrt(w * w + s * s)
    return Fit(k=k, c=c, k_std=k_std, c_std=c_std, omega_n=omega_n, zeta=s / omega_n,
               offset=float(p[2]), amplitude=float(np.max(np.abs(y - p[2]))),
               rms_residual=math.sqrt(float(r @ r) / len(t)), params=tuple(float(v) for v in p))


def _block_bootstrap(t, p, r, inertia, k_gravity, n, seed) -> tuple[float, float]:
    """Standard deviations of k and c over refits of the fitted swing plus residuals
    resampled in blocks of one period (which keeps their correlation)."""
    rng = np.random.default_rng(seed)
    dt = float(np.median(np.diff(t)))
    block = max(1, int(round(2 * math.pi / p[4] / dt)))
    fitted = _model(p, t)
    ks, cs = [], []
    for _ in range(n):
        starts = rng.integers(0, max(1, len(r) - block), size=len(r) // block + 1)
        resampled = np.concatenate([r[s:s + block] for s in starts])[:len(r)]
        q = _levenberg_marquardt(t, fitted + resampled, p.copy(), iterations=50)
        k, c = _derived(q, inertia, k_gravity)
        ks.append(k)
        cs.append(c)
    return float(np.std(ks, ddof=1)), float(np.std(cs, ddof=1))


def validity(fits: list[Fit], tolerance: float = 0.05) -> float:
    """The largest amplitude up to which every fit's k is within `tolerance` (relative) of
    the smallest-amplitude fit's: the deflection range of the linear model."""
    ordered = sorted(fits, key=lambda f: f.amplitude)
    reference = ordered[0].k
    valid = ordered[0].amplitude
    for f in ordered[1:]:
        if abs(f.k / reference - 1.0) > tolerance:
            break
        valid = f.amplitude
    return valid


def windowed_fits(time, angle, inertia: float, *, periods: float = 3.0,
                  k_gravity: float = 0.0) -> list[Fit]:
    """Fits of consecutive windows of `periods` periods each of one record: k against the
    (decaying) amplitude, for a record that is all there is (a CSV)."""
    t = np.asarray(time, dtype=float)
    y = np.asarray(angle, dtype=float)
    whole = fit_swing(t, y, inertia, k_gravity=k_gravity, bootstrap=0)
    span = periods * 2 * math.pi / whole.params[4]
    fits, start = [], t[0]
    while start + span <= t[-1] + 1e-12:
        sel = (t >= start) & (t <= start + span)
        try:
            fits.append(fit_swing(t[sel], y[sel], inertia, k_gravity=k_gravity, bootstrap=0))
        except ValueError:
            pass
        start += span
    return fits or [whole]


def read_csv(path: Path, time_column: str = "time", angle_column: str = "theta12"):
    """A recorded swing: the named columns of a CSV with a header row."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = {time_column, angle_column} - set(reader.fieldnames or [])
        if missing:
            raise ValueError(f"{path}: no column {', '.join(sorted(missing))} "
                             f"(columns: {', '.join(reader.fieldnames or [])})")
        rows = [(float(r[time_column]), float(r[angle_column])) for r in reader]
    data = np.array(rows)
    return data[:, 0], data[:, 1]


def controller_parameters(fit: Fit) -> dict:
    """What the fit gives the exact-linearizing controller: its `ke` (Case-E). The
    controller has no damping term; the identified c goes to the torque bridge, which
    cancels it (docs/qbmove.md)."""
    return {"ke": fit.k, "bridge_damping": fit.c}


def plot(records, fits: list[Fit], valid: float, tolerance: float, path: Path,
         title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7))
    for (t, y), f in zip(records, fits):
        line, = ax1.plot(t, np.degrees(y), lw=1.0,
                         label=f"A = {math.degrees(f.amplitude):.1f}°: k = {f.k:.3f} ± "
                               f"{f.k_std:.3f}, c = {f.c:.4f} ± {f.c_std:.4f}")
        ax1.plot(t, np.degrees(f.model(t - t[0])), "--", color=line.get_color(), lw=0.8)
    ax1.set_xlabel("time [s]")
    ax1.set_ylabel("link angle [deg]")
    ax1.set_title(title + " (data solid, linear fit dashed)")
    ax1.legend(fontsize=7, loc="upper right")
    amps = np.degrees([f.amplitude for f in fits])
    ks = np.array([f.k for f in fits])
    ax2.errorbar(amps, ks, yerr=[f.k_std for f in fits], fmt="o")
    ref = min(fits, key=lambda f: f.amplitude).k
    ax2.axhspan(ref * (1 - tolerance), ref * (1 + tolerance), alpha=0.2,
                label=f"±{tolerance * 100:.0f} % of the small-deflection k")
    ax2.axvline(math.degrees(valid), ls=":", label=f"linear within ±{math.degrees(valid):.1f}°")
    ax2.set_xlabel("swing amplitude [deg]")
    ax2.set_ylabel("equivalent stiffness k [N.m/rad]")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="aerialarm identify",
        description="Identify the joint's linear stiffness and damping from a free swing: a "
                    "simulated one of QbmoveVSA + the arm (default) or a recorded CSV.")
    parser.add_argument("--csv", type=Path, help="recorded swing (header row)")
    parser.add_argument("--time-column", default="time")
    parser.add_argument("--angle-column", default="theta12", help="link angle [rad]")
    parser.add_argument("--inertia", type=float,
                        help="link inertia about the joint [kg.m2] (default: the plant's "
                             "J2 + m2 |d2|^2 = 0.016)")
    parser.add_argument("--k-gravity", type=float, default=0.0,
                        help="gravity stiffness to subtract [N.m/rad] (0: swing with g = 0)")
    parser.add_argument("--stiffness", type=float, default=8.0,
                        help="simulated: the Qbmove's stiffness_ref [N.m/rad]")
    parser.add_argument("--amplitudes", default="1,2,3,5,8,12,20",
                        help="simulated: release angles [deg], comma-separated")
    parser.add_argument("--duration", type=float, default=1.0, help="simulated: [s]")
    parser.add_argument("--tolerance", type=float, default=0.05,
                        help="relative change of k that ends the linear range")
    parser.add_argument("--out", type=Path, default=Path("results"))
    args = parser.parse_args(argv)
    from .qbmove_loop import bench, link_inertia

    inertia = args.inertia if args.inertia is not None else link_inertia()
    if args.csv is not None:
        t, y = read_csv(args.csv, args.time_column, args.angle_column)
        fits = windowed_fits(t, y, inertia, k_gravity=args.k_gravity)
        main_fit = fit_swing(t, y, inertia, k_gravity=args.k_gravity)
        records = [(t, y)]
        shown = [main_fit]
        title = f"free swing {args.csv.name}"
    else:
        amplitudes = [math.radians(float(a)) for a in args.amplitudes.split(",")]
        records, fits = [], []
        for a in amplitudes:
            run = bench(a, args.stiffness, args.duration)
            records.append((run.time, run["theta12"]))
            fits.append(fit_swing(run.time, run["theta12"], inertia, k_gravity=args.k_gravity))
        main_fit = min(fits, key=lambda f: f.amplitude)
        shown = fits
        title = f"QbmoveVSA + arm, stiffness_ref = {args.stiffness} N.m/rad, base clamped, g = 0"
    valid = validity(fits, args.tolerance)
    figure = args.out / "identify.png"
    plot(records, shown, valid, args.tolerance, figure, title)
    summary = {"fit": asdict(main_fit), "valid_deflection_rad": valid,
               "tolerance": args.tolerance, "inertia": inertia,
               "by_amplitude": [{"amplitude": f.amplitude, "k": f.k, "k_std": f.k_std,
                                 "c": f.c, "c_std": f.c_std} for f in fits],
               "controller_parameters": controller_parameters(main_fit)}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "identify.json").write_text(json.dumps(summary, indent=2))
    print(f"k = {main_fit.k:.4f} ± {main_fit.k_std:.4f} N.m/rad, c = {main_fit.c:.5f} ± "
          f"{main_fit.c_std:.5f} N.m.s/rad (ζ = {main_fit.zeta:.4f}) at "
          f"{math.degrees(main_fit.amplitude):.1f}°; linear within ±{math.degrees(valid):.1f}° "
          f"(k within {args.tolerance * 100:.0f} %)")
    print(f"controller: ke = {main_fit.k:.4f}; figure {figure}, summary {args.out / 'identify.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
