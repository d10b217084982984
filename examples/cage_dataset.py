#!/usr/bin/env python3
"""Cages every model of a folder on a dask.distributed cluster.

usage: cage_dataset.py FOLDER OUT [--scheduler ADDRESS] [--workers N] [--max-vertices N] [--retry-failed]

Every .obj, .off, .ply and .stl file of FOLDER (not its subfolders) is caged with
cagekit.generate on a worker; the cage is written to OUT/<model file stem>_cage.obj and one row
per model to OUT/cages.csv (columns model, vertices, volume_ratio, E_c, checks, seconds, error).
A model that fails (a corrupt file, a model that cannot be caged, a worker that died) gets its
reason in the error column; the others go on. The CSV is rewritten atomically (a temporary file,
then a rename) after every model, so an interrupted run leaves a whole CSV of what was done.

A rerun resumes: a model is skipped when its row says checks "pass" with no error, its cage file
is there, newer than the model file, holds the row's vertex count, and (with --max-vertices) is
within the budget. A model whose row has an error or failed checks is retried only when its file
changed since that row was written (it is newer than cages.csv), or with --retry-failed.

Without --scheduler a LocalCluster of --workers processes (default 2, one thread each) runs
here. With --scheduler, the workers must import cagekit themselves (PYTHONPATH) and read FOLDER
at the same path; cages come back to this process, which alone writes OUT.

The cagekit module is found on PYTHONPATH, else in CAGEKIT_PYTHON, else in build/python next to
this script's folder; the local workers get the same path. See docs/python.md.
"""
import argparse
import csv
import io
import os
import sys
import time

COLUMNS = ["model", "vertices", "volume_ratio", "E_c", "checks", "seconds", "error"]
EXTENSIONS = (".obj", ".off", ".ply", ".stl")


def find_module():
    """Puts the folder of the cagekit module on sys.path and PYTHONPATH (for local workers)."""
    try:
        import cagekit  # noqa: F401
        return
    except ImportError:
        pass
    here = os.path.dirname(os.path.abspath(__file__))
    for folder in (os.environ.get("CAGEKIT_PYTHON"), os.path.join(here, "..", "build", "python")):
        if folder and os.path.isdir(folder):
            folder = os.path.abspath(folder)
            sys.path.insert(0, folder)
            os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (folder, os.environ.get("PYTHONPATH")) if p)
            try:
                import cagekit  # noqa: F401
                return
            except ImportError:
                sys.path.remove(folder)
    sys.exit("cage_dataset: cannot import cagekit; build it (cmake --build build --target cagekit-python) and set "
             "PYTHONPATH or CAGEKIT_PYTHON to build/python")


def failed_checks(checks):
    """The names of the checks a report's checks dict fails ("" when all pass)."""
    bad = [k for k in ("closed", "manifold", "oriented_outward", "encloses") if not checks.get(k)]
    bad += [k for k in ("self_intersecting", "surfaces_intersect") if checks.get(k)]
    if checks.get("vertices_outside"):
        bad.append(f"vertices_outside={checks['vertices_outside']}")
    return " ".join(bad)


def cage_model(path, max_vertices):
    """On a worker: (row, cage vertices, cage faces) for one model; failures go into the row."""
    name = os.path.basename(path)
    try:
        import cagekit  # imported on the worker
    except ImportError as e:
        return {"model": name, "error": f"the worker cannot import cagekit ({e}): put the module's folder "
                                        f"(build/python) on the workers' PYTHONPATH"}, None, None
    t0 = time.perf_counter()
    try:
        V, F = cagekit.load_mesh(path)
        cage = cagekit.generate(V, F, max_vertices=max_vertices)
    except (ValueError, RuntimeError, MemoryError) as e:
        return {"model": name, "seconds": f"{time.perf_counter() - t0:.3f}", "error": str(e)}, None, None
    r = cage.report
    bad = failed_checks(r["checks"])
    row = {"model": name, "vertices": len(cage.vertices),
           "volume_ratio": "" if r["volume_ratio"] is None else f"{r['volume_ratio']:.6g}",
           "E_c": "" if r["E_c"] is None else f"{r['E_c']:.6g}",
           "checks": "pass" if not bad else f"FAILED: {bad}",
           "seconds": f"{time.perf_counter() - t0:.3f}", "error": ""}
    return row, cage.vertices, cage.faces


def read_rows(csv_path):
    if not os.path.exists(csv_path):
        return {}
    with open(csv_path, newline="") as f:
        return {row["model"]: row for row in csv.DictReader(f) if row.get("model")}


def write_rows(csv_path, rows):
    """cages.csv, one row per model sorted by name, written to a temporary sibling then renamed."""
    text = io.StringIO()
    w = csv.DictWriter(text, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    for name in sorted(rows):
        w.writerow({k: rows[name].get(k, "") for k in COLUMNS})
    tmp = os.path.join(os.path.dirname(csv_path), f".cages.csv.tmp{os.getpid()}")
    with open(tmp, "w", newline="") as f:
        f.write(text.getvalue())
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, csv_path)


