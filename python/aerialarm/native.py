"""The native backend: the runner's master algorithm compiled (the Rust crate
`cosim_master`, bound to Python by `cosim_master_py` as `aerialarm._cosim_master`).

It drives the same FMUs through their C ABI with the operations, order and arithmetic of
`master._co_simulate`, so its signals equal the FMPy backend's bit for bit and its
verdicts read the same, at a fraction of the host's cost per step. FMPy stays available
(`--backend fmpy`, `backend="fmpy"`) and is the reference the tests compare against.

Which compiled module is used:

* run from a checkout (`aerialarm.in_checkout()`), the build's own
  `target/release/lib_cosim_master.so`, which `cargo run --release -p packaging` (run.sh,
  test.sh) rebuilds with the FMUs, so the extension is never older than the sources;
* otherwise the copy `pip install .` built into the package (`aerialarm/_cosim_master*.so`).

The backend is chosen per call (`backend=`), else by `AERIALARM_BACKEND`, else native; the
command's `--backend` sets the variable, so Dask's worker processes inherit the choice.
"""

from __future__ import annotations

import argparse
import atexit
import importlib.machinery
import importlib.util
import os
import sys
import time as wallclock
from pathlib import Path

from . import _CHECKOUT, in_checkout
from .errors import UserError

BACKENDS = ("native", "fmpy")
BACKEND_VARIABLE = "AERIALARM_BACKEND"
#: The extension as Cargo builds it in the checkout (a cdylib named after its lib target).
CHECKOUT_EXTENSION = _CHECKOUT / "target" / "release" / "lib_cosim_master.so"
_MODULE_NAME = "aerialarm._cosim_master"


class NativeUnavailable(UserError, RuntimeError):
    """The compiled master is not built (checkout) or not installed; says how to get it."""


def default_backend() -> str:
    return resolve_backend(os.environ.get(BACKEND_VARIABLE) or "native")


def resolve_backend(backend: str | None) -> str:
    """`backend`, or the default when None; a name outside BACKENDS is a UserError."""
    if backend is None:
        return default_backend()
    if backend not in BACKENDS:
        raise UserError(f"unknown backend {backend!r}: choose one of {', '.join(BACKENDS)}")
    return backend


def take_backend_option(argv: list[str]) -> list[str]:
    """Applies `--backend NAME` (anywhere on the line) by setting AERIALARM_BACKEND, and
    returns the other arguments (as `--fmu-dir` is taken in __main__)."""
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--backend", choices=BACKENDS)
    known, rest = pre.parse_known_args(argv)
    if known.backend is not None:
        os.environ[BACKEND_VARIABLE] = known.backend
    return rest


_module = None


def extension():
    """The compiled module (loaded once per process)."""
    global _module
    if _module is not None:
        return _module
    if in_checkout():
        path = CHECKOUT_EXTENSION
        if not path.is_file():
            raise NativeUnavailable(
                f"{path} does not exist: build it with `cargo run --release -p packaging` "
                "(which builds the FMUs and the native master), or use --backend fmpy")
        loader = importlib.machinery.ExtensionFileLoader(_MODULE_NAME, str(path))
        spec = importlib.util.spec_from_file_location(_MODULE_NAME, path, loader=loader)
        module = importlib.util.module_from_spec(spec)
        loader.exec_module(module)
        sys.modules[_MODULE_NAME] = module
    else:
        try:
            from . import _cosim_master as module
        except ImportError as error:
            raise NativeUnavailable(
                f"this aerialarm package has no native master ({error}); reinstall it with "
                "`pip install .` from the checkout, or use --backend fmpy") from None
    _check_layout(module)
    atexit.register(module.clear_cache)
    _module = module
    return module


def _check_layout(module) -> None:
    from .master import APPLIED, CONTROL, DESIRED, MEASURED, STATE

    expected = ["time"] + STATE + MEASURED + APPLIED + ["xe", "ze"] + CONTROL + DESIRED
    if list(module.columns()) != expected:
        raise NativeUnavailable(f"the native master records {module.columns()}, the runner "
                                f"expects {expected}: rebuild it")


def _fmu_error(error):
    """The binding's FmiError as the runner's FmuError; an archive the native master cannot
    read (the `fmi` crate's modelDescription.xml parser refuses unknown elements and
    attributes) names the other reader."""
    from .fmu import FmuError

    message, status = error.args
    if "not a readable FMU" in message:
        message += "; --backend fmpy reads it with FMPy instead"
    return FmuError(message, status)


def prepare(*fmus) -> None:
    """Unpacks the FMUs into this process's native cache, before an isolated run forks,
    so that the child reuses them (a child never cleans up what it unpacked)."""
    module = extension()
    for path in fmus:
        try:
            module.prepare(str(path))
        except module.FmiError as error:
            raise _fmu_error(error) from None


def co_simulate(spec, plant_fmu, controller_fmu):
    """`master._co_simulate` through the compiled master: the same RunResult."""
    from .fmu import describe
    from .master import (DIVERGED_ATTITUDE, DIVERGED_POSITION_ERROR, RunResult, not_applied)
    from .scenario import whole_steps

    module = extension()
    started = wallclock.perf_counter()
    skipped = not_applied(spec, controller_fmu)
    controller_values = {k: v for k, v in spec.controller.items() if k not in skipped}
    n = whole_steps(spec.duration, spec.step)
    if n is None:
        raise ValueError(f"{spec.study}: step {spec.step} s does not divide the duration "
                         f"{spec.duration} s")
    try:
        signals, verdict, plant_messages, controller_messages = module.co_simulate(
            str(plant_fmu), str(controller_fmu), spec.plant, controller_values,
            float(spec.duration), float(spec.step), n, DIVERGED_POSITION_ERROR,
            DIVERGED_ATTITUDE)
    except module.FmiError as error:
        raise _fmu_error(error) from None
    model = describe(controller_fmu).modelName if skipped else ""
    messages = [f"{model} does not declare {k}: the scenario's value is not applied"
                for k in skipped]
    messages += plant_messages + controller_messages
    return RunResult(spec=spec, signals=signals, verdict=verdict,
                     wall_time=wallclock.perf_counter() - started, messages=messages,
                     not_applied=skipped)
