#!/usr/bin/env bash
# Runs COMMAND under an X server of its own, for the editor tests. Unlike `xvfb-run -a`:
# - the server picks a free display number itself (-displayfd), so tests started together cannot
#   race for the same number;
# - it does not reset when its last client leaves (-noreset): the tests quit and restart the editor;
# - its output is kept in LOGFILE, and XVFB_LOG and XVFB_PID are exported, for the failure report.
# usage: with_xvfb.sh WIDTHxHEIGHT LOGFILE COMMAND [ARG...]
set -euo pipefail
SIZE=$1 LOG=$2
shift 2

DISPLAY_FILE=$(mktemp /tmp/cagekit-xvfb.XXXXXX)
Xvfb -displayfd 3 -noreset -nolisten tcp -screen 0 "${SIZE}x24" 3>"$DISPLAY_FILE" >"$LOG" 2>&1 &
XVFB_PID=$!
trap 'kill "$XVFB_PID" 2>/dev/null || true; wait "$XVFB_PID" 2>/dev/null || true; rm -f "$DISPLAY_FILE"' EXIT
trap 'exit 143' TERM INT

# Xvfb writes "N\n" to the descriptor once it accepts connections.
for _ in $(seq 400); do
  [[ "$(wc -l < "$DISPLAY_FILE")" -ge 1 ]] && break
  kill -0 "$XVFB_PID" 2>/dev/null || { echo "Xvfb failed to start:" >&2; cat "$LOG" >&2; exit 1; }
  sleep 0.05
done
[[ "$(wc -l < "$DISPLAY_FILE")" -ge 1 ]] || { echo "Xvfb gave no display number in 20 s" >&2; exit 1; }

export DISPLAY=":$(head -n 1 "$DISPLAY_FILE")" XVFB_LOG=$LOG XVFB_PID
unset XAUTHORITY
"$@"
