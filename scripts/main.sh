#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job. Until the paper's experiments exist
# (issue 6: `aimpc bench paper`), the main job is the dynamics benchmark.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./build/bin/aimpc bench dynamics
