"""Scenario files: one human-readable TOML file per study, validated before anything runs.

A study names the case, the trajectory, the duration, the plant's parameters, Table II's
deviations, the sensors, the actuator limits, the grasp and the controller's knowledge, plus
the variants it compares (known vs unknown object mass, ke = 8 vs 30, limits off vs on).
Every run of a study is derived from the file alone, so a figure can always be traced back
to the text that produced it. A bad file is rejected with a message naming the key.
"""

from __future__ import annotations

import copy
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .errors import UserError

from . import scenario_dir

#: The standard studies: the checkout's scenarios/, or the copy an installed package took.
SCENARIO_DIR = scenario_dir()

TRAJECTORIES = {"hold": 0, "grasp": 1, "oscillation": 2, "external": 3}
CASES = {"R": False, "E": True}


class ScenarioError(UserError, ValueError):
    """A scenario file that cannot be run; the message names the offending key."""


#: What a scenario name may be: it names the study's directory under the output directory,
#: so it is one plain path component (no separator, no leading dot, nothing a shell or a
#: file system treats specially), which can never point outside that directory.
NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_=+.-]*")


def label_key(label: str) -> str:
    """The file-system and task-key form of a variant label (spaces to underscores, every
    other character but letters, digits, `_ = + -` dropped): `"k.m."` → `"km"`. Two labels
    with the same key would overwrite each other's files, so a scenario must not have them.
    """
    return re.sub(r"[^A-Za-z0-9_=+-]", "", label.replace(" ", "_"))


def whole_steps(duration: float, step: float) -> int | None:
    """The number of communication steps in `duration`, or None when `step` does not divide
    it (a run would otherwise stop early or overrun the FMUs' stop time)."""
    n = round(duration / step)
    return n if n >= 1 and math.isclose(n * step, duration, rel_tol=1e-9, abs_tol=0.0) \
        else None


