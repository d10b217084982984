#!/usr/bin/env bash
# Builds and runs the benchmark (not a test): a Table-1-like row per model.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/cagekit-bench "$@"
