#!/usr/bin/env bash
# Issue 26 in the editor: the Cage section's symmetry choice regenerates a symmetric cage, which
# turns mirrored editing on across its own plane with every vertex paired; the plane is a layer.
# usage: symmetry_test.sh EDITOR MODEL [WORKDIR]   (MODEL: cow.off, a symmetric model)
set -euo pipefail

EDITOR=$1 MODEL=$2
WORK=${3:-$(mktemp -d /tmp/cagekit-symmetry-test.XXXXXX)}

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
[[ "$(state symmetric_cage)" == "0 0 0" ]] || fail "the default cage is symmetric already: $(state symmetric_cage)"

echo "symmetry: auto (the combo's first item)"
read -r SX SY <<< "$(state symmetry)"
click_at "$SX" "$SY"
f=$(state frame); sleep 0.2; wait_frames "$f" 3
click_at "$SX" $(( SY + 24 ))
f=$(state frame); sleep 0.3; wait_frames "$f" 3
wait_state status ready 90
read -r SYM PAIRS ON <<< "$(state symmetric_cage)"
[[ "$SYM" == 1 ]] || fail "no symmetric cage after choosing auto: $(state symmetric_cage)"
echo "symmetric cage: $PAIRS pairs, $ON on the plane"
wait_state mirror_unmatched 0 20
[[ -n "$(state mirror_plane)" ]] || fail "mirrored editing is not on"
read -r LX LY <<< "$(state symmetry_plane_layer)"
[[ -n "$LX" ]] || fail "no symmetry plane layer"
click_at "$LX" "$LY"
f=$(state frame); sleep 0.2; wait_frames "$f" 3
snap symmetric
press ctrl+q
wait_quit
PID=
echo "symmetry test passed"
