"""Command line of the Monte Carlo studies.

    python -m aerialarm.study grasp_case_r -n 200 --seed 1 [--workers N | --scheduler ADDR]
    python -m aerialarm.study summary results/studies/grasp_case_r
    python -m aerialarm.study compare results/studies/grasp_case_r results/studies/grasp_case_e

`run` is the default command, so a scenario name may come first. Exit status: 0 when every
run is stored, 1 when some runs failed (re-run to retry them), 2 for a bad scenario or an
output directory holding another study or in use by another, a bad option or output path,
130 when interrupted (re-run to resume).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import CONTROLLER_FMU, PLANT_FMU
from ..errors import UserError
from ..native import take_backend_option
from .execution import DEFAULT_OUT, run_study
from .report import compare, write_report

COMMANDS = ("run", "summary", "compare")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m aerialarm.study",
                                     description="Monte Carlo robustness studies over Table "
                                                 "II's deviations and the sensor noise.")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run or resume a study (the default command)")
    run.add_argument("scenario", help="scenario name in scenarios/ or a .toml path")
    run.add_argument("-n", "--runs", type=int, required=True, help="number of draws")
    run.add_argument("--seed", type=int, default=1, help="base seed of every draw")
    run.add_argument("--variant", action="append", dest="variants", metavar="LABEL",
                     help="only this variant (repeatable; default: all)")
    run.add_argument("--scheduler", metavar="ADDRESS",
                     help="an existing Dask scheduler, e.g. tcp://10.0.0.5:8786")
    run.add_argument("--upload-code", action="store_true",
                     help="send this aerialarm package to the workers (for a cluster whose "
                          "workers have only the requirements installed)")
    run.add_argument("--workers", type=int, default=None,
                     help="local worker processes (default: one per core; 0: serial, no Dask)")
    run.add_argument("--out", type=Path, default=DEFAULT_OUT)
    run.add_argument("--fresh", action="store_true",
                     help="discard the stored runs of this study instead of resuming")
    run.add_argument("--retries", type=int, default=2, help="retries of a task that raised")
    run.add_argument("--plant", type=Path, default=PLANT_FMU, help="plant FMU")
    run.add_argument("--controller", type=Path, default=CONTROLLER_FMU, help="controller FMU")
    summary = sub.add_parser("summary", help="(re)write the summary and plots of studies")
    summary.add_argument("directories", nargs="+", type=Path)
    comp = sub.add_parser("compare", help="box plots of several finished studies")
    comp.add_argument("directories", nargs="+", type=Path)
    comp.add_argument("--out", type=Path, default=DEFAULT_OUT / "compare.png")
    comp.add_argument("--columns", help="comma-separated metric columns to draw")
    comp.add_argument("--title", default="")
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    # --backend (as on `aerialarm study`): the workers inherit AERIALARM_BACKEND.
    argv = take_backend_option(argv)
    if argv and argv[0] not in COMMANDS and argv[0] not in ("-h", "--help"):
        argv.insert(0, "run")
    args = _parser().parse_args(argv)
    try:
        if args.command == "summary":
            for directory in args.directories:
                write_report(directory)
                print(f"wrote {directory / 'summary.md'}, summary.json, boxplots.png")
            return 0
        if args.command == "compare":
            columns = args.columns.split(",") if args.columns else None
            path = compare(args.directories, args.out, columns=columns, title=args.title)
            print(f"wrote {path} and {path.with_suffix('.md')}")
            return 0
        outcome = run_study(args.scenario, args.runs, seed=args.seed, out=args.out,
                            variants=args.variants, plant_fmu=args.plant,
                            controller_fmu=args.controller, scheduler=args.scheduler,
                            workers=args.workers, fresh=args.fresh, retries=args.retries,
                            upload_code=args.upload_code)
    except (UserError, OSError, ValueError, RuntimeError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    print(f"{outcome.directory}: {len(outcome.executed)} runs in {outcome.wall_time:.1f} s "
          f"({outcome.runs_per_second:.2f} runs/s on {outcome.workers} workers after "
          f"{outcome.wall_time - outcome.compute_time:.1f} s of start-up), "
          f"{outcome.skipped} already stored; {len(outcome.rows)} rows in runs.csv",
          file=sys.stderr)
    return 1 if outcome.failed else 0
