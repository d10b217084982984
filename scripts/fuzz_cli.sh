#!/usr/bin/env bash
# Fuzzes the whole CLI for SECONDS (default 900): mutated copies of a real model in every format
# and of its cage through generate, evaluate and deform (scripts/fuzz_cli.py). Inputs that crash,
# hang, or give a cage that fails the checks land in fuzz/cli-findings/<kind>/ with the command
# and its output; a summary per format is printed. Exit 1 when anything was kept.
# usage: scripts/fuzz_cli.sh [SECONDS] [MODEL]   (MODEL: an OFF file, default the CGAL data's cow)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-900}"
[[ -x build/bin/cagekit-cli ]] || bash scripts/build.sh
model="${2:-build/cgal-data/data/meshes/cow.off}"
python3 scripts/fuzz_cli.py build/bin/cagekit-cli "$model" "$seconds" fuzz/cli-findings
