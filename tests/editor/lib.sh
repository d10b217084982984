# Shared by the editor tests: failure report, ui-state polling, key presses, a vertex drag, the
# deformed-model export. Expects STATE, LOG, PID (empty until the editor runs) and, for the mouse,
# WIN to be set by the caller.

fail() {
  echo "FAIL: $*" >&2
  echo "--- ui state:" >&2; cat "$STATE" >&2 || true
  echo "--- editor log:" >&2; cat "$LOG" >&2 || true
  if [[ -n "${XVFB_PID:-}" ]]; then
    if kill -0 "$XVFB_PID" 2>/dev/null; then echo "--- X server $DISPLAY (pid $XVFB_PID) is running" >&2
    else echo "--- X server $DISPLAY (pid $XVFB_PID) has exited" >&2; fi
    echo "--- X server log:" >&2; tail -n 40 "$XVFB_LOG" >&2 || true
  fi
  [[ -n "$PID" ]] && kill "$PID" 2>/dev/null || true
  exit 1
}
# A failed xdotool call (no X server to talk to, say) ends the test with the full report.
xdotool() { command xdotool "$@" || fail "xdotool $* failed (status $?)"; }
snap() { if [[ -n "${CAGEKIT_TEST_SNAPSHOTS:-}" ]]; then import -window root "$WORK/step-$1.png"; fi; }
state() { awk -v k="$1" '$1 == k { $1 = ""; sub(/^ /, ""); print; exit }' "$STATE" 2>/dev/null || true; }
# Waits (up to $3 s) until the ui-state line $1 reads $2.
wait_state() {
  local deadline=$((SECONDS + ${3:-30}))
  while (( SECONDS < deadline )); do
    [[ "$(state "$1")" == "$2" ]] && return 0
    kill -0 "$PID" 2>/dev/null || fail "the editor died"
    sleep 0.05
  done
  fail "ui state '$1' never became '$2' (it is '$(state "$1")')"
}
wait_file() {
  local deadline=$((SECONDS + ${2:-20}))
  while (( SECONDS < deadline )); do [[ -s "$1" ]] && return 0; sleep 0.05; done
  fail "$1 was never written"
}
# Waits until the editor has drawn $2 frames after frame $1 (its ui-state says which frame it is
# on), or has quit.
wait_frames() {
  local deadline=$((SECONDS + 10)) f
  while (( SECONDS < deadline )); do
    f=$(state frame)
    [[ -n "$f" && -n "$1" ]] && (( f >= $1 + $2 )) && return 0
    [[ -z "$1" ]] && { sleep 0.1; return 0; }  # no frame count yet: a fixed wait
    [[ -n "$PID" ]] && ! kill -0 "$PID" 2>/dev/null && return 0  # it quit (the key was Ctrl+Q)
    sleep 0.02
  done
  fail "the editor drew no frame for 10 s"
}
# A key held until the editor has drawn two frames with it down, then released the same way, as
# a person would: Dear ImGui 1.86 samples key state once a frame, so a press shorter than a frame
# (software-rendered frames take tens of milliseconds, more when the machine is busy) is lost.
press() {
  local f
  f=$(state frame)
  xdotool keydown $(echo "$1" | tr + ' ')
  sleep 0.05
  wait_frames "$f" 2
  f=$(state frame)
  xdotool keyup $(echo "$1" | tr + ' ' | awk '{for (i = NF; i > 0; --i) printf "%s ", $i}')
  sleep 0.05
  wait_frames "$f" 2
}
# Exports the deformed model through its dialog (Ctrl+Shift+E) to $1.
export_deformed() {
  press ctrl+shift+e
  wait_state dialog export 10
  press ctrl+a
  xdotool type --delay 8 "$1"
  sleep 0.1
  press Return
  wait_file "$1" 10
  wait_state dialog none 10
}
# A left-button drag from ($1, $2) by ($3, $4) window pixels in 7 steps (a cage vertex's drag).
# The press and the first move are separate, each after the editor drew frames: a move sent with
# the press once missed the vertex and started a box selection, and under load a press in the
# frame of a move landed where the mouse had been (the animation test's drag after a scrub made
# two edits).
drag_vertex() {
  local x=$1 y=$2 dx=$3 dy=$4 i f
  xdotool mousemove --window "$WIN" "$x" "$y"
  f=$(state frame); sleep 0.15; wait_frames "$f" 2
  xdotool mousedown 1
  f=$(state frame); sleep 0.05; wait_frames "$f" 2
  for i in 1 2 3 4 5 6 7; do
    xdotool mousemove --window "$WIN" $(( x + dx * i / 7 )) $(( y + dy * i / 7 )); sleep 0.1
  done
  f=$(state frame); sleep 0.2; wait_frames "$f" 2
  xdotool mouseup 1
}
# A left click at ($1, $2) window pixels.
click_at() {
  xdotool mousemove --window "$WIN" "$1" "$2"; sleep 0.15
  xdotool mousedown 1; sleep 0.1; xdotool mouseup 1
}
# Waits (5 s) for the editor to exit after a quit; fails if it does not.
wait_quit() {
  for _ in $(seq 100); do kill -0 "$PID" 2>/dev/null || break; sleep 0.05; done
  kill -0 "$PID" 2>/dev/null && fail "the editor did not quit"
  return 0
}
# A test starts without an earlier session's autosave: a run that failed (its editor killed)
# left one, and the next run met the restore offer instead of its first key.
if [[ -n "${XDG_CONFIG_HOME:-}" ]]; then rm -f "$XDG_CONFIG_HOME/cagekit/autosave.json" "$XDG_CONFIG_HOME/cagekit/autosave.cagekit"; fi
