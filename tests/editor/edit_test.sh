#!/usr/bin/env bash
# Edit mode (issue 24), driven by real X input under Xvfb: E enters edit mode at rest; a cage
# vertex moved into the model (typed grabs to the model's centre) makes the live check fail with
# a count, undo makes it pass again; a shift+clicked edge is split (W); with mirroring on
# (Shift+M: the cow's own plane) a move of a vertex moves its mirror partner by the mirror image of
# its motion, and one undo takes both back; E leaves edit mode
# and binds the edited cage (one vertex more); a drag in deform mode poses it; an edge of the
# posed cage split (W) leaves the deformed model where it was, and equals `cagekit-cli deform`
# with the editor's rest and posed cages; Ctrl+E exports the edited cage, which `cagekit-cli
# evaluate` passes.
# usage: edit_test.sh EDITOR CLI MODEL [WORKDIR]
# CAGEKIT_TEST_SNAPSHOTS=1 saves the screen after each step into WORKDIR.
set -euo pipefail

EDITOR=$1 CLI=$2 MODEL=$3
WORK=${4:-$(mktemp -d /tmp/cagekit-edit-test.XXXXXX)}

if [[ -z "${CAGEKIT_IN_XVFB:-}" ]]; then
  export CAGEKIT_IN_XVFB=1 LIBGL_ALWAYS_SOFTWARE=1
  mkdir -p "$WORK"
  exec timeout 150 "$(dirname "$0")/with_xvfb.sh" 1280x1000 "$WORK/xvfb.log" "$0" "$EDITOR" "$CLI" "$MODEL" "$WORK"
fi

mkdir -p "$WORK"
export XDG_CONFIG_HOME="$WORK/config"
rm -f "$XDG_CONFIG_HOME/cagekit/preferences.txt"
STATE="$WORK/ui-state.txt" LOG="$WORK/editor.log" CAGE="$WORK/edited-cage.obj"
rm -f "$STATE" "$CAGE" "$WORK"/step-*.png
MODEL=$(realpath "$MODEL")
PID=

source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# A typed grab: G, the axis, the signed value $2 typed key by key, Enter.
typed_grab() {
  press g
  wait_state tool grab 10
  press "$1"
  local v=$2 i c
  for (( i = 0; i < ${#v}; ++i )); do
    c=${v:i:1}
    case "$c" in
      -) press minus ;;
      .) press period ;;
      *) press "$c" ;;
    esac
  done
  press Return
  wait_state tool none 10
}
# Shift+clicks a neighbour of the one selected vertex: the two vertices of an edge are selected.
select_neighbour() {
  read -r NB NX NY <<< "$(state selected_neighbour)"
  [[ -n "${NY:-}" ]] || fail "no neighbour of the selected vertex on screen"
  xdotool mousemove --window "$WIN" "$NX" "$NY"; sleep 0.15
  xdotool keydown shift; sleep 0.05
  xdotool mousedown 1; sleep 0.1; xdotool mouseup 1; sleep 0.1
  xdotool keyup shift
  wait_state selected 2 10
}
# Waits until the live check has run on the latest edit.
checked() { sleep 0.2; wait_state validity_stale 0 10; }

"$EDITOR" "$MODEL" --ui-state "$STATE" --size 1280x1000 >"$LOG" 2>&1 &
PID=$!
WIN=$(timeout 20 xdotool search --sync --name '^cagekit' | head -1) || fail "no editor window"
xdotool mousemove --window "$WIN" 820 120
wait_state status ready 40
wait_state bind ready 30

echo "E: edit mode at rest; the generated cage passes the live check"
press e
wait_state mode edit 10
checked
[[ "$(state validity)" == valid ]] || fail "the generated cage fails the live check: $(state validity)"
N=$(state cage_vertices)

echo "select a vertex and move it to the model's centre (typed grabs): the check fails, with a count"
read -r V X Y _ <<< "$(state target_vertex)"
click_at "$X" "$Y"
wait_state selected 1 10
read -r PX PY PZ <<< "$(state selected_position)"
read -r CX CY CZ <<< "$(state model_center)"
xdotool mousemove --window "$WIN" 820 120
for axis in x y z; do
  D=$(python3 -c "import sys; p = dict(x=($PX, $CX), y=($PY, $CY), z=($PZ, $CZ))[sys.argv[1]]; print('%.4f' % (p[1] - p[0]))" "$axis")
  typed_grab "$axis" "$D"
