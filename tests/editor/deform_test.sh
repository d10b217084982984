#!/usr/bin/env bash
# Live deformation driven by real X input events under Xvfb and Mesa's software OpenGL: open a
# model, wait for the cage and the bind, enter deform mode (Tab), export the deformed model at rest
# (Ctrl+Shift+E), drag a cage vertex with the mouse, export again, undo (Ctrl+Z), export again;
# then Blender-style keys: G with an X lock cancelled by Escape, G confirmed by Enter, G cancelled
# by Ctrl+Z (which undoes nothing else), undo, redo; a cage arriving over an edit, kept.
# deform_check.py then checks that model vertices near the cage vertex moved along the drag,
# distant ones barely moved, and the undone model is back at rest (1e-4 of the diagonal).
# The editor's --ui-state file says when the bind is ready and where a cage vertex to grab is.
# usage: deform_test.sh EDITOR MODEL [WORKDIR]
# CAGEKIT_TEST_SNAPSHOTS=1 saves the screen after each step into WORKDIR.
set -euo pipefail

EDITOR=$1 MODEL=$2
WORK=${3:-$(mktemp -d /tmp/cagekit-deform-test.XXXXXX)}
HERE=$(cd "$(dirname "$0")" && pwd)

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 150 "$(dirname "$0")/with_xvfb.sh" 1280x800 "$WORK/xvfb.log" "$0" "$EDITOR" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"   # keep the user's recent files out of it
STATE="$WORK/ui-state.txt" LOG="$WORK/editor.log" SHOT="$WORK/deformed.png"
REST="$WORK/rest.obj" MOVED="$WORK/moved.obj" UNDONE="$WORK/undone.obj"
rm -f "$STATE" "$REST" "$MOVED" "$UNDONE" "$SHOT" "$WORK"/step-*.png "$WORK/generated.off"
MODEL=$(realpath "$MODEL")
PID=

source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

"$EDITOR" "$MODEL" --ui-state "$STATE" --verbose >"$LOG" 2>&1 &
PID=$!
WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
xdotool mousemove --window "$WIN" 820 120
echo "wait for the cage and the bind"
wait_state status ready 40
wait_state bind ready 30

echo "deform mode (Tab), export the model at rest"
press Tab
wait_state deform_mode 1 10
[[ "$(state text_input)" == 0 ]] || fail "Tab moved the keyboard focus into a text field"
export_deformed "$REST"
snap 1-rest

read -r V X Y CX CY CZ <<< "$(state target_vertex)"
[[ -n "${Y:-}" ]] || fail "no cage vertex to grab in the ui state"
read -r RX RY RZ <<< "$(state view_right)"
read -r UX UY UZ <<< "$(state view_up)"
DX=70 DY=-35
echo "drag cage vertex $V from ($X, $Y) by ($DX, $DY) pixels"
drag_vertex "$X" "$Y" "$DX" "$DY"
wait_state undo 1 10
[[ "$(state selected)" == 1 ]] || fail "the drag did not select exactly the grabbed vertex"
import -window root "$SHOT"
export_deformed "$MOVED"
MILD=$(state folds)  # a 70-pixel drag may turn a few small faces over already

# The fold warning (issue 18): a vertex dragged through the cage to the far side folds it; undo
# clears the warning.
echo "drag the vertex through the cage: the fold is reported; undo"
read -r V2 X2 Y2 _ <<< "$(state target_vertex)"
FX=$(( 2 * 825 - X2 )) FY=$(( 2 * 410 - Y2 ))
xdotool mousemove --window "$WIN" "$X2" "$Y2"
sleep 0.15
xdotool mousedown 1 mousemove --window "$WIN" $(( X2 + (FX - X2) / 8 )) $(( Y2 + (FY - Y2) / 8 ))
for i in 2 3 4 5 6 7 8; do
  xdotool mousemove --window "$WIN" $(( X2 + (FX - X2) * i / 8 )) $(( Y2 + (FY - Y2) * i / 8 )); sleep 0.1
done
sleep 0.2
xdotool mouseup 1
wait_state undo 2 10
F=$(state folds)
(( F > MILD )) || fail "a vertex dragged through the cage reports $F folded faces, no more than before ($MILD)"
snap 2b-folded
press ctrl+z
wait_state undo 1 10
[[ "$(state folds)" == "$MILD" ]] || fail "undo left $(state folds) folded faces, not $MILD"

