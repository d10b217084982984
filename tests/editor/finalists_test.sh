#!/usr/bin/env bash
# Bug 5 of issue 25: one cage showed two E_c values (armadillo: "kept 6.051: 130 vertices, E_c
# 0.458" in the Cage section, 0.626 on the status line) without saying what each was of. The
# finalists' line says it is the method's cage, and which cage won when the tightened wrap did.
# usage: finalists_test.sh EDITOR MODEL [WORKDIR]   (MODEL: armadillo.off, whose auto size carries
# two finalists through)
set -euo pipefail

EDITOR=$1 MODEL=$2
WORK=${3:-$(mktemp -d /tmp/cagekit-finalists-test.XXXXXX)}

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 150 "$(dirname "$0")/with_xvfb.sh" 1280x800 "$WORK/xvfb.log" "$0" "$EDITOR" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
rm -rf "$XDG_CONFIG_HOME"
STATE="$WORK/ui-state.txt" LOG="$WORK/editor.log"
rm -f "$STATE"
PID=
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

"$EDITOR" "$(realpath "$MODEL")" --ui-state "$STATE" >"$LOG" 2>&1 &
PID=$!
WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
wait_state status ready 90
sleep 0.5
F0=$(state finalist_0) SOURCE=$(state cage_source)
echo "status E_c $(state status_ec), cage from: $SOURCE; $F0"
[[ "$F0" == "size kept "*"method's cage"*"E_c "* ]] || fail "the kept finalist's line does not say whose E_c it is: '$F0'"
if [[ "$SOURCE" != voxels ]]; then
  [[ "$F0" == *"the cage: $SOURCE" ]] || fail "the line does not say the cage is from the $SOURCE: '$F0'"
fi
[[ "$(state finalist_1)" == "tried "*"method's cage"* ]] || fail "the other finalist's line: '$(state finalist_1)'"
press ctrl+q
wait_quit
PID=
echo "PASS"
