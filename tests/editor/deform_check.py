#!/usr/bin/env python3
"""Checks the deformed models the editor exported in deform_test.sh (plain Python, no numpy).

usage: deform_check.py REST.obj MOVED.obj UNDONE.obj CX CY CZ RX RY RZ UX UY UZ DX DY [MODEL.off|.obj]

REST, MOVED and UNDONE are the deformed model exported at rest, after dragging the cage vertex
at (CX, CY, CZ) by (DX, DY) window pixels (y down) in a view with right vector R and up vector U,
and after undoing that drag. Passes when model vertices near the cage vertex moved along the
drag, distant ones barely moved, and UNDONE is REST within 1e-4 of the bounding-box diagonal;
with MODEL (the file the editor opened), REST and UNDONE are also MODEL within 1e-4 (the bound
cage at rest reproduces the model).
"""
import math
import sys


def read_obj(path):
    pts = []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                x, y, z = line.split()[1:4]
                pts.append((float(x), float(y), float(z)))
    if not pts:
        sys.exit(f"FAIL: {path} has no vertices")
    return pts


def read_off(path):
    words = []
    with open(path) as f:
        for line in f:
            words += line.split("#", 1)[0].split()
    if not words or not words[0].endswith("OFF"):
        sys.exit(f"FAIL: {path} is not an OFF file")
    nv = int(words[1])
    w = words[4:4 + 3 * nv]
    return [(float(w[3 * i]), float(w[3 * i + 1]), float(w[3 * i + 2])) for i in range(nv)]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def main():
    if len(sys.argv) not in (15, 16):
        sys.exit(__doc__)
    rest, moved, undone = (read_obj(p) for p in sys.argv[1:4])
    c = tuple(map(float, sys.argv[4:7]))
    right = tuple(map(float, sys.argv[7:10]))
    up = tuple(map(float, sys.argv[10:13]))
    dx, dy = map(float, sys.argv[13:15])
    if not (len(rest) == len(moved) == len(undone)):
        sys.exit(f"FAIL: vertex counts differ: {len(rest)}, {len(moved)}, {len(undone)}")
    lo = [min(p[k] for p in rest) for k in range(3)]
    hi = [max(p[k] for p in rest) for k in range(3)]
    diag = norm(sub(hi, lo))
    drag = tuple(dx * right[k] - dy * up[k] for k in range(3))  # window y points down
    drag = tuple(v / norm(drag) for v in drag)

    disp = [sub(m, r) for m, r in zip(moved, rest)]
    order = sorted(range(len(rest)), key=lambda i: norm(sub(rest[i], c)))
    n_near = max(10, len(rest) // 100)
    near, far = order[:n_near], order[len(order) // 2:]
    near_along = [dot(disp[i], drag) for i in near]
    near_cos = [dot(disp[i], drag) / max(norm(disp[i]), 1e-30) for i in near]
    mean_near = sum(norm(disp[i]) for i in near) / len(near)
    mean_along = sum(near_along) / len(near)
    aligned = sum(1 for v in near_cos if v > 0.7) / len(near)
    far_max = max(norm(disp[i]) for i in far)
    far_mean = sum(norm(disp[i]) for i in far) / len(far)
    back = max(norm(sub(u, r)) for u, r in zip(undone, rest))
    print(f"diagonal {diag:.4g}; near ({len(near)} vertices): mean displacement {mean_near / diag:.4g} diag, "
          f"along the drag {mean_along / diag:.4g} diag, {100 * aligned:.0f}% within 45 deg of it; "
          f"far half: mean {far_mean / diag:.3g}, max {far_max / diag:.3g} diag; after undo: max {back / diag:.3g} diag")
    failures = []
    if mean_along < 0.01 * diag:
        failures.append("vertices near the dragged cage vertex did not move along the drag")
    if aligned < 0.9:
        failures.append("near vertices moved in other directions than the drag")
    if far_mean > 0.05 * mean_near or far_max > 0.3 * mean_near:
        failures.append("distant vertices moved too much")
    if back > 1e-4 * diag:
        failures.append(f"after undo the model is {back / diag:.3g} diagonals from rest (limit 1e-4)")
    if len(sys.argv) == 16:
        path = sys.argv[15]
        model = read_off(path) if path.lower().endswith(".off") else read_obj(path)
        if len(model) != len(rest):
            failures.append(f"{path} has {len(model)} vertices, the exported model {len(rest)}")
        else:
            err = max(max(norm(sub(r, m)), norm(sub(u, m))) for r, u, m in zip(rest, undone, model))
            print(f"at rest vs the input model: max {err / diag:.3g} diag")
            if err > 1e-4 * diag:
                failures.append(f"at rest the model is {err / diag:.3g} diagonals from the input (limit 1e-4)")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
