#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job on the default model (assets/creature.off):
# the editor when a display is available, else a cage with cagekit-cli (written to out/).
# Extra arguments are passed on (e.g. scripts/run.sh path/to/model.off).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
model="${1:-assets/creature.off}"
if [ -x build/bin/cagekit ] && [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/bin/cagekit "$@"
fi
if [ -x build/bin/cagekit ] && [ -z "${CAGEKIT_NO_XVFB:-}" ] && command -v xvfb-run >/dev/null; then
  echo "run.sh: no display; running the editor under Xvfb to take a screenshot of its window"
  mkdir -p out
  xvfb-run -a -s "-screen 0 1280x800x24" build/bin/cagekit "$model" --screenshot out/editor.png --screenshot-panels
  echo "run.sh: saved the editor's window, panels included, to $(pwd)/out/editor.png"
  exit 0
fi
mkdir -p out
exec build/bin/cagekit-cli generate "$model" -o out/cage.obj --report out/report.json
