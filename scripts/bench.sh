#!/usr/bin/env bash
# Builds and runs the benchmarks (not tests): Table 1 of the paper, then binding and deformation.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/cagekit-bench "$@"
build/bin/cagekit-bench-deform
