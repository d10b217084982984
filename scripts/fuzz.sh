#!/usr/bin/env bash
# Builds the libFuzzer target with clang + ASan/UBSan in build-fuzz/ and fuzzes loading plus
# generation for SECONDS (default 600). Crashes land in fuzz/crashes/; the corpus in build-fuzz/corpus.
# With CAGEKIT_FUZZ_LOAD_ONLY=1 in the environment, inputs are only loaded (the readers alone).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
bash scripts/deps.sh
command -v clang++ >/dev/null || apt-get install -y -qq clang libclang-rt-14-dev >/dev/null
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAGEKIT_FUZZ=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target cagekit-fuzz
mkdir -p build-fuzz/corpus fuzz/crashes
# Seeds: a few real models, each prefixed with the byte that selects its format.
for f in cube.off octahedron.off hedra.off u.off; do
  [ -f "build/cgal-data/data/meshes/$f" ] && { printf '\x00'; cat "build/cgal-data/data/meshes/$f"; } > "build-fuzz/corpus/seed-$f"
done
printf '\x00OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > build-fuzz/corpus/seed-tet
printf '\x01v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > build-fuzz/corpus/seed-tet-obj
printf '\x02ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > build-fuzz/corpus/seed-tet-ply
printf '\x00OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 3 0 1 3\n3 0 3 2 3 1 2 3\n' > build-fuzz/corpus/seed-tet-shared-lines
# Binary PLY (little-endian floats, uchar counts, int indices), binary STL and ASCII STL tetrahedra.
python3 - <<'PY'
import struct
v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
h = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
     "element face 4\nproperty list uchar int vertex_indices\nend_header\n").encode()
ply = h + b"".join(struct.pack("<3f", *p) for p in v) + b"".join(struct.pack("<B3i", 3, *t) for t in f)
stl = b" " * 80 + struct.pack("<I", 4) + b"".join(struct.pack("<12fH", 0, 0, 0, *v[t[0]], *v[t[1]], *v[t[2]], 0) for t in f)
ascii = "solid t\n" + "".join(" facet normal 0 0 0\n  outer loop\n" + "".join("   vertex %g %g %g\n" % v[i] for i in t) +
                               "  endloop\n endfacet\n" for t in f) + "endsolid t\n"
open("build-fuzz/corpus/seed-tet-binary-ply", "wb").write(b"\x02" + ply)
open("build-fuzz/corpus/seed-tet-binary-stl", "wb").write(b"\x03" + stl)
open("build-fuzz/corpus/seed-tet-ascii-stl", "wb").write(b"\x03" + ascii.encode())
PY
# OpenMesh (still used for decimation) keeps small static allocations it never frees; not ours to fix.
LSAN_OPTIONS=suppressions=fuzz/lsan.supp build-fuzz/bin/cagekit-fuzz build-fuzz/corpus -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=20000 \
  -artifact_prefix=fuzz/crashes/ -print_final_stats=1
