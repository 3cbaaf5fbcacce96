#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the paper's experiments
# (`aimpc bench paper`: PD, MIAC and MRAC on the light and heavy door and the lift, in the sim
# and hardware profiles) into results/paper/ (table.md, summary.json, figures, every run).
# Extra arguments go to `aimpc bench paper` (e.g. --jobs 2, --out DIR). An earlier
# results/paper is replaced (--overwrite) once the new one is complete.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./build/bin/aimpc bench paper --out results/paper --overwrite "$@"
