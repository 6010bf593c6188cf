"""The `aerialarm` command (also `python -m aerialarm`): `aerialarm run [NAME ...]`,
`aerialarm list`, `aerialarm check FILE`, `aerialarm byoc CONTROLLER.fmu`,
`aerialarm study SCENARIO -n N` (Monte Carlo on Dask), `aerialarm identify` (the joint's
stiffness and damping from a free swing, docs/qbmove.md), `aerialarm run3d` (the 3D check),
`aerialarm qbmove` (the studies with the Qbmove VSA as the joint).

`--fmu-dir DIR`, anywhere on the line, reads the FMUs from DIR (as AERIALARM_FMU_DIR does).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path


def _take_fmu_dir(argv: list[str]) -> list[str]:
    """Applies `--fmu-dir` before anything reads the FMU paths (every subcommand's defaults
    come from the package's FMU directory), and returns the other arguments."""
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--fmu-dir", type=Path)
    known, rest = pre.parse_known_args(argv)
    if known.fmu_dir is not None:
        from . import ENVIRONMENT_VARIABLE

        os.environ[ENVIRONMENT_VARIABLE] = str(known.fmu_dir.expanduser().resolve())
    return rest


def main(argv: list[str] | None = None) -> int:
    argv = _take_fmu_dir(sys.argv[1:] if argv is None else list(argv))
    from .native import take_backend_option

    argv = take_backend_option(argv)
    from . import CONTROLLER_FMU, PLANT_FMU, MissingFmus, require_fmus
    from .errors import UserError
    from .scenario import ScenarioError, all_scenarios, load

    parser = argparse.ArgumentParser(prog="aerialarm",
                                     description="Reproduce the report's studies with the "
                                                 "AerialArm FMUs.",
                                     epilog="--fmu-dir DIR (anywhere on the line, or the "
                                            "environment variable AERIALARM_FMU_DIR): read the "
                                            "FMUs from DIR instead of the build's target/fmu. "
                                            "--backend native|fmpy (anywhere, or "
                                            "AERIALARM_BACKEND): the master that runs the "
                                            "closed loops of run, study and byoc (default "
                                            "native: compiled; fmpy: the reference).")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run studies (all when none is named)")
    run.add_argument("names", nargs="*", help="scenario names or .toml paths")
    run.add_argument("--out", type=Path, default=Path("results"))
    run.add_argument("--plant", type=Path, default=PLANT_FMU, help="plant FMU")
    run.add_argument("--controller", type=Path, default=CONTROLLER_FMU,
                     help="controller FMU (swap in your own)")
    sub.add_parser("list", help="list the scenario files")
    byoc = sub.add_parser("byoc", help="check a controller FMU against the interface and run "
                                       "the standard studies with it", add_help=False)
    byoc.add_argument("rest", nargs=argparse.REMAINDER)
    study = sub.add_parser("study", help="Monte Carlo study on Dask (see docs/studies.md)",
                           add_help=False)
    study.add_argument("rest", nargs=argparse.REMAINDER)
    identify = sub.add_parser("identify", help="fit the joint's linear stiffness and damping "
                                               "from a free swing (docs/qbmove.md)",
                              add_help=False)
    identify.add_argument("rest", nargs=argparse.REMAINDER)
    check = sub.add_parser("check", help="validate scenario files")
    check.add_argument("files", nargs="+", type=Path)
    run3d = sub.add_parser("run3d", help="the 3D check: grasp and oscillation on "
                                         "AerialArm3DPlant vs the planar plant (study3d)")
    run3d.add_argument("--out", type=Path, default=Path("results"))
    qbmove = sub.add_parser("qbmove", help="the report's grasp and oscillation with the Qbmove "
                                           "VSA as the joint, on AerialArm3DQbmove "
                                           "(docs/qbmove.md)", add_help=False)
    qbmove.add_argument("rest", nargs=argparse.REMAINDER)
    args, extra = parser.parse_known_args(argv)
    if args.command == "qbmove":
        from .qbmove_study import main as qbmove_main

        return qbmove_main(argv[argv.index("qbmove") + 1:])
    if args.command == "byoc":
        from .hosts.byoc import main as byoc_main

        return byoc_main(args.rest + extra)
    if args.command == "identify":
        from .identify import main as identify_main

        # Its own options, in the order given (argparse splits them between REMAINDER
        # and the unknown ones otherwise).
        return identify_main(argv[argv.index("identify") + 1:])
    if args.command == "study":
        from .study.cli import main as study_main

        return study_main(args.rest + extra)
    if extra:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    try:
        if args.command == "list":
            for s in all_scenarios():
                print(f"{s.name:24s} {s.title}")
        elif args.command == "check":
            from .scenario import distinct

            loaded = []
            for f in args.files:
                loaded.append(load(f))
                print(f"{f}: ok")
            distinct(loaded)  # two files of one name would overwrite each other's results
        elif args.command == "run3d":
            from .study3d import run_study

            for row in run_study(args.out):
                print(f"{row['scenario']:12s} Case-{row['case']}: "
                      f"{row['verdict']}, Plane-A gap "
                      f"x1 {row['x1_gap_max']:.2e} m, final |y1| {row['y1_final']:.2e} m")
        else:
            from .runner import run_all

            require_fmus(args.plant, args.controller)
            from .hosts.byoc import refuse_nonconforming

            refused = refuse_nonconforming(args.controller)  # the interface check of byoc
            if refused is not None:
                return refused
            names = args.names or [s.name for s in all_scenarios()]
            run_all(names, args.out, plant_fmu=args.plant, controller_fmu=args.controller)
    except (ScenarioError, MissingFmus, UserError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
