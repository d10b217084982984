#!/usr/bin/env bash
# The cage animation in the editor, driven by real X input events under Xvfb (issue 17): deform
# mode, K inserts a key at 0 s; the time slider dragged to 1 s, a cage vertex dragged and K
# again (two keys); scrubbing back shows the rest pose; Space plays and pauses; Export .glb and
# Export frames write the files. Then checks that the .glb is a glTF binary and that the first
# and last frames are the model at rest and moved.
# usage: animation_test.sh EDITOR MODEL [WORKDIR]
# CAGEKIT_TEST_SNAPSHOTS=1 saves the screen after each step into WORKDIR.
set -euo pipefail

EDITOR=$1 MODEL=$2
WORK=${3:-$(mktemp -d /tmp/cagekit-animation-test.XXXXXX)}

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 150 "$(dirname "$0")/with_xvfb.sh" 1280x1000 "$WORK/xvfb.log" "$0" "$EDITOR" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
rm -f "$XDG_CONFIG_HOME/cagekit/preferences.txt"
STATE="$WORK/ui-state.txt" LOG="$WORK/editor.log" BASE="$WORK/anim"
rm -rf "$STATE" "$BASE.glb" "$BASE.json" "${BASE}_frames" "$WORK"/step-*.png
MODEL=$(realpath "$MODEL")
PID=

source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# Drags the time slider's grab from its position for time $1 to time $2 (seconds, of a 2 s line).
scrub() {
  read -r SX SY <<< "$(state anim_slider)"
  read -r EX _ <<< "$(state anim_slider_end)"
  local from=$(( SX + 5 + (EX - SX - 10) * $1 / 200 )) to=$(( SX + 5 + (EX - SX - 10) * $2 / 200 ))
  xdotool mousemove --window "$WIN" "$from" "$SY"; sleep 0.15
  xdotool mousedown 1
  for i in 1 2 3 4; do xdotool mousemove --window "$WIN" $(( from + (to - from) * i / 4 )) "$SY"; sleep 0.1; done
  xdotool mouseup 1; sleep 0.2
}

"$EDITOR" "$MODEL" --ui-state "$STATE" --size 1280x1000 >"$LOG" 2>&1 &
PID=$!
WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
xdotool mousemove --window "$WIN" 820 120
wait_state status ready 40
wait_state bind ready 30
press Tab
wait_state deform_mode 1 10
# The Animation section is at the side panel's end: scroll the panel down (wheel over it).
xdotool mousemove --window "$WIN" 150 500
for _ in $(seq 15); do xdotool click 5; sleep 0.03; done
sleep 0.3

echo "K: a key of the rest pose at 0 s"
xdotool mousemove --window "$WIN" 820 120
press k
wait_state anim_keys 1 10

echo "time to 1 s (drag the slider), drag a cage vertex, K: a second key"
scrub 0 100
T=$(state anim_time)
python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - 1.0) < 0.1 else 1)" "$T" || fail "the slider drag set the time to $T, not about 1 s"
read -r V X Y _ <<< "$(state target_vertex)"
drag_vertex "$X" "$Y" 70 -35
wait_state undo 1 10
xdotool mousemove --window "$WIN" 820 120
press k
wait_state anim_keys 2 10
snap 1-two-keys

echo "drag the first key's tick to about 0.5 s: the key moves (an undo step); Ctrl+Z puts it back"
[[ "$(state anim_key_times)" == "0.000 1.000" ]] || fail "the keys are at $(state anim_key_times)"
read -r KX KY <<< "$(state anim_tick_0)"
read -r SX _ <<< "$(state anim_slider)"
read -r EX _ <<< "$(state anim_slider_end)"
TO=$(( SX + 5 + (EX - SX - 10) / 4 ))  # 0.5 s of a 2 s line
# Each step waits for frames: under load a press in the frame of the move missed the tick.
xdotool mousemove --window "$WIN" "$KX" "$KY"
f=$(state frame); sleep 0.05; wait_frames "$f" 2
xdotool mousedown 1
f=$(state frame); sleep 0.05; wait_frames "$f" 2
for i in 1 2 3 4; do
  xdotool mousemove --window "$WIN" $(( KX + (TO - KX) * i / 4 )) "$KY"
  f=$(state frame); sleep 0.03; wait_frames "$f" 1
