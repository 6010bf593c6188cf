"""The report against this reproduction, number by number.

Every number the report's Figs. 3-6 print (the magnified insets, the axis extents) and every
claim of its text about them, each with where in our studies it is measured, our value and
whether ours falls inside the report's. `python -m aerialarm run` writes it as
`report_table.md` and `report_table.json` next to the metrics.

How the figures' numbers are read (the report's text extraction prints an inset as its time
ticks then its value ticks, in the order of the subplots): an inset is a time window and a
value range, a magnified box the curves pass through (they may leave it: the report's own
peaks leave their boxes at the windows' edges); ours "falls inside" when the signal of the
runs the figure draws passes through that box, and the table gives our range over the
window and the share of its samples inside the box. An inset with a single value tick is a value the curves pass
through in the window. An axis is the range of a subplot's labelled ticks; ours falls inside
when the signal of every drawn run stays within it, one tick spacing beyond the outermost
labels, over the whole run (the report's axes are also stretched by start-up transients
from initial conditions it does not give, so reaching an extent is not asked for). Torque insets compare the applied inputs (what the
plant receives; the same as the commanded ones without limits).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np

#: The runs each figure draws, by study.
FIGURE_RUNS = {
    "grasp_case_r": ("nominal k.m.", "actual k.m.", "actual u.m."),
    "grasp_case_e": ("nominal high stiffness ke=30", "actual high stiffness ke=30",
                     "actual low stiffness ke=8"),
    "oscillation_case_r": ("nominal limits off", "actual limits off"),
    "oscillation_case_e": ("nominal limits on", "actual limits on"),
}
FIGURE = {"grasp_case_r": "Fig. 3", "grasp_case_e": "Fig. 4", "oscillation_case_r": "Fig. 5",
          "oscillation_case_e": "Fig. 6"}

#: Our signal for each quantity the figures plot (applied inputs: see the module docstring).
SIGNAL = {"x1": "x1", "z1": "z1", "θ1": "theta1", "θ12": "theta12", "θ1m": "theta1m",
          "θ̇12": "theta12_dot", "θ̇1m": "theta1m_dot", "u_t": "u_t_applied",
          "u_r": "u_r_applied", "τ": "tau_applied"}

#: (study, quantity, t0, t1, lo, hi): the insets. lo == hi: a single value tick.
INSETS = [
    ("grasp_case_r", "x1", 2.63, 2.95, 7.4, 8.0),
    ("grasp_case_r", "x1", 4.5, 5.5, 9.5, 9.9),
    ("grasp_case_r", "z1", 2.62, 3.3, 0.36, 0.36),
    ("grasp_case_r", "θ1", 2.6, 3.0, 0.05, 0.15),
    ("grasp_case_r", "θ12", 2.5, 3.5, 0.4, 0.5),
    ("grasp_case_r", "u_t", 2.6, 3.8, 20.0, 22.0),
    ("grasp_case_r", "u_r", 2.6, 3.6, 0.5, 3.0),
    ("grasp_case_r", "τ", 2.5, 3.5, 1.0, 2.8),
    ("grasp_case_e", "z1", 2.65, 3.05, 0.24, 0.36),
    ("grasp_case_e", "θ1", 2.6, 3.0, -0.1, 0.1),
    ("grasp_case_e", "θ12", 3.0, 3.5, 0.45, 0.55),
    ("grasp_case_e", "u_r", 2.6, 3.6, -10.0, 10.0),
    ("grasp_case_e", "τ", 2.64, 2.85, -30.0, 30.0),
    ("oscillation_case_r", "x1", 2.5, 3.0, -0.01, 0.01),
    ("oscillation_case_r", "z1", 2.5, 3.0, -0.01, 0.01),
    ("oscillation_case_r", "θ1", 4.055, 4.065, -0.3, -0.2),
    ("oscillation_case_r", "θ12", 4.46, 4.51, 0.18, 0.22),
    ("oscillation_case_r", "θ̇12", 3.64, 3.68, 4.8, 5.1),
    ("oscillation_case_r", "u_r", 4.092, 4.11, 62.0, 63.5),
    ("oscillation_case_r", "τ", 4.09, 4.12, 51.0, 54.0),
    ("oscillation_case_e", "x1", 2.5, 3.0, -0.01, 0.01),
    ("oscillation_case_e", "z1", 2.5, 3.0, -0.01, 0.01),
    ("oscillation_case_e", "θ1", 4.05, 4.08, -0.3, 0.1),
    ("oscillation_case_e", "θ12", 4.44, 4.54, -0.05, 0.3),
    ("oscillation_case_e", "θ12", 4.44, 4.54, 0.19, 0.26),
    ("oscillation_case_e", "θ̇12", 3.6, 3.7, -1.0, 6.0),
    ("oscillation_case_e", "θ̇12", 4.65, 4.69, 4.8, 5.6),
    ("oscillation_case_e", "u_t", 4.0, 4.2, 14.4, 16.7),
]

#: Printed by the report but not comparable, with why.
UNREAD = [
    ("Fig. 4", "inset ticks 0.56, 0.7 / 0.5, 0.8",
     "no time ticks: not placeable on a signal (θ12/θ1m around t_g is a candidate)"),
    ("Fig. 4", "u_t inset over 2.6-3.6 s", "prints no value ticks"),
]

#: (study, quantity, first tick, last tick, tick spacing): the labelled axis ticks of each
#: subplot. The text extraction drops some end labels (Figs. 5-6 label θ12 only from −1 to 0
#: although their insets show +0.2), so an axis is taken to reach one tick spacing beyond its
#: outermost printed ticks.
AXES = [
    ("grasp_case_r", "x1", 0.0, 10.0, 2.0), ("grasp_case_r", "z1", -0.4, 0.4, 0.2),
    ("grasp_case_r", "θ1", -0.4, 0.2, 0.2), ("grasp_case_r", "θ12", 0.0, 0.6, 0.2),
    ("grasp_case_r", "u_t", 10.0, 25.0, 5.0), ("grasp_case_r", "u_r", -4.0, 4.0, 2.0),
    ("grasp_case_r", "τ", 0.0, 2.5, 0.5),
    ("grasp_case_e", "z1", -0.4, 0.4, 0.2), ("grasp_case_e", "θ1", -0.4, 0.2, 0.2),
    ("grasp_case_e", "θ12", 0.0, 0.8, 0.2), ("grasp_case_e", "θ1m", 0.0, 0.8, 0.2),
    ("grasp_case_e", "u_t", 10.0, 25.0, 5.0), ("grasp_case_e", "u_r", -100.0, 200.0, 100.0),
    ("grasp_case_e", "τ", -100.0, 200.0, 100.0),
    ("oscillation_case_r", "x1", -0.5, 1.0, 0.5), ("oscillation_case_r", "z1", -0.5, 1.0, 0.5),
    ("oscillation_case_r", "θ1", -2.0, 0.5, 0.5), ("oscillation_case_r", "θ12", -1.0, 0.0, 0.5),
    ("oscillation_case_r", "θ̇12", -20.0, 5.0, 5.0),
    ("oscillation_case_r", "u_t", 13.0, 18.0, 1.0),
    ("oscillation_case_r", "u_r", -200.0, 50.0, 50.0),
    ("oscillation_case_r", "τ", -150.0, 50.0, 50.0),
    ("oscillation_case_e", "x1", -0.5, 1.0, 0.5), ("oscillation_case_e", "z1", -0.5, 1.0, 0.5),
    ("oscillation_case_e", "θ1", -2.0, 0.5, 0.5), ("oscillation_case_e", "θ12", -1.0, 0.0, 0.5),
    ("oscillation_case_e", "θ̇12", -20.0, 5.0, 5.0),
    ("oscillation_case_e", "u_t", 12.0, 20.0, 2.0), ("oscillation_case_e", "u_r", -5.0, 5.0, 5.0),
    ("oscillation_case_e", "τ", -5.0, 5.0, 5.0),
]


@dataclass
class Row:
    figure: str
    item: str
    report: str
    ours: str
    inside: bool | None  # None: not comparable
    where: str = ""
    values: dict = field(default_factory=dict)

    def as_json(self) -> dict:
        def clean(v):
            return None if isinstance(v, float) and not math.isfinite(v) else v
        return {"figure": self.figure, "item": self.item, "report": self.report,
                "ours": self.ours, "inside": self.inside, "where": self.where,
                "values": {k: clean(v) for k, v in self.values.items()}}


def _window(study, label: str, quantity: str, t0: float | None, t1: float | None):
    s = study.run(label).signals
    t, v = s["time"], s[SIGNAL[quantity]]
    keep = np.ones(t.shape, dtype=bool)
    if t0 is not None:
        keep &= (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    return v[keep]


def _fraction_in(study, quantity, t0, t1, lo, hi) -> float:
    """The fraction of the window's samples, over every drawn run, inside [lo, hi]."""
    values = np.concatenate([_window(study, label, quantity, t0, t1)
                             for label in FIGURE_RUNS[study.scenario.name]])
    return float(np.mean((values >= lo) & (values <= hi))) if values.size else math.nan


