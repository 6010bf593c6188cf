"""The two backends of the runner side by side, with the FMUs' own cost as the yardstick:

1. each FMU's own per-step cost through its C ABI (set inputs, doStep, get outputs), from
   `cargo bench -p perf --bench plant_fmu --bench controller_fmu` run now, on this machine;
2. the runner's per-cycle cost from Python, `master.co_simulate` on a 10 s study run, with
   the native backend and with FMPy (target: native within 1.5× of the sum of 1.);
3. a Monte Carlo study's runs per second on local Dask clusters of 1 and 2 workers, before
   (FMPy) and after (native), as `python -m aerialarm.study.throughput` measures them.

    .venv/bin/python -m aerialarm.bench_backends [--scenario grasp_case_r] [--runs 40]

A benchmark, not a test: it prints a Markdown table (README, "Performance") and the
machine's CPU, and exits 1 if the per-cycle target is missed.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import time

from . import CONTROLLER_FMU, FMU_DIR, PLANT_FMU
from .master import co_simulate, run_specs, table_one
from .native import BACKEND_VARIABLE, BACKENDS
from .scenario import find

REPOSITORY = FMU_DIR.parents[1]
TARGET_RATIO = 1.5
#: The benches' lines of one FMU step as the master drives it: the plant's set 3 / step /
#: get 27, the controller's master order set 10 / get 6 / step.
_LINE = re.compile(r"^(plant: set 3, step, get 27|controller: set 10, get 6, step);"
                   r".*?median\s+([\d.]+) ns/step\s+min\s+([\d.]+) ns/step")


def fmu_step_costs() -> dict[str, tuple[float, float]]:
    """{"plant": (median, min), "controller": (median, min)} [s]: each FMU's per-step cost
    in its bench, averaged over the bench's studies."""
    done = subprocess.run(["cargo", "bench", "--quiet", "-p", "perf", "--bench", "plant_fmu",
                           "--bench", "controller_fmu"], cwd=REPOSITORY, check=True,
                          capture_output=True, text=True)
    found: dict[str, list[tuple[float, float]]] = {}
    for line in done.stdout.splitlines():
        match = _LINE.match(line)
        if match:
            found.setdefault(match[1].split(":")[0], []).append(
                (float(match[2]) * 1e-9, float(match[3]) * 1e-9))
    if set(found) != {"plant", "controller"}:
        raise RuntimeError(f"cannot read the benches' output:\n{done.stdout[-2000:]}")
    return {name: (statistics.mean(v[0] for v in values), statistics.mean(v[1] for v in values))
            for name, values in found.items()}


def per_cycle(spec, backend: str, repeats: int) -> tuple[float, float]:
    """(median, min) wall time per master cycle [s] of `repeats` runs of `spec`."""
    co_simulate(spec, PLANT_FMU, CONTROLLER_FMU, backend=backend)  # warm-up: unpack, load
    times, cycles = [], 0
    for _ in range(repeats):
        started = time.perf_counter()
        result = co_simulate(spec, PLANT_FMU, CONTROLLER_FMU, backend=backend)
        times.append(time.perf_counter() - started)
        cycles = len(result.signals["time"])
    return statistics.median(times) / cycles, min(times) / cycles


def runs_per_second(scenario: str, runs: int, workers: int, backend: str) -> float:
    from .study.throughput import measure

    previous = os.environ.get(BACKEND_VARIABLE)
    os.environ[BACKEND_VARIABLE] = backend  # the workers inherit it
    try:
        return measure(scenario, runs, [workers])[0]["runs_per_second"]
    finally:
        if previous is None:
            os.environ.pop(BACKEND_VARIABLE, None)
        else:
            os.environ[BACKEND_VARIABLE] = previous


def machine() -> str:
    try:
        lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    except OSError:
        return "unknown CPU"
    fields = dict(line.split(":", 1) for line in lscpu.splitlines() if ":" in line)
    name = fields.get("Model name", "unknown CPU").strip()
    return f"{name}, {os.cpu_count()} logical CPUs (lscpu)"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m aerialarm.bench_backends",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="grasp_case_r")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--runs", type=int, default=40, help="runs per throughput trial")
    parser.add_argument("--no-studies", action="store_true", help="skip the Dask part")
    args = parser.parse_args(argv)
    print(f"machine: {machine()}; load average {os.getloadavg()[0]:.1f}")
    steps = fmu_step_costs()
    floor = tuple(p + c for p, c in zip(steps["plant"], steps["controller"]))
    spec = run_specs(find(args.scenario), table_one(PLANT_FMU))[-1]
    cycle = {backend: per_cycle(spec, backend, args.repeats) for backend in BACKENDS}
    print(f"\n{args.scenario} ({spec.label}, {spec.duration:g} s at h = {spec.step:g} s), "
          f"{args.repeats} runs per backend\n")
    print("| per 1 ms master cycle | median µs | min µs | × the FMUs' own (median, min) |")
    print("|---|---:|---:|---:|")
    for label, (median, least) in (("plant FMU's own step (bench)", steps["plant"]),
                                   ("controller FMU's own step (bench)", steps["controller"]),
                                   ("sum of the two", floor)):
        print(f"| {label} | {median * 1e6:.2f} | {least * 1e6:.2f} | |")
    for backend in BACKENDS:
        median, least = cycle[backend]
        print(f"| `co_simulate`, {backend} backend | {median * 1e6:.2f} | {least * 1e6:.2f} "
              f"| {median / floor[0]:.2f}, {least / floor[1]:.2f} |")
    # Judged on the minima: on a machine shared with other work a median measures the
    # load as much as the code, and the benches and the runs are timed at different moments.
    ratio = cycle["native"][1] / floor[1]
    met = ratio <= TARGET_RATIO
    print(f"\nnative / FMUs' own (minima): {ratio:.2f} (target ≤ {TARGET_RATIO}: "
          f"{'met' if met else 'MISSED'}); FMPy / native (minima): "
          f"{cycle['fmpy'][1] / cycle['native'][1]:.1f}")
    if not args.no_studies:
        print(f"\n| {args.scenario}, {args.runs} runs | 1 worker | 2 workers |")
        print("|---|---:|---:|")
        for backend, label in (("fmpy", "before (FMPy) runs/s"),
                               ("native", "after (native) runs/s")):
            rates = [runs_per_second(args.scenario, args.runs, k, backend) for k in (1, 2)]
            print(f"| {label} | {rates[0]:.2f} | {rates[1]:.2f} |", flush=True)
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