done
xdotool mouseup 1
f=$(state frame); sleep 0.05; wait_frames "$f" 2
read -r K0 K1 <<< "$(state anim_key_times)"
python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - 0.5) < 0.1 and sys.argv[2] == '1.000' else 1)" "$K0" "$K1" ||
  fail "dragging the first tick to 0.5 s left the keys at $(state anim_key_times)"
xdotool mousemove --window "$WIN" 820 120
press ctrl+z
wait_state anim_key_times "0.000 1.000" 10

echo "scrub back to 0: the cage is at rest again (nothing counts as an edit)"
scrub 100 0
wait_state anim_time 0.000 10

echo "undo (Ctrl+Z) takes the second key back and the time to it; redo (Ctrl+Shift+Z) restores it"
xdotool mousemove --window "$WIN" 820 120
press ctrl+z
wait_state anim_keys 1 10
wait_state anim_time 1.000 10
press ctrl+shift+z
wait_state anim_keys 2 10

echo "Space plays, Space pauses"
xdotool mousemove --window "$WIN" 820 120
press space
wait_state anim_playing 1 10
sleep 0.5
press space
wait_state anim_playing 0 10

echo "type the file name, Export .glb, Export frames"
read -r FX FY <<< "$(state anim_file)"
click_at "$FX" "$FY"; sleep 0.2
wait_state text_input 1 10
press ctrl+a
xdotool type --delay 8 "$BASE"
press Return
sleep 0.2
read -r GX GY <<< "$(state anim_glb)"
click_at "$GX" "$GY"; sleep 0.2
wait_file "$BASE.glb" 20
read -r OX OY <<< "$(state anim_frames)"
click_at "$OX" "$OY"; sleep 0.2
for _ in $(seq 100); do [[ -e "${BASE}_frames/frame_0024.obj" ]] && break; sleep 0.1; done
snap 2-exported

echo "bug 1 (issue 25): the cage at rest on the first key, keys not saved: Ctrl+Q asks, naming the animation"
xdotool mousemove --window "$WIN" 820 120
press Down; press Down
wait_state anim_time 0.000 10
wait_state cage_edited 0 10
wait_state anim_unsaved 1 10
press ctrl+q
wait_state dialog discard 10
snap 3-discard-keys
press Escape   # keep editing: nothing lost
wait_state dialog none 10
wait_state anim_keys 2 10
echo "Ctrl+Q again, 'Save animation, then go on': the keys are saved, then the editor quits"
press ctrl+q
wait_state dialog discard 10
read -r SVX SVY <<< "$(state discard_save)"
[[ -n "$SVX" ]] || fail "the discard dialog offers no Save of the animation"
click_at "$SVX" "$SVY"
wait_quit
PID=
python3 - "$BASE.json" <<'PY' || fail "$BASE.json does not hold the two keys"
import json, sys
a = json.load(open(sys.argv[1]))
sys.exit(0 if len(a["keys"]) == 2 else 1)
PY

[[ "$(head -c 4 "$BASE.glb")" == glTF ]] || fail "$BASE.glb is not a glTF binary"
N=$(ls "${BASE}_frames" | wc -l)
(( N == 25 )) || fail "the frames folder has $N files, not 25 (0 to 1 s at 24 fps)"
python3 - "$MODEL" "${BASE}_frames/frame_0000.obj" "${BASE}_frames/frame_0024.obj" <<'PY' || fail "the frames are not the rest and the moved model"
import sys
def obj(path):
    return [tuple(map(float, l.split()[1:4])) for l in open(path) if l.startswith("v ")]
def off(path):
    words = [w for l in open(path) for w in l.split("#")[0].split()]
    n = int(words[1]); return [tuple(map(float, words[4 + 3 * i: 7 + 3 * i])) for i in range(n)]
model, first, last = off(sys.argv[1]), obj(sys.argv[2]), obj(sys.argv[3])
lo = [min(p[k] for p in model) for k in range(3)]; hi = [max(p[k] for p in model) for k in range(3)]
diag = sum((h - l) ** 2 for h, l in zip(hi, lo)) ** 0.5
d0 = max(sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5 for p, q in zip(model, first)) / diag
d1 = max(sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5 for p, q in zip(model, last)) / diag
print(f"frame 0 vs the model: {d0:.2e} diag; frame 24: {d1:.2e} diag")
sys.exit(0 if d0 < 1e-4 and d1 > 1e-3 else 1)
PY
echo "PASS"
