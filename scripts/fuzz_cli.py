#!/usr/bin/env python3
"""A black-box mutation fuzzer of the whole CLI (issue 29): mutated copies of real models in every
format (OFF, OBJ, ASCII and binary PLY, ASCII and binary STL) and of a cage go through
`generate`, `evaluate` and `deform` under a time limit. An input is kept when the run crashes
(a signal, an exit status other than 0, 1, 2 or 3), hangs (past the limit), or writes a cage that
`evaluate` does not pass, or writes anything on exit 1 or 2.

usage: fuzz_cli.py CLI MODEL SECONDS OUT_DIR   (scripts/fuzz_cli.sh wraps it)

The mutator is our own (no dependency): bit flips, byte runs replaced, inserted, deleted or
duplicated, the file cut short, and for text formats numbers replaced by extreme ones (2e38, 1e300,
-0, 1e-320, huge integers, nan, inf) or tokens swapped, for binary ones aligned floats and
integers replaced by extreme ones. Deterministic for a seed (--seed)."""
import argparse
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile
import time

EXTREME = [b"2e38", b"-2e38", b"1e300", b"1e150", b"1e149", b"-0", b"0", b"1e-320", b"1e-300", b"nan", b"inf",
           b"-inf", b"4294967296", b"99999999999999999999", b"-1", b"3.4028235e38", b"1e10", b"0.5"]


def read_off(path):
    words = [w for line in open(path) for w in line.split("#")[0].split()]
    nv, nf = int(words[1]), int(words[2])
    v = [tuple(map(float, words[4 + 3 * i: 7 + 3 * i])) for i in range(nv)]
    rest, f, at = words[4 + 3 * nv:], [], 0
    for _ in range(nf):
        n = int(rest[at])
        f.append(tuple(map(int, rest[at + 1: at + 1 + n])))
        at += 1 + n
    return v, f


def seeds(v, f):
    """The model in every format the readers take, as bytes, by file extension."""
    off = "OFF\n%d %d 0\n" % (len(v), len(f)) + "".join("%.9g %.9g %.9g\n" % p for p in v) + \
          "".join("3 %d %d %d\n" % t for t in f)
    obj = "".join("v %.9g %.9g %.9g\n" % p for p in v) + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in f)
    header = "ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n" \
             "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
    ply_ascii = header % ("ascii", len(v), len(f)) + "".join("%.9g %.9g %.9g\n" % p for p in v) + \
        "".join("3 %d %d %d\n" % t for t in f)
    ply_binary = (header % ("binary_little_endian", len(v), len(f))).encode() + \
        b"".join(struct.pack("<3f", *p) for p in v) + b"".join(struct.pack("<B3i", 3, *t) for t in f)
    stl_ascii = "solid m\n" + "".join(
        " facet normal 0 0 0\n  outer loop\n" + "".join("   vertex %.9g %.9g %.9g\n" % v[i] for i in t) +
        "  endloop\n endfacet\n" for t in f) + "endsolid m\n"
    stl_binary = b" " * 80 + struct.pack("<I", len(f)) + b"".join(
        struct.pack("<12fH", 0, 0, 0, *v[t[0]], *v[t[1]], *v[t[2]], 0) for t in f)
    return {"off": [off.encode()], "obj": [obj.encode()], "ply": [ply_ascii.encode(), ply_binary],
            "stl": [stl_ascii.encode(), stl_binary]}