def _range(study, quantity, t0=None, t1=None) -> tuple[float, float]:
    lows, highs = [], []
    for label in FIGURE_RUNS[study.scenario.name]:
        v = _window(study, label, quantity, t0, t1)
        if v.size == 0:
            return math.nan, math.nan
        lows.append(float(v.min()))
        highs.append(float(v.max()))
    return min(lows), max(highs)


def _fmt(x: float) -> str:
    if not math.isfinite(x):
        return "–"
    return f"{x:.3g}" if abs(x) < 100 else f"{x:.0f}"


def inset_rows(studies: dict) -> list[Row]:
    rows = []
    for name, q, t0, t1, lo, hi in INSETS:
        if name not in studies:
            continue
        low, high = _range(studies[name], q, t0, t1)
        if lo == hi:
            report = f"{q} passes {lo:g} in {t0:g}–{t1:g} s"
            inside, ours = low <= lo <= high, f"[{_fmt(low)}, {_fmt(high)}]"
            share = math.nan
        else:
            report = f"{q} in [{lo:g}, {hi:g}] over {t0:g}–{t1:g} s"
            share = _fraction_in(studies[name], q, t0, t1, lo, hi)
            inside = share > 0.0
            ours = f"[{_fmt(low)}, {_fmt(high)}], {share:.0%} in the box"
        rows.append(Row(FIGURE[name], f"inset {q}", report, ours, bool(inside), name,
                        {"low": low, "high": high, "fraction_in_box": share}))
    return rows


