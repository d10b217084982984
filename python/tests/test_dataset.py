"""examples/cage_dataset.py on a LocalCluster of 2 workers: three real models and a corrupt file,
then a rerun that resumes without recomputing anything. Run by ctest (python_dataset)."""
import csv
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import cagekit

DATA = os.environ.get("CAGEKIT_DATA_DIR", "build/cgal-data/data/meshes")
SOURCE = os.environ.get("CAGEKIT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE, "examples", "cage_dataset.py")
MODELS = ["cow.off", "elephant.off", "hand.off"]


def run(folder, out, *extra):
    r = subprocess.run([sys.executable, SCRIPT, str(folder), str(out), "--workers", "2", "--max-vertices", "80", *extra],
                       capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def rows(out):
    with open(out / "cages.csv", newline="") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == ["model", "vertices", "volume_ratio", "E_c", "checks", "seconds", "error"]
        return {r["model"]: r for r in reader}


def test_dataset_cages_reports_failures_and_resumes(tmp_path):
    folder, out = tmp_path / "models", tmp_path / "out"
    folder.mkdir()
    for m in MODELS:
        if not os.path.exists(os.path.join(DATA, m)):
            pytest.skip(f"{m} is missing from {DATA}")
        shutil.copy(os.path.join(DATA, m), folder / m)
    (folder / "broken.off").write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 nan\n")  # truncated, a NaN
    (folder / "notes.txt").write_text("not a model")

    first = run(folder, out)
    print(first)
    assert "on 2 dask workers" in first
    assert "4 models" in first and "3 caged, 1 failed, 0 skipped" in first
    table = rows(out)
    assert sorted(table) == ["broken.off", "cow.off", "elephant.off", "hand.off"]
    broken = table["broken.off"]
    assert broken["error"] and "broken.off" in broken["error"] and broken["checks"] == "" and broken["vertices"] == ""
    for m in MODELS:
        r = table[m]
        assert r["error"] == "" and r["checks"] == "pass", r
        cage_path = out / (m[:-4] + "_cage.obj")
        cV, cF = cagekit.load_mesh(cage_path)
        assert len(cV) == int(r["vertices"]) <= 80
        # The cage file is the cage: evaluated again here, it encloses the model.
        V, F = cagekit.load_mesh(folder / m)
        e = cagekit.evaluate(V, F, cV, cF)
        assert e["checks"]["encloses"] and abs(e["volume_ratio"] - float(r["volume_ratio"])) < 1e-5 * e["volume_ratio"]
        assert float(r["seconds"]) > 0
    assert not [p for p in os.listdir(out) if p.startswith(".")]  # no temporary file left

    csv_before = (out / "cages.csv").read_bytes()
    mtimes = {p: os.stat(out / p).st_mtime_ns for p in os.listdir(out)}
    second = run(folder, out)
    print(second)
    assert "0 to cage, 4 already done" in second and "dask worker" not in second  # no cluster started and "0 caged, 0 failed, 4 skipped" in second
    assert (out / "cages.csv").read_bytes() == csv_before
    assert {p: os.stat(out / p).st_mtime_ns for p in os.listdir(out)} == mtimes  # nothing rewritten

    # A changed model is caged again; a removed cage too; the others stay.
    os.remove(out / "hand_cage.obj")
    (folder / "broken.off").write_text((folder / "cow.off").read_text().replace("OFF", "OFF", 1))
    os.utime(folder / "broken.off", ns=(mtimes["cages.csv"] + 10**9, mtimes["cages.csv"] + 10**9))
    third = run(folder, out)
    print(third)
    assert "2 to cage" in third and "2 caged, 0 failed, 2 skipped" in third
    table = rows(out)
    assert table["broken.off"]["checks"] == "pass" and table["hand.off"]["checks"] == "pass"
    assert table["cow.off"] == rows_before_cow(csv_before)
    assert os.stat(out / "cow_cage.obj").st_mtime_ns == mtimes["cow_cage.obj"]


def rows_before_cow(csv_bytes):
    reader = csv.DictReader(csv_bytes.decode().splitlines())
    return next(r for r in reader if r["model"] == "cow.off")