def mutate(data, rng, text):
    data = bytearray(data)
    for _ in range(rng.choice([1, 1, 2, 3, 5])):
        if not data:
            break
        kind = rng.randrange(8)
        at = rng.randrange(len(data))
        if kind == 0:  # bit flip
            data[at] ^= 1 << rng.randrange(8)
        elif kind == 1:  # a run of random bytes
            n = rng.randint(1, 8)
            data[at:at + n] = bytes(rng.randrange(256) for _ in range(n))
        elif kind == 2:  # insert
            data[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
        elif kind == 3:  # delete
            del data[at:at + rng.randint(1, 64)]
        elif kind == 4:  # duplicate a chunk
            n = rng.randint(1, 256)
            data[at:at] = data[at:at + n]
        elif kind == 5:  # cut short
            del data[at:]
        elif not text:  # binary: a float or an int32 replaced by an extreme one
            at -= at % 4
            value = struct.pack("<f", rng.choice([2e38, -2e38, 3.4e38, 1e-38, 1e-45, 0.0, -0.0, float("nan"),
                                                   float("inf"), 1e10])) if kind == 6 else \
                struct.pack("<i", rng.choice([-1, 0, 2 ** 31 - 1, -2 ** 31, 65536, 3]))
            data[at:at + 4] = value
        else:  # text: a number replaced by an extreme one, or two tokens swapped
            tokens = data.split(b" ")
            if len(tokens) > 2:
                i = rng.randrange(len(tokens))
                if kind == 6:
                    tokens[i] = rng.choice(EXTREME) + (b"\n" if tokens[i].endswith(b"\n") else b"")
                else:
                    j = rng.randrange(len(tokens))
                    tokens[i], tokens[j] = tokens[j], tokens[i]
                data = bytearray(b" ".join(tokens))
    return bytes(data)


def run(cmd, limit):
    t0 = time.time()
    try:
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=limit)
        return p.returncode, p.stderr.decode(errors="replace")[-400:], time.time() - t0
    except subprocess.TimeoutExpired:
        return "hang", "", time.time() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("model")
    ap.add_argument("seconds", type=float)
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--limit", type=float, default=30.0, help="seconds a run may take")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    work = tempfile.mkdtemp(prefix="cagekit-fuzz-cli-")
    v, f = read_off(a.model)
    inputs = seeds(v, f)
    cage = os.path.join(work, "cage.off")
    if subprocess.run([a.cli, "generate", a.model, "-o", cage], stdout=subprocess.DEVNULL).returncode != 0:
        sys.exit("the seed model does not give a verified cage")
    cage_text = open(cage, "rb").read()
    counts = {}  # (format, command) -> [runs, crash, hang, unverified, written on error]
    kept = 0
    deadline = time.time() + a.seconds
    n = 0

    def keep(kind, name, data, why):
        nonlocal kept
        d = os.path.join(a.out, kind)
        os.makedirs(d, exist_ok=True)
        path = os.path.join(d, "%05d-%s" % (n, name))
        open(path, "wb").write(data)
        open(path + ".why", "w").write(why + "\n")
        kept += 1

    while time.time() < deadline:
        n += 1
        ext = rng.choice(sorted(inputs))
        seed = rng.choice(inputs[ext])
        text = not seed.startswith(b" " * 80) and b"binary" not in seed[:200]
        command = rng.choice(["generate", "generate", "evaluate", "deform"])
        out = os.path.join(work, "out.obj")
        if os.path.exists(out):
            os.remove(out)
        if command == "generate" or rng.random() < 0.5:  # the model mutated
            data = mutate(seed, rng, text)
            target = os.path.join(work, "model." + ext)
            open(target, "wb").write(data)
            model, cage_in = target, cage
        else:  # the cage mutated (as OFF)
            data = mutate(cage_text, rng, True)
            model, cage_in = os.path.join(work, "seed.off"), os.path.join(work, "fuzzed-cage.off")
            open(model, "wb").write(inputs["off"][0])
            open(cage_in, "wb").write(data)
        name = os.path.basename(cage_in if model.endswith("seed.off") else model)
        if command == "generate":
            cmd = [a.cli, "generate", model, "-o", out]
        elif command == "evaluate":
            cmd = [a.cli, "evaluate", model, cage_in]
        else:
            cmd = [a.cli, "deform", model, cage_in, cage_in, "-o", out]
        code, err, _ = run(cmd, a.limit)
        key = (ext if not model.endswith("seed.off") else "cage", command)
        c = counts.setdefault(key, [0, 0, 0, 0, 0])
        c[0] += 1
        if code == "hang":
            c[2] += 1
            keep("hang", name, data, " ".join(cmd))
        elif code not in (0, 1, 2, 3):
            c[1] += 1
            keep("crash", name, data, "%s -> %s\n%s" % (" ".join(cmd), code, err))
        elif code in (1, 2) and os.path.exists(out):
            c[4] += 1
            keep("written-on-error", name, data, "%s -> %s" % (" ".join(cmd), code))
        elif command == "generate" and code in (0, 3) and os.path.exists(out):
            check, cerr, _ = run([a.cli, "evaluate", model, out], a.limit)
            if code == 0 and check != 0:
                c[3] += 1
                keep("unverified", name, data, "generate exited 0, evaluate %s:\n%s" % (check, cerr))
    print("%d runs in %.0f s, %d inputs kept in %s" % (n, a.seconds, kept, a.out))
    print("%-8s %-9s %6s %6s %6s %10s %16s" % ("input", "command", "runs", "crash", "hang", "unverified", "written on error"))
    for (fmt, command), c in sorted(counts.items()):
        print("%-8s %-9s %6d %6d %6d %10d %16d" % (fmt, command, *c))
    shutil.rmtree(work, ignore_errors=True)
    sys.exit(1 if kept else 0)


if __name__ == "__main__":
    main()