def axis_rows(studies: dict) -> list[Row]:
    rows = []
    for name, q, lo, hi, step in AXES:
        if name not in studies:
            continue
        low, high = _range(studies[name], q)
        inside = lo - step <= low and high <= hi + step
        rows.append(Row(FIGURE[name], f"axis {q}", f"ticks {lo:g} … {hi:g} (step {step:g})",
                        f"[{_fmt(low)}, {_fmt(high)}]", bool(inside), name,
                        {"low": low, "high": high}))
    return rows


def _m(studies, name, label) -> dict:
    return next(m for m in studies[name].metrics if m["run"] == label)


def claim_rows(studies: dict, limits: dict, period: float | None) -> list[Row]:
    """The report's text claims about its figures, each measured."""
    rows = []
    have = studies.__contains__
    ur_max, tau_max = limits["u_r_max"], limits["tau_max"]
    if have("oscillation_case_e"):
        runs = [_m(studies, "oscillation_case_e", k) for k in FIGURE_RUNS["oscillation_case_e"]]
        worst = max(max(m["x1_peak_error_after"], m["z1_peak_error_after"]) for m in runs)
        rows.append(Row("Fig. 6", "Case-E position error after the transient",
                        "< 1 cm", f"{worst * 100:.2f} cm", worst < 0.01,
                        "oscillation_case_e", {"peak": worst}))
        ratio = min(m["velocity_ratio"] for m in runs)
        rows.append(Row("Fig. 6", "link velocity / motor velocity", "> 5", f"{ratio:.2f}",
                        ratio > 5.0, "oscillation_case_e", {"ratio": ratio}))
        stable = all(m["verdict"] == "stable" for m in runs)
        sat = max(m["fraction_at_limit"] for m in runs)
        rows.append(Row("Fig. 6", "Case-E with the torque limits enforced",
                        "stable, torques saturated", f"{'stable' if stable else 'unstable'}, "
                        f"on a limit {sat:.1%} of the time", stable and sat > 0.0,
                        "oscillation_case_e", {"fraction_at_limit": sat}))
    if have("oscillation_case_r"):
        off = [_m(studies, "oscillation_case_r", k) for k in FIGURE_RUNS["oscillation_case_r"]]
        ur = max(m["u_r_peak"] for m in off)
        tau = max(m["tau_peak"] for m in off)
        rows.append(Row("Fig. 5", "Case-R torques (limits off)",
                        f"far beyond ±{ur_max:g} / ±{tau_max:g} N.m",
                        f"u_r {ur:.0f} ({ur / ur_max:.0f}×), τ {tau:.0f} N.m "
                        f"({tau / tau_max:.0f}×)", ur > 5 * ur_max and tau > 5 * tau_max,
                        "oscillation_case_r", {"u_r_peak": ur, "tau_peak": tau}))
        on = [m for m in studies["oscillation_case_r"].metrics if "limits on" in m["run"]]
        verdicts = [m["verdict"] for m in on]
        rows.append(Row("Fig. 5", "Case-R with the limits enforced", "unstable",
                        "; ".join(verdicts), all(v.startswith("unstable") for v in verdicts),
                        "oscillation_case_r"))
        if have("oscillation_case_e"):
            rigid = _m(studies, "oscillation_case_r", "actual limits off")
            elastic = _m(studies, "oscillation_case_e", "actual limits on")
            ratios = {o: rigid[f"{o}_peak_error_after"] / elastic[f"{o}_peak_error_after"]
                      for o in ("x1", "z1", "theta12")}
            rows.append(Row("Fig. 5", "Case-R tracking vs Case-E (peak error ratio)",
                            "even better (< 1)",
                            ", ".join(f"{o} {r:.2f}" for o, r in ratios.items()),
                            all(r < 1.0 for r in ratios.values()), "oscillation_case_r",
                            ratios))
    if period is not None:
        rows.append(Row("Sec. II-B", "free-swing period, Table I arm", "0.255 s",
                        f"{period:.4f} s", abs(period - 0.255) < 0.0005, "identification",
                        {"period": period}))
    if have("grasp_case_r"):
        km = _m(studies, "grasp_case_r", "actual k.m.")
        um = _m(studies, "grasp_case_r", "actual u.m.")
        pairs = {o: (km[f"{o}_peak_error_after"], um[f"{o}_peak_error_after"])
                 for o in ("x1", "z1", "theta12")}
        rows.append(Row("Fig. 3", "unknown mass: deviation after t_g",
                        "higher for all flat outputs",
                        ", ".join(f"{o} {a:.3f} → {b:.3f}" for o, (a, b) in pairs.items()),
                        all(b > a for a, b in pairs.values()), "grasp_case_r"))
        nominal = _m(studies, "grasp_case_r", "nominal k.m.")
        rows.append(Row("Fig. 3", "nominal controller's torque peak vs actual (k.m.)",
                        "higher (reacts harder to the impact)",
                        f"u_r {nominal['u_r_peak']:.2f} vs {km['u_r_peak']:.2f} N.m",
                        nominal["u_r_peak"] > km["u_r_peak"], "grasp_case_r"))
        stable = all(m["verdict"] == "stable" for m in studies["grasp_case_r"].metrics)
        rows.append(Row("Fig. 3", "Case-R grasp with the limits enforced", "stable",
                        "stable" if stable else "unstable", stable, "grasp_case_r"))
    if have("grasp_case_e") and have("grasp_case_r"):
        rigid = _m(studies, "grasp_case_r", "actual k.m.")
        for label in FIGURE_RUNS["grasp_case_e"][1:]:
            e = _m(studies, "grasp_case_e", label)
            pos = max(e["x1_peak_error_after"] / rigid["x1_peak_error_after"],
                      e["z1_peak_error_after"] / rigid["z1_peak_error_after"])
            rows.append(Row("Fig. 4", f"{label}: position error / Case-R's",
                            "very close (≈ 1)", f"{pos:.2f}", pos < 1.5, "grasp_case_e"))
            th = e["theta12_peak_error_after"] / rigid["theta12_peak_error_after"]
            rows.append(Row("Fig. 4", f"{label}: θ12 error / Case-R's", "clearly larger",
                            f"{th:.2f}", th > 1.5, "grasp_case_e"))
            effort = min(e["u_r_peak"] / rigid["u_r_peak"], e["tau_peak"] / rigid["tau_peak"])
            rows.append(Row("Fig. 4", f"{label}: torque peaks / Case-R's", "much more",
                            f"{effort:.1f}×", effort > 3.0, "grasp_case_e"))
    if have("grasp_case_e_ke50"):
        runs = [m for m in studies["grasp_case_e_ke50"].metrics if "ke=50" in m["run"]]
        stable = all(m["verdict"] == "stable" for m in runs)
        rows.append(Row("Sec. II-A", "ke = 50 grasp with the limits enforced", "stable",
                        "stable" if stable else "unstable", stable, "grasp_case_e_ke50"))
        demand = max(max(m["u_r_peak"] / ur_max, m["tau_peak"] / tau_max) for m in runs)
        rows.append(Row("Sec. II-A", "ke = 50: torques within the limits (no overshoots)",
                        "demand ≤ limits",
                        f"demand up to {demand:.1f}× a limit, on a limit "
                        f"{max(m['fraction_at_limit'] for m in runs):.1%} of the time",
                        demand <= 1.0, "grasp_case_e_ke50"))
        if have("grasp_case_r"):
            rigid = _m(studies, "grasp_case_r", "actual k.m.")
            th = max(m["theta12_peak_error_after"] for m in runs)
            rows.append(Row("Sec. II-A", "ke = 50: θ12 tracking", "less performant",
                            f"{th:.3f} rad vs Case-R {rigid['theta12_peak_error_after']:.3f}",
                            th > rigid["theta12_peak_error_after"], "grasp_case_e_ke50"))
    return rows


