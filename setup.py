"""Builds the FMUs with cargo and copies them, and the standard scenarios, into the package.

An installed `aerialarm` then finds its FMUs and studies without the checkout (see
`aerialarm/__init__.py`). An editable install (`pip install -e .`) copies nothing: it reads
the checkout's `target/fmu` and `scenarios/` directly, so a rebuild is seen at once.
All metadata lives in pyproject.toml.
"""

import shutil
import subprocess
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent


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
            subprocess.run(command, cwd=ROOT, check=True)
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


setup(cmdclass={"build_py": BuildPyWithFmus})
