#!/usr/bin/env bash
# Builds and runs the benchmarks (not tests): Table 1 of the paper, tightness against the stock
# CGAL recipe, binding and deformation, then large models from files (written to bench-files/).
# Arguments go to cagekit-bench (see its --help).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/cagekit-bench "$@"
build/bin/cagekit-bench-tight
build/bin/cagekit-bench-deform
build/bin/cagekit-bench-files
