#!/usr/bin/env bash
# Drives the real editor with X input events under Xvfb and Mesa's software OpenGL: open a model
# with a face past its header's count (the warning), open a model by path (Ctrl+O), wait for the
# cage, toggle layers by key, drag the voxel-size slider, export the cage (Ctrl+E, twice), save a
# screenshot (F12), quit (Ctrl+Q). Then checks that the exported cage passes `cagekit-cli
# evaluate` and that the screenshot is not one flat colour.
# The editor's --ui-state file tells where the slider is and when a dialog or the cage is ready.
# usage: xdotool_test.sh EDITOR CLI MODEL [WORKDIR]
# CAGEKIT_TEST_SNAPSHOTS=1 saves the screen after each step into WORKDIR.
set -euo pipefail

EDITOR=$1 CLI=$2 MODEL=$3
WORK=${4:-$(mktemp -d /tmp/cagekit-editor-test.XXXXXX)}

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 120 "$(dirname "$0")/with_xvfb.sh" 1280x800 "$WORK/xvfb.log" "$0" "$EDITOR" "$CLI" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"   # keep the user's recent files out of it
rm -f "$XDG_CONFIG_HOME/cagekit/preferences.txt"  # an earlier run leaves Z up remembered
STATE="$WORK/ui-state.txt" CAGE="$WORK/cage.obj" SHOT="$WORK/shot.png" LOG="$WORK/editor.log"
rm -f "$STATE" "$CAGE" "$SHOT" "$WORK"/step-*.png
MODEL=$(realpath "$MODEL")
MODEL_NAME=$(basename "$MODEL")
PID=

source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# Replaces the focused text field's content with $1 and presses Return.
type_path() {
  press ctrl+a
  xdotool type --delay 8 "$1"
  sleep 0.1
  press Return
}

# Start with no model argument: the editor opens its default model, then we open MODEL by path.
"$EDITOR" --ui-state "$STATE" --verbose >"$LOG" 2>&1 &
PID=$!
WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
xdotool mousemove --window "$WIN" 800 400
wait_state dialog none 10

echo "a file with a face past its header's count opens with a warning under its name"
python3 -c "import sys; l = open(sys.argv[1]).read().split('\n'); h = l[1].split(); h[1] = str(int(h[1]) - 1); l[1] = ' '.join(h); open(sys.argv[2], 'w').write('\n'.join(l))" \
  "$MODEL" "$WORK/one-face-past.off"
[[ "$(sed -n 1p "$MODEL")" == OFF ]] || fail "the test expects an OFF model with its counts on line 2"
press ctrl+o
wait_state dialog open 10
type_path "$WORK/one-face-past.off"
wait_state model one-face-past.off 20
[[ "$(state model_warning)" == "the file holds more after the "*" faces its header declares"* ]] ||
  fail "no warning for the face past the count (model_warning: $(state model_warning))"

echo "open $MODEL_NAME by path (Ctrl+O): the warning goes with the model it was about"
press ctrl+o
wait_state dialog open 10
type_path "$MODEL"
wait_state model "$MODEL_NAME" 10
wait_state dialog none 10
wait_state status ready 40
wait_state model_warning - 5
snap 1-open

echo "a file that fails while it is read (in the background): its error, and the open model stays"
CAGE_BEFORE=$(state result_vertices)
head -c "$(( $(stat -c %s "$MODEL") / 2 ))" "$MODEL" > "$WORK/cut-in-half.off"
press ctrl+o
wait_state dialog open 10
type_path "$WORK/cut-in-half.off"
wait_state dialog none 10
deadline=$((SECONDS + 20))
until [[ "$(state error)" == *"cut-in-half.off"*truncated* ]]; do
  (( SECONDS < deadline )) || fail "no 'truncated' error for the cut file (error: $(state error))"
  sleep 0.05
done
[[ "$(state model)" == "$MODEL_NAME" && "$(state status)" == ready && "$(state result_vertices)" == "$CAGE_BEFORE" ]] ||
  fail "a file that failed to load replaced the open model ($(state model), $(state status), $(state result_vertices))"

[[ "$(state up)" == y ]] || fail "the up axis starts as $(state up), not y"
press 1
read -r EX EY EZ <<< "$(state eye_dir)"
python3 -c "import sys; x, y, z = map(float, sys.argv[1:]); sys.exit(0 if abs(x) < 1e-3 and abs(y) < 1e-3 and z > 0.999 else 1)" \
  "$EX" "$EY" "$EZ" || fail "Y up: the front view looks from ($EX $EY $EZ), not from +Z"

