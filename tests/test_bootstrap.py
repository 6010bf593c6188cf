"""The setup's decisions, with stubs for apt-get, ldconfig and valgrind: what bootstrap
installs must follow from what bindgen can load, not from file names that look alike.

The libclang decision is the real one: bootstrap asks clang-sys (scripts/libclang_probe),
which searches the directories LIBCLANG_PATH names. A directory holding only Debian's
libclang-cpp (the library `ldconfig -p | grep libclang` used to mistake for libclang) must
lead to an install; one holding libclang itself must not.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BOOTSTRAP = ROOT / "scripts" / "bootstrap.sh"
PROBE = ROOT / "target" / "libclang_probe" / "release" / "libclang_probe"


def _libclang() -> Path:
    """The libclang the machine's bindgen loads (bootstrap has installed it for the build)."""
    out = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "--manifest-path",
         str(ROOT / "scripts" / "libclang_probe" / "Cargo.toml")],
        env={**os.environ, "CARGO_TARGET_DIR": str(PROBE.parents[1])},
        capture_output=True, text=True, check=True)
    return Path(out.stdout.split(" (")[0].strip())


def _stub(directory: Path, name: str, body: str) -> Path:
    path = directory / name
    path.write_text(f"#!/usr/bin/env bash\n{body}\n")
    path.chmod(0o755)
    return path


def _bootstrap(tmp_path: Path, libclang_dir: Path, *, tbb: bool = True,
               valgrind: bool = True) -> tuple[subprocess.CompletedProcess, list[str]]:
    """Runs bootstrap with apt-get recording its calls instead of installing."""
    log = tmp_path / "apt.log"
    stubs = tmp_path / "stubs"
    stubs.mkdir(exist_ok=True)
    apt = _stub(stubs, "apt-get", f'echo "$*" >> {log}')
    listing = "libtbb.so.12 (libc6,x86-64) => /usr/lib/libtbb.so.12" if tbb else ""
    ldconfig = _stub(stubs, "ldconfig", f'echo "{listing}"')
    env = {**os.environ, "APT_GET": str(apt), "LDCONFIG": str(ldconfig),
           "VALGRIND": shutil.which("valgrind") if valgrind else str(tmp_path / "no-valgrind"),
           "LIBCLANG_PATH": str(libclang_dir), "BOOTSTRAP_SKIP_VENV": "1"}
    result = subprocess.run(["bash", str(BOOTSTRAP)], env=env, capture_output=True, text=True,
                            timeout=600)
    calls = log.read_text().splitlines() if log.exists() else []
    return result, calls


def _installs(calls: list[str]) -> list[str]:
    return [c.split()[-1] for c in calls if c.startswith("install")]


def test_libclang_cpp_alone_is_not_libclang(tmp_path):
    """Debian's libclang-cpp without libclang: bootstrap installs libclang-dev, and when the
    install does not provide a loadable library it stops with clang-sys's reason."""
    decoy = tmp_path / "decoy"
    decoy.mkdir()
    cpp = next(Path("/usr/lib/x86_64-linux-gnu").glob("libclang-cpp.so*"), None)
    if cpp is None:  # the machine has none: make a file of that name, which is what matters
        (decoy / "libclang-cpp.so.14").write_bytes(b"\x7fELF\x02")
    else:
        (decoy / cpp.name).symlink_to(cpp)
    result, calls = _bootstrap(tmp_path, decoy)
    assert "libclang-dev" in _installs(calls), (calls, result.stdout, result.stderr)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "still cannot load libclang" in result.stderr
    assert "couldn't find any valid shared libraries" in result.stderr


def test_a_loadable_libclang_is_not_reinstalled(tmp_path):
    found = tmp_path / "found"
    found.mkdir()
    real = _libclang()
    (found / real.name).symlink_to(real)
    result, calls = _bootstrap(tmp_path, found)
    assert result.returncode == 0, result.stdout + result.stderr
    assert _installs(calls) == [], calls


def test_missing_runtime_packages_are_installed_once(tmp_path):
    """No libtbb12 in ldconfig's cache and no valgrind: both installed, apt updated once."""
    found = tmp_path / "found"
    found.mkdir()
    real = _libclang()
    (found / real.name).symlink_to(real)
    result, calls = _bootstrap(tmp_path, found, tbb=False, valgrind=False)
    assert result.returncode == 0, result.stdout + result.stderr
    assert _installs(calls) == ["libtbb12", "valgrind"], calls
    assert sum(c.startswith("update") for c in calls) == 1, calls


@pytest.mark.parametrize("tool", ["apt-get", "cargo"])
def test_the_stubbed_tools_are_the_ones_used(tmp_path, tool):
    """Guards the test itself: a stub that fails is seen, so the stubs are really called."""
    decoy = tmp_path / "empty"
    decoy.mkdir()
    stubs = tmp_path / "failing"
    stubs.mkdir()
    failing = _stub(stubs, tool, "exit 42")
    harmless = _stub(stubs, "apt-get-noop", "exit 0")
    env = {**os.environ, "LIBCLANG_PATH": str(decoy), "BOOTSTRAP_SKIP_VENV": "1",
           "APT_GET": str(failing if tool == "apt-get" else harmless)}
    if tool == "cargo":
        env["CARGO"] = str(failing)
    result = subprocess.run(["bash", str(BOOTSTRAP)], env=env, capture_output=True, text=True,
                            timeout=600)
    assert result.returncode != 0
