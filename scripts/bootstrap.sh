#!/usr/bin/env bash
# Installs what the build and the tests need on a fresh Debian machine, and nothing twice:
# * libclang, which bindgen opens to generate the FMI 2.0 C types from the standard's headers
#   (fmi-sys). Whether it is there is asked of clang-sys itself, the loader bindgen uses
#   (scripts/libclang_probe): a file-name test is fooled by libclang-cpp, which Debian
#   installs without libclang.
# * libtbb12 (ecospy's runtime) and valgrind (the robustness suite's memcheck test).
# * A Python virtualenv .venv with the pinned packages of requirements.txt and this project's
#   package `aerialarm` installed into it in editable mode (the `aerialarm` command).
# Environment: APT_GET, CARGO, LDCONFIG and VALGRIND (default: those commands) name the tools,
# so that tests/test_bootstrap.py can put stubs in their place; BOOTSTRAP_SKIP_VENV=1 stops
# before the virtualenv.
set -euo pipefail
cd "$(dirname "$0")/.."

apt_get=${APT_GET:-apt-get}
cargo=${CARGO:-cargo}
ldconfig=${LDCONFIG:-ldconfig}
valgrind=${VALGRIND:-valgrind}
apt_updated=
apt_install() {
    export DEBIAN_FRONTEND=noninteractive
    if [ -z "$apt_updated" ]; then
        "$apt_get" update -qq
        apt_updated=1
    fi
    "$apt_get" install -y -qq "$@" >/dev/null
}

# The probe builds in seconds and is cached under target/; its answer is not, since a
# library can disappear between runs.
probe_libclang() {
    CARGO_TARGET_DIR="$PWD/target/libclang_probe" "$cargo" run --quiet --release \
        --manifest-path scripts/libclang_probe/Cargo.toml 2>&1
}
if ! reason=$(probe_libclang); then
    echo "bootstrap: bindgen cannot load libclang ($reason); installing libclang-dev"
    apt_install libclang-dev
    if ! reason=$(probe_libclang); then
        echo "bootstrap: libclang-dev is installed but clang-sys still cannot load libclang:" >&2
        echo "  $reason" >&2
        echo "  set LIBCLANG_PATH to the directory holding libclang.so" >&2
        exit 1
    fi
fi

if ! "$ldconfig" -p 2>/dev/null | grep -q 'libtbb\.so\.12 '; then
    echo "bootstrap: installing libtbb12 for ecospy (the ecos co-simulation host)"
    apt_install libtbb12
fi

if ! command -v "$valgrind" >/dev/null 2>&1; then
    echo "bootstrap: installing valgrind for the robustness suite's memcheck test"
    apt_install valgrind
fi

[ "${BOOTSTRAP_SKIP_VENV:-}" = 1 ] && exit 0

stamp=.venv/.requirements.sha256
want=$(cat requirements.txt pyproject.toml setup.py | sha256sum | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "bootstrap: creating .venv from requirements.txt"
    python3 -m venv .venv
    .venv/bin/pip install -q --disable-pip-version-check -r requirements.txt
    # Editable: the `aerialarm` command runs this checkout's sources and reads its
    # target/fmu, so nothing is copied and a rebuild is seen at once.
    .venv/bin/pip install -q --disable-pip-version-check --no-deps -e .
    echo "$want" >"$stamp"
fi
