#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""MDAnalysis (Debian's python3-mdanalysis 2.4) and our H5MD: its H5MDReader refuses SI lengths
("length unit 'm' is not recognized"), which H5MD 1.1 allows, so docs/python.md gives the recipe
that works: the frames read by python/grantherm into a MemoryReader, in Å, with each frame's
triclinic cell (the Lees–Edwards tilt) as MDAnalysis dimensions. This checks both: the refusal
is still what it was (so the docs stay true), and the recipe's Universe holds our positions and
cells to float32 precision.

    mdanalysis_recipe.py RUN.h5
"""
import sys
import warnings

warnings.filterwarnings("ignore")

import MDAnalysis as mda  # noqa: E402
import numpy as np  # noqa: E402
from MDAnalysis.lib.mdamath import triclinic_box, triclinic_vectors  # noqa: E402

import grantherm  # noqa: E402

failures = []


def check(what, ok, detail=""):
    print(f"{'ok' if ok else 'FAIL'} - {what}{': ' + detail if detail else ''}")
    if not ok:
        failures.append(what)


def universe(path):
    """The recipe of docs/python.md: our frames in an MDAnalysis Universe (lengths in Å)."""
    t = grantherm.load_shear(path).trajectory()
    u = mda.Universe.empty(t["position"].shape[1], trajectory=True)
    u.load_new(t["position"] * 1e10, format=mda.coordinates.memory.MemoryReader, order="fac",
               dimensions=np.array([triclinic_box(*(edges * 1e10)) for edges in t["box_edges"]]))
    u.add_TopologyAttr("radii", t["radius"] * 1e10)
    return u, t


def main(path):
    empty = mda.Universe.empty(grantherm.load_shear(path).trajectory()["position"].shape[1])
    try:
        empty.load_new(path, format="H5MD")
        check("MDAnalysis's H5MDReader still refuses SI lengths (else docs/python.md needs its recipe no more)", False,
              "it read the file")
    except RuntimeError as e:
        check("MDAnalysis's H5MDReader refuses SI lengths, as docs/python.md says", "length unit 'm'" in str(e), str(e)[:120])
    u, t = universe(path)
    check("one MDAnalysis frame per saved frame", u.trajectory.n_frames == t["position"].shape[0], str(u.trajectory.n_frames))
    worst, cell = 0.0, 0.0
    for k, ts in enumerate(u.trajectory):
        ours = t["position"][k] * 1e10
        worst = max(worst, float(np.max(np.abs(ts.positions - ours) / np.max(np.abs(ours)))))
        edges = t["box_edges"][k] * 1e10
        cell = max(cell, float(np.max(np.abs(triclinic_vectors(ts.dimensions) - edges)) / np.max(np.abs(edges))))
    # float32 holds 7 digits: 1e-6 relative
    check("positions in Å equal ours", worst <= 1e-6, f"largest relative difference {worst:.2g}")
    check("the triclinic cell with the Lees-Edwards tilt equals ours", cell <= 1e-6 and t["box_edges"][-1][1][0] != 0.0,
          f"largest relative difference {cell:.2g}")
    check("radii carried", np.allclose(u.atoms.radii, t["radius"] * 1e10, rtol=1e-6))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