def build(studies: list, period: float | None) -> list[Row]:
    by_name = {s.scenario.name: s for s in studies}
    limits = next((s.limits for s in studies if s.limits), None) or {"u_r_max": 3.0,
                                                                       "tau_max": 5.0}
    rows = inset_rows(by_name) + axis_rows(by_name) + claim_rows(by_name, limits, period)
    rows += [Row(f, item, "printed", "–", None, "", {"why": why}) for f, item, why in UNREAD]
    return rows


def markdown(rows: list[Row]) -> str:
    mark = {True: "yes", False: "**no**", None: "–"}
    n_in = sum(r.inside is True for r in rows)
    n_cmp = sum(r.inside is not None for r in rows)
    lines = ["# The report against this reproduction", "",
             f"{n_in} of {n_cmp} comparable numbers and claims fall inside the report's. "
             "Insets: inside when the runs the figure draws pass through the inset's box "
             "(our range over its window and the share of our samples in the box are "
             "given); axes: within the labelled ticks plus one tick spacing, over the whole "
             "run; claims as the report states them (see python/aerialarm/report_table.py).",
             "",
             "| figure | item | report | ours | inside |", "|---|---|---|---|---|"]
    for r in rows:
        ours = r.ours if r.inside is not None else r.values.get("why", r.ours)
        lines.append(f"| {r.figure} | {r.item} | {r.report} | {ours} | {mark[r.inside]} |")
    return "\n".join(lines) + "\n"


def write(studies: list, out, period: float | None) -> list[Row]:
    """report_table.md and report_table.json under `out`."""
    from pathlib import Path

    rows = build(studies, period)
    out = Path(out)
    (out / "report_table.md").write_text(markdown(rows))
    (out / "report_table.json").write_text(json.dumps([r.as_json() for r in rows], indent=2))
    return rows