def _number(path: str, value, *, positive=False, non_negative=False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(f"{path}: expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ScenarioError(f"{path}: {value} is not finite")
    if positive and value <= 0:
        raise ScenarioError(f"{path}: {value} must be positive")
    if non_negative and value < 0:
        raise ScenarioError(f"{path}: {value} must not be negative")
    return value


def _boolean(path: str, value) -> bool:
    if not isinstance(value, bool):
        raise ScenarioError(f"{path}: expected true or false, got {value!r}")
    return value


def _integer(path: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ScenarioError(f"{path}: expected an integer, got {value!r}")
    return value


def _string(path: str, value) -> str:
    if not isinstance(value, str) or not value:
        raise ScenarioError(f"{path}: expected a non-empty string, got {value!r}")
    return value


def _pair(path: str, value) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise ScenarioError(f"{path}: expected a list of two numbers [x, z], got {value!r}")
    return (_number(f"{path}[0]", value[0]), _number(f"{path}[1]", value[1]))


def _table(path: str, value) -> dict:
    if not isinstance(value, dict):
        raise ScenarioError(f"{path}: expected a table, got {value!r}")
    return value


def _only(path: str, table: dict, allowed) -> None:
    for key in table:
        if key not in allowed:
            known = ", ".join(sorted(allowed))
            raise ScenarioError(f"{path + '.' if path else ''}{key}: unknown key (known: {known})")


# Plant parameters a scenario may set, with their checks. Names are the FMU's variables.
PLANT_KEYS = {
    **{k: dict(positive=True) for k in ("m1", "m2", "J1", "J2", "Jm", "ke")},
    "mm": dict(non_negative=True),
    **{k: {} for k in ("g", "d2x", "d2z", "dex", "dez", "dGx", "dGz")},
    **{k: {} for k in ("x1_0", "z1_0", "theta1_0", "theta12_0", "theta1m_0", "x1_dot_0",
                       "z1_dot_0", "theta1_dot_0", "theta12_dot_0", "theta1m_dot_0")},
}
#: Switches of the controller FMU, true or false.
CONTROLLER_SWITCHES = ("known_object_mass", "zoh_compensation")
CONTROLLER_NUMBERS = {
    "x1_d0": {}, "z1_d0": {}, "theta12_d0": {}, "osc_amplitude": {},
    "osc_ramp": dict(non_negative=True), "u_t_floor": dict(positive=True),
    "grasp_x_travel": {}, "grasp_z_amplitude": {}, "grasp_theta12_amplitude": {},
    **{k: {} for k in ("lc_pole_x1", "lc_pole_z1", "lc_pole_theta12", "tg_pole_x1",
                       "tg_pole_z1", "tg_pole_theta12")},
}


@dataclass
class Deviations:
    """Table II: relative deviations of masses, inertias and stiffness, offsets of d2, dG."""
    masses: float = 0.02
    inertias: float = 0.10
    d2: tuple[float, float] = (0.0, 0.01)
    dG: tuple[float, float] = (0.0, 0.01)
    ke: float = 0.05


@dataclass
class Variant:
    label: str
    plant: dict = field(default_factory=dict)
    controller: dict = field(default_factory=dict)
    limits: bool | None = None


@dataclass
class Scenario:
    name: str
    title: str
    figure: str
    elastic: bool
    trajectory: int
    duration: float
    step: float
    plant: dict
    controller: dict
    limits: bool
    grasp: dict | None
    deviations: Deviations
    noise: bool
    sampling: bool
    seed: int
    identify_period: bool
    split_time: float
    variants: list[Variant]
    source: Path | None = None

    @property
    def case(self) -> str:
        return "E" if self.elastic else "R"


def _plant_overrides(path: str, table) -> dict:
    table = _table(path, table)
    _only(path, table, PLANT_KEYS)
    return {k: _number(f"{path}.{k}", v, **PLANT_KEYS[k]) for k, v in table.items()}


def _controller_overrides(path: str, table) -> dict:
    table = _table(path, table)
    allowed = set(CONTROLLER_NUMBERS) | set(CONTROLLER_SWITCHES) | {"osc_period"}
    _only(path, table, allowed)
    out = {}
    for key, value in table.items():
        where = f"{path}.{key}"
        if key in CONTROLLER_SWITCHES:
            out[key] = _boolean(where, value)
        elif key == "osc_period":
            if value == "identified":
                out[key] = value
            else:
                out[key] = _number(where, value, positive=True)
        else:
            out[key] = _number(where, value, **CONTROLLER_NUMBERS[key])
    for key in ("lc_pole_x1", "lc_pole_z1", "lc_pole_theta12", "tg_pole_x1", "tg_pole_z1",
                "tg_pole_theta12"):
        if key in out and out[key] >= 0:
            raise ScenarioError(f"{path}.{key}: pole {out[key]} must be negative (stable)")
    return out


def parse(data: dict, source: Path | None = None) -> Scenario:
    """Validates the parsed TOML of one scenario and returns it; raises ScenarioError."""
    top = {"name", "title", "figure", "case", "trajectory", "duration", "step", "plant",
           "controller", "limits", "grasp", "deviations", "sensors", "oscillation", "metrics",
           "variant"}
    _only("", data, top)
    for required in ("name", "case", "trajectory", "duration"):
        if required not in data:
            raise ScenarioError(f"{required}: missing (required)")
    case = _string("case", data["case"])
    if case not in CASES:
        raise ScenarioError(f"case: {case!r} must be \"R\" (rigid joint) or \"E\" (elastic)")
    trajectory = _string("trajectory", data["trajectory"])
    if trajectory not in TRAJECTORIES:
        raise ScenarioError(f"trajectory: {trajectory!r} must be one of "
                            f"{', '.join(TRAJECTORIES)}")
    duration = _number("duration", data["duration"], positive=True)
    step = _number("step", data.get("step", 1e-3), positive=True)
    if step > duration:
        raise ScenarioError(f"step: {step} s is longer than the duration {duration} s")
    if whole_steps(duration, step) is None:
        raise ScenarioError(f"step: {step} s does not divide the duration {duration} s into "
                            "whole steps (a run would stop early or overrun its end)")

    limits_table = _table("limits", data.get("limits", {}))
    _only("limits", limits_table, {"enabled"})
    limits = _boolean("limits.enabled", limits_table.get("enabled", True))

    grasp = None
    if "grasp" in data:
        g = _table("grasp", data["grasp"])
        _only("grasp", g, {"t_g", "m_o", "T_i"})
        grasp = {"t_g": _number("grasp.t_g", g.get("t_g", 2.67), positive=True),
                 "m_o": _number("grasp.m_o", g.get("m_o", 0.5), non_negative=True),
                 "T_i": _number("grasp.T_i", g.get("T_i", 0.01), positive=True)}
        if grasp["t_g"] >= duration:
            raise ScenarioError(f"grasp.t_g: {grasp['t_g']} s is not before the end "
                                f"({duration} s)")

    dev_table = _table("deviations", data.get("deviations", {}))
    _only("deviations", dev_table, {"masses", "inertias", "d2", "dG", "ke"})
    deviations = Deviations(
        masses=_number("deviations.masses", dev_table.get("masses", 0.02)),
        inertias=_number("deviations.inertias", dev_table.get("inertias", 0.10)),
        d2=_pair("deviations.d2", dev_table.get("d2", [0.0, 0.01])),
        dG=_pair("deviations.dG", dev_table.get("dG", [0.0, 0.01])),
        ke=_number("deviations.ke", dev_table.get("ke", 0.05)))
    for key in ("masses", "inertias", "ke"):
        if getattr(deviations, key) <= -1.0:
            raise ScenarioError(f"deviations.{key}: {getattr(deviations, key)} would make the "
                                "parameter non-positive")

    sensors = _table("sensors", data.get("sensors", {}))
    _only("sensors", sensors, {"noise", "sampling", "seed"})
    seed = _integer("sensors.seed", sensors.get("seed", 1))
    if not 0 <= seed < 2**31:
        raise ScenarioError(f"sensors.seed: {seed} must be in [0, 2^31)")

    osc = _table("oscillation", data.get("oscillation", {}))
    _only("oscillation", osc, {"identify_period"})
    metrics = _table("metrics", data.get("metrics", {}))
    _only("metrics", metrics, {"split_time"})
    default_split = grasp["t_g"] if grasp else min(1.0, duration / 2)
    split_time = _number("metrics.split_time", metrics.get("split_time", default_split),
                         non_negative=True)
    if split_time >= duration:
        raise ScenarioError(f"metrics.split_time: {split_time} s is not before the end")

    variants = []
    raw_variants = data.get("variant", [{"label": "actual"}])
    if not isinstance(raw_variants, list) or not raw_variants:
        raise ScenarioError("variant: expected one or more [[variant]] tables")
    for i, raw in enumerate(raw_variants):
        where = f"variant[{i}]"
        raw = _table(where, raw)
        _only(where, raw, {"label", "plant", "controller", "limits"})
        variants.append(Variant(
            label=_string(f"{where}.label", raw.get("label", f"variant {i}")),
            plant=_plant_overrides(f"{where}.plant", raw.get("plant", {})),
            controller=_controller_overrides(f"{where}.controller", raw.get("controller", {})),
            limits=None if "limits" not in raw else _boolean(f"{where}.limits", raw["limits"])))
    labels = [v.label for v in variants]
    if len(set(labels)) != len(labels):
        raise ScenarioError(f"variant: labels must be unique, got {labels}")
    keys: dict[str, str] = {}
    for i, label in enumerate(labels):
        key = label_key(label)
        if not key:
            raise ScenarioError(f"variant[{i}].label: {label!r} has no letter or digit to name "
                                "its files by")
        if key in keys:
            raise ScenarioError(f"variant[{i}].label: {label!r} and {keys[key]!r} both name "
                                f"their files {key!r}: make the labels differ in letters or "
                                "digits")
        keys[key] = label
    name = _string("name", data["name"])
    if not NAME_PATTERN.fullmatch(name):
        raise ScenarioError(f"name: {name!r} names the study's output directory: use letters, "
                            "digits and _ = + . - only, starting with a letter or digit")

    return Scenario(
        name=name,
        title=_string("title", data.get("title", data["name"])),
        figure=_string("figure", data.get("figure", "")) if "figure" in data else "",
        elastic=CASES[case], trajectory=TRAJECTORIES[trajectory], duration=duration, step=step,
        plant=_plant_overrides("plant", data.get("plant", {})),
        controller=_controller_overrides("controller", data.get("controller", {})),
        limits=limits, grasp=grasp, deviations=deviations,
        noise=_boolean("sensors.noise", sensors.get("noise", True)),
        sampling=_boolean("sensors.sampling", sensors.get("sampling", True)), seed=seed,
        identify_period=_boolean("oscillation.identify_period",
                                 osc.get("identify_period", False)),
        split_time=split_time, variants=variants, source=source)


def load(path: Path | str) -> Scenario:
    """Reads and validates one scenario file."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as error:
        raise ScenarioError(f"{path.name}: not valid TOML: {error}") from None
    try:
        return parse(data, source=path)
    except ScenarioError as error:
        raise ScenarioError(f"{path.name}: {error}") from None


def find(name_or_path: str | Path) -> Scenario:
    """A scenario by file path or by name in the repository's scenarios/ directory."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
        return load(path)
    candidate = SCENARIO_DIR / f"{name_or_path}.toml"
    if not candidate.exists():
        known = ", ".join(sorted(p.stem for p in SCENARIO_DIR.glob("*.toml")))
        raise ScenarioError(f"no scenario named {name_or_path!r} (known: {known})")
    return load(candidate)


def all_scenarios() -> list[Scenario]:
    return [load(p) for p in sorted(SCENARIO_DIR.glob("*.toml"))]


def deviated(nominal: dict, dev: Deviations, elastic: bool) -> dict:
    """The real plant: Table I (with the scenario's overrides) plus Table II's deviations."""
    real = copy.deepcopy(nominal)
    for key in ("m1", "mm", "m2"):
        real[key] *= 1.0 + dev.masses
    for key in ("J1", "J2", "Jm"):
        real[key] *= 1.0 + dev.inertias
    real["d2x"] += dev.d2[0]
    real["d2z"] += dev.d2[1]
    real["dGx"] += dev.dG[0]
    real["dGz"] += dev.dG[1]
    if elastic:
        real["ke"] *= 1.0 + dev.ke
    return real


def to_data(scenario: Scenario) -> dict:
    """The TOML tables that `parse` would turn into `scenario`: the inverse of `parse`, so
    that a Scenario built or changed in Python goes through exactly the checks of a file."""
    if not isinstance(scenario, Scenario):
        raise ScenarioError(f"expected a Scenario, a scenario name or a .toml path, got "
                            f"{type(scenario).__name__}")
    cases = {v: k for k, v in CASES.items()}
    trajectories = {v: k for k, v in TRAJECTORIES.items()}
    if not isinstance(scenario.elastic, bool):
        raise ScenarioError(f"case: elastic = {scenario.elastic!r} must be True or False")
    if isinstance(scenario.trajectory, bool) or scenario.trajectory not in trajectories:
        raise ScenarioError(f"trajectory: {scenario.trajectory!r} must be one of "
                            f"{sorted(trajectories)}")
    dev = scenario.deviations
    if not isinstance(dev, Deviations):
        raise ScenarioError(f"deviations: expected a Deviations, got {dev!r}")
    data = {"name": scenario.name, "title": scenario.title, "case": cases[scenario.elastic],
            "trajectory": trajectories[scenario.trajectory], "duration": scenario.duration,
            "step": scenario.step, "plant": scenario.plant, "controller": scenario.controller,
            "limits": {"enabled": scenario.limits},
            "deviations": {"masses": dev.masses, "inertias": dev.inertias,
                           "d2": list(dev.d2), "dG": list(dev.dG), "ke": dev.ke},
            "sensors": {"noise": scenario.noise, "sampling": scenario.sampling,
                        "seed": scenario.seed},
            "oscillation": {"identify_period": scenario.identify_period},
            "metrics": {"split_time": scenario.split_time}}
    if scenario.figure:
        data["figure"] = scenario.figure
    if scenario.grasp is not None:
        data["grasp"] = scenario.grasp
    variants = []
    for i, v in enumerate(scenario.variants if isinstance(scenario.variants, list) else []):
        if not isinstance(v, Variant):
            raise ScenarioError(f"variant[{i}]: expected a Variant, got {v!r}")
        raw = {"label": v.label, "plant": v.plant, "controller": v.controller}
        if v.limits is not None:
            raw["limits"] = v.limits
        variants.append(raw)
    data["variant"] = variants
    return data


def validate(scenario: Scenario) -> Scenario:
    """Checks a Scenario object as `load` checks a file (ScenarioError naming the key) and
    returns it: every entry point of the API calls this, since dataclasses can be changed
    after they were loaded."""
    try:
        parse(to_data(scenario), source=scenario.source)
    except ScenarioError as error:
        raise ScenarioError(f"scenario {scenario.name!r}: {error}") from None
    return scenario


def resolve(scenario: Scenario | str | Path) -> Scenario:
    """A scenario given as a Scenario, a name in scenarios/ or a .toml path, validated."""
    if isinstance(scenario, Scenario):
        return validate(scenario)
    if not isinstance(scenario, (str, Path)):
        raise ScenarioError(f"expected a Scenario, a scenario name or a .toml path, got "
                            f"{type(scenario).__name__}")
    return find(scenario)


def distinct(scenarios: list[Scenario]) -> list[Scenario]:
    """Refuses two scenarios of one name in one call: they would write the same directory
    and the same section of the metrics, and the second would silently replace the first."""
    seen: dict[str, Scenario] = {}
    for s in scenarios:
        if s.name in seen:
            first = seen[s.name]
            where = [str(x.source) if x.source else "(Python)" for x in (first, s)]
            raise ScenarioError(f"name: {where[0]} and {where[1]} are both named {s.name!r}; "
                                "one call can run only one study of a name")
        seen[s.name] = s
    return scenarios
