#!/usr/bin/env bash
# The camera's mouse gestures driven by real X input events under Xvfb (issue 18): Blender's
# scheme by default in both modes (middle drag orbits, Shift+middle pans, left drag does not
# orbit), the Classic scheme chosen in Edit > Preferences and remembered across a restart (left
# drag orbits outside deform mode, middle pans in it), and the side panel resized by dragging
# its edge, its width remembered too.
# usage: navigation_test.sh EDITOR MODEL [WORKDIR]
# CAGEKIT_TEST_SNAPSHOTS=1 saves the screen after each step into WORKDIR.
set -euo pipefail

EDITOR=$1 MODEL=$2
WORK=${3:-$(mktemp -d /tmp/cagekit-navigation-test.XXXXXX)}

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 150 "$(dirname "$0")/with_xvfb.sh" 1280x800 "$WORK/xvfb.log" "$0" "$EDITOR" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
PREFS="$XDG_CONFIG_HOME/cagekit/preferences.txt"
rm -f "$PREFS"  # an earlier run's choices
STATE="$WORK/ui-state.txt" LOG="$WORK/editor.log"
rm -f "$STATE" "$WORK"/step-*.png
MODEL=$(realpath "$MODEL")
PID=

source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

start_editor() {
  "$EDITOR" "$MODEL" --ui-state "$STATE" >>"$LOG" 2>&1 &
  PID=$!
  WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
  xdotool mousemove --window "$WIN" 800 400
  wait_state status ready 40
  wait_state bind ready 30
}
quit_editor() {
  press ctrl+q
  wait_quit
  PID=
}
# A drag with mouse button $1 (modifier keys $2, or "") over the viewport, from (800, 400) by
# (120, 60) in six steps, each held for a frame.
# Each step waits for the editor to draw a frame with it (under load a step shorter than a frame
# was lost, and a press and release in one frame is no drag).
drag() {
  local f
  [[ -n "$2" ]] && xdotool keydown $(echo "$2" | tr + ' ')
  xdotool mousemove --window "$WIN" 800 400
  f=$(state frame); sleep 0.05; wait_frames "$f" 2
  xdotool mousedown "$1"
  f=$(state frame); sleep 0.05; wait_frames "$f" 2
  for i in 1 2 3 4 5 6; do
    xdotool mousemove --window "$WIN" $(( 800 + 20 * i )) $(( 400 + 10 * i ))
    f=$(state frame); sleep 0.03; wait_frames "$f" 1
  done
  xdotool mouseup "$1"
  f=$(state frame); sleep 0.05; wait_frames "$f" 2
  [[ -n "$2" ]] && xdotool keyup $(echo "$2" | tr + ' ')
  f=$(state frame); sleep 0.05; wait_frames "$f" 2
}
# Whether the state line $1 changed from $2 (by more than rounding).
moved() {
  python3 -c "import sys; a, b = (list(map(float, x.split())) for x in sys.argv[1:]); sys.exit(0 if max(abs(p - q) for p, q in zip(a, b)) > 1e-3 else 1)" \
    "$(state "$1")" "$2"
}

start_editor
[[ "$(state navigation)" == blender ]] || fail "navigation starts as $(state navigation), not blender"

echo "Blender scheme, outside deform mode: left drag does not orbit, middle drag orbits, Shift+middle pans"
EYE=$(state eye_dir) TARGET=$(state target)
drag 1 ""
moved eye_dir "$EYE" && fail "a left drag orbited in the Blender scheme"
drag 2 ""
moved eye_dir "$EYE" || fail "a middle drag did not orbit"
EYE=$(state eye_dir)
drag 2 shift
moved target "$TARGET" || fail "Shift+middle drag did not pan"
moved eye_dir "$EYE" && fail "Shift+middle drag orbited"
snap 1-blender