echo "toggle layers by key (Alt+letter): voxels, OBBs, model off and on; plain G and N are no layer keys"
[[ "$(state layers)" == 1000 ]] || fail "the layers start as $(state layers), not model only (1000)"
for k in alt+v alt+o alt+m alt+m; do press "$k"; done
[[ "$(state layers)" == 1101 ]] || fail "Alt+V, Alt+O, Alt+M twice left layers $(state layers), not 1101"
press g
[[ "$(state layers)" == 1101 ]] || fail "a plain G outside deform mode toggled a layer ($(state layers))"
echo "N hides the side panel and shows it again"
press n
wait_state panel 0 10
press n
wait_state panel 1 10

echo "drag the voxel-size slider"
read -r X0 X1 Y <<< "$(state voxel_slider)"
GEN=$(state generations) PREVIEWS=$(state previews)
XA=$(( X0 + (X1 - X0) * 45 / 100 )) XB=$(( X0 + (X1 - X0) * 30 / 100 ))
xdotool mousemove --window "$WIN" "$XA" "$Y" mousedown 1
for i in 1 2 3 4 5 6; do
  xdotool mousemove --window "$WIN" $(( XA + (XB - XA) * i / 6 )) "$Y"; sleep 0.12
done
snap 2-dragging
xdotool mouseup 1
wait_state generations $((GEN + 1)) 40
wait_state status ready 40
(( $(state previews) > PREVIEWS )) || fail "the slider drag produced no live preview"
snap 3-after-drag

# Regression (issue 18, bug 3): one click on a number field opens it for typing, and the keys
# typed go to it, not to the viewport ("3" switched to the side view).
echo "one click on mu0, type 0.73 and Enter"
read -r MX MY <<< "$(state mu0_field)"
click_at "$MX" "$MY"
wait_state text_input 1 10
press ctrl+a
xdotool type --delay 30 "0.73"
sleep 0.1
press Return
wait_state text_input 0 10
[[ "$(state mu0)" == 0.73 ]] || fail "typing after one click on mu0 gave mu0 $(state mu0), not 0.73"

echo "export the cage (Ctrl+E), typed fast: key presses shorter than a frame count too"
xdotool mousemove --window "$WIN" 800 400
xdotool key ctrl+e
wait_state dialog export 10
xdotool key ctrl+a
xdotool type --delay 8 "$CAGE"
xdotool key Return
wait_file "$CAGE" 10
wait_state dialog none 10

echo "export again, Ctrl+A and the name typed at once after Ctrl+E (no wait for the dialog)"
# Ctrl went up before A and the text went in after the suggestion; keys typed as the dialog
# opened were lost.
CAGE2="$WORK/cage-again.obj"
rm -f "$CAGE2"
xdotool key ctrl+e key ctrl+a
xdotool type --delay 8 "$CAGE2"
xdotool key Return
wait_file "$CAGE2" 10
wait_state dialog none 10

echo "screenshot (F12)"
press F12
wait_state dialog screenshot 10
type_path "$SHOT"
wait_file "$SHOT" 10
wait_state dialog none 10

echo "quit (Ctrl+Q)"
press ctrl+q
wait_quit
wait "$PID" || fail "the editor exited with status $?"
PID=

# Up axis (issue 18): with Z up remembered, the front view (1) looks along +Y from -Y and the
# top view (7) from +Z; with Y up (the default, seen above) front looks from +Z.
echo "Z up, remembered: the front view looks from -Y"
mkdir -p "$XDG_CONFIG_HOME/cagekit"
echo "up z" > "$XDG_CONFIG_HOME/cagekit/preferences.txt"
"$EDITOR" "$MODEL" --ui-state "$STATE" >>"$LOG" 2>&1 &
PID=$!
WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
xdotool mousemove --window "$WIN" 800 400
wait_state status ready 40
wait_state up z 10
press 1
read -r EX EY EZ <<< "$(state eye_dir)"
python3 -c "import sys; x, y, z = map(float, sys.argv[1:]); sys.exit(0 if abs(x) < 1e-3 and y < -0.999 and abs(z) < 1e-3 else 1)" \
  "$EX" "$EY" "$EZ" || fail "Z up: the front view looks from ($EX $EY $EZ), not from -Y"
press 7
read -r EX EY EZ <<< "$(state eye_dir)"
python3 -c "import sys; x, y, z = map(float, sys.argv[1:]); sys.exit(0 if z > 0.99 else 1)" "$EX" "$EY" "$EZ" ||
  fail "Z up: the top view looks from ($EX $EY $EZ), not from +Z"
press ctrl+q
wait_quit
PID=

echo "check the exported cage and the screenshot"
"$CLI" evaluate "$MODEL" "$CAGE" || fail "cagekit-cli evaluate rejected the exported cage"
COLOURS=$(convert "$SHOT" -format %k info:)
echo "screenshot colours: $COLOURS"
(( COLOURS > 20 )) || fail "the screenshot has only $COLOURS colours"
grep -E "cage on screen|preview on screen|frames while|idle frame" "$LOG" | tail -6 || true
echo "PASS"