done
wait_state undo 3 10
checked
VAL=$(state validity)
[[ "$VAL" == *"model vert"*"outside"* ]] || fail "a cage vertex at the model's centre: the check says '$VAL'"
(( $(state offending_faces) > 0 )) || fail "no offending face shown for a vertex inside the model"
[[ "$(state mode)" == edit && "$(state bind)" == ready ]] || fail "the edit left edit mode"
snap 1-vertex-inside

echo "undo the three moves: the check passes again"
for _ in 1 2 3; do press ctrl+z; done
wait_state undo 0 10
checked
[[ "$(state validity)" == valid ]] || fail "after undo the check says '$(state validity)'"
[[ "$(state selected_position)" == "$PX $PY $PZ" ]] || fail "undo did not put the vertex back"

echo "shift+click a neighbour, W: the edge is split, the cage still passes"
select_neighbour
xdotool mousemove --window "$WIN" 820 120
press w
wait_state cage_vertices $(( N + 1 )) 10
checked
[[ "$(state validity)" == valid ]] || fail "the split cage fails: $(state validity)"
snap 2-split

echo "Shift+M mirror on; a vertex with a partner moved: the partner moves to its mirror image"
press shift+m
wait_state mirror 1 10
read -r M MX MY <<< "$(state mirrored_vertex)"
[[ -n "${MY:-}" ]] || fail "no cage vertex with a mirror partner on screen"
click_at "$MX" "$MY"
wait_state selected 1 10
wait_state selected_vertex "$M" 10
read -r AX AY AZ <<< "$(state selected_position)"
read -r Q BX BY BZ <<< "$(state partner_position)"
# Outward (away from the model's centre) along the axis in the mirror plane that points most so,
# 1% of the model's size.
read -r NX NY NZ _ <<< "$(state mirror_plane)"
read -r AXIS D <<< "$(python3 -c "
n = ($NX, $NY, $NZ); p = ($AX, $AY, $AZ); c = ($CX, $CY, $CZ)
k = max((i for i in range(3) if abs(n[i]) < 0.5), key=lambda i: abs(p[i] - c[i]))
print('xyz'[k], '%.4f' % (0.01 if p[k] > c[k] else -0.01))")"
xdotool mousemove --window "$WIN" 820 120
typed_grab "$AXIS" "$D"
checked
read -r AX2 AY2 AZ2 <<< "$(state selected_position)"
P2=$(awk -v q="$Q" '$1 == "partner_position" && $2 == q { print $3, $4, $5 }' "$STATE")
[[ -n "$P2" ]] || fail "the moved vertex lost its mirror partner $Q"
# The cow is symmetric: the plane is its own (not quite a world axis'); the partner moves by the
# mirror image of the vertex's motion.
python3 - "$AX" "$AY" "$AZ" "$AX2" "$AY2" "$AZ2" "$BX" "$BY" "$BZ" $P2 "$NX" "$NY" "$NZ" <<'PY' || fail "the partner did not follow the mirrored move"
import sys
ax, ay, az, ax2, ay2, az2, bx, by, bz, bx2, by2, bz2, nx, ny, nz = map(float, sys.argv[1:])
m = (ax2 - ax, ay2 - ay, az2 - az)
moved = max(abs(v) for v in m)
dot = m[0] * nx + m[1] * ny + m[2] * nz
image = (m[0] - 2 * dot * nx, m[1] - 2 * dot * ny, m[2] - 2 * dot * nz)
got = (bx2 - bx, by2 - by, bz2 - bz)
err = max(abs(a - b) for a, b in zip(image, got))
print(f"moved by ({m[0]:+.4f}, {m[1]:+.4f}, {m[2]:+.4f}); the partner by ({got[0]:+.4f}, {got[1]:+.4f}, {got[2]:+.4f}), its image off by {err:.1e}")
sys.exit(0 if moved > 1e-3 and err < 1e-6 else 1)
PY
snap 3-mirrored
echo "Ctrl+Z takes the mirrored move back, both vertices at once"
press ctrl+z
checked
[[ "$(state selected_position)" == "$AX $AY $AZ" ]] || fail "undo left the vertex at $(state selected_position)"
[[ "$(awk -v q="$Q" '$1 == "partner_position" && $2 == q { print $3, $4, $5 }' "$STATE")" == "$BX $BY $BZ" ]] ||
  fail "undo left the partner moved"
[[ "$(state validity)" == valid ]] || fail "after undo the check says '$(state validity)'"
xdotool mousemove --window "$WIN" 820 120
press shift+m
wait_state mirror 0 10

