"""Builds the FMUs with cargo and copies them, and the standard scenarios, into the package.

An installed `aerialarm` then finds its FMUs and studies without the checkout (see
`aerialarm/__init__.py`). An editable install (`pip install -e .`) copies nothing: it reads
the checkout's `target/fmu` and `scenarios/` directly, so a rebuild is seen at once.
All metadata lives in pyproject.toml.

The native master (`aerialarm._cosim_master`, the PyO3 crate cosim_master_py) is built by
the same packaging command, for the interpreter that runs this build (PYO3_PYTHON), and
copied into the package under the interpreter's extension-module name; the wheel is then
tagged for this interpreter and platform. An editable install takes no copy: the checkout
loads the build's own target/release/lib_cosim_master.so (aerialarm/native.py).
"""

import json
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
#: The interpreter the extension is built for, by its real path (as packaging names the
#: checkout's virtualenv's), so that builds for virtualenvs of one Python share PyO3's build.
PYTHON = os.path.realpath(sys.executable)


class BuildPyWithFmus(build_py):
    def run(self):
        if not getattr(self, "editable_mode", False):
            # pip builds in the source tree: a module deleted since the last build would
            # otherwise still be in build/lib and be installed.
            shutil.rmtree(Path(self.build_lib) / "aerialarm", ignore_errors=True)
        super().run()
        if getattr(self, "editable_mode", False):
            return
        command = ["cargo", "run", "--quiet", "--release", "-p", "packaging"]
        try:
            subprocess.run(command, cwd=ROOT, check=True,
                           env={**os.environ, "PYO3_PYTHON": PYTHON})
        except (OSError, subprocess.CalledProcessError) as error:
            raise SystemExit(
                f"aerialarm: building the FMUs with `{' '.join(command)}` failed ({error}); "
                "run scripts/bootstrap.sh first, which installs what the build needs "
                "(libclang for bindgen)") from None
        data = Path(self.build_lib) / "aerialarm" / "data"
        for source, target, pattern in ((ROOT / "target" / "fmu", data / "fmu", ("*.fmu", "*.ssp")),
                                        (ROOT / "scenarios", data / "scenarios", ("*.toml",))):
            if target.exists():
                shutil.rmtree(target)
            target.mkdir(parents=True)
            for glob in pattern:
                for path in sorted(source.glob(glob)):
                    shutil.copy2(path, target / path.name)
        extension = native_extension()
        shutil.copy2(extension, Path(self.build_lib) / "aerialarm"
                     / ("_cosim_master" + sysconfig.get_config_var("EXT_SUFFIX")))


def native_extension() -> Path:
    """The extension the packaging command just built (Cargo's own record of the file; a
    no-op build when it is up to date)."""
    command = ["cargo", "build", "--release", "--quiet", "-p", "cosim_master_py",
               "--message-format=json-render-diagnostics"]
    output = subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True,
                            env={**os.environ, "PYO3_PYTHON": PYTHON}).stdout
    for line in output.splitlines():
        message = json.loads(line) if line.startswith("{") else {}
        if message.get("reason") == "compiler-artifact" and \
                "cdylib" in message.get("target", {}).get("kind", []):
            return Path(next(f for f in message["filenames"] if f.endswith(".so")))
    raise SystemExit("aerialarm: cargo built no native master (cosim_master_py)")


class PlatformDistribution(Distribution):
    """A distribution with a compiled module, so that the wheel is tagged for this
    interpreter and platform (setuptools cannot see the module Cargo built)."""

    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": BuildPyWithFmus}, distclass=PlatformDistribution)
