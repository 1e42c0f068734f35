#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The python package reads a study as the C++ tools wrote it: every row of study_report's
table.tsv that names one file equals what grantherm reads from that file (to the 1e-8 the table
prints), and every line of runs.tsv (workflow/scripts/summarize, 15 digits) equals grantherm's
read of its HDF5 dataset to 1e-14, error and unit included.

    python_reads_study.py REPORT_DIR RESULTS_DIR
"""
import math
import os
import sys

import grantherm


def close(a, b, tolerance):
    if math.isnan(a) and math.isnan(b):
        return True
    return abs(a - b) <= tolerance * abs(b) + 1e-300


def find(tree, key):
    """The first number under ``key`` anywhere in a JSON tree (as the CI study's grep finds it)."""
    if isinstance(tree, dict):
        if key in tree and isinstance(tree[key], (int, float)):
            return float(tree[key])
        children = tree.values()
    elif isinstance(tree, list):
        children = tree
    else:
        return None
    for child in children:
        found = find(child, key)
        if found is not None:
            return found
    return None


def main(report, results):
    runs, failures, checked = {}, [], 0

    def run(path):
        if path not in runs:
            runs[path] = grantherm.Run(path)
        return runs[path]

    for row in grantherm.read_table(os.path.join(report, "table.tsv")):
        source = row["source"]
        if source.startswith(("inverse-variance mean of ", "ratio of ")):
            continue
        path, dataset = source.split(":", 1)
        if path.endswith(".h5"):
            ours = run(path).quantity(dataset).value
        elif path.endswith(".json"):
            ours = find(grantherm.read_summary(path), dataset)
        else:
            continue
        checked += 1
        if ours is None or not close(row["value"].value, ours, 1e-8):
            failures.append(f"{row['quantity']} ({source}): table {row['value'].value}, grantherm {ours}")
    print(f"{'ok' if not failures else 'FAIL'} - {checked} table.tsv entries equal grantherm's reads of their sources")
    lines = grantherm.read_runs(os.path.join(report, "runs.tsv"))
    summarized = 0
    for (path, dataset), q in lines.items():
        if not path.endswith(".h5"):
            continue
        theirs = run(os.path.join(results, path)).quantity(dataset)
        summarized += 1
        if not (close(q.value, theirs.value, 1e-14) and close(q.error, theirs.error, 1e-14) and q.unit == theirs.unit):
            failures.append(f"runs.tsv {path} {dataset}: {q} against {theirs}")
    print(f"{'ok' if not failures else 'FAIL'} - {summarized} runs.tsv lines equal grantherm's reads of the HDF5 files")
    for f in failures[:20]:
        print("  " + f)
    return 0 if not failures and checked >= 60 and summarized >= 100 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
