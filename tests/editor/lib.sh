# Shared by the editor tests: failure report, ui-state polling and key presses.
# Expects STATE, LOG and PID to be set by the caller (PID may stay empty until the editor runs).

fail() {
  echo "FAIL: $*" >&2
  echo "--- ui state:" >&2; cat "$STATE" >&2 || true
  echo "--- editor log:" >&2; cat "$LOG" >&2 || true
  [[ -n "$PID" ]] && kill "$PID" 2>/dev/null || true
  exit 1
}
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
