"""An FMPy-driven study beside the same master loop on pass-through FMUs: the host's floor.

The pass-through FMUs (`tests/passthrough_fmu/`) carry the plant's and the controller's own
variable declarations, are exported by the same FMI layer, and do no modelling: every step
copies their Real inputs onto their Real outputs. Running a study's runs through
`aerialarm.master.co_simulate` once with the real FMUs and once with the pass-through ones
leaves everything equal (FMPy, ctypes, the master's bookkeeping, the layer's checks on the
same numbers of values) except the models' own computation, so the ratio of the two wall
times is what the models add to what a Python host costs anyway. Target: at most 1.25.

    .venv/bin/python -m aerialarm.bench_master [--scenario grasp_case_r] [--repeats 5]

Needs the packaged FMUs (`cargo run --release -p packaging`); builds and packs the
pass-through FMUs itself (Linux x86-64). Exits with status 1 if the target is missed.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
import zipfile
from dataclasses import replace
from pathlib import Path

from . import CONTROLLER_FMU, FMU_DIR, PLANT_FMU
from .master import co_simulate, run_specs, table_one
from .scenario import find

REPOSITORY = FMU_DIR.parents[1]
RELEASE_DIR = FMU_DIR.parent / "release"
#: Where the pass-through archives are written (apart from the shipped FMUs).
FLOOR_DIR = FMU_DIR / "bench"
TARGET_RATIO = 1.25

#: (Cargo package, describe binary, model identifier) of each pass-through FMU.
PASS_THROUGH = {
    "plant": ("passthrough_plant_fmu", "passthrough_plant_describe",
              "AerialArmPlantPassThrough"),
    "controller": ("passthrough_controller_fmu", "passthrough_controller_describe",
                   "AerialArmControllerPassThrough"),
}


def _describe(binary: str, what: str) -> bytes:
    return subprocess.run([str(RELEASE_DIR / binary), what], check=True,
                          capture_output=True).stdout


def build_pass_through() -> dict[str, Path]:
    """Builds the pass-through cdylibs (release, as the shipped FMUs) and packs each into
    an .fmu: modelDescription.xml and documentation from its describe binary, the library
    under binaries/linux64/<modelIdentifier>.so."""
    packages = [arg for package, _, _ in PASS_THROUGH.values() for arg in ("-p", package)]
    subprocess.run(["cargo", "build", "--release", "--quiet", *packages], check=True,
                   cwd=REPOSITORY)
    FLOOR_DIR.mkdir(parents=True, exist_ok=True)
    archives = {}
    for role, (package, describe, identifier) in PASS_THROUGH.items():
        archive = FLOOR_DIR / f"{identifier}.fmu"
        with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("modelDescription.xml", _describe(describe, "xml"))
            z.writestr("documentation/index.html", _describe(describe, "html"))
            z.write(RELEASE_DIR / f"lib{package}.so", f"binaries/linux64/{identifier}.so")
        archives[role] = archive
    return archives


def run_study(specs, plant_fmu: Path, controller_fmu: Path) -> tuple[float, list[int]]:
    """Wall time [s] of every run of the study through `co_simulate` with the FMPy backend
    (the floor of a Python host; bench_backends compares the native one), and the number of
    master cycles each run made (fewer than its duration asks if the loop diverged)."""
    started = time.perf_counter()
    cycles = [len(co_simulate(spec, plant_fmu, controller_fmu, backend="fmpy").signals["time"])
              for spec in specs]
    return time.perf_counter() - started, cycles


def same_cycles(specs, cycles: list[int]):
    """The specs shortened to the cycles the real FMUs made, for the floor: a run that
    diverged early is compared on the part it ran."""
    return [replace(s, duration=(n - 1) * s.step) for s, n in zip(specs, cycles)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m aerialarm.bench_master",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="grasp_case_r")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args(argv)
    for fmu in (PLANT_FMU, CONTROLLER_FMU):
        if not fmu.exists():
            print(f"{fmu} is missing: run `cargo run --release -p packaging` first",
                  file=sys.stderr)
            return 2
    floor = build_pass_through()
    scenario = find(args.scenario)
    specs = run_specs(scenario, table_one(PLANT_FMU))
    fmus = (PLANT_FMU, CONTROLLER_FMU)
    floor_fmus = (floor["plant"], floor["controller"])
    run_study(specs[:1], *fmus)  # warm-up: extraction, imports, caches
    _, made = run_study(specs, *fmus)
    floor_specs = same_cycles(specs, made)
    run_study(floor_specs[:1], *floor_fmus)
    times: dict[str, list[float]] = {"FMUs": [], "pass-through (floor)": []}
    for _ in range(args.repeats):  # interleaved, so a load change hits both alike
        elapsed, again = run_study(specs, *fmus)
        if again != made:
            raise RuntimeError(f"the study is not deterministic: cycles {made} then {again}")
        times["FMUs"].append(elapsed)
        times["pass-through (floor)"].append(run_study(floor_specs, *floor_fmus)[0])
    cycles = sum(made)
    print(f"{scenario.name}: {len(specs)} runs of {specs[0].duration:g} s at "
          f"h = {specs[0].step:g} s ({cycles} master cycles), {args.repeats} repeats")
    for spec, n in zip(specs, made):
        full = int(round(spec.duration / spec.step)) + 1
        if n < full:
            print(f"  ({spec.label} diverged after {n} of {full} cycles; the floor runs "
                  f"as many)")
    for name, t in times.items():
        print(f"  {name:<22} median {statistics.median(t):6.2f} s  min {min(t):6.2f} s  "
              f"{statistics.median(t) / cycles * 1e6:6.1f} µs per cycle")
    ratio = statistics.median(times["FMUs"]) / statistics.median(times["pass-through (floor)"])
    met = ratio <= TARGET_RATIO
    print(f"  ratio to the floor: {ratio:.3f} (target ≤ {TARGET_RATIO}: "
          f"{'met' if met else 'MISSED'})")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