echo "undo (Ctrl+Z), export again"
press ctrl+z
wait_state undo 0 10
wait_state redo 2 10  # the first drag and the fold drag
export_deformed "$UNDONE"
snap 3-undone

echo "grab (G) locked to X (X), cancel (Esc); grab again, confirm (Enter); undo, redo"
read -r PX PY PZ <<< "$(state selected_position)"
[[ -n "${PZ:-}" ]] || fail "no selected vertex after undo"
xdotool mousemove --window "$WIN" "$X" "$Y"
sleep 0.1
press g
wait_state tool grab 10
press x
for i in 1 2 3 4; do xdotool mousemove --window "$WIN" $(( X + 15 * i )) $(( Y - 10 * i )); sleep 0.1; done
sleep 0.2
read -r GX GY GZ <<< "$(state selected_position)"
python3 -c "import sys; x, y, z, a, b, c = map(float, sys.argv[1:]); sys.exit(0 if abs(a - x) > 1e-3 and abs(b - y) < 1e-6 and abs(c - z) < 1e-6 else 1)" \
  "$PX" "$PY" "$PZ" "$GX" "$GY" "$GZ" || fail "G X did not move the vertex along X only: ($PX $PY $PZ) -> ($GX $GY $GZ)"
press Escape
wait_state tool none 10
[[ "$(state selected_position)" == "$PX $PY $PZ" ]] || fail "Escape did not put the vertex back ($(state selected_position))"
[[ "$(state undo)" == 0 ]] || fail "a cancelled grab left an undo step"
press g
for i in 1 2 3; do xdotool mousemove --window "$WIN" $(( X - 12 * i )) $(( Y + 8 * i )); sleep 0.1; done
press Return
wait_state tool none 10
wait_state undo 1 10
[[ "$(state selected_position)" != "$PX $PY $PZ" ]] || fail "the confirmed grab did not move the vertex"
# Regression (issue 18, bug 2): Ctrl+Z during a grab cancels the grab and nothing more (it also
# undid the edit before it).
echo "grab again, Ctrl+Z: only the grab is cancelled"
read -r QX QY QZ <<< "$(state selected_position)"
press g
for i in 1 2 3; do xdotool mousemove --window "$WIN" $(( X + 9 * i )) $(( Y + 11 * i )); sleep 0.1; done
sleep 0.2
[[ "$(state selected_position)" != "$QX $QY $QZ" ]] || fail "the second grab did not move the vertex"
press ctrl+z
wait_state tool none 10
[[ "$(state undo)" == 1 ]] || fail "Ctrl+Z in a grab also undid the edit before it (undo $(state undo))"
[[ "$(state selected_position)" == "$QX $QY $QZ" ]] || fail "Ctrl+Z in a grab did not put the vertex back"
# Typed values (issue 18): G X 0.25 Enter moves the selection by exactly 0.25 along X; the digit
# keys go to the value, not to the views (3 is the side view).
echo "G X 0.25 Enter: a typed move"
press g
press x
for k in 0 period 2 5; do press "$k"; done
press Return
wait_state tool none 10
wait_state undo 2 10
read -r TX TY TZ <<< "$(state selected_position)"
python3 -c "import sys; x, y, z, a, b, c = map(float, sys.argv[1:]); sys.exit(0 if abs(a - x - 0.25) < 1e-6 and abs(b - y) < 1e-9 and abs(c - z) < 1e-9 else 1)" \
  "$QX" "$QY" "$QZ" "$TX" "$TY" "$TZ" || fail "G X 0.25 moved the vertex from ($QX $QY $QZ) to ($TX $TY $TZ)"
press ctrl+z
wait_state undo 1 10
[[ "$(state selected_position)" == "$QX $QY $QZ" ]] || fail "undo did not take the typed move back"

# Ctrl snaps a grab to the grid step (issue 18); Escape cancels it.
echo "G with Ctrl held: the move snaps to the grid step"
STEP=$(state grid_step)
press g
xdotool keydown ctrl
for i in 1 2 3; do xdotool mousemove --window "$WIN" $(( X + 25 * i )) $(( Y - 20 * i )); sleep 0.12; done
sleep 0.3
read -r SX SY SZ <<< "$(state selected_position)"
xdotool keyup ctrl
python3 -c "
import sys
q = list(map(float, sys.argv[1:4])); p = list(map(float, sys.argv[4:7])); step = float(sys.argv[7])
k = [(b - a) / step for a, b in zip(q, p)]
sys.exit(0 if all(abs(x - round(x)) < 1e-3 for x in k) and any(abs(x) > 0.5 for x in k) else 1)" \
  "$QX" "$QY" "$QZ" "$SX" "$SY" "$SZ" "$STEP" || fail "Ctrl did not snap the grab to $STEP: ($QX $QY $QZ) -> ($SX $SY $SZ)"
