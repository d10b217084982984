"""The cagekit module against cagekit-cli: the same cage bit for bit, the same evaluation, the same
deformations, and clear ValueErrors for bad arrays. Run by ctest (python_module) with
PYTHONPATH=build/python, CAGEKIT_CLI and CAGEKIT_DATA_DIR set."""
import json
import os
import subprocess
import threading
import time
import warnings

import numpy as np
import pytest

import cagekit

CLI = os.environ.get("CAGEKIT_CLI", "build/bin/cagekit-cli")
DATA = os.environ.get("CAGEKIT_DATA_DIR", "build/cgal-data/data/meshes")


def model_path(name):
    path = os.path.join(DATA, name)
    if not os.path.exists(path):
        pytest.skip(f"{path} is missing (CMake unpacks libcgal-demo's data)")
    return path


def read_obj(path):
    """An OBJ's v and f lines, parsed here (not by cagekit): 17-digit doubles read back exactly."""
    V, F = [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if t and t[0] == "v":
                V.append([float(x) for x in t[1:4]])
            elif t and t[0] == "f":
                F.append([int(x.split("/")[0]) - 1 for x in t[1:4]])
    return np.array(V, dtype=np.float64), np.array(F, dtype=np.int64)


def cli(*args):
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    assert r.returncode in (0, 3), f"cagekit-cli {' '.join(map(str, args))} failed: {r.stderr}"
    return r


def without(d, *keys):
    return {k: v for k, v in d.items() if k not in keys}


# cow with the README's budget, cow's method cage alone, armadillo at the paper's budget.
CASES = [
    ("cow.off", {"max_vertices": 100}, ["--max-vertices", "100"]),
    ("cow.off", {"tighten": False, "voxel_size": 0.05}, ["--no-tighten", "--voxel-size", "0.05"]),
    ("armadillo.off", {"max_vertices": 139}, ["--max-vertices", "139"]),
]


@pytest.mark.parametrize("name,kwargs,flags", CASES, ids=["cow-100", "cow-method", "armadillo-139"])
def test_generate_matches_cli_bit_for_bit(tmp_path, name, kwargs, flags):
    path = model_path(name)
    t0 = time.perf_counter()
    cli("generate", path, "-o", tmp_path / "cli.obj", "--report", tmp_path / "cli.json", *flags)
    t_cli = time.perf_counter() - t0
    V, F = cagekit.load_mesh(path)
    t0 = time.perf_counter()
    cage = cagekit.generate(V, F, **kwargs)
    t_module = time.perf_counter() - t0
    print(f"{name} {kwargs}: module {t_module * 1000:.0f} ms, cli {t_cli * 1000:.0f} ms (process, load and write included)")

    cV, cF = read_obj(tmp_path / "cli.obj")
    assert cage.vertices.dtype == np.float64 and cage.faces.dtype == np.int32
    assert cage.vertices.shape == cV.shape and cage.faces.shape == cF.shape
    assert np.array_equal(cage.vertices, cV), "the module's cage vertices differ from the CLI's"
    assert np.array_equal(cage.faces, cF)
    cagekit.save_mesh(tmp_path / "module.obj", cage.vertices, cage.faces)
    assert (tmp_path / "module.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()

    # The same report but for what differs by nature: timings, the model's path.
    report = json.loads((tmp_path / "cli.json").read_text())
    assert without(cage.report, "timings_ms", "model", "tighten") == without(report, "timings_ms", "model", "tighten")
    timing_free = ("collapse_ms", "sweep_ms")
    assert without(cage.report["tighten"], *timing_free) == without(report["tighten"], *timing_free)
    assert cage.report["model"] == {"path": "", "vertices": report["model"]["vertices"], "faces": report["model"]["faces"]}
    checks = cage.report["checks"]
    assert cage.checks_pass and checks["closed"] and checks["manifold"] and checks["encloses"]
    assert not checks["self_intersecting"] and checks["vertices_outside"] == 0
    if "max_vertices" in kwargs:
        assert len(cage.vertices) <= kwargs["max_vertices"]


def test_generate_accepts_lists_and_other_dtypes():
    path = model_path("cow.off")
    V, F = cagekit.load_mesh(path)
    a = cagekit.generate(V, F, voxel_size=0.08, tighten=False)
    b = cagekit.generate(V.astype(np.float64).tolist(), F.astype(np.uint32), voxel_size=0.08, tighten=False)
    assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces)
    # Fortran order and a view with strides are copied into core's layout, not misread.
    c = cagekit.generate(np.asfortranarray(V), np.asfortranarray(F.astype(np.int64)), voxel_size=0.08, tighten=False)
    assert np.array_equal(a.vertices, c.vertices)


def test_evaluate_matches_cli(tmp_path):
    path = model_path("cow.off")
    cli("generate", path, "-o", tmp_path / "cage.obj", "--max-vertices", "65")
    cli("evaluate", path, tmp_path / "cage.obj", "--report", tmp_path / "eval.json")
    report = json.loads((tmp_path / "eval.json").read_text())
    V, F = cagekit.load_mesh(path)
    cV, cF = cagekit.load_mesh(tmp_path / "cage.obj")
    e = cagekit.evaluate(V, F, cV, cF)
    assert set(e) == set(report)
    assert without(e, "timings_ms", "model", "cage_path") == without(report, "timings_ms", "model", "cage_path")
    assert e["cage"]["vertices"] == len(cV) <= 65 and e["checks"]["encloses"] is True
    # A cage moved away no longer encloses the model: the checks say so.
    moved = cagekit.evaluate(V, F, cV + [10.0, 0, 0], cF)
    assert moved["checks"]["encloses"] is False


def posed(cage_V):
    """A pose that is not affine: the cage twisted about z and stretched along x."""
    c = cage_V - cage_V.mean(axis=0)
    a = 0.6 * c[:, 2] / np.abs(c[:, 2]).max()
    x = np.cos(a) * c[:, 0] - np.sin(a) * c[:, 1]
    y = np.sin(a) * c[:, 0] + np.cos(a) * c[:, 1]
    return np.stack([1.3 * x, y, c[:, 2]], axis=1) + cage_V.mean(axis=0)


@pytest.mark.parametrize("coordinates", ["mvc", "green"])
def test_deformer_matches_cli(tmp_path, coordinates):
    path = model_path("cow.off")
    cli("generate", path, "-o", tmp_path / "cage.obj", "--max-vertices", "65")
    V, F = cagekit.load_mesh(path)
    cV, cF = cagekit.load_mesh(tmp_path / "cage.obj")
    P = posed(cV)
    cagekit.save_mesh(tmp_path / "posed.obj", P, cF)
    cli("deform", path, tmp_path / "cage.obj", tmp_path / "posed.obj", "-o", tmp_path / "out.obj",
        "--coordinates", coordinates, "--report", tmp_path / "deform.json")
    expected, _ = read_obj(tmp_path / "out.obj")
    t0 = time.perf_counter()
    d = cagekit.Deformer(V, cV, cF, coordinates=coordinates)
    t_bind = time.perf_counter() - t0
    out = d.deform(P)
    print(f"{coordinates}: bind {t_bind * 1000:.0f} ms")
    assert d.coordinates == coordinates and d.encloses and d.model_points == len(V) and d.cage_vertices == len(cV)
    assert np.array_equal(out, expected), f"max difference {np.abs(out - expected).max()}"
    report = json.loads((tmp_path / "deform.json").read_text())
    assert d.weights_bytes == report["weights_bytes"]
    assert d.folds(P) == {k: report["deformed_cage"][k] for k in ("self_intersecting", "intersecting_faces", "inverted_faces")}
    # The rest pose gives the model back (both coordinates reproduce points inside the cage).
    diag = np.linalg.norm(V.max(0) - V.min(0))
    assert np.abs(d.deform(cV) - V).max() < 1e-5 * diag
    # move_vertex from the rest pose: the same as deform() of that pose, to float precision.
    to = cV[7] + [0.05, -0.03, 0.02]
    moved = d.move_vertex(7, to)
    pose = cV.copy()
    pose[7] = to
    assert np.abs(moved - d.deform(pose)).max() < 1e-5 * diag
    assert np.abs(moved - V).max() > 1e-3 * diag  # it did move the model


def test_mvc_reproduces_a_translation():
    V, F = cagekit.load_mesh(model_path("cow.off"))
    cage = cagekit.generate(V, F, voxel_size=0.08, tighten=False)
    d = cagekit.Deformer(V, cage.vertices, cage.faces)
    shift = np.array([0.3, -0.2, 0.1])
    assert np.abs(d.deform(cage.vertices + shift) - (V + shift)).max() < 1e-5


def test_bad_arrays_raise_value_error_saying_what_is_wrong():
    V, F = cagekit.load_mesh(model_path("cow.off"))
    cases = [
        (lambda: cagekit.generate(V[:, :2], F), r"V must be an \(n, 3\) array .* got shape \(2904, 2\)"),
        (lambda: cagekit.generate(V.ravel(), F), r"reshape a flat array"),
        (lambda: cagekit.generate(np.where(np.arange(len(V))[:, None] == 5, np.nan, V), F),
         r"V has 3 coordinates that are NaN or infinite \(the first in row 5\)"),
        (lambda: cagekit.generate(V, np.vstack([F, [[0, 1, len(V)]]])),
         rf"F\[{len(F)}\] refers to vertex {len(V)}, but there are {len(V)} vertices"),
        (lambda: cagekit.generate(V, F - 1), r"refers to vertex -1"),
        (lambda: cagekit.generate(np.zeros((0, 3)), F[:0]), r"V is empty"),
        (lambda: cagekit.generate(V, F.astype(float)), r"F must hold integer vertex indices, got dtype float64"),
        (lambda: cagekit.generate(V.astype(str), F), r"V must hold real numbers"),
        (lambda: cagekit.generate(None, F), r"V is None"),
        (lambda: cagekit.generate([[0, 0], [1]], F), r"V is not an array numpy can read"),
        (lambda: cagekit.generate(V, F, max_vertices=2), r"max_vertices needs a whole number of cage vertices, at least 4"),
        (lambda: cagekit.generate(V, F, voxel_size=-1.0), r"voxel_size needs a positive finite number"),
        (lambda: cagekit.generate(V, F, voxel_size=0.1, resolution=10), r"at most one of voxel_size and resolution"),
        (lambda: cagekit.generate(V, F, mu0=2.0), r"0 < mu0 <= mu1"),
        (lambda: cagekit.generate(V, F, union="fast"), r"union takes 'corefine' or 'nef'"),
        (lambda: cagekit.generate(V, F, voxel_size=1e-5), r"give a larger voxel_size"),  # core's grid cap, CLI's advice
        (lambda: cagekit.generate(np.zeros((4, 3)), F[:0]), r"single point"),  # core's messages
        (lambda: cagekit.generate([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], [[0, 1, 2], [1, 3, 2]]), r"flat"),
        (lambda: cagekit.evaluate(V, F, V, F[:0]), r"cage_F is empty"),
        (lambda: cagekit.Deformer(V, V[:10], F[:2]), r"refers to vertex"),
        (lambda: cagekit.Deformer(V, V, F[:10]), r"not a closed, consistently oriented triangle mesh"),  # core's check_bindable_cage
        (lambda: cagekit.Deformer(V, V, F, coordinates="harmonic"), r"coordinates takes 'mvc' or 'green'"),
        (lambda: cagekit.load_mesh("/nonexistent/cow.off"), r"/nonexistent/cow.off"),
        (lambda: cagekit.save_mesh("/tmp/x.xyz", V, F), r"unsupported format"),
    ]
    for call, pattern in cases:
        with pytest.raises(ValueError, match=pattern):
            call()


def test_deformer_checks_poses():
    V, F = cagekit.load_mesh(model_path("cow.off"))
    cage = cagekit.generate(V, F, voxel_size=0.08, tighten=False)
    d = cagekit.Deformer(V, cage.vertices, cage.faces, coordinates="green")
    with pytest.raises(ValueError, match=r"posed_cage_V has 3 vertices, the cage \d+"):
        d.deform(cage.vertices[:3])
    with pytest.raises(ValueError, match=r"cage vertex 100000 does not exist"):
        d.move_vertex(100000, [0, 0, 0])
    with pytest.raises(ValueError, match=r"to must be one position, 3 numbers, got 4"):
        d.move_vertex(0, [0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"NaN"):
        d.move_vertex(0, [np.nan, 0, 0])


def test_a_cage_that_does_not_enclose_warns():
    V, F = cagekit.load_mesh(model_path("cow.off"))
    cage = cagekit.generate(V, F, voxel_size=0.08, tighten=False)
    with pytest.warns(UserWarning, match="does not enclose every model vertex"):
        d = cagekit.Deformer(V, cage.vertices * 0.5, cage.faces)
    assert not d.encloses


def test_save_mesh_is_atomic_and_round_trips(tmp_path):
    V, F = cagekit.load_mesh(model_path("cow.off"))
    for ext in ("obj", "off", "ply"):
        p = tmp_path / f"cow.{ext}"
        cagekit.save_mesh(p, V, F)
        V2, F2 = cagekit.load_mesh(str(p))
        assert np.array_equal(V, V2) and np.array_equal(F, F2)
    target = tmp_path / "cow.obj"
    before = target.read_bytes()
    with pytest.raises(ValueError):
        cagekit.save_mesh(tmp_path / "missing" / "cow.obj", V, F)
    with pytest.raises(ValueError):  # bad arrays: the existing file is not touched
        cagekit.save_mesh(target, V, F + len(V))
    assert target.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cow.obj", "cow.off", "cow.ply"]  # no temporary left


def test_long_calls_release_the_gil():
    V, F = cagekit.load_mesh(model_path("armadillo.off"))
    ticks = 0
    worker = threading.Thread(target=lambda: cagekit.generate(V, F, tighten=False, voxel_size=8.0))
    t0 = time.perf_counter()
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    elapsed = time.perf_counter() - t0
    # With the GIL held the loop would not run while the cage is built (a tick or two); released,
    # it ticks about once a millisecond (10 is far below that, for a loaded machine).
    print(f"{ticks} ticks of the main thread in {elapsed * 1000:.0f} ms of generate")
    assert elapsed > 0.05, "generate was too quick to tell"
    assert ticks >= 10, f"{ticks} ticks in {elapsed:.2f} s: the GIL was held"


def test_docstrings():
    for obj in (cagekit, cagekit.generate, cagekit.evaluate, cagekit.Deformer, cagekit.Deformer.deform,
                cagekit.Deformer.move_vertex, cagekit.Deformer.folds, cagekit.load_mesh, cagekit.save_mesh, cagekit.Cage):
        assert obj.__doc__ and len(obj.__doc__) > 40, obj


def test_ctrl_c_stops_generate():
    import signal
    V, F = cagekit.load_mesh(model_path("armadillo.off"))
    t0 = time.perf_counter()
    cagekit.generate(V, F, max_vertices=139)
    full = time.perf_counter() - t0
    timer = threading.Timer(0.1, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        cagekit.generate(V, F, max_vertices=139)
        time.sleep(5)  # not reached when generate saw the signal; if it did not, the signal lands here
    stopped = time.perf_counter() - t0
    print(f"generate on armadillo: {full * 1000:.0f} ms whole, stopped by Ctrl+C after {stopped * 1000:.0f} ms")
    assert stopped < full, "generate ran to its end instead of stopping"


def test_triangles_with_a_repeated_vertex_are_dropped_as_the_readers_drop_them(tmp_path):
    V, F = cagekit.load_mesh(model_path("cow.off"))
    with_degenerate = np.vstack([F, [[0, 0, 1], [5, 6, 5]]])
    a = cagekit.generate(V, F, voxel_size=0.08, tighten=False)
    b = cagekit.generate(V, with_degenerate, voxel_size=0.08, tighten=False)
    assert np.array_equal(a.vertices, b.vertices) and b.report["model"]["faces"] == len(F)
    # The reader does the same with a file holding them.
    cagekit.save_mesh(tmp_path / "cow.obj", V, with_degenerate)
    assert np.array_equal(cagekit.load_mesh(tmp_path / "cow.obj")[1], F)
