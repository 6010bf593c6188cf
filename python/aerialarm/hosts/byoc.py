"""Bring your own controller: check a controller FMU against the contract, run it against the
plant on the standard studies, print the metrics table.

    python -m aerialarm.hosts.byoc path/to/MyController.fmu
    python -m aerialarm.hosts.byoc path/to/MyController.fmu --studies grasp_case_r
    python -m aerialarm.hosts.byoc path/to/MyController.fmu --interface-only

Exit status: 0 when the FMU conforms (and every study ran), 1 when the interface check found
errors (nothing is run then), 2 when a study could not be run at all.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import PLANT_FMU
from ..errors import UserError
from ..metrics import markdown_table
from ..scenario import all_scenarios, distinct, resolve
from .contract import check, report


def run_studies(controller: Path, names: list[str], plant: Path = PLANT_FMU,
                progress=None) -> dict[str, tuple[float, list[dict]]]:
    """The metrics of every run of each named study with `controller` in the loop. Only
    the contract is asked of the controller: a scenario's other controller settings are
    applied when it declares them, and listed in each row's `not_applied` otherwise."""
    from ..runner import run_scenario

    out = {}
    for scenario in distinct([resolve(name) for name in names]):
        study = run_scenario(scenario, plant_fmu=plant, controller_fmu=controller,
                             progress=progress)
        out[study.scenario.name] = (study.scenario.split_time, study.metrics)
    return out


def refuse_nonconforming(controller: Path) -> int | None:
    """For `run --controller`: the interface check's report and exit status 1 when the FMU
    does not conform (nothing is run then), None when it does."""
    findings, description = check(controller)
    if any(f.level == "error" for f in findings):
        print(report(controller, findings, description), file=sys.stderr)
        print("\nerror: the controller does not implement the contract; nothing was run",
              file=sys.stderr)
        return 1
    return None


def notes(results: dict[str, tuple[float, list[dict]]], controller: Path) -> list[str]:
    """One line per study naming the scenario settings this controller did not get."""
    lines = []
    for name, (_, rows) in results.items():
        missing = sorted({n for r in rows for n in r.get("not_applied", "").split(", ") if n})
        if missing:
            lines.append(f"note: {name}: {controller.name} does not declare "
                         f"{', '.join(missing)}; not applied (not part of the contract)")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m aerialarm.hosts.byoc",
        description="Check a controller FMU against the AerialArm controller contract and "
                    "run it against the plant on the standard studies.")
    parser.add_argument("controller", type=Path, help="the controller FMU to check")
    parser.add_argument("--plant", type=Path, default=PLANT_FMU, help="plant FMU")
    parser.add_argument("--studies", nargs="*", default=None,
                        help="scenario names or .toml paths (default: all in scenarios/)")
    parser.add_argument("--interface-only", action="store_true",
                        help="check the interface, run nothing")
    args = parser.parse_args(argv)

    if not args.controller.exists():
        print(f"error: {args.controller} does not exist", file=sys.stderr)
        return 2
    findings, description = check(args.controller)
    print(report(args.controller, findings, description))
    if any(f.level == "error" for f in findings):
        print("\nFix the errors above; the studies need every required variable.")
        return 1
    if args.interface_only:
        return 0
    names = args.studies if args.studies else [s.name for s in all_scenarios()]
    print(f"\nRunning {len(names)} stud{'y' if len(names) == 1 else 'ies'} with "
          f"{args.controller.name} against {args.plant.name} …", flush=True)

    def progress(done, total, label, seconds):
        print(f"  [{done}/{total}] {label} ({seconds:.1f} s)", file=sys.stderr, flush=True)

    try:
        results = run_studies(args.controller, names, args.plant, progress)
    except (UserError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print()
    print(markdown_table({k: v[1] for k, v in results.items()},
                         {k: v[0] for k, v in results.items()}))
    for line in notes(results, args.controller):
        print(line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
