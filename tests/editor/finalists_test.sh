#!/usr/bin/env bash
# Bug 5 of issue 25: one cage showed two E_c values (armadillo: "kept 6.051: 130 vertices, E_c
# 0.458" in the Cage section, 0.626 on the status line) without saying what each was of. The
# finalists' line says it is the method's cage, and which cage won when the tightened wrap did.
# Issue 27: at the defaults the paper's rule decides (one size); a higher [mu0, mu1] typed into
# the fields regenerates with a coarser size; a range no f reaches ([0.05, 0.05]: every f above
# it, the search runs to s_f) leaves the size to the fallback, which carries two finalists through
# on armadillo.
# usage: finalists_test.sh EDITOR MODEL [WORKDIR]   (MODEL: armadillo.off)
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
[[ "$(state auto_rule)" == paper ]] || fail "at the defaults the rule was '$(state auto_rule)', not the paper's"
[[ "$(state finalist_1)" == "-" ]] || fail "converged, yet a second finalist: '$(state finalist_1)'"
SIZE0=$(state voxel_size)
# Types $2 into the field whose centre the ui-state line $1 gives, and waits for the new cage.
set_field() {
  local gen x y
  gen=$(state generations)
  read -r x y <<< "$(state "$1")"
  click_at "$x" "$y"
  wait_state text_input 1 10
  press ctrl+a
  xdotool type --delay 30 "$2"
  sleep 0.1
  press Return
  local deadline=$((SECONDS + 90))
  while (( $(state generations) <= gen )); do
    (( SECONDS < deadline )) || fail "typing $2 into $1 started no generation"
    sleep 0.1
  done
  wait_state status ready 90
  sleep 0.3
}
set_field mu1_field 2.0
set_field mu0_field 1.2
SIZE1=$(state voxel_size)
echo "[0.8, 1.2]: voxel $SIZE0; [1.2, 2.0]: voxel $SIZE1 ($(state auto_rule))"
awk -v a="$SIZE0" -v b="$SIZE1" 'BEGIN { exit !(b > a) }' || fail "a higher range gave voxel $SIZE1, not coarser than $SIZE0"
set_field mu0_field 0.05
set_field mu1_field 0.05
[[ "$(state auto_rule)" == "least volume" ]] || fail "with [0.05, 0.05] the rule was '$(state auto_rule)'"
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
