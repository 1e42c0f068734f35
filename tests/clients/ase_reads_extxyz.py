#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""ASE (Debian's python3-ase) reads shear_md's extended XYZ, and what it reads is the state the
HDF5 output holds at the same step: positions, radii, lab-frame velocities, angular velocities,
the size class, the Lees-Edwards cell (the offset as the xy tilt of the second cell vector) and
pbc. Both files print 17 significant digits, so the values agree to the last bit or within a
few ulp where one of them is derived (the tilt): 1e-12 relative is far above that and far below
any real error.

    ase_reads_extxyz.py STATE.xyz RUN.h5
"""
import sys

import ase.io
import h5py
import numpy as np


def main(xyz_path, h5_path):
    atoms = ase.io.read(xyz_path, format="extxyz")
    with h5py.File(h5_path, "r") as f:
        group = f["/particles/all"]
        position = group["position/value"][-1]
        velocity = group["velocity/value"][-1]
        omega = group["angular_velocity/value"][-1]
        edges = group["box/edges/value"][-1]
        radius = group["radius"][...]
        species = group["species"][...]
        names = [str(n) for n in group["species"].attrs["names"]]
        step = group["position/step"][-1]
    failures = []

    def check(what, ours, theirs, scale):
        worst = float(np.max(np.abs(np.asarray(ours) - np.asarray(theirs)))) / scale
        ok = worst <= 1e-12
        print(f"{'ok' if ok else 'FAIL'} - {what}: largest relative difference {worst:.3g}")
        if not ok:
            failures.append(what)

    length = float(np.max(np.abs(edges)))
    speed = float(np.max(np.abs(velocity)))
    check("the cell (rows = cell vectors, the Lees-Edwards tilt in the second)", atoms.cell.array, edges, length)
    check("positions", atoms.positions, position, length)
    check("radii", atoms.arrays["radius"], radius, length)
    check("lab-frame velocities", atoms.arrays["velo"], velocity, speed)
    if np.any(omega):
        check("angular velocities", atoms.arrays["omega"], omega, float(np.max(np.abs(omega))))
    size_class = [names[s] for s in species]
    same_class = list(atoms.arrays["size_class"]) == size_class
    print(f"{'ok' if same_class else 'FAIL'} - the size class of every grain ({sum(c == 'large' for c in size_class)} large)")
    if not same_class:
        failures.append("size class")
    pbc = bool(np.all(atoms.pbc))
    print(f"{'ok' if pbc else 'FAIL'} - periodic in x, y and z")
    if not pbc:
        failures.append("pbc")
    same_step = int(atoms.info["step"]) == int(step)
    print(f"{'ok' if same_step else 'FAIL'} - the same step ({atoms.info['step']} and {step})")
    if not same_step:
        failures.append("step")
    print(f"{len(atoms)} grains, strain {atoms.info['strain']:.4g}, shear rate {atoms.info['shear_rate']:.4g} 1/s")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