# Bug 2 of issue 25: motion that came in the frame of a middle press counted as a drag (the eye
# turned 90 degrees on a click right after the pointer moved 200 px).
echo "a middle click right after a 200 px move does not turn the view"
press 1
EYE=$(state eye_dir)
xdotool mousemove --window "$WIN" 600 300 mousemove --window "$WIN" 800 400 click 2
f=$(state frame); sleep 0.05; wait_frames "$f" 3
moved eye_dir "$EYE" && fail "a middle click after a move turned the view: $EYE -> $(state eye_dir)"
xdotool mousemove --window "$WIN" 600 400 keydown alt mousedown 1 mouseup 1 keyup alt
f=$(state frame); sleep 0.05; wait_frames "$f" 3
moved eye_dir "$EYE" && fail "an Alt+left click after a move turned the view: $EYE -> $(state eye_dir)"

echo "Blender scheme, deform mode: the same middle drag orbits; left drag selects (box), no orbit"
press Tab
wait_state deform_mode 1 10
EYE=$(state eye_dir) TARGET=$(state target)
drag 2 ""
moved eye_dir "$EYE" || fail "a middle drag did not orbit in deform mode"
EYE=$(state eye_dir)
drag 2 shift
moved target "$TARGET" || fail "Shift+middle drag did not pan in deform mode"
drag 1 ""
moved eye_dir "$EYE" && fail "a left drag orbited in deform mode"
press Tab
wait_state deform_mode 0 10

echo "Edit > Preferences: choose Classic"
read -r EX EY <<< "$(state edit_menu)"
click_at "$EX" "$EY"
for _ in $(seq 40); do [[ -n "$(state preferences_item)" ]] && break; sleep 0.05; done
sleep 0.2
read -r PX PY <<< "$(state preferences_item)"
click_at "$PX" "$PY"
wait_state dialog preferences 10
sleep 0.2
read -r CX CY <<< "$(state classic_radio)"
click_at "$CX" "$CY"
wait_state navigation classic 10
snap 2-preferences
grep -qx "navigation classic" "$PREFS" || fail "the Classic choice was not saved in $PREFS"
press Escape
wait_state dialog none 10

echo "resize the side panel by its edge"
# Each step waits for frames (under load a fixed sleep let the press come before the hover).
W0=$(state panel_width) SX=$(state splitter)
xdotool mousemove --window "$WIN" "$SX" 500
f=$(state frame); sleep 0.05; wait_frames "$f" 2
xdotool mousedown 1
f=$(state frame); sleep 0.05; wait_frames "$f" 2
for i in 1 2 3 4; do
  xdotool mousemove --window "$WIN" $(( SX + 20 * i )) 500
  f=$(state frame); sleep 0.03; wait_frames "$f" 1
done
xdotool mouseup 1
f=$(state frame); sleep 0.05; wait_frames "$f" 2
W1=$(state panel_width)
(( W1 >= W0 + 60 && W1 <= W0 + 100 )) || fail "dragging the panel's edge by 80 px made it $W1 px wide (was $W0)"
quit_editor
grep -qx "panel_width $W1" "$PREFS" || fail "the panel width $W1 was not saved: $(cat "$PREFS")"

echo "after a restart: Classic remembered (left drag orbits; middle pans in deform mode), the width too"
start_editor
wait_state navigation classic 10
[[ "$(state panel_width)" == "$W1" ]] || fail "the panel width came back as $(state panel_width), not $W1"
EYE=$(state eye_dir) TARGET=$(state target)
drag 1 ""
moved eye_dir "$EYE" || fail "a left drag did not orbit in the Classic scheme"
press Tab
wait_state deform_mode 1 10
EYE=$(state eye_dir)
drag 2 ""
moved target "$TARGET" || fail "a middle drag did not pan in deform mode (Classic)"
moved eye_dir "$EYE" && fail "a middle drag orbited in deform mode (Classic)"
drag 1 alt
moved eye_dir "$EYE" || fail "Alt+left drag did not orbit in deform mode (Classic)"
snap 3-classic
quit_editor
echo "PASS"
