#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds once, and runs every test (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest -j"$(nproc)" --output-on-failure --timeout 900
