#!/usr/bin/env bash
# The main job: install what is missing, build the FMUs and the SSP system files, identify
# the arm's free-swing period, run the report's studies through FMPy, and write figures,
# signals (CSV) and the metrics table (Markdown and JSON) under results/; then the 3D check
# (figures 3d_*.png, metrics3d.md/json), and the Qbmove study (results/qbmove/).
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/bootstrap.sh
cargo run --quiet --release -p packaging
# .venv holds the package in editable mode: these run this checkout's sources on its FMUs.
.venv/bin/python -m aerialarm.free_swing --out results
.venv/bin/aerialarm run --out results
# The report's 3D check: the planar controller on AerialArm3DPlant with PlaneBHoverController.
.venv/bin/aerialarm run3d --out results
# Sec. III's arm: the Qbmove VSA as the joint, through the torque-to-position bridge, on the
# 3D system (results/qbmove/: figures, metrics, the stiffness-setting investigation).
.venv/bin/aerialarm qbmove --out results/qbmove
echo "results: $(ls results/*.png | wc -l) figures, results/metrics.md, results/metrics.json"