def is_done(row, model_path, cage_path, csv_mtime, max_vertices, retry_failed):
    """Whether a model's earlier row stands (see the module docstring: what "verified" means)."""
    import cagekit
    if row is None:
        return False
    model_mtime = os.path.getmtime(model_path)
    if row.get("error") or row.get("checks") != "pass":
        return not retry_failed and csv_mtime is not None and model_mtime <= csv_mtime
    if not os.path.exists(cage_path) or os.path.getmtime(cage_path) < model_mtime:
        return False
    try:
        V, _ = cagekit.load_mesh(cage_path)
        n = int(row["vertices"])
    except (ValueError, KeyError):
        return False
    return len(V) == n and (max_vertices == 0 or n <= max_vertices)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("folder", help="a folder of .obj, .off, .ply or .stl models")
    p.add_argument("out", help="where the cages and cages.csv go (created if missing)")
    p.add_argument("--scheduler", help="a dask.distributed scheduler's address (default: a LocalCluster here)")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    p.add_argument("--max-vertices", type=int, default=0, help="the cages' vertex budget (0: none; else >= 4)")
    p.add_argument("--retry-failed", action="store_true", help="retry models whose row has an error or failed checks")
    a = p.parse_args(argv)
    if not os.path.isdir(a.folder):
        p.error(f"'{a.folder}' is not a folder")
    if a.max_vertices != 0 and a.max_vertices < 4:
        p.error("--max-vertices needs at least 4 (0: no budget)")
    if a.workers < 1:
        p.error("--workers needs at least 1")
    find_module()
    os.makedirs(a.out, exist_ok=True)
    csv_path = os.path.join(a.out, "cages.csv")
    csv_mtime = os.path.getmtime(csv_path) if os.path.exists(csv_path) else None
    old = read_rows(csv_path)

    models = sorted(f for f in os.listdir(a.folder)
                    if f.lower().endswith(EXTENSIONS) and os.path.isfile(os.path.join(a.folder, f)))
    rows, todo, stems = {}, [], {}
    for name in models:
        stem = os.path.splitext(name)[0]
        if stem in stems:  # cow.off and cow.obj would write one cow_cage.obj
            rows[name] = {"model": name, "error": f"its cage would be {stem}_cage.obj, as {stems[stem]}'s: rename one"}
            continue
        stems[stem] = name
        path = os.path.abspath(os.path.join(a.folder, name))
        if is_done(old.get(name), path, os.path.join(a.out, f"{stem}_cage.obj"), csv_mtime, a.max_vertices,
                   a.retry_failed):
            rows[name] = old[name]
        else:
            todo.append(path)
    skipped = sum(1 for n in rows if rows[n] is old.get(n))  # earlier rows that stand
    print(f"cage_dataset: {len(models)} models in {a.folder}: {len(todo)} to cage, {skipped} already done", flush=True)
    caged, failed = 0, len(rows) - skipped  # stems taken twice fail here, before any work
    if todo:
        from dask.distributed import Client, LocalCluster, as_completed
        cluster = None
        if a.scheduler:
            client = Client(a.scheduler)
        else:
            cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        try:
            workers = len(client.scheduler_info()["workers"])
            print(f"cage_dataset: on {workers} dask worker{'s' if workers != 1 else ''} ({client.scheduler.address})",
                  flush=True)
            futures = {client.submit(cage_model, path, a.max_vertices, pure=False,
                                     key=f"cage-{os.path.basename(path)}-{time.time_ns()}"): path for path in todo}
            for future in as_completed(futures):
                name = os.path.basename(futures[future])
                try:
                    row, cV, cF = future.result()
                except Exception as e:  # the worker died (KilledWorker) or the task could not run
                    row, cV = {"model": name, "error": f"{type(e).__name__}: {e}"}, None
                if cV is not None:
                    import cagekit
                    cagekit.save_mesh(os.path.join(a.out, os.path.splitext(name)[0] + "_cage.obj"), cV, cF)
                rows[name] = row
                ok = not row.get("error") and row.get("checks") == "pass"
                caged += ok
                failed += not ok
                write_rows(csv_path, rows)
                print(f"  {name}: " + (f"{row['vertices']} vertices, volume ratio {row['volume_ratio']}, "
                                       f"{row['checks']}, {row['seconds']} s" if not row.get("error")
                                       else f"FAILED: {row['error']}"), flush=True)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    if not todo and (set(old) != set(rows) or not os.path.exists(csv_path)):
        write_rows(csv_path, rows)
    print(f"cage_dataset: {caged} caged, {failed} failed, {skipped} skipped (already done); {csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
