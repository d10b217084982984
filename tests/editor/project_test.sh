#!/usr/bin/env bash
# Projects (issue 25), driven by real X input under Xvfb: a posed cage and an animation key saved
# as a project (Ctrl+Shift+S), then opened in a fresh editor from the command line: the same
# cage, pose, keys and settings (the ui-state's fingerprints), nothing unsaved. A model changed
# after saving is reported. An editor killed with unsaved work offers it at the next start, and
# restoring gives the same pose back.
# usage: project_test.sh EDITOR MODEL [WORKDIR]
# CAGEKIT_TEST_SNAPSHOTS=1 saves the screen after each step into WORKDIR.
set -euo pipefail

EDITOR=$1 MODEL=$2
WORK=${3:-$(mktemp -d /tmp/cagekit-project-test.XXXXXX)}

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 200 "$(dirname "$0")/with_xvfb.sh" 1280x1000 "$WORK/xvfb.log" "$0" "$EDITOR" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
rm -rf "$XDG_CONFIG_HOME"
STATE="$WORK/ui-state.txt" LOG="$WORK/editor.log" PROJECT="$WORK/session.cagekit" COPY="$WORK/model.off"
rm -f "$STATE" "$PROJECT" "$WORK"/step-*.png
cp "$MODEL" "$COPY"
PID=

source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

start_editor() {  # $@: the editor's arguments
  rm -f "$STATE"
  "$EDITOR" "$@" --ui-state "$STATE" --size 1280x1000 >>"$LOG" 2>&1 &
  PID=$!
  WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
  xdotool mousemove --window "$WIN" 820 120
}
ready() { wait_state status ready 40; wait_state bind ready 30; sleep 0.3; }

echo "pose the cage, insert a key, save the project (Ctrl+Shift+S)"
start_editor "$COPY"
ready
press Tab
wait_state deform_mode 1 10
read -r V X Y _ <<< "$(state target_vertex)"
drag_vertex "$X" "$Y" 60 -30
wait_state undo 1 10
xdotool mousemove --window "$WIN" 820 120
press k
wait_state anim_keys 1 10
# A second key at 0.5 s with another pose; the project is saved there (a regression: reopening it
# put the 0.5 s pose into the key at 0 s).
for _ in $(seq 12); do xdotool key Right; sleep 0.05; done
wait_state anim_time 0.500 10
read -r V X Y _ <<< "$(state target_vertex)"
drag_vertex "$X" "$Y" -40 30
xdotool mousemove --window "$WIN" 820 120
press k
wait_state anim_keys 2 10
wait_state project_dirty 1 10
press ctrl+shift+s
wait_state dialog project 10
press ctrl+a
xdotool type --delay 8 "$PROJECT"
press Return
wait_file "$PROJECT" 10
wait_state dialog none 10
wait_state project_dirty 0 10
[[ "$(state project)" == session.cagekit ]] || fail "the project is '$(state project)'"
CAGE=$(state cage_hash) POSE=$(state pose_hash) KEYS=$(state anim_keys) PARAMS=$(state params) ANIM=$(state anim_hash)
snap 1-saved
press ctrl+q   # nothing unsaved: no question
wait_quit
PID=

echo "open the project in a fresh editor: the same cage, pose, keys and settings"
start_editor "$PROJECT"
ready
wait_state project session.cagekit 20
[[ "$(state cage_hash)" == "$CAGE" ]] || fail "the cage came back as $(state cage_hash), not $CAGE"
[[ "$(state pose_hash)" == "$POSE" ]] || fail "the pose came back as $(state pose_hash), not $POSE"
[[ "$(state anim_keys)" == "$KEYS" ]] || fail "$(state anim_keys) keys came back, not $KEYS"
sleep 0.5
[[ "$(state anim_hash)" == "$ANIM" ]] || fail "the keys came back changed ($(state anim_key_times))"
[[ "$(state anim_time)" == 0.500 ]] || fail "the time came back as $(state anim_time), not 0.500"
[[ "$(state params)" == "$PARAMS" ]] || fail "the settings came back as '$(state params)', not '$PARAMS'"
[[ "$(state project_dirty)" == 0 ]] || fail "a project just opened has unsaved changes"
[[ "$(state cage_edited)" == 1 ]] || fail "the pose did not come back off rest"
snap 2-reopened
press ctrl+q
wait_quit
PID=

echo "the model changed after saving: opening the project says so"
echo "# changed after the project was saved" >> "$COPY"
start_editor "$PROJECT"
ready
wait_state project session.cagekit 20
[[ "$(state model_warning)" == *"changed since the project was saved"* ]] ||
  fail "the changed model was not reported: '$(state model_warning)'"
press ctrl+q
wait_quit
PID=

echo "unsaved work, then the editor killed: the next start offers it, and Restore brings it back"
export CAGEKIT_AUTOSAVE_SECONDS=1
start_editor "$PROJECT"
ready
press Tab
wait_state deform_mode 1 10
read -r V X Y _ <<< "$(state target_vertex)"
drag_vertex "$X" "$Y" -50 40
wait_state project_dirty 1 10
DRAGGED=$(state pose_hash)
sleep 2.5  # an autosave is due every second
[[ -s "$XDG_CONFIG_HOME/cagekit/autosave.cagekit" ]] || fail "no autosave was written"
kill -9 "$PID"
wait "$PID" 2>/dev/null || true
PID=
start_editor "$COPY"
wait_state dialog restore 30
snap 3-restore-offered
press Return
wait_state dialog none 10
for _ in $(seq 200); do [[ "$(state pose_hash)" == "$DRAGGED" && "$(state bind)" == ready ]] && break; sleep 0.1; done
[[ "$(state pose_hash)" == "$DRAGGED" ]] || fail "the restored pose is $(state pose_hash), not the dragged $DRAGGED"
[[ "$(state project_dirty)" == 1 ]] || fail "restored work is shown as saved"
press ctrl+q
wait_state dialog discard 10
press Return
wait_quit
PID=
echo "PASS"
