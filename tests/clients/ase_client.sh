#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A real client reads what shear_md writes: a sheared frictional packing (so that the cell is tilted
# and the grains spin) saved as extended XYZ, read by Debian's python3-ase and compared with the
# HDF5 output of the same run (ase_reads_extxyz.py).
#   ase_client.sh <shear_md> <python3 with ase and h5py> <work-dir>
set -u
exe=$1
python=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$python" -c "import ase, h5py" 2> /dev/null || { echo "FAIL: $python has no ase or h5py (scripts/install-deps installs python3-ase, python3-h5py)"; exit 1; }
"$exe" --particles.count 64 --packing.phi 0.66 --contact.friction 0.3 --shear.inertial-number 0.01 --shear.strain 0.1 \
    --output.samples 20 --output.xyz final.xyz --out run.h5 > run.log 2>&1 || { echo "FAIL: shear_md failed (run.log)"; exit 1; }
"$python" "$here/ase_reads_extxyz.py" final.xyz run.h5