echo "E: leave edit mode; the edited cage is bound (one vertex more)"
press e
wait_state mode deform 10
wait_state bind ready 30
[[ "$(state bound_vertices)" == $(( N + 1 )) ]] || fail "bound $(state bound_vertices) vertices, not $(( N + 1 ))"

echo "drag a cage vertex in deform mode"
U=$(state undo)
read -r V X Y _ <<< "$(state target_vertex)"
drag_vertex "$X" "$Y" 40 -25
wait_state undo $(( U + 1 )) 10
snap 4-deformed

# Bug 4 of issue 25: F framed the rest model, and a stretched cage ran off the screen.
echo "the whole cage scaled 4x along X runs off the screen; F frames the deformed model and the cage"
xdotool mousemove --window "$WIN" 820 120
press a
wait_state selected $(( N + 1 )) 10
U=$(state undo)
press s
wait_state tool scale 10
press x; press 4; press Return
wait_state tool none 10
wait_state undo $(( U + 1 )) 10
(( $(state cage_off_screen) > 0 )) || fail "a cage scaled 4x along X still fits the view: the test shows nothing"
press f
sleep 0.3
[[ "$(state cage_off_screen)" == 0 ]] || fail "after F, $(state cage_off_screen) cage vertices are off the screen"
press ctrl+z
wait_state undo "$U" 10
press a

echo "a topology edit of the posed cage: split an edge in deform mode; the deformed model does not move"
export_file() {  # $1: the export's keys, $2: the path
  press "$1"
  wait_state dialog export 10
  press ctrl+a
  xdotool type --delay 8 "$2"
  sleep 0.1
  press Return
  wait_file "$2" 10
  wait_state dialog none 10
}
BEFORE="$WORK/posed-before.obj" AFTER="$WORK/posed-after.obj" POSED="$WORK/posed-cage.obj" CLIOUT="$WORK/cli-deformed.obj"
rm -f "$BEFORE" "$AFTER" "$POSED" "$CLIOUT"
export_file ctrl+shift+e "$BEFORE"
read -r V X Y _ <<< "$(state target_vertex)"
click_at "$X" "$Y"
wait_state selected 1 10
select_neighbour
xdotool mousemove --window "$WIN" 820 120
press w
wait_state bind ready 30
wait_state bound_vertices $(( N + 2 )) 10
export_file ctrl+shift+e "$AFTER"
export_file ctrl+alt+e "$POSED"

echo "Ctrl+E exports the edited rest cage; the notice says every check passes"
export_file ctrl+e "$CAGE"
[[ "$(state notice)" == *"every check passes"* ]] || fail "the export notice: $(state notice)"
snap 5-split-posed
press ctrl+q
wait_state dialog discard 10
press Return
wait_quit
PID=

"$CLI" evaluate "$MODEL" "$CAGE" || fail "cagekit-cli evaluate refuses the exported cage"
V=$(grep -c '^v ' "$CAGE")
(( V == N + 2 )) || fail "the exported cage has $V vertices, not $(( N + 2 ))"
"$CLI" deform "$MODEL" "$CAGE" "$POSED" -o "$CLIOUT" || fail "cagekit-cli deform refuses the editor's rest and posed cages"
python3 - "$MODEL" "$BEFORE" "$AFTER" "$CLIOUT" <<'PY' || fail "the split moved the deformed model, or the CLI disagrees"
import sys
def obj(path): return [tuple(map(float, l.split()[1:4])) for l in open(path) if l.startswith("v ")]
def off(path):
    words = [w for l in open(path) for w in l.split("#")[0].split()]
    n = int(words[1]); return [tuple(map(float, words[4 + 3 * i: 7 + 3 * i])) for i in range(n)]
model, before, after, cli = off(sys.argv[1]), obj(sys.argv[2]), obj(sys.argv[3]), obj(sys.argv[4])
lo = [min(p[k] for p in model) for k in range(3)]; hi = [max(p[k] for p in model) for k in range(3)]
diag = sum((h - l) ** 2 for h, l in zip(hi, lo)) ** 0.5
far = lambda a, b: max(sum((x - y) ** 2 for x, y in zip(p, q)) ** 0.5 for p, q in zip(a, b)) / diag
moved = far(model, before)
print(f"posed model vs rest {moved:.2e} diag; after the split vs before {far(before, after):.2e}; editor vs CLI {far(after, cli):.2e}")
sys.exit(0 if moved > 1e-3 and far(before, after) < 1e-6 and far(after, cli) < 1e-6 else 1)
PY
echo "PASS"
