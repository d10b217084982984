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
# A key held for 80 ms, as a person would: Dear ImGui 1.86 samples key state once a frame, and
# software-rendered frames take tens of milliseconds.
press() {
  xdotool keydown $(echo "$1" | tr + ' ')
  sleep 0.08
  xdotool keyup $(echo "$1" | tr + ' ' | awk '{for (i = NF; i > 0; --i) printf "%s ", $i}')
  sleep 0.08
}
