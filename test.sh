#!/usr/bin/env bash
# The whole test suite, as CI runs it: formatting, lints, Rust tests, the packaged FMUs, and
# the FMPy-driven tests.
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/bootstrap.sh
cargo fmt --all --check
cargo clippy --quiet --workspace --all-targets -- -D warnings
cargo run --quiet --release -p packaging
cargo test --quiet --workspace
# One million 1 ms steps: affordable only optimized.
cargo test --quiet --release -p robustness --test time_drift
cargo run --quiet -p robustness --bin coverage_summary
.venv/bin/python -m pytest -q tests
