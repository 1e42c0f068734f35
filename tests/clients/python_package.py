#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The python package (python/grantherm) reads a shear_md file as HDF5's own h5dump does: every
/results scalar with its error and unit, the observables, the curves and the last frame. h5dump
prints 17 significant digits, so the values agree to the bit. A replica_exchange file is read as an
Ensemble: its temperatures, per-rung results and series as h5dump reads them. Then the bad input: a shear file
asked for as an ensemble, a truncated copy and an unfinished run each raise FormatError naming
the file and what is wrong, never a half-read object.

    python_package.py RUN.h5 LADDER.h5 WORK_DIR
"""
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

import grantherm

failures = []


def check(what, ok, detail=""):
    print(f"{'ok' if ok else 'FAIL'} - {what}{': ' + detail if detail else ''}")
    if not ok:
        failures.append(what)


def h5dump_values(path, dataset):
    """The dataset's values as h5dump prints them (-m %.17g, no indices, no attributes), flattened."""
    out = subprocess.run(["h5dump", "-y", "-A", "0", "-m", "%.17g", "-d", dataset, path], capture_output=True, text=True,
                         check=True).stdout
    body = out[out.index("DATA {") + 6:]
    body = body[: body.index("}")]
    return np.array([float(x) for x in body.replace(",", " ").split()])


def same(a, b):
    a, b = np.asarray(a, dtype=float).ravel(), np.asarray(b, dtype=float).ravel()
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def check_ensemble(path):
    e = grantherm.load_ensemble(path)
    check("the ladder's temperatures", same(e.temperature, h5dump_values(path, "/ladder/temperature")), str(e.temperature))
    check("per-rung results with errors", same(e.results["E"].value, h5dump_values(path, "/results/E"))
          and same(e.results["E"].error, h5dump_values(path, "/results/E_err")) and e.results["E"].unit == "J")
    check("a ladder series [samples, rungs]", "E" in e.ladder and e.ladder["E"]["value"].shape[1] == 3
          and same(e.ladder["E"]["value"], h5dump_values(path, "/ladder/E/value")), str(e.ladder["E"]["value"].shape))
    check("the quenches' series", "inherent/E_inherent" in e.ladder, ", ".join(sorted(e.ladder))[:200])


def main(path, ladder, work):
    check_ensemble(ladder)
    run = grantherm.load_shear(path)
    check("program and version", run.program == "shear_md" and run.version != "", f"{run.program} {run.version}")
    check("configuration holds the run's keys", run.configuration.get("particles.count") == "64", run.configuration.get("particles.count", "?"))
    mismatched = []
    for name, q in run.results.items():
        value = h5dump_values(path, "/results/" + name)
        if not same(q.value, value):
            mismatched.append(name)
        if not math.isnan(q.error) and not same(q.error, h5dump_values(path, "/results/" + name + "_err")):
            mismatched.append(name + "_err")
    check(f"{len(run.results)} /results scalars and errors equal h5dump's", not mismatched and len(run.results) > 20, ", ".join(mismatched))
    check("units read with the results", run.results["pressure"].unit == "Pa" and run.results["all/D_z"].unit == "m2 s-1",
          f"{run.results['pressure'].unit}, {run.results['all/D_z'].unit}")
    s = run.observables["shear_stress"]
    check("an observable series equals h5dump's", same(s["value"], h5dump_values(path, "/observables/shear_stress/value"))
          and same(s["time"], h5dump_values(path, "/observables/shear_stress/time")) and s.unit == "Pa")
    check("a curve equals h5dump's", same(run.curves["all"]["msd_z"], h5dump_values(path, "/curves/all/msd_z")))
    t = run.trajectory()
    check("the trajectory's positions equal h5dump's", same(t["position"], h5dump_values(path, "/particles/all/position/value")),
          str(t["position"].shape))
    check("the trajectory's Lees-Edwards cell", t["box_edges"].shape[-2:] == (3, 3) and t["box_edges"][-1][1][0] != 0.0)
    evt = grantherm.error_vs_time(run)
    check("error against run time", "fraction" in evt and same(evt["D_z_err"], h5dump_values(path, "/results/error_vs_time/D_z_err")))

    def refused(what, call, words):
        try:
            call()
        except grantherm.FormatError as e:
            check(what, all(w in str(e) for w in words), str(e))
            return
        except Exception as e:  # any other exception is a failure: it names neither file nor group
            check(what, False, f"{type(e).__name__}: {e}")
            return
        check(what, False, "no exception")

    refused("a shear file asked for as an ensemble", lambda: grantherm.load_ensemble(path), [path, "shear_md", "replica_exchange"])
    truncated = os.path.join(work, "truncated.h5")
    with open(path, "rb") as src, open(truncated, "wb") as dst:
        dst.write(src.read(os.path.getsize(path) // 2))
    refused("a truncated file", lambda: grantherm.load_shear(truncated), [truncated])
    missing = os.path.join(work, "no_results.h5")
    shutil.copy(path, missing)
    with h5py.File(missing, "r+") as f:
        del f["/results"]
    refused("a file without /results", lambda: grantherm.load_shear(missing), [missing, "/results"])
    unfinished = os.path.join(work, "unfinished.h5")
    shutil.copy(path, unfinished)
    with h5py.File(unfinished, "r+") as f:
        f.attrs["complete"] = 0
    refused("an unfinished run", lambda: grantherm.load_shear(unfinished), [unfinished, "not complete"])
    refused("a runs.tsv that is not one", lambda: grantherm.read_runs(path), [path, "header"])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3]))
