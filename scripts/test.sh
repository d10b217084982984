#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds once, and runs every test (ctest): the
# GoogleTest tests, the editor under Xvfb, the Python module, the Blender add-on and the Dask example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest -j"$(nproc)" --output-on-failure --timeout 900