press Escape
wait_state tool none 10
[[ "$(state selected_position)" == "$QX $QY $QZ" ]] || fail "Escape did not cancel the snapped grab"
press ctrl+z
wait_state undo 0 10
[[ "$(state selected_position)" == "$PX $PY $PZ" ]] || fail "undo did not restore the vertex"
press ctrl+shift+z
wait_state undo 1 10

# Regression (issue 18, bug 1): a new cage arriving over an edit made while it was generated,
# then Keep editing: the cage on screen, the status and the "generated cage" export stay the
# bound cage (they had moved on to the new cage while the model stayed bound to the old one).
echo "undo, regenerate (voxel-size slider), redo while it runs, keep editing: the bound cage stays"
press ctrl+z
wait_state undo 0 10
[[ "$(state result_is_bound)" == 1 ]] || fail "before regenerating, the cage on screen is not the bound cage"
BOUND_V=$(state bound_vertices)
GEN=$(state generations)
read -r SX0 SX1 SY <<< "$(state voxel_slider)"
click_at $(( SX0 + (SX1 - SX0) / 5 )) "$SY"
xdotool mousemove --window "$WIN" 820 120
press ctrl+shift+z  # the edit back while the cage is generated
wait_state undo 1 10
[[ "$(state status)" != ready ]] || fail "the generation ended before the edit: no cage arrived over it"
wait_state dialog discard 60
press Escape
wait_state dialog none 10
[[ "$(state undo)" == 1 ]] || fail "keeping the edits lost the edit"
[[ "$(state result_is_bound)" == 1 ]] || fail "after Keep editing the cage on screen ($(state result_vertices) vertices) is not the bound one ($BOUND_V)"
[[ "$(state generations)" == "$GEN" ]] || fail "the refused cage still counts as the cage"
press ctrl+e
wait_state dialog export 10
press ctrl+a
xdotool type --delay 8 "$WORK/generated.off"
sleep 0.1
press Return
wait_file "$WORK/generated.off" 10
wait_state dialog none 10
EXPORTED_V=$(awk 'NR == 1 && $1 == "OFF" { getline } NR <= 2 && NF >= 3 { print $1; exit }' "$WORK/generated.off")
[[ "$EXPORTED_V" == "$BOUND_V" ]] || fail "the generated-cage export has $EXPORTED_V vertices, the bound cage $BOUND_V"

# Regression: the Enter that submits a path in the Open dialog must not also answer the discard
# question (it threw the edits away unseen).
echo "open another model with Enter: the discard question stays up"
press ctrl+o
wait_state dialog open 10
press ctrl+a
xdotool type --delay 8 "$MODEL"
sleep 0.1
press Return
wait_state dialog discard 10
press Escape
wait_state dialog none 10
[[ "$(state undo)" == 1 ]] || fail "opening a model with Enter threw the edit away"

# Quitting with an edit asks first: Escape keeps editing, Enter discards and quits.
press ctrl+q
wait_state dialog discard 10
press Escape
wait_state dialog none 10
kill -0 "$PID" 2>/dev/null || fail "the editor quit without asking about the edit"
[[ "$(state undo)" == 1 ]] || fail "keeping the edits lost the edit"
press ctrl+q
wait_state dialog discard 10
press Return
wait_quit
wait "$PID" || fail "the editor exited with status $?"
PID=

echo "check the exported models"
python3 "$HERE/deform_check.py" "$REST" "$MOVED" "$UNDONE" "$CX" "$CY" "$CZ" "$RX" "$RY" "$RZ" "$UX" "$UY" "$UZ" "$DX" "$DY" "$MODEL" ||
  fail "deform_check.py rejected the exported models"
COLOURS=$(convert "$SHOT" -format %k info:)
(( COLOURS > 20 )) || fail "the screenshot while deformed has only $COLOURS colours"
grep -E "bound |drag " "$LOG" || true
echo "PASS"
