#!/usr/bin/env bash
# Green coordinates in the editor, driven by real X input events under Xvfb (issue 15): deform
# mode, export the model at rest (mean value coordinates), click "Green" in the Deform panel (the
# model is bound again), drag a cage vertex and export the deformed model, switch back to mean
# value (the edit and the selection stay), undo and export again. deform_check.py then checks
# that the model followed the drag near the vertex and is back at rest after the undo.
# usage: green_test.sh EDITOR MODEL [WORKDIR]
# CAGEKIT_TEST_SNAPSHOTS=1 saves the screen after each step into WORKDIR.
set -euo pipefail

EDITOR=$1 MODEL=$2
WORK=${3:-$(mktemp -d /tmp/cagekit-green-test.XXXXXX)}
HERE=$(cd "$(dirname "$0")" && pwd)

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 150 "$(dirname "$0")/with_xvfb.sh" 1280x800 "$WORK/xvfb.log" "$0" "$EDITOR" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
rm -f "$XDG_CONFIG_HOME/cagekit/preferences.txt"
STATE="$WORK/ui-state.txt" LOG="$WORK/editor.log"
REST="$WORK/rest.obj" MOVED="$WORK/moved-green.obj" UNDONE="$WORK/undone.obj"
rm -f "$STATE" "$REST" "$MOVED" "$UNDONE" "$WORK"/step-*.png
MODEL=$(realpath "$MODEL")
PID=

source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

"$EDITOR" "$MODEL" --ui-state "$STATE" --verbose >"$LOG" 2>&1 &
PID=$!
WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
xdotool mousemove --window "$WIN" 820 120
wait_state status ready 40
wait_state bind ready 30
[[ "$(state coordinates)" == mvc ]] || fail "the first binding uses $(state coordinates), not mean value coordinates"
press Tab
wait_state deform_mode 1 10
export_deformed "$REST"

echo "click Green: the model is bound again with Green coordinates"
read -r GX GY <<< "$(state green_radio)"
click_at "$GX" "$GY"
wait_state coordinates green 30
wait_state bind ready 30
snap 1-green

read -r V X Y CX CY CZ <<< "$(state target_vertex)"
[[ -n "${Y:-}" ]] || fail "no cage vertex to grab in the ui state"
read -r RX RY RZ <<< "$(state view_right)"
read -r UX UY UZ <<< "$(state view_up)"
DX=70 DY=-35
echo "drag cage vertex $V by ($DX, $DY) pixels under Green coordinates"
drag_vertex "$X" "$Y" "$DX" "$DY"
wait_state undo 1 10
[[ "$(state selected)" == 1 ]] || fail "the drag did not select exactly the grabbed vertex"
snap 2-dragged
export_deformed "$MOVED"

echo "back to mean value coordinates: the edit and the selection stay"
read -r MX MY <<< "$(state mvc_radio)"
click_at "$MX" "$MY"
wait_state coordinates mvc 30
wait_state bind ready 30
[[ "$(state undo)" == 1 ]] || fail "switching the coordinates lost the edit (undo $(state undo))"
[[ "$(state selected)" == 1 ]] || fail "switching the coordinates lost the selection"

echo "undo (Ctrl+Z), export again"
press ctrl+z
wait_state undo 0 10
export_deformed "$UNDONE"
press ctrl+q
wait_quit
PID=
python3 "$HERE/deform_check.py" "$REST" "$MOVED" "$UNDONE" "$CX" "$CY" "$CZ" "$RX" "$RY" "$RZ" "$UX" "$UY" "$UZ" "$DX" "$DY" "$MODEL" ||
  fail "deform_check.py rejected the exported models"
echo "PASS"
